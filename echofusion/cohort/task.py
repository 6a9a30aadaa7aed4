"""One cohort task: ``run`` + ``evaluate`` of one sequence into its run folder, on a Dask worker
(or in this process), and the cohort row that the run folder gives.

:func:`run_is_complete` is the one place that decides whether a run folder holds a finished run:
a complete run folder (``io/run_folder.py``: its completion record ``run.json`` vouches for every
file) with a valid ``evaluation.json``, which ``evaluate`` writes after the run.
"""

from __future__ import annotations

import dataclasses
import json
import os
import time
from pathlib import Path

from echofusion.errors import EchoFusionError
from echofusion.pipeline import PipelineConfig

# cohort.csv columns: the row of one sequence (DESIGN.md: one row per sequence, an error column)
COLUMNS = ("name", "sequence", "status", "reused", "frames", "tracked_frames", "tracking_losses",
           "losses_per_100_frames", "longest_tracked_run", "relocalisations", "fraction_localised_in_main_model",
           "ate_rmse_mm", "ate_rmse_deg", "rpe_trans_mm", "rpe_rot_deg", "dice_mean", "surface_error_mm",
           "surface_error_p95_mm", "seconds_per_frame", "seconds", "report", "error")
FROM_EVALUATION = ("frames", "tracking_losses", "losses_per_100_frames", "longest_tracked_run", "relocalisations",
                   "fraction_localised_in_main_model", "ate_rmse_mm", "ate_rmse_deg", "rpe_trans_mm", "rpe_rot_deg",
                   "dice_mean", "surface_error_mm", "surface_error_p95_mm")


@dataclasses.dataclass(frozen=True)
class TaskOptions:
    """What every task of a cohort runs with: the segmenter (``unet`` or ``oracle``), weights and
    target and the network's ``precision`` and test-time ``flips`` as ``echofusion run`` takes them, the pipeline settings,
    and ``threads``: the threads
    torch and OpenVINO may use in one task (None: the worker's ``OMP_NUM_THREADS``, which Dask's
    nanny sets to 1 unless told otherwise)."""

    segmenter: str = "unet"
    weights: str | None = None
    target: str | None = None
    precision: str = "auto"
    flips: int | None = None            # None: the segmenter's default (segment.inference.DEFAULT_FLIPS)
    config: PipelineConfig = dataclasses.field(default_factory=PipelineConfig)
    threads: int | None = None


def _json_object(path: Path) -> dict | None:
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    return doc if isinstance(doc, dict) else None


def run_is_complete(run_dir: str | Path) -> bool:
    """True when ``run_dir`` holds a complete run (its completion record vouches for every file,
    :func:`echofusion.io.run_folder.read_run`) and its evaluation (see the module docstring)."""
    from echofusion.errors import InputError
    from echofusion.io.run_folder import read_run

    try:
        run = read_run(run_dir)
    except InputError:
        return False
    return _json_object(run.evaluation) is not None


def row_from_run(name: str, sequence: str, run_dir: Path, metrics: dict, evaluation: dict, reused: bool) -> dict:
    """The cohort row of a complete run: figures of ``evaluation.json`` (robustness, ATE, RPE,
    Dice, surface error) and of ``metrics.json`` (localised frames, seconds per frame); ``report``
    is the run's ``report.html`` relative to the cohort's folder (empty when the run wrote none)."""
    row = {key: evaluation.get(key) for key in FROM_EVALUATION}
    spf = metrics.get("seconds_per_frame") or {}
    row.update({"name": name, "sequence": sequence, "status": "complete", "reused": reused,
                "tracked_frames": metrics.get("tracked_frames"), "seconds_per_frame": spf.get("total"),
                "seconds": metrics.get("seconds_total"), "error": "",
                "report": f"runs/{name}/report.html" if (Path(run_dir) / "report.html").is_file() else ""})
    if row["frames"] is None:
        row["frames"] = metrics.get("frames")
    return {key: row.get(key) for key in COLUMNS}


def read_complete_run(name: str, sequence: str, run_dir: str | Path) -> dict:
    """The row of a run folder that :func:`run_is_complete` accepted (reused by a rerun)."""
    run_dir = Path(run_dir)
    return row_from_run(name, sequence, run_dir, _json_object(run_dir / "metrics.json"),
                        _json_object(run_dir / "evaluation.json"), reused=True)


def failed_row(name: str, sequence: str, error: str, seconds: float | None = None) -> dict:
    row = {key: None for key in COLUMNS}
    row.update({"name": name, "sequence": sequence, "status": "failed", "reused": False, "seconds": seconds,
                "report": "", "error": " ".join(str(error).split()) or "unknown error"})
    return row


def limit_threads(threads: int | None) -> int | None:
    """Keep torch (and, through the segmenter, OpenVINO) to ``threads`` threads in this process;
    None: the process's ``OMP_NUM_THREADS`` when set. Returns the number used (None: unlimited)."""
    if threads is None:
        value = os.environ.get("OMP_NUM_THREADS", "")
        threads = int(value) if value.isdigit() and int(value) > 0 else None
    if threads is not None:
        import torch

        if torch.get_num_threads() != threads:
            torch.set_num_threads(threads)
    return threads


def run_sequence(name: str, sequence_path: str, run_dir: str, options: TaskOptions) -> dict:
    """Run and evaluate one sequence into ``run_dir`` exactly as ``echofusion run`` and
    ``echofusion evaluate`` do; return its cohort row. Never raises for a bad sequence: its error
    becomes the row's ``error`` (status ``failed``)."""
    from echofusion.evaluate.run import write_evaluation
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import make_segmenter, run_pipeline

    started = time.perf_counter()
    try:
        threads = limit_threads(options.threads)
        sequence = read_sequence(sequence_path)
        segmenter = make_segmenter(options.segmenter, sequence, options.weights, options.target, threads=threads,
                                   precision=options.precision, flips=options.flips)
        # not complete (else it would have been skipped): an earlier, unfinished attempt is replaced,
        # and only once this run is complete itself
        metrics = run_pipeline(sequence, run_dir, options.config, segmenter, overwrite=True)
        evaluation = write_evaluation(sequence, run_dir)
    except EchoFusionError as exc:
        return failed_row(name, sequence_path, str(exc), time.perf_counter() - started)
    except Exception as exc:  # noqa: BLE001 - one sequence's crash (a library error, memory) must not end the cohort
        return failed_row(name, sequence_path, f"{type(exc).__name__}: {exc}", time.perf_counter() - started)
    return row_from_run(name, sequence_path, Path(run_dir), metrics, evaluation, reused=False)
