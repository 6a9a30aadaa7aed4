"""Ground-truth labels of a simulated frame: the target label and the paper's weak label.

The structure label marks the target's internal anatomy that pins its orientation down (the head
is close to a spheroid, so its outline alone barely shows a rotation about its centre): the midline
falx, the choroid plexus, the lateral ventricles and the cavum septi pellucidi (cerebrospinal fluid
deeper than ``deep_mm`` under the head's surface; the thin fluid layer under the skull is not a
structure), and the eyes (fluid and lens inside the target).

The target label is the analytic target (its implicit surface mapped through the ground-truth pose)
evaluated at the voxel centres, inside the sector only (nothing outside the sector is imaged).

The weak label imitates the paper's annotators: on 6-7 slices across the target they outline the
surface nearest the probe accurately and guess the far side with a smooth convex shape (here the
sonographer's ellipsoid guess of the target, off by several percent); the slices are then
interpolated in 3D (``echofusion.segment.interpolate.interpolate_slices``).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from echofusion.geometry import se3
from echofusion.segment.interpolate import interpolate_slices
from echofusion.simulate.shapes import transform


def shape_mask(shape, T_shape_from_volume: np.ndarray, points_volume_mm: np.ndarray, spacing_mm: float,
               radius_mm: float, centre_shape_mm: np.ndarray, stride: int = 4) -> np.ndarray:
    """(Z, Y, X) bool: voxel centres (``points_volume_mm`` (Z, Y, X, 3)) inside ``shape`` (an implicit
    shape in its own frame) under ``T_shape_from_volume``. Only voxels within ``radius_mm`` of
    ``centre_shape_mm`` (mapped into the volume) are evaluated: first on every ``stride``-th voxel,
    then exactly on the voxels near the surface (the rest take the sign of their coarse node)."""
    out = np.zeros(points_volume_mm.shape[:3], bool)
    centre_vol = se3.apply(se3.invert(T_shape_from_volume), centre_shape_mm)
    origin = points_volume_mm[0, 0, 0]
    lo = np.floor((centre_vol - radius_mm - origin) / spacing_mm).astype(int)
    hi = np.ceil((centre_vol + radius_mm - origin) / spacing_mm).astype(int) + 1
    n = np.array(points_volume_mm.shape[:3][::-1])
    lo, hi = np.clip(lo, 0, n), np.clip(hi, 0, n)
    if np.any(hi <= lo):
        return out
    sl = (slice(lo[2], hi[2]), slice(lo[1], hi[1]), slice(lo[0], hi[0]))
    box = points_volume_mm[sl]
    out[sl] = coarse_to_fine_signed(lambda p: shape.signed(transform(T_shape_from_volume, p)), box, spacing_mm,
                                    stride) <= 0.0
    return out


STRUCTURE_TISSUES = ("falx", "choroid", "lens")


def structure_mask(truth: np.ndarray, points_volume_mm: np.ndarray, tissue_at, signed_at,
                   deep_mm: float = 8.0) -> np.ndarray:
    """(Z, Y, X) bool: the target's internal structures among the voxels of ``truth`` (Z, Y, X) bool.
    ``points_volume_mm`` (Z, Y, X, 3) voxel centres; ``tissue_at`` maps (N, 3) volume-frame points to
    (N,) tissue ids (:mod:`echofusion.simulate.tissues`); ``signed_at`` maps them to the target's
    signed distance (mm, negative inside)."""
    from echofusion.simulate.tissues import ID

    out = np.zeros(truth.shape, bool)
    flat = np.flatnonzero(truth)
    if len(flat) == 0:
        return out
    points = points_volume_mm.reshape(-1, 3)[flat]
    tissue = tissue_at(points)
    keep = np.isin(tissue, [ID[name] for name in STRUCTURE_TISSUES]) | (tissue == ID["fluid"])
    csf = np.flatnonzero(tissue == ID["csf"])
    if len(csf):
        keep[csf] = signed_at(points[csf]) < -deep_mm
    out.reshape(-1)[flat[keep]] = True
    return out


def coarse_to_fine_signed(signed, points: np.ndarray, spacing_mm: float, stride: int = 4) -> np.ndarray:
    """(A, B, C) float32 signed distances of a grid of points (A, B, C, 3), exact near the surface.

    ``signed`` maps (N, 3) points to (N,) signed distances (mm). It is evaluated on every
    ``stride``-th point first (block centres); blocks whose centre lies farther from the surface than
    1.25 stride spacings (more than the block's half diagonal, sqrt(3) stride / 2) keep that value,
    the others are evaluated point by point. The sign is exact everywhere; the value is exact near
    the surface."""
    half = stride // 2
    coarse_pts = points[half::stride, half::stride, half::stride]
    if stride <= 1 or min(coarse_pts.shape[:3]) == 0:
        return signed(points.reshape(-1, 3)).reshape(points.shape[:3]).astype(np.float32)
    s_coarse = signed(coarse_pts.reshape(-1, 3)).reshape(coarse_pts.shape[:3]).astype(np.float32)
    near = np.abs(s_coarse) < 1.25 * stride * spacing_mm
    reps = [np.minimum(np.arange(points.shape[k]) // stride, s_coarse.shape[k] - 1) for k in range(3)]
    field = s_coarse[np.ix_(*reps)]
    fine_near = near[np.ix_(*reps)]
    pts = points[fine_near]
    if len(pts):
        field[fine_near] = signed(pts)
    return field


def annotate_slice(truth: np.ndarray, guess: np.ndarray, depth_axis: int, reverse: bool,
                   near_fraction: float = 0.5) -> np.ndarray:
    """One annotated 2D slice: ``truth`` (H, W) bool on the near side (the first ``near_fraction`` of
    the target's thickness along ``depth_axis``, counted from the probe), ``guess`` (H, W) bool behind
    it. ``reverse``: the probe is at the high-index end of ``depth_axis``."""
    t = np.moveaxis(truth, depth_axis, 0)
    g = np.moveaxis(guess, depth_axis, 0)
    if reverse:
        t, g = t[::-1], g[::-1]
    n = t.shape[0]
    has = t.any(axis=0)
    first = np.argmax(t, axis=0)
    last = n - 1 - np.argmax(t[::-1], axis=0)
    cut = first + near_fraction * (last - first)
    depth = np.arange(n)[:, None]
    out = (t & (depth <= cut)) | (g & (depth > cut) & has)
    out = ndimage.binary_closing(out, iterations=2) | out
    out = ndimage.binary_fill_holes(out)
    if reverse:
        out = out[::-1]
    return np.moveaxis(out, 0, depth_axis)


def weak_label(truth: np.ndarray, guess, inside: np.ndarray, depth_axis: int, reverse: bool,
               slice_axis: int, n_slices: int, spacing_mm: float) -> np.ndarray:
    """(Z, Y, X) bool weak label from the true label ``truth`` and the annotator's convex ``guess``
    ((Z, Y, X) bool, or a function of a slice index along ``slice_axis`` giving that 2D slice):
    ``n_slices`` slices along ``slice_axis`` spread over the target, annotated with
    :func:`annotate_slice`, interpolated in 3D and cut to the sector (``inside``)."""
    present = np.flatnonzero(truth.any(axis=tuple(a for a in range(3) if a != slice_axis)))
    if present.size == 0:
        return np.zeros_like(truth)
    a, b = int(present[0]), int(present[-1])
    margin = 0.06 * (b - a)
    idx = np.unique(np.round(np.linspace(a + margin, b - margin, n_slices)).astype(int))
    in_slice_depth = depth_axis if depth_axis < slice_axis else depth_axis - 1
    slices = {}
    for k in idx:
        t = np.take(truth, k, axis=slice_axis)
        g = guess(int(k)) if callable(guess) else np.take(guess, k, axis=slice_axis)
        slices[int(k)] = annotate_slice(t, g, in_slice_depth, reverse)
    mask = interpolate_slices(slices, truth.shape, axis=slice_axis, spacing_mm=(spacing_mm,) * 3)
    return mask & inside
