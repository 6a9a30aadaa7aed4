"""Output grids of the compounder: empty volumes in the model frame."""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume

DEFAULT_MAX_VOXELS = 100_000_000


def grid_around(points_model_mm: np.ndarray, spacing_mm: float, margin_mm: float,
                max_voxels: int = DEFAULT_MAX_VOXELS) -> Volume:
    """An empty grid (uint8 zeros, identity direction) in the model frame around ``points_model_mm``.

    points_model_mm: (N, 3) points (x, y, z) in mm, e.g. the vertices of the fused target surface.
    The grid spans their bounding box plus ``margin_mm`` on every side, with isotropic
    ``spacing_mm``; voxel centres start at the lower corner of the box.
    """
    pts = np.asarray(points_model_mm, dtype=np.float64).reshape(-1, 3)
    if len(pts) == 0 or not np.all(np.isfinite(pts)):
        raise InputError("grid_around needs at least one finite point")
    if not spacing_mm > 0 or margin_mm < 0:
        raise InputError(f"grid spacing must be > 0 and margin >= 0 (got {spacing_mm}, {margin_mm})")
    lo = pts.min(axis=0) - margin_mm
    hi = pts.max(axis=0) + margin_mm
    size_xyz = np.maximum(np.ceil((hi - lo) / spacing_mm).astype(int) + 1, 1)
    n = int(np.prod(size_xyz))
    if n > max_voxels:
        raise InputError(f"compounding grid of {size_xyz.tolist()} voxels ({n}) exceeds {max_voxels}: "
                         "use a larger spacing or a smaller margin")
    return Volume(np.zeros(tuple(size_xyz[::-1]), np.uint8), (spacing_mm,) * 3, tuple(lo), np.eye(3))


def volume_corners_mm(volume: Volume) -> np.ndarray:
    """(8, 3) corners of a volume's voxel-centre box in its own frame (mm)."""
    nz, ny, nx = volume.shape
    idx = np.array([[i, j, k] for i in (0, nx - 1) for j in (0, ny - 1) for k in (0, nz - 1)], float)
    return volume.physical_points(idx)


def footprint_points_mm(volume: Volume, sector: SectorGeometry | None = None) -> np.ndarray:
    """Points that bound the part of a volume holding data, in its own frame (mm): the grid's
    corners, or, with a sector, sector points clipped to the grid's box."""
    corners = volume_corners_mm(volume)
    if sector is None:
        return corners
    az = np.linspace(-0.5, 0.5, 9) * np.radians(sector.azimuth_fov_deg)
    el = np.linspace(-0.5, 0.5, 9) * np.radians(sector.elevation_fov_deg)
    r = np.linspace(sector.radius_min_mm, sector.radius_max_mm, 5)
    A, E, R = np.meshgrid(az, el, r, indexing="ij")
    pts = sector.points_from_beam(A.ravel(), E.ravel(), R.ravel())
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    return np.clip(pts, lo, hi)


def grid_for_volumes(volumes: list[Volume], T_model_from_volume: list[np.ndarray], spacing_mm: float,
                     margin_mm: float, sectors: list[SectorGeometry | None] | None = None,
                     max_voxels: int = DEFAULT_MAX_VOXELS) -> Volume:
    """A grid around the footprints of all volumes placed with their poses (model frame)."""
    if not volumes:
        raise InputError("no volumes to compound")
    sectors = sectors or [None] * len(volumes)
    pts = [se3.apply(np.asarray(T, float), footprint_points_mm(v, s))
           for v, T, s in zip(volumes, T_model_from_volume, sectors)]
    return grid_around(np.concatenate(pts), spacing_mm, margin_mm, max_voxels)
