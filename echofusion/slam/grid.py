"""Sampling kernels on regular (Z, Y, X) grids for the volumetric label alignment.

* :func:`trilinear`: trilinear samples of a grid at scattered points from one gather of the 8 cell
  corners (0.12 ms for 1500 points on a 151^3 grid; ``scipy.ndimage.map_coordinates`` took one
  call for the value and six for central differences: 1.4 ms against 0.6 ms for four samples of
  3000 points).
* :func:`trilinear_with_steps`: what each Gauss-Newton iteration of the alignment takes, the
  distance and its neighbour differences along x, y, z (the gradient) from a (4, Z, Y, X) array,
  their 32 corners in one gather and the arithmetic on (corner, channel, point) arrays: 0.30 ms
  where four :func:`trilinear` calls (and ``np.nan_to_num`` on their indices) took 0.69 ms (1500
  points on a 151^3 grid, this machine's 2 cores), the same results to the bit. Storing the four interleaved per voxel, (Z, Y, X, 4), made
  the gather 12 us faster but doubled the model's update (``SDFModel._refresh``).
* :func:`resample_linear`: a grid resampled onto a box of another grid under an affine map of
  indices, with SimpleITK's multi-threaded ``Resample`` (64^3 voxels: 2.6 ms against 11 ms for
  ``scipy.ndimage.affine_transform`` on this machine's 2 cores). The one place where index maps are
  handed to SimpleITK.

Points and index maps use x, y, z index order (continuous indices: voxel centres are integers);
arrays are (Z, Y, X), a field with its differences (4, Z, Y, X). NaN in a grid marks "unknown"
and propagates into the samples (the details differ between the kernels, see each).
"""

from __future__ import annotations

import numpy as np


def trilinear(field_zyx: np.ndarray, index_xyz: np.ndarray) -> np.ndarray:
    """(N,) trilinear samples of ``field_zyx`` (Z, Y, X) float at (N, 3) continuous x, y, z indices.
    A point whose cell is not wholly inside the grid (``0 <= floor(index) < n - 1`` on every axis;
    so also the last voxel's centre, every point of a grid with a side under 2, and a NaN or
    infinite index) is NaN, and so is a point with a NaN among its 8 corners, whatever its weight."""
    field = np.ascontiguousarray(field_zyx)
    if min(field.shape) < 2:
        return np.full(len(index_xyz), np.nan)
    cells = _Cells(index_xyz, field.shape)
    value = _interpolate(field.reshape(-1), cells.voxel[None], cells.strides, cells.fraction[:, None])[0]
    return np.where(cells.inside, value, np.nan)


def trilinear_with_steps(field_czyx: np.ndarray, index_xyz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Trilinear samples of a field and of its neighbour differences, from one gather.

    ``field_czyx`` (4, Z, Y, X) float: ``[0]`` the field f, ``[1]``, ``[2]``, ``[3]`` its forward
    differences along x, y, z (``f[..., i + 1] - f[..., i]`` at voxel i along that axis; the last
    voxel's entry along its axis is never read). At (N, 3) continuous x, y, z indices returns
    ``value`` (N,), :func:`trilinear` of ``[0]`` (NaN outside or with a NaN corner), and ``steps``
    (N, 3): along each axis e the trilinear interpolant of e's differences, which sit half a voxel
    ahead of their voxel, i.e. ``[1 + e]`` sampled at ``index - e / 2``: ``f(p + e / 2) - f(p - e / 2)``
    of the trilinear f. A step is 0 where its cell leaves the differences' grid (within half a voxel
    of the faces across e, outside ``0.5 <= index < n - 1.5``; and wherever ``value`` is outside); a
    NaN difference would propagate (the differences of a finite field have none).

    The half-voxel shift moves a step's cell one voxel back along e where the point's fraction along
    e is below 1/2 and keeps it otherwise, its fraction becoming ``f + 1/2`` or ``f - 1/2`` (exactly
    the fraction of ``index - e / 2``); along the other axes it is the value's cell. The 32 corners
    of the four come from one ``take``, and the interpolation is the arithmetic of sampling each on
    its own with :func:`trilinear`: the same results to the bit."""
    field = np.ascontiguousarray(field_czyx)
    shape = field.shape[1:]
    if min(shape) < 2:
        return np.full(len(index_xyz), np.nan), np.zeros((len(index_xyz), 3))
    cells = _Cells(index_xyz, shape)
    n_xyz = np.asarray(shape[::-1], float)[:, None]
    step_inside = cells.inside & (cells.index >= 0.5) & (cells.index < n_xyz - 1.5)      # (3, N)
    back = cells.fraction < 0.5                                                            # (3, N)
    first = np.empty((4, len(cells.voxel)), np.intp)            # the element of each one's cell corner (0, 0, 0)
    first[0] = cells.voxel
    first[1:] = cells.voxel - (back & step_inside) * cells.strides[:, None] + np.arange(1, 4)[:, None] * cells.voxels
    fraction = np.repeat(cells.fraction[:, None], 4, axis=1)                              # (3 axes, 4, N)
    axes = np.arange(3)
    fraction[axes, axes + 1] = np.where(back, cells.fraction + 0.5, cells.fraction - 0.5)
    samples = _interpolate(field.reshape(-1), first, cells.strides, fraction)              # (4, N)
    return np.where(cells.inside, samples[0], np.nan), np.where(step_inside, samples[1:], 0.0).T


class _Cells:
    """The cells of (N, 3) x, y, z indices on a (Z, Y, X) grid, per axis in rows: ``index`` (3, N),
    ``inside`` (N,) ``0 <= index < n - 1`` on every axis (False for NaN), ``fraction`` (3, N)
    ``index - floor(index)``, ``voxel`` (N,) the raveled number of the cell's corner (0, 0, 0) (0
    where outside), ``strides`` (3,) the raveled steps of x, y, z, ``voxels`` the grid's count."""

    def __init__(self, index_xyz: np.ndarray, shape_zyx):
        self.index = np.ascontiguousarray(np.asarray(index_xyz, float).T)
        self.inside = np.all((self.index >= 0) & (self.index < np.asarray(shape_zyx[::-1], float)[:, None] - 1), axis=0)
        floor = np.floor(self.index)
        with np.errstate(invalid="ignore"):                   # an infinite index: NaN, outside
            self.fraction = self.index - floor
        self.strides = np.array([1, shape_zyx[2], shape_zyx[2] * shape_zyx[1]], np.intp)
        self.voxels = int(self.strides[2] * shape_zyx[0])
        self.voxel = np.where(self.inside, self.strides @ floor, 0.0).astype(np.intp)


# each cell corner's offset (z, y, x) in the order the interpolation reduces them: x innermost
_CORNERS_ZYX = np.array([(z, y, x) for z in (0, 1) for y in (0, 1) for x in (0, 1)])


def _interpolate(flat: np.ndarray, first: np.ndarray, strides_xyz: np.ndarray, fraction: np.ndarray) -> np.ndarray:
    """(K, N) trilinear interpolation in ``flat`` (a raveled grid) of K cells per point: ``first``
    (K, N) the element of each cell's corner (0, 0, 0), ``strides_xyz`` (3,) the elements from one
    corner to the next along x, y, z, ``fraction`` (3, K, N) x, y, z (or (3, 1, N)). One gather of
    the 8 K corners; x first, then y, then z, each ``c0 + f (c1 - c0)`` (float64 fractions)."""
    offsets = _CORNERS_ZYX[:, ::-1] @ strides_xyz
    c = flat.take(first + offsets[:, None, None]).reshape((2, 2, 2) + first.shape)      # (z, y, x, K, N)
    c = c[:, :, 0] + fraction[0] * (c[:, :, 1] - c[:, :, 0])
    c = c[:, 0] + fraction[1] * (c[:, 1] - c[:, 0])
    return c[0] + fraction[2] * (c[1] - c[0])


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
