"""Settings of the compounder (mm, degrees)."""

from __future__ import annotations

import dataclasses

from echofusion.config import FRACTION, NON_NEGATIVE, POSITIVE, between, one_of

MODES = ("weighted", "mean", "max", "latest")
INTERPOLATIONS = ("linear", "nearest")


@dataclasses.dataclass(frozen=True)
class CompoundConfig:
    """How volumes are combined into one grid.

    mode: ``weighted`` | ``mean`` | ``max`` | ``latest`` (PLUS toolkit's MEAN / MAXIMUM / LATEST,
        plus a quality-weighted mean).
    spacing_mm: isotropic output spacing of a grid made by :func:`grid_around`; None (default): the
        finest voxel spacing of the (first) volume compounded, :func:`with_spacing_of` (a finer grid
        adds voxels, and time, not detail: 0.75 mm for 1 mm volumes took 142 instead of 80 ms per
        frame, ``docs/performance.md``).
    margin_mm: margin added on every side of the bounding box the grid is made around.
    interpolation: ``linear`` or ``nearest`` (SimpleITK interpolator of the resampling).
    coverage_threshold: a grid voxel counts as seen by a volume when the resampled mask exceeds
        this (the mask is 1 inside the volume/sector, 0 outside, interpolated like the data).
    depth_attenuation_per_mm: weighted mode; weight ``exp(-a * (range - radius_min))`` along the beam.
    shadow_threshold: weighted mode; grey value (fraction of the volume's maximum) above which a
        voxel counts as a bright reflector that shadows the voxels behind it.
    shadow_strength: weighted mode; weight ``exp(-k * sum of reflector excess in front)``, the sum
        in units of (fraction of maximum) * mm.
    edge_falloff_deg: weighted mode; the weight ramps from 0 at the sector edge to 1 this far inside.
    edge_falloff_mm: the same ramp at the near and far radius of the sector and at the grid faces.
    min_weight: weighted mode; floor of the quality weight inside the sector.
    max_voxels: refuse grids larger than this (a wrong pose or spacing would otherwise exhaust memory).
    """

    mode: str = "weighted"
    spacing_mm: float | None = None
    margin_mm: float = 10.0
    interpolation: str = "linear"
    coverage_threshold: float = 0.5
    depth_attenuation_per_mm: float = 0.01
    shadow_threshold: float = 0.7
    shadow_strength: float = 0.05
    edge_falloff_deg: float = 5.0
    edge_falloff_mm: float = 3.0
    min_weight: float = 0.02
    max_voxels: int = 100_000_000

    LIMITS = {"mode": one_of(*MODES), "spacing_mm": POSITIVE, "margin_mm": NON_NEGATIVE,
              "interpolation": one_of(*INTERPOLATIONS), "coverage_threshold": FRACTION,
              "depth_attenuation_per_mm": NON_NEGATIVE, "shadow_threshold": NON_NEGATIVE,
              "shadow_strength": NON_NEGATIVE, "edge_falloff_deg": NON_NEGATIVE, "edge_falloff_mm": NON_NEGATIVE,
              "min_weight": FRACTION, "max_voxels": between(1, 10**12)}


def with_spacing_of(config: CompoundConfig, volume) -> CompoundConfig:
    """``config`` with its grid spacing decided: its own ``spacing_mm``, or (None) the finest voxel
    spacing of ``volume`` (an :class:`~echofusion.io.volume.Volume`)."""
    if config.spacing_mm is not None:
        return config
    return dataclasses.replace(config, spacing_mm=float(min(volume.spacing_zyx_mm)))
