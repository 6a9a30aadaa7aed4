"""Image similarity of two volumes on one grid."""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError


def ncc(a: np.ndarray, b: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Normalised cross-correlation of two same-shape arrays over ``mask`` (bool, None: all voxels):
    ``sum(a' b') / sqrt(sum(a'^2) sum(b'^2))`` with ``a' = a - mean(a)`` inside the mask."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape != b.shape:
        raise InputError(f"ncc: arrays of different shapes {a.shape} and {b.shape}")
    if mask is not None:
        a, b = a[mask], b[mask]
    if a.size < 2:
        raise InputError("ncc: fewer than two voxels in the overlap")
    a, b = a - a.mean(), b - b.mean()
    den = np.sqrt((a * a).sum() * (b * b).sum())
    return float((a * b).sum() / den) if den > 0 else float("nan")
