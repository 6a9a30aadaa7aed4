"""The compounder: resample each volume into the model-frame grid and combine.

Each volume's weighted data ``data * w`` and its weight ``w`` are resampled by ONE
:class:`~echofusion.geometry.resample.Resampler` (a SimpleITK ``ResampleImageFilter``) with one setting (grid, transform, interpolator, default value), so both
see exactly the same interpolation and border handling (two scalar executions: about 1.6x faster than one
two-component image, measured); the value a volume gives a grid voxel is ``R(data * w) / R(w)``
(normalised interpolation), which keeps the zeros outside the sector from bleeding into the result.
"""

from __future__ import annotations

import numpy as np
import SimpleITK as sitk

from echofusion.compound.config import INTERPOLATIONS, MODES, CompoundConfig, with_spacing_of
from echofusion.compound.grid import footprint_points_mm, grid_for_volumes
from echofusion.compound.weights import geometric_weights, quality_weights, sector_mask
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.resample import Resampler
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume

_EPS = 1e-6


def _check_config(config: CompoundConfig) -> None:
    if config.mode not in MODES:
        raise InputError(f"compounding mode must be one of {', '.join(MODES)}, got '{config.mode}'")
    if config.interpolation not in INTERPOLATIONS:
        raise InputError(f"interpolation must be one of {', '.join(INTERPOLATIONS)}, got '{config.interpolation}'")


def _check_pose(T: np.ndarray) -> np.ndarray:
    T = np.asarray(T, dtype=np.float64)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)) or not se3.is_pose(T, atol=1e-4):
        raise InputError("T_model_from_volume must be a finite rigid 4x4 transform")
    return T


class Compounder:
    """Incremental compounding into a fixed grid in the model frame.

    ``grid``: a :class:`Volume` whose origin/spacing/direction define the output grid (its array is
    not used beyond its shape). Add volumes one at a time with their pose ``T_model_from_volume``;
    :meth:`result` gives the compounded volume (float32, 0 where no volume reached), :meth:`weight`
    the accumulated weight (mean/weighted) or coverage count (max/latest).
    """

    def __init__(self, grid: Volume, config: CompoundConfig | None = None):
        self.config = config or CompoundConfig()
        _check_config(self.config)
        self.grid = grid
        shape = grid.shape
        self._value = np.zeros(shape, np.float32)
        self._weight = np.zeros(shape, np.float32)
        self._T_index_from_model = np.linalg.inv(grid.T_volume_from_index())
        self.frames_added = 0
        self._geometry_cache: dict = {}
        self._last_source = None           # (volume, sector, images) of the last volume resampled

    def _source_weights(self, volume: Volume, sector: SectorGeometry | None) -> np.ndarray:
        # the geometric part of the weights is the same for every volume on one grid with one sector
        key = (volume.shape, volume.spacing_zyx_mm, volume.origin_xyz_mm, volume.direction.tobytes(), sector)
        cached = self._geometry_cache.get(key)
        if cached is None:
            if self.config.mode == "weighted":
                cached = geometric_weights(volume, sector, self.config)
            else:
                cached = sector_mask(volume, sector)
            self._geometry_cache = {key: cached}  # keep one: a sequence shares one grid
        if self.config.mode == "weighted":
            return quality_weights(volume, sector, self.config, cached)
        return cached

    def _source_images(self, volume: Volume, sector: SectorGeometry | None) -> tuple[sitk.Image, sitk.Image]:
        """SimpleITK images of ``data * w`` and ``w`` on the volume's grid; those of the last volume
        are kept, so the boxes of one frame (``IncrementalCompounder.result``) share them."""
        if self._last_source is not None and self._last_source[0] is volume and self._last_source[1] == sector:
            return self._last_source[2]
        w = self._source_weights(volume, sector)
        weighted = sitk.GetImageFromArray(np.multiply(volume.array, w, dtype=np.float32))
        weight = sitk.GetImageFromArray(w)
        for image in (weighted, weight):
            image.SetSpacing(volume.spacing_xyz_mm)
            image.SetOrigin(volume.origin_xyz_mm)
            image.SetDirection(volume.direction.flatten().tolist())
        self._last_source = (volume, sector, (weighted, weight))
        return weighted, weight

    def _subgrid(self, volume: Volume, T_model_from_volume: np.ndarray, sector) -> tuple[slice, ...] | None:
        """The (Z, Y, X) slices of the grid that the volume can reach (None when it misses the grid)."""
        pts = se3.apply(self._T_index_from_model @ T_model_from_volume, footprint_points_mm(volume, sector))
        pad = 2
        lo = np.floor(pts.min(axis=0)).astype(int) - pad
        hi = np.ceil(pts.max(axis=0)).astype(int) + pad + 1
        size_xyz = np.array(self.grid.shape[::-1])
        lo, hi = np.clip(lo, 0, size_xyz), np.clip(hi, 0, size_xyz)
        if np.any(hi <= lo):
            return None
        return tuple(slice(int(lo[a]), int(hi[a])) for a in (2, 1, 0))

    def reach(self, volume: Volume, T_model_from_volume: np.ndarray, sector=None) -> tuple[slice, ...] | None:
        """The (Z, Y, X) slices of the grid that the volume can reach (None when it misses the grid)."""
        return self._subgrid(volume, _check_pose(T_model_from_volume), sector)

    def resample(self, volume: Volume, T_model_from_volume: np.ndarray, sector: SectorGeometry | None = None,
                 within: tuple[slice, ...] | None = None):
        """Resample one volume into the grid: ``(slices, num, den, images)`` on the part of the grid
        it reaches (and of ``within``, (Z, Y, X) slices of the grid, when given), with
        ``num = R(data * w)`` and ``den = R(w)`` (float32 (Z, Y, X) views of the SimpleITK
        ``images``, valid while they are referenced); the volume's value at a voxel is
        ``num / den`` where ``den > 0``. None when the volume misses the grid (or ``within``)."""
        T = _check_pose(T_model_from_volume)
        region = self._subgrid(volume, T, sector)
        if region is not None and within is not None:
            region = tuple(slice(max(a.start, b.start), min(a.stop, b.stop)) for a, b in zip(region, within))
            if any(r.stop <= r.start for r in region):
                region = None
        if region is None:
            return None
        weighted, weight = self._source_images(volume, sector)
        start_xyz = [region[2].start, region[1].start, region[0].start]
        resampler = Resampler([int(region[a].stop - region[a].start) for a in (2, 1, 0)],   # one setting for both
                              self.grid.physical_points(np.array([start_xyz], float))[0], self.grid.spacing_xyz_mm,
                              self.grid.direction, se3.invert(T), self.config.interpolation, 0.0, sitk.sitkFloat32)
        num, den = resampler(weighted), resampler(weight)
        # views valid while the images live: the caller keeps them
        return region, sitk.GetArrayViewFromImage(num), sitk.GetArrayViewFromImage(den), (num, den)

    def add(self, volume: Volume, T_model_from_volume: np.ndarray, sector: SectorGeometry | None = None,
            within: tuple[slice, ...] | None = None) -> tuple[slice, ...] | None:
        """Compound one volume (pose ``T_model_from_volume``, optional sector in its volume frame),
        on the part of the grid it reaches (and of ``within``). Returns that part ((Z, Y, X)
        slices), None when the volume does not reach it."""
        res = self.resample(volume, T_model_from_volume, sector, within)
        self.frames_added += 1
        if res is None:
            return None
        region, num, den, _keep_alive = res
        mode = self.config.mode
        if mode in ("mean", "weighted"):
            self._value[region] += num
            self._weight[region] += den
            return region
        seen = den > self.config.coverage_threshold
        value = num[seen] / den[seen]
        current = self._value[region]
        if mode == "max":
            before = self._weight[region][seen] > 0
            current[seen] = np.where(before, np.maximum(current[seen], value), value)
        else:  # latest
            current[seen] = value
        self._weight[region] += seen
        return region

    def result(self) -> Volume:
        """The compounded volume: float32 (Z, Y, X) on the grid, 0 where no volume reached."""
        if self.config.mode in ("mean", "weighted"):
            w = self._weight
            array = np.zeros(w.shape, np.float32)
            np.divide(self._value, w, out=array, where=w > _EPS)
        else:
            array = self._value.astype(np.float32)
        return self.grid.with_array(array)

    def covered(self) -> np.ndarray:
        """(Z, Y, X) bool: the grid voxels that hold a compounded value."""
        if self.config.mode in ("mean", "weighted"):
            return self._weight > _EPS
        return self._weight > 0

    def weight(self) -> Volume:
        """Accumulated weight (mean/weighted: sum of resampled weights; max/latest: how many volumes
        saw each voxel), float32 on the grid."""
        return self.grid.with_array(self._weight.astype(np.float32))


def compound_volumes(volumes: list[Volume], T_model_from_volume: list[np.ndarray],
                     config: CompoundConfig | None = None, grid: Volume | None = None,
                     sectors: list[SectorGeometry | None] | SectorGeometry | None = None) -> Volume:
    """Compound ``volumes`` placed with poses ``T_model_from_volume`` (4x4, mm) into one volume.

    grid: the output grid in the model frame; None -> :func:`grid_for_volumes` around all
    footprints with ``config.spacing_mm`` (None: the first volume's finest) / ``config.margin_mm``. sectors: one
    :class:`SectorGeometry` for all volumes, one per volume, or None (whole volumes).
    Returns a float32 (Z, Y, X) :class:`Volume` in the model frame.
    """
    config = config or CompoundConfig()
    _check_config(config)
    if len(volumes) != len(T_model_from_volume):
        raise InputError(f"{len(volumes)} volumes but {len(T_model_from_volume)} poses")
    if not volumes:
        raise InputError("no volumes to compound")
    if sectors is None or isinstance(sectors, SectorGeometry):
        sectors = [sectors] * len(volumes)
    if len(sectors) != len(volumes):
        raise InputError(f"{len(volumes)} volumes but {len(sectors)} sectors")
    poses = [_check_pose(T) for T in T_model_from_volume]
    if grid is None:
        config = with_spacing_of(config, volumes[0])
        grid = grid_for_volumes(volumes, poses, config.spacing_mm, config.margin_mm, sectors, config.max_voxels)
    compounder = Compounder(grid, config)
    for volume, T, sector in zip(volumes, poses, sectors):
        compounder.add(volume, T, sector)
    return compounder.result()
