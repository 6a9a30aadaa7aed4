"""A live run: frames from a source (a followed folder, an OpenIGTLink connection) through one
:class:`echofusion.Pipeline`, a status line per frame, the live view kept up to date
(:mod:`echofusion.live.view`), and the run folder written when the run stops, whatever stops it.

The loop (:func:`run_live`) asks the source for the next frame, processes it, lets the source
answer (OpenIGTLink sends the pose back), and stops on the first of the
:class:`~echofusion.live.stop.StopConditions` or a signal; then :meth:`LiveRun.finish` writes
the run folder (built beside OUT and put in place complete, :mod:`echofusion.io.run_folder`).
"""

from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path
from typing import Protocol

from echofusion.errors import EchoFusionError, InputError
from echofusion.io.output import claim_output
from echofusion.io.trajectory import write_tum
from echofusion.io.volume import Volume
from echofusion.live.coverage import Coverage, surface_coverage
from echofusion.live.stop import StopWatch, stop_on_signals
from echofusion.live.view import live_dir_for, near_axis, write_coverage_png, write_status


@dataclasses.dataclass
class LiveFrame:
    """One frame from a live source: the volume (LPS), its time (s from the first frame), a name
    for the status line (the file name, the OpenIGTLink device) and the sender's time stamp. (The
    pipeline keeps the volume for the compounding at the end, not the file: a scanner may remove it.)"""

    volume: Volume
    time_s: float
    name: str
    timestamp: float | None = None


class Source(Protocol):
    """Where a live run's frames come from."""

    def next_frame(self) -> LiveFrame | None:
        """The next frame, or None when none is ready yet (the loop waits and asks again)."""

    def reply(self, frame: LiveFrame, result, run: "LiveRun") -> None:
        """Answer the frame's sender, once the frame is processed (nothing for a folder)."""

    def close(self) -> None: ...


class LiveRun:
    """Frames into ``pipeline``; the live view in ``live_dir`` (default ``OUT.live``), refreshed
    every ``view_every`` frames; the run folder ``out`` written by :meth:`finish`. OUT is checked
    now (it must be free, or ``overwrite``; never one of ``inputs``), so that a live session does
    not end in an error about OUT."""

    def __init__(self, pipeline, out: str | Path, overwrite: bool = False, live_dir: str | Path | None = None,
                 view_every: int = 5, progress: bool = True, inputs=()):
        if view_every < 1:
            raise InputError(f"the live view's refresh interval must be at least 1 frame, got {view_every}")
        self.pipeline, self.out, self.overwrite = pipeline, Path(out), overwrite
        self.inputs = [Path(p) for p in inputs]
        with claim_output(self.out, overwrite, folder=True, inputs=self.inputs):
            pass                                   # the same rule finish() applies, checked up front
        self.live_dir = Path(live_dir) if live_dir is not None else live_dir_for(self.out)
        self.live_dir.mkdir(parents=True, exist_ok=True)
        self.view_every, self.progress = int(view_every), progress
        self.results: list = []            # the pipeline's FrameResults, in frame order
        self.given = 0
        self._pending: dict[int, LiveFrame] = {}
        self.coverage: Coverage | None = None
        self.history: list[tuple[int, float]] = []
        self._axis = None
        self.view_seconds = 0.0                 # what the last refresh of the live view took
        self._start = time.monotonic()

    @property
    def frames(self) -> int:
        """Frames decided so far (the pipeline holds the first ones until it has found the sector)."""
        return len(self.results)

    @property
    def rate(self) -> float:
        """Frames given per second since the run started."""
        return self.given / max(time.monotonic() - self._start, 1e-9)

    @property
    def coverage_fraction(self) -> float | None:
        return None if self.coverage is None else self.coverage.fraction

    @property
    def localised(self) -> int:
        return sum(r.T_model_from_volume is not None for r in self.results)

    def process(self, frame: LiveFrame) -> list:
        """One frame into the pipeline. Returns ``[(LiveFrame, FrameResult)]`` of the frames decided
        by it: this one, none while the pipeline waits for the volumes to find the sector in
        (then ``[(frame, its "pending" result)]``), or all the held ones once it has. Prints a
        status line per frame; refreshes the live view every ``view_every`` decided frames."""
        number = self.given
        self.given += 1
        self._pending[number] = frame
        result = self.pipeline.process(frame.volume, time_s=frame.time_s, frame_index=number)
        decided = list(self.pipeline.results[len(self.results):])
        before = self.frames
        self.results.extend(decided)
        if before // self.view_every != self.frames // self.view_every:
            self.refresh_view()
        if not decided:
            decided_pairs = [(frame, result)]
        else:
            decided_pairs = [(self._pending.pop(r.index), r) for r in decided]
        if self.progress:
            for f, r in decided_pairs:
                print(self.status_line(f, r), file=sys.stderr, flush=True)
        return decided_pairs

    def status_line(self, frame: LiveFrame, result) -> str:
        reason = f" ({result.reason})" if getattr(result, "reason", None) else ""
        coverage = "" if self.coverage is None else f", coverage {100 * self.coverage.fraction:.0f} %"
        localised = sum(r.T_model_from_volume is not None for r in self.results[:result.index + 1])
        return (f"live: frame {result.index + 1} {frame.name}: {result.status}{reason}; {localised} localised, "
                f"{self.rate:.2f} frames/s{coverage}")

    def refresh_view(self) -> None:
        """Recompute the coverage from the pipeline's snapshot; rewrite the live view's files."""
        from echofusion.io.mesh import write_mesh

        started = time.perf_counter()
        snap = self.pipeline.snapshot()
        self.coverage = surface_coverage(snap.vertices, snap.triangles)
        self.history.append((self.frames, self.coverage.fraction))
        if self._axis is None and self.coverage.seen.any():
            self._axis = near_axis(self.coverage)     # fixed once: the near side is the side first seen
        write_mesh(self.live_dir / "mesh.ply", snap.vertices, snap.triangles)
        localised = [r for r in self.results if r.T_model_from_volume is not None and r.fragment == 0]
        write_tum(self.live_dir / "trajectory.tum", [r.time_s for r in localised],
                  [r.T_model_from_volume for r in localised])
        write_coverage_png(self.live_dir / "coverage.png", self.coverage,
                           self._axis if self._axis is not None else near_axis(self.coverage), self.history,
                           title=f"{self.frames} frames")
        self.view_seconds = time.perf_counter() - started
        write_status(self.live_dir, self.status())

    def status(self) -> dict:
        last = self.results[-1] if self.results else None
        return {"frames": self.frames, "frames_given": self.given, "localised_frames": self.localised,
                "last_status": None if last is None else last.status,
                "frames_per_s": round(self.rate, 3), "out": str(self.out),
                "view_refresh_s": round(self.view_seconds, 4),
                "coverage": None if self.coverage is None else self.coverage.to_json()}

    def finish(self, why: str) -> dict:
        """Refresh the live view one last time and write the run folder; returns the metrics."""
        if not self.given:
            raise InputError(f"no frame came before the run stopped ({why}): nothing to write into {self.out}")
        if self.progress:
            print(f"live: stopping ({why}) after {self.given} frames; writing {self.out}", file=sys.stderr, flush=True)
        metrics = self.pipeline.finish(self.out, overwrite=self.overwrite)
        self.results = list(self.pipeline.results)   # with the frames held for the sector, if any
        try:
            self.refresh_view()                      # the final state of the live view
        except EchoFusionError as exc:
            print(f"live: warning: the live view was not updated: {exc}", file=sys.stderr)
        return metrics


def run_live(source: Source, run: LiveRun, watch: StopWatch, poll_s: float = 0.1) -> tuple[dict, str]:
    """Frames from ``source`` into ``run`` until ``watch`` says stop; then the run folder. Returns
    ``(metrics, why it stopped)``. The run folder is written however the loop ends (a stop
    condition, a signal, an error in a frame), except when a second Ctrl-C aborts it: then
    ``KeyboardInterrupt`` propagates and OUT is left as it was."""
    why = None
    with stop_on_signals(watch):
        try:
            while (why := watch.reason()) is None:
                frame = source.next_frame()
                if frame is None:
                    watch.wait(poll_s)
                    continue
                for decided, result in run.process(frame):
                    source.reply(decided, result, run)
                watch.frame_done()
        except KeyboardInterrupt:
            source.close()
            raise
        except BaseException as exc:
            source.close()
            why = f"error: {exc}"
            if run.given:
                _finish_keeping(run, why)
            raise
        source.close()
        return run.finish(why), why


def _finish_keeping(run: LiveRun, why: str) -> None:
    """Write the run folder after an error; a failure here must not hide the first error."""
    try:
        run.finish(why)
    except EchoFusionError as exc:
        print(f"live: could not write {run.out} after the error: {exc}", file=sys.stderr)
