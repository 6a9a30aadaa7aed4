"""The pipeline, one frame at a time: segment -> (sector geometry, once) -> depth image -> track
and fuse; at the end mesh extraction, compounding, the run folder and its report.

:class:`Pipeline` is the one path to results (``echofusion run``, the live modes, the cohort runner,
the demo); :func:`run_pipeline` runs it over a sequence on disk. Modules: ``config`` (settings),
``core`` (the API), ``stages`` (one function per stage, the timing helper), ``frames`` (what is
kept for the compounding), ``outputs`` (the run folder), ``coverage``, ``progress``.
"""

from __future__ import annotations

from pathlib import Path

from echofusion.errors import InputError
from echofusion.io import run_folder
from echofusion.pipeline.config import PipelineConfig
from echofusion.pipeline.core import FrameResult, Pipeline, Snapshot, check_settings
from echofusion.pipeline.outputs import _fragments_doc, make_segmenter
from echofusion.pipeline.stages import STAGES

__all__ = ["Pipeline", "PipelineConfig", "FrameResult", "Snapshot", "run_pipeline", "make_segmenter", "STAGES",
           "_fragments_doc"]


def run_pipeline(sequence, out: str | Path, config: PipelineConfig | None = None, segmenter=None,
                 overwrite: bool = False) -> dict:
    """Track and reconstruct ``sequence``; write the outputs into the run folder ``out``; return the
    metrics dict. The run is built beside ``out`` and replaces it only once complete
    (:func:`echofusion.io.run_folder.write_run`); an existing ``out`` is replaced only with ``overwrite``."""
    config = config or PipelineConfig()
    check_settings(config, segmenter)     # every bad setting fails now, before OUT is claimed
    if len(sequence) == 0:
        raise InputError("the sequence has no frames")
    with run_folder.write_run(out, overwrite=overwrite, inputs=[sequence.root]) as run:
        if not config.work_dir:   # labels and spilled volumes go into the run's staging folder
            config = _with_work_dir(config, run.path)
        pipe = Pipeline.for_sequence(sequence, config, segmenter)
        for _ in pipe.process_sequence():
            pass
        return pipe.finish_into(run)


def _with_work_dir(config: PipelineConfig, path) -> PipelineConfig:
    import dataclasses

    return dataclasses.replace(config, work_dir=str(path))
