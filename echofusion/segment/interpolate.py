"""Weak annotations: shape-based interpolation of a few delineated slices into a 3D mask.

The paper's protocol: a sonographer outlines the target on 6-7 representative slices; the slices
are interpolated in 3D into a shape (as MITK's 3D interpolation does). Here the interpolation goes
through signed distances (Raya & Udupa's shape-based interpolation): each annotated slice becomes a
2D signed distance map (negative inside, positive outside, in mm), the maps are interpolated
linearly between consecutive annotated slices, and the zero level set is the interpolated shape.
Nothing is produced before the first or after the last annotated slice.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np
from scipy import ndimage

from echofusion.errors import InputError


def signed_distance(mask: np.ndarray, spacing_mm: tuple[float, ...] | None = None) -> np.ndarray:
    """Signed distance float32 in mm of a bool mask of any dimension ((H, W) slices here, (Z, Y, X)
    patches in ``segment/boundary_loss.py``): < 0 inside, > 0 outside. ``spacing_mm`` per axis, in
    the array's axis order (default 1 mm: distances in voxels).

    The boundary sits half-way between an inside and an outside pixel. An empty mask gives +inf
    everywhere (no shape), a full mask -inf.
    """
    mask = np.asarray(mask, dtype=bool)
    spacing_mm = (1.0,) * mask.ndim if spacing_mm is None else tuple(spacing_mm)
    if not mask.any():
        return np.full(mask.shape, np.inf, dtype=np.float32)
    if mask.all():
        return np.full(mask.shape, -np.inf, dtype=np.float32)
    outside = ndimage.distance_transform_edt(~mask, sampling=spacing_mm)   # distance to the nearest inside pixel
    inside = ndimage.distance_transform_edt(mask, sampling=spacing_mm)     # distance to the nearest outside pixel
    # Shift both by half a pixel so that the zero level set lies between the two pixels.
    half = 0.5 * float(min(spacing_mm))
    return np.where(mask, -(inside - half), outside - half).astype(np.float32)


def _interpolate_pair(d0: np.ndarray, d1: np.ndarray, t: float) -> np.ndarray:
    """Mask where the linear interpolation (1 - t) d0 + t d1 of two signed distances is <= 0."""
    if np.isinf(d0).all() and np.isinf(d1).all():
        return (d0 if t < 0.5 else d1) < 0
    # An empty slice next to a shape: the shape ends between them. The empty slice stands for the
    # shape's own distances raised by its depth (the deepest interior distance), so that the shape
    # erodes linearly and vanishes at the empty slice, whatever the unit (mm) and spacing.
    a, b = d0, d1
    if np.isinf(d0).all():
        a = d1 + float(max(-d1.min(), 0.0)) + 1e-6
    if np.isinf(d1).all():
        b = d0 + float(max(-d0.min(), 0.0)) + 1e-6
    return (1.0 - t) * a + t * b <= 0.0


def interpolate_slices(slices: Mapping[int, np.ndarray], shape: tuple[int, int, int], axis: int = 0,
                       spacing_mm: tuple[float, float, float] = (1.0, 1.0, 1.0)) -> np.ndarray:
    """Interpolate annotated 2D slices into a 3D bool mask of ``shape``.

    ``slices`` maps a slice index along ``axis`` to the 2D bool mask of that slice (the shape of
    ``shape`` without ``axis``); ``spacing_mm`` is the voxel spacing in the order of ``shape``'s axes
    (only the in-slice spacing matters: distances are interpolated linearly in the slice index).
    Returns a (shape) bool array: annotated slices are copied, slices between two annotated ones are
    the zero level set of the linearly interpolated signed distances, and slices outside
    [first, last] annotated index are empty.
    """
    shape = tuple(int(s) for s in shape)
    if len(shape) != 3:
        raise InputError(f"shape must have 3 dimensions, got {shape}")
    if axis not in (0, 1, 2, -1, -2, -3):
        raise InputError(f"axis must be 0, 1 or 2, got {axis}")
    axis = axis % 3
    if not slices:
        raise InputError("no annotated slices given")
    slice_shape = tuple(s for a, s in enumerate(shape) if a != axis)
    in_plane = tuple(float(s) for a, s in enumerate(spacing_mm) if a != axis)
    distances: dict[int, np.ndarray] = {}
    for index, mask in slices.items():
        index = int(index)
        mask = np.asarray(mask)
        if mask.shape != slice_shape:
            raise InputError(f"slice {index} has shape {mask.shape}, expected {slice_shape}")
        if not 0 <= index < shape[axis]:
            raise InputError(f"slice index {index} is outside [0, {shape[axis]})")
        distances[index] = signed_distance(mask > 0, in_plane)
    out = np.zeros(shape, dtype=bool)
    view = np.moveaxis(out, axis, 0)   # a view: writing into it writes into out
    keys = sorted(distances)
    for k in keys:
        view[k] = distances[k] < 0
    for k0, k1 in zip(keys[:-1], keys[1:]):
        for k in range(k0 + 1, k1):
            view[k] = _interpolate_pair(distances[k0], distances[k1], (k - k0) / (k1 - k0))
    return out


def slices_from_sparse_label(label: np.ndarray, axis: int = 0) -> dict[int, np.ndarray]:
    """The annotated slices of a sparse label volume: every slice along ``axis`` with a non-zero voxel."""
    label = np.moveaxis(np.asarray(label) > 0, axis, 0)
    return {int(k): label[k].copy() for k in range(label.shape[0]) if label[k].any()}


def choose_slices(label: np.ndarray, n: int, axis: int = 0) -> list[int]:
    """``n`` evenly spaced slice indices along ``axis`` through the extent of a full label, first and
    last slice of the target included (what an annotator would pick to cover the shape)."""
    if n < 2:
        raise InputError(f"at least 2 slices are needed, got {n}")
    if axis not in (0, 1, 2, -1, -2, -3):
        raise InputError(f"axis must be 0, 1 or 2, got {axis}")
    axis = axis % 3
    other = tuple(a for a in range(3) if a != axis)
    present = np.flatnonzero(np.asarray(label > 0).any(axis=other))
    if present.size == 0:
        raise InputError("the label is empty: no slices to choose")
    lo, hi = int(present[0]), int(present[-1])
    return sorted({int(round(v)) for v in np.linspace(lo, hi, n)})


def weak_label_from_full(label: np.ndarray, n: int = 7, axis: int = 0) -> np.ndarray:
    """Simulate the annotation protocol on a full label: keep ``n`` evenly spaced slices and
    interpolate them back into a 3D bool mask of the label's shape."""
    label = np.asarray(label) > 0
    idx = choose_slices(label, n, axis)
    moved = np.moveaxis(label, axis, 0)
    return interpolate_slices({k: moved[k] for k in idx}, label.shape, axis=axis)
