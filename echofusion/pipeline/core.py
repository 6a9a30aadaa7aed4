"""The Pipeline API: one volume at a time in, a pose and a status out; the run folder at the end.

::

    from echofusion import Pipeline, PipelineConfig
    pipe = Pipeline(PipelineConfig(), segmenter)            # sector: detected from the first volumes
    for volume in volumes:
        r = pipe.process(volume)                            # FrameResult: r.status, r.T_model_from_volume
    snap = pipe.snapshot()                                  # fused mesh, coverage, (compounded volume)
    metrics = pipe.finish("OUT")                            # the complete run folder, as ``echofusion run``

A sequence on disk: ``Pipeline.for_sequence(sequence, config, segmenter)`` (its probe geometry or
the sector detected on frames spread over it, as ``echofusion run`` does) and
:meth:`Pipeline.process_sequence`, which segments the next frame in a background thread while the
current one is tracked (``config.lookahead``; the results are those of one frame after the other:
only tracking depends on earlier frames, and it runs in frame order).

Frames: ``T_model_from_volume`` (4x4, mm) takes a point of the frame's volume frame into its
fragment's model frame, the volume frame of the fragment's first frame (fragment 0: the run's
first localised frame).
"""

from __future__ import annotations

import collections
import concurrent.futures
import dataclasses
import time
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from echofusion.config import check as check_config
from echofusion.errors import InputError
from echofusion.io.sequence import Sequence
from echofusion.io.volume import Volume
from echofusion.pipeline import stages
from echofusion.pipeline.config import PipelineConfig, for_target
from echofusion.pipeline.frames import FrameStore
from echofusion.pipeline.progress import Progress
from echofusion.pipeline.stages import Frame, timed
from echofusion.resources import require_memory, run_memory_bytes
from echofusion.segment.base import SegmentationResult


@dataclasses.dataclass
class FrameResult:
    """What the pipeline decided for one frame. ``index``: its place in the run (0-based, in the
    order given); ``frame_index``: the sequence's index; ``status``: ``initial``, ``tracked``,
    ``relocalised``, ``reset``, ``lost`` or ``pending`` (held until the sector is detected: its
    result comes with a later call, see :attr:`Pipeline.results`); ``T_model_from_volume``: 4x4 mm
    pose in fragment ``fragment``'s model frame, None when not localised; ``seconds``: this frame's
    time per stage; ``segmentation``: the frame's label (None while pending)."""

    index: int
    frame_index: int
    time_s: float
    status: str
    reason: str
    fragment: int | None
    T_model_from_volume: np.ndarray | None
    seconds: dict
    segmentation: SegmentationResult | None

    @property
    def localised(self) -> bool:
        return self.T_model_from_volume is not None


@dataclasses.dataclass
class Snapshot:
    """The state of a run: the main model's fused surface (``vertices`` (N, 3) mm and ``triangles``
    (M, 3), model frame), ``coverage_fraction`` (the part of the target's surface seen so far,
    :func:`~echofusion.live.coverage.surface_coverage`: equal-area cells of a sphere fitted to the
    fused mesh), frames given and localised, and the
    compounded volume (model frame) when asked for."""

    vertices: np.ndarray
    triangles: np.ndarray
    coverage_fraction: float
    frames: int
    localised_frames: int
    compounded: Volume | None = None


def segmenter_target(segmenter) -> str | None:
    """The target a segmenter's weights were trained for (``info.target``), None when it does not say."""
    return getattr(getattr(segmenter, "info", None), "target", None)


def check_settings(config: PipelineConfig, segmenter) -> None:
    """Every setting of ``config`` checked (and the memory it needs), a segmenter given; raises
    :class:`~echofusion.errors.EchoFusionError` naming the first problem."""
    if segmenter is None:
        raise InputError("the pipeline needs a segmenter")
    check_config(config, "pipeline config")
    require_memory(run_memory_bytes(config.image_size_px), f"image_size_px = {config.image_size_px}")
    from echofusion.compound.compounder import _check_config as check_compound_config
    from echofusion.io.trajectory import check_units

    check_compound_config(config.compound)
    check_units(config.trajectory_units)


class Pipeline:
    """Track and reconstruct the target frame by frame (module docstring). ``sector``: the
    :class:`~echofusion.geometry.sector.SectorGeometry` of the volumes (volume frame), or None:
    ``config.sector`` decides (a sector file; otherwise detected on the first
    ``config.sector_frames`` volumes given). ``on_result``: called with every :class:`FrameResult`
    as it is decided, in frame order.

    :attr:`results` holds every decided frame's result without its label (``segmentation`` None):
    the label comes with the result that :meth:`process` returns, :meth:`process_sequence` yields
    and ``on_result`` is given; kept for every frame it would hold about 10 MB per 128^3 frame
    (probability, mask and structures), 1.6 GB over 300 frames of 96^3."""

    def __init__(self, config: PipelineConfig | None = None, segmenter=None, sector=None,
                 on_result: Callable[[FrameResult], None] | None = None, expected_frames: int | None = None):
        config = for_target(config or PipelineConfig(), segmenter_target(segmenter))
        self.config = config
        check_settings(config, segmenter)
        self.segmenter = segmenter
        self.on_result = on_result
        self.results: list[FrameResult] = []
        self.sequence: Sequence | None = None
        self.setup_seconds = stages.zero_seconds()
        self.geometry: stages.Geometry | None = None
        self.compounder = None                  # IncrementalCompounder, once the sector is known
        self._frame_index: list[int] = []
        self._times: list[float] = []
        self._held: list[Frame] = []
        self._t_start: float | None = None
        self._store = FrameStore(config.keep_volumes_mb, config.work_dir or None)
        self._write_labels = config.write_segmentations and not getattr(segmenter, "is_oracle", False)
        self._progress = Progress(config.progress, expected_frames)
        from echofusion.probe.sector_detect import SECTOR_POLICIES

        if sector is None and config.sector not in SECTOR_POLICIES:
            from echofusion.probe.sector_detect import choose_sector

            sector = choose_sector(config.sector, None, None, 0)   # a sector file, read now
        if sector is not None:
            self._set_sector(sector)

    @classmethod
    def for_sequence(cls, sequence: Sequence, config: PipelineConfig | None = None, segmenter=None,
                     on_result=None) -> "Pipeline":
        """A pipeline for ``sequence``: the sector by ``config.sector`` from its probe geometry or
        detected on frames spread over it; beyond the memory budget its frames are read again from it
        for the compounding."""
        from echofusion.geometry.sector import parse_beam_direction
        from echofusion.probe.sector_detect import choose_sector

        config = for_target(config or PipelineConfig(), segmenter_target(segmenter) or sequence.target)
        if len(sequence) == 0:
            raise InputError("the sequence has no frames")
        pipe = cls(config, segmenter, on_result=on_result, expected_frames=len(sequence))
        if pipe.geometry is None:
            with timed(pipe.setup_seconds, "geometry"):
                sector = choose_sector(config.sector, sequence.probe, sequence.volume, len(sequence),
                                       parse_beam_direction(config.beam_axis), config.sector_frames)
            pipe._set_sector(sector)
        pipe.sequence = sequence
        return pipe

    # --- frames in ------------------------------------------------------------------------

    def process(self, volume: Volume, time_s: float | None = None, frame_index: int | None = None,
                source: Callable[[], Volume] | None = None) -> FrameResult:
        """Segment, localise and fuse one volume. ``time_s``: its time (None: seconds since the first
        volume was given); ``frame_index``: its index (None: its place in the run); ``source``: a
        way to read it again at :meth:`finish` (else it is kept, see
        :class:`~echofusion.pipeline.frames.FrameStore`)."""
        decided = self._decide(volume, time_s, frame_index, source)
        if decided:
            return decided[-1]
        frame = self._held[-1]
        return FrameResult(frame.number, frame.frame_index, frame.time_s, "pending",
                           "waiting for volumes to detect the sector", None, None, frame.seconds, None)

    def process_sequence(self) -> Iterable[FrameResult]:
        """Every frame of the sequence of :meth:`for_sequence`, in order, the next ``lookahead`` ones
        segmented in a background thread; yields each frame's :class:`FrameResult`."""
        if self.sequence is None:
            raise InputError("process_sequence needs a pipeline made by Pipeline.for_sequence")
        sequence = self.sequence
        items = ((lambda i=i: sequence.volume(i), float(f.time_s), int(f.index), (lambda i=i: sequence.volume(i)))
                 for i, f in enumerate(sequence.frames))
        yield from self.process_many(items)

    def process_many(self, items: Iterable) -> Iterable[FrameResult]:
        """Frames ``(volume or a function returning it, time_s, frame_index, source)`` in order, as
        :meth:`process`, the next ``config.lookahead`` ones prepared (read, segmented, depth
        image) in a background thread while the current one is tracked."""
        items = iter(items)
        while self.geometry is None:   # the sector first, from the first volumes
            item = next(items, None)
            if item is None:
                return
            volume, time_s, frame_index, source = item
            yield from self._decide(volume() if callable(volume) else volume, time_s, frame_index, source)
        lookahead = self.config.lookahead
        if lookahead == 0:
            for volume, time_s, frame_index, source in items:
                yield self.process(volume() if callable(volume) else volume, time_s, frame_index, source)
            return
        with concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="echofusion-prepare") as pool:
            queue = collections.deque()
            for item in items:
                queue.append(pool.submit(self._load_and_prepare, self._admit(None, item[1], item[2], item[3]), item[0]))
                if len(queue) > lookahead:
                    yield self._track(queue.popleft().result())
            while queue:
                yield self._track(queue.popleft().result())

    # --- state out --------------------------------------------------------------------------

    def snapshot(self, compound: bool = False) -> Snapshot:
        """The fused surface and coverage so far; with ``compound`` also the compounded volume of
        the localised frames of the main fragment (a full pass: seconds, not milliseconds)."""
        from echofusion.live.coverage import surface_coverage

        if self.geometry is None:
            empty = np.zeros((0, 3))
            return Snapshot(empty, empty.astype(np.int64), 0.0, len(self._frame_index), 0)
        vertices, triangles = self.geometry.tracker.main_mesh()
        localised = sum(r.localised for r in self.results)
        compounded = None
        if compound:
            from echofusion.pipeline.outputs import compound_run

            compounded = compound_run(self.compounder, vertices, self._store.volume)[0]
        return Snapshot(vertices, triangles, surface_coverage(vertices, triangles).fraction, len(self._frame_index),
                        localised, compounded)

    def finish(self, out: str | Path, overwrite: bool = False) -> dict:
        """Write the complete run folder ``out`` (:mod:`echofusion.io.run_folder`: built beside it,
        put in place once complete; an existing ``out`` only with ``overwrite``) and return its
        metrics (``metrics.json``)."""
        from echofusion.io.run_folder import write_run

        inputs = [self.sequence.root] if self.sequence is not None else []
        with write_run(out, overwrite=overwrite, inputs=inputs) as run:
            return self.finish_into(run)

    def finish_into(self, run) -> dict:
        """Write the run into the open :class:`~echofusion.io.run_folder.RunFolder` ``run`` (of
        :func:`~echofusion.io.run_folder.write_run`) and seal it; the report after it."""
        from echofusion.pipeline.outputs import write_outputs

        try:
            if self._held:
                self._release_held()
            if not self._frame_index:
                raise InputError("no frames were given to the pipeline")
            self._progress.close()
            if self.geometry is not None:
                with timed(self.setup_seconds, "refine"):
                    stages.refine(self.results, self.geometry,
                                  self.compounder if self.config.compound_enabled else None)
            metrics = write_outputs(self, run)
        finally:
            self._store.close()
        if self.config.report:
            from echofusion.report.html import write_run_report

            write_run_report(run, self.sequence if self.sequence is not None and self.sequence.root is not None
                             else None)
        return metrics

    def close(self) -> None:
        """Drop what was kept for :meth:`finish` (its spill folder) without writing a run."""
        self._store.close()

    # --- internals --------------------------------------------------------------------------

    def _set_sector(self, sector) -> None:
        from echofusion.compound.incremental import IncrementalCompounder

        with timed(self.setup_seconds, "geometry"):
            self.geometry = stages.make_geometry(sector, self.config)
        # refined poses at the end would undo the frames compounded as they come: all at finish then
        self.compounder = IncrementalCompounder(self.config.compound, sector, deferred=self.config.tracking.refine)

    def _decide(self, volume: Volume, time_s, frame_index, source) -> list[FrameResult]:
        """The results decided by this volume, with their labels: none while it is held for the
        sector, all the held ones once the sector is detected, else its own."""
        frame = self._admit(volume, time_s, frame_index, source)
        if self.geometry is None:
            self._held.append(frame)
            return self._release_held() if len(self._held) >= self.config.sector_frames else []
        return [self._track(self._prepare(frame))]

    def _admit(self, volume, time_s, frame_index, source) -> Frame:
        now = time.perf_counter()
        if self._t_start is None:
            self._t_start = now
        number = len(self._frame_index)
        self._frame_index.append(number if frame_index is None else int(frame_index))
        self._times.append(now - self._t_start if time_s is None else float(time_s))
        frame = Frame(number, self._frame_index[-1], self._times[-1], volume)
        frame.source = source
        if volume is not None:
            self._keep(frame)
        return frame

    def _keep(self, frame: Frame) -> None:
        if not isinstance(frame.volume, Volume):
            raise InputError(f"process() needs an echofusion.io.volume.Volume, got {type(frame.volume).__name__}")
        if frame.volume.array.ndim != 3:
            raise InputError(f"frame {frame.frame_index}: expected a 3D volume, got shape {frame.volume.array.shape}")
        self._store.keep(frame.number, frame.volume, frame.source)

    def _load_and_prepare(self, frame: Frame, load) -> Frame:
        frame.volume = load() if callable(load) else load
        self._keep(frame)
        return self._prepare(frame)

    def _prepare(self, frame: Frame) -> Frame:
        return stages.prepare(frame, self.segmenter, self.geometry, self._store if self._write_labels else None)

    def _release_held(self) -> list[FrameResult]:
        from echofusion.geometry.sector import parse_beam_direction
        from echofusion.probe.sector_detect import estimate_sequence_sector

        with timed(self.setup_seconds, "geometry"):
            sector = estimate_sequence_sector([f.volume for f in self._held],
                                              parse_beam_direction(self.config.beam_axis))
        self._set_sector(sector)
        held, self._held = self._held, []
        return [self._track(self._prepare(f)) for f in held]

    def _track(self, frame: Frame) -> FrameResult:
        record = stages.track(frame, self.geometry)
        T = None
        if record.T_model_from_camera is not None:
            T = record.T_model_from_camera @ self.geometry.T_camera_from_volume
        result = FrameResult(frame.number, frame.frame_index, frame.time_s, record.status, record.reason,
                             record.fragment, T, frame.seconds, frame.segmentation)
        if self.config.compound_enabled and record.fragment == 0 and T is not None:
            stages.compound(frame, T, self.compounder)
        self.results.append(dataclasses.replace(result, segmentation=None))
        self._progress.update(result)
        if self.on_result is not None:
            self.on_result(result)
        return result

