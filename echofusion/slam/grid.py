"""Sampling kernels on regular (Z, Y, X) grids for the volumetric label alignment.

* :func:`trilinear`: trilinear samples of a grid at scattered points from one gather of the 8 cell
  corners. The alignment takes four per Gauss-Newton iteration (the distance and the neighbour
  differences along x, y, z); ``scipy.ndimage.map_coordinates`` took one call for the value and six
  for central differences: 1.4 ms against 0.6 ms for 3000 points on this machine.
* :func:`resample_linear`: a grid resampled onto a box of another grid under an affine map of
  indices, with SimpleITK's multi-threaded ``Resample`` (64^3 voxels: 2.6 ms against 11 ms for
  ``scipy.ndimage.affine_transform`` on this machine's 2 cores). The one place where index maps are
  handed to SimpleITK.

Points and index maps use x, y, z index order (continuous indices: voxel centres are integers);
arrays are (Z, Y, X). NaN in a grid marks "unknown" and propagates into the samples (the details
differ between the two kernels, see each).
"""

from __future__ import annotations

import numpy as np


def trilinear(field_zyx: np.ndarray, index_xyz: np.ndarray) -> np.ndarray:
    """(N,) trilinear samples of ``field_zyx`` (Z, Y, X) float at (N, 3) continuous x, y, z indices.
    A point whose cell is not wholly inside the grid (``0 <= floor(index) < n - 1`` on every axis;
    so also the last voxel's centre, and every point of a grid with a side under 2) is NaN, and so is
    a point with a NaN among its 8 corners, whatever its weight."""
    field = np.ascontiguousarray(field_zyx)
    index = np.asarray(index_xyz, float)
    nz, ny, nx = field.shape
    if min(nz, ny, nx) < 2:
        return np.full(len(index), np.nan)
    flat = field.ravel()
    with np.errstate(invalid="ignore"):                 # NaN / infinite indices: outside, below
        i0 = np.floor(np.nan_to_num(index, nan=-1.0, posinf=-1.0, neginf=-1.0)).astype(np.int64)
    f = index - i0
    ix, iy, iz = i0[:, 0], i0[:, 1], i0[:, 2]
    inside = (ix >= 0) & (ix < nx - 1) & (iy >= 0) & (iy < ny - 1) & (iz >= 0) & (iz < nz - 1)
    base = (np.where(inside, iz, 0) * ny + np.where(inside, iy, 0)) * nx + np.where(inside, ix, 0)
    fx, fy, fz = f[:, 0], f[:, 1], f[:, 2]
    sy, sz = nx, nx * ny
    take = flat.take
    c000, c100, c010, c110 = take(base), take(base + 1), take(base + sy), take(base + sy + 1)
    c001, c101, c011, c111 = take(base + sz), take(base + sz + 1), take(base + sz + sy), take(base + sz + sy + 1)
    c00, c10 = c000 + fx * (c100 - c000), c010 + fx * (c110 - c010)
    c01, c11 = c001 + fx * (c101 - c001), c011 + fx * (c111 - c011)
    c0, c1 = c00 + fy * (c10 - c00), c01 + fy * (c11 - c01)
    value = c0 + fz * (c1 - c0)
    value[~inside] = np.nan
    return value


def resample_linear(source_zyx: np.ndarray, T_source_index_from_target_index: np.ndarray, target_lo_xyz,
                    target_shape_zyx) -> np.ndarray:
    """(Z, Y, X) float32: ``source_zyx`` sampled (trilinear) at the voxels of a target box, whose
    voxel (0, 0, 0) is target index ``target_lo_xyz``; ``T_source_index_from_target_index`` (4, 4)
    affine, x, y, z indices. Samples outside the source are NaN, and so are samples with a NaN
    corner of non-zero weight (SimpleITK skips corners of weight 0: a sample exactly on a source
    voxel plane ignores a NaN neighbour across it; its value is exact)."""
    import SimpleITK as sitk

    from echofusion.geometry.resample import Resampler

    # one NaN voxel around the source: SimpleITK would clamp samples within half a voxel outside it
    A = np.asarray(T_source_index_from_target_index, float).copy()
    A[:3, 3] += 1.0
    padded = np.pad(np.asarray(source_zyx, np.float32), 1, constant_values=np.nan)
    source = sitk.GetImageFromArray(padded)                       # spacing 1, origin 0: physical = index
    resampler = Resampler(np.asarray(target_shape_zyx)[::-1], target_lo_xyz, (1.0, 1.0, 1.0),   # physical = target index
                          T_source_from_output=A, interpolation="linear", default=float("nan"))
    return sitk.GetArrayFromImage(resampler(source))
