"""Settings of the pipeline (``echofusion run``, :class:`~echofusion.pipeline.Pipeline`)."""

from __future__ import annotations

import dataclasses

from echofusion.config import between
from echofusion.slam.config import TrackingConfig, decided_for_target


def _compound_config():
    from echofusion.compound import CompoundConfig

    return CompoundConfig()


@dataclasses.dataclass
class PipelineConfig:
    """Settings of ``echofusion run``. ``sector``: ``"auto"`` (the sequence's probe geometry when
    ``sequence.json`` has one, else detected), ``"detect"`` (always detected from the volumes) or
    the path of a sector JSON file (``probe-geometry --json``). ``beam_axis``: the beam for the
    detection: ``"auto"``, ``+x`` ... ``-z`` or a direction ``X,Y,Z`` (volume frame).
    ``sector_frames``: how many volumes the detection looks at (spread over a sequence; the first
    ones given to :meth:`Pipeline.process` otherwise). ``lookahead``: frames segmented ahead, in a
    background thread, while the current one is tracked (0: everything in the calling thread;
    results are the same). ``keep_volumes_mb``: the volumes are kept in memory up to this size for
    the compounding at ``finish``; beyond it they are read again (a sequence's frames, or through
    ``process``'s ``source``) or spilled to a temporary folder (``work_dir``, default the system's)."""

    tracking: TrackingConfig = dataclasses.field(default_factory=TrackingConfig)
    image_size_px: int = 480
    sector: str = "auto"
    sector_frames: int = 3
    beam_axis: str = "auto"
    compound: object = dataclasses.field(default_factory=_compound_config)
    compound_enabled: bool = True
    write_segmentations: bool = True    # the network's label of every frame into OUT/segmentations/ (not the oracle's)
    report: bool = True
    progress: bool = True
    trajectory_units: str = "mm"        # of trajectory.tum and fragments/*.tum: "mm" or "m" (TUM's and evo's metres)
    lookahead: int = 1
    keep_volumes_mb: int = 512
    work_dir: str = ""

    # sector: auto, detect or a JSON file, checked by geometry.sector_detect.choose_sector
    LIMITS = {"image_size_px": between(16, 4096), "sector_frames": between(1, 100), "lookahead": between(0, 8),
              "keep_volumes_mb": between(0, 10**7)}


def for_target(config: PipelineConfig, target: str | None) -> PipelineConfig:
    """``config`` with its ``"auto"`` settings that depend on the target decided for ``target`` (the
    segmenter's or the sequence's, e.g. ``"fetal-head"``, ``"phantom"``; None: left as they are), by
    :func:`~echofusion.slam.config.decided_for_target`."""
    if target is None:
        return config
    tracking = decided_for_target(config.tracking, target)
    return config if tracking is config.tracking else dataclasses.replace(config, tracking=tracking)
