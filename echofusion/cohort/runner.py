"""``run_cohort``: every sequence of a cohort through ``run`` + ``evaluate`` on Dask, resumable,
with progress on stderr, then ``cohort.csv`` and ``cohort.html``.

OUT receives ``runs/<name>/`` (each exactly what ``echofusion run`` and ``echofusion evaluate``
write), ``cohort.csv`` and ``cohort.html``; the two summaries are written last (atomically), so a
killed cohort leaves complete run folders and no summary. A rerun skips the sequences whose run is
complete (:func:`~echofusion.cohort.task.run_is_complete`) and redoes the others.
"""

from __future__ import annotations

import dataclasses
import sys
import time
import uuid
from pathlib import Path

from echofusion.cohort.cluster import local_plan, open_client
from echofusion.cohort.report import write_cohort_report
from echofusion.cohort.sequences import find_cohort_sequences
from echofusion.cohort.table import table2, write_csv
from echofusion.cohort.task import TaskOptions, failed_row, read_complete_run, run_is_complete, run_sequence
from echofusion.errors import InputError


@dataclasses.dataclass
class CohortResult:
    """``rows`` (one per sequence, the cohort's order), ``summary`` (Table 2, see
    :func:`~echofusion.cohort.table.table2`), ``seconds`` (wall time of this call), ``ran`` (tasks run
    by this call), ``workers`` (Dask workers used; 0 when nothing had to run)."""

    rows: list[dict]
    summary: dict
    seconds: float
    ran: int
    workers: int

    @property
    def complete(self) -> int:
        return sum(r["status"] == "complete" for r in self.rows)

    @property
    def failed(self) -> int:
        return len(self.rows) - self.complete


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 60}m{seconds % 60:02d}s" if seconds >= 60 else f"{seconds}s"


class _Progress:
    """Progress lines on stderr: done (failed), running, waiting, time left (from this call's
    throughput)."""

    def __init__(self, total: int, reused: int, enabled: bool):
        self.total, self.reused, self.enabled = total, reused, enabled
        self.started = time.perf_counter()
        self.done = self.failed = 0
        self.last = ""

    def finished(self, row: dict) -> None:
        self.done += 1
        self.failed += row["status"] == "failed"
        if self.enabled:
            what = (f"failed: {row['error']}" if row["status"] == "failed" else
                    f"{row['frames']} frames, {row['tracking_losses']} losses, longest run {row['longest_tracked_run']}")
            print(f"cohort: {row['name']} {what}", file=sys.stderr, flush=True)

    def show(self, running: int, force: bool = False) -> None:
        remaining = self.total - self.reused - self.done
        elapsed = time.perf_counter() - self.started
        left = f"about {_duration(elapsed / self.done * remaining)} left" if self.done and remaining else (
            "time left unknown" if remaining else "finished")
        line = (f"cohort: {self.reused + self.done}/{self.total} done ({self.failed} failed"
                + (f", {self.reused} from an earlier cohort" if self.reused else "")
                + f"), {running} running, {max(0, remaining - running)} waiting; {_duration(elapsed)} elapsed, {left}")
        if self.enabled and (force or line.split(";")[0] != self.last.split(";")[0]):
            print(line, file=sys.stderr, flush=True)
        self.last = line


def _running(client, keys: set) -> int:
    """Tasks of ``keys`` on a worker now (at most the workers' threads: a worker may hold one queued)."""
    try:
        held = sum(len(set(tasks) & keys) for tasks in client.processing().values())
        return min(held, sum(client.nthreads().values()))
    except Exception:  # noqa: BLE001 - progress must never end the cohort (a scheduler hiccup)
        return 0


def _run_on_dask(client, todo: list, out: Path, options: TaskOptions, progress: _Progress,
                 report_every_s: float) -> dict:
    """Submit one task per (entry, run folder) and collect the rows by name as they finish."""
    futures = {}
    for entry in todo:
        key = f"echofusion-run-{entry.name}-{uuid.uuid4().hex[:8]}"
        futures[client.submit(run_sequence, entry.name, str(entry.path), str(out / "runs" / entry.name), options,
                              key=key, pure=False, retries=0)] = entry
    keys = {f.key for f in futures}
    rows, pending = {}, set(futures)
    last_report = time.perf_counter()
    progress.show(_running(client, keys), force=True)
    while pending:
        finished = [f for f in pending if f.done()]
        for future in finished:
            entry = futures[future]
            pending.discard(future)
            keys.discard(future.key)
            try:
                row = future.result()
            except Exception as exc:  # noqa: BLE001 - a worker that died (memory, crash) fails only this sequence
                row = failed_row(entry.name, str(entry.path), f"the task failed on its worker: "
                                 f"{type(exc).__name__}: {exc}")
            rows[entry.name] = row
            progress.finished(row)
        now = time.perf_counter()
        if finished or now - last_report >= report_every_s:
            progress.show(_running(client, keys), force=now - last_report >= report_every_s)
            last_report = now
        if pending:
            time.sleep(0.2)
    return rows


def run_cohort(seqs: str | Path, out: str | Path, options: TaskOptions | None = None, scheduler: str | None = None,
               workers: int | None = None, progress: bool = True, report_every_s: float = 30.0) -> CohortResult:
    """Run and evaluate every sequence of ``seqs`` (see :mod:`echofusion.cohort.sequences`) into
    ``out`` (see the module docstring) on a LocalCluster of ``workers`` (default: sized to the
    machine, :func:`~echofusion.cohort.cluster.local_plan`) or on the Dask ``scheduler``."""
    options = options or TaskOptions()
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a folder")
    if scheduler and workers is not None:
        raise InputError("--workers sizes the local cluster; with --scheduler the scheduler's workers are used")
    entries = find_cohort_sequences(seqs, exclude=out)
    started = time.perf_counter()
    (out / "runs").mkdir(parents=True, exist_ok=True)
    rows = {e.name: read_complete_run(e.name, str(e.path), out / "runs" / e.name)
            for e in entries if run_is_complete(out / "runs" / e.name)}
    todo = [e for e in entries if e.name not in rows]
    tracker = _Progress(len(entries), len(rows), progress)
    used_workers = 0
    if todo:
        plan = None if scheduler else local_plan(len(todo), workers)
        if plan is not None:
            options = dataclasses.replace(options, threads=options.threads or plan.threads_per_task)
        with open_client(scheduler, plan) as client:
            used_workers = len(client.scheduler_info().get("workers", {}))
            if progress:
                where = f"scheduler {scheduler}" if scheduler else (
                    f"a local cluster of {plan.workers} workers, {plan.threads_per_task} thread(s) per task")
                print(f"cohort: {len(todo)} of {len(entries)} sequences to run on {where}"
                      + (f" (dashboard {client.dashboard_link})" if _has_dashboard(client) else ""),
                      file=sys.stderr, flush=True)
            rows.update(_run_on_dask(client, todo, out, options, tracker, report_every_s))
    elif progress:
        print(f"cohort: all {len(entries)} runs are complete already", file=sys.stderr, flush=True)
    ordered = [rows[e.name] for e in entries]
    summary = table2(ordered)
    settings = {"segmenter": options.segmenter, "scheduler": scheduler or "local",
                "workers": used_workers or "-", "on loss": options.config.tracking.on_loss}
    write_csv(ordered, out / "cohort.csv")
    write_cohort_report(out, ordered, summary, settings)
    return CohortResult(rows=ordered, summary=summary, seconds=time.perf_counter() - started, ran=len(todo),
                        workers=used_workers)


def _has_dashboard(client) -> bool:
    try:
        import bokeh  # noqa: F401  (distributed serves its dashboard only with bokeh)
    except ImportError:
        return False
    return bool(client.dashboard_link)
