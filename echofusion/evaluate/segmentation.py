"""Overlap of segmentations."""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError


def dice(prediction: np.ndarray, reference: np.ndarray) -> float:
    """Dice coefficient ``2 |A & B| / (|A| + |B|)`` of two masks of one shape (non-zero = inside).
    Two empty masks agree perfectly: 1.0."""
    a, b = np.asarray(prediction) != 0, np.asarray(reference) != 0
    if a.shape != b.shape:
        raise InputError(f"dice: masks of different shapes {a.shape} and {b.shape}")
    total = int(a.sum()) + int(b.sum())
    return 1.0 if total == 0 else 2.0 * int(np.logical_and(a, b).sum()) / total
