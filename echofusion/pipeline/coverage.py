"""How much of the target's surface a run has seen: directions from the fused surface's centre.

The fetal head (and a phantom) is roughly star-shaped about its centre, so every direction from the
centre meets its surface once; the fraction of directions (``bins`` near-uniform directions, a
Fibonacci sphere) that hold a vertex of the fused mesh is the fraction of the surface seen.
"""

from __future__ import annotations

import numpy as np

DEFAULT_BINS = 500


def sphere_directions(n: int = DEFAULT_BINS) -> np.ndarray:
    """(n, 3) near-uniform unit vectors (Fibonacci sphere)."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (3.0 - np.sqrt(5.0)) * k
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def seen_directions(vertices_mm: np.ndarray, bins: int = DEFAULT_BINS, centre_mm=None) -> np.ndarray:
    """(bins,) bool: the directions of :func:`sphere_directions` (from ``centre_mm``, default the
    vertices' centroid) nearest to at least one vertex."""
    v = np.asarray(vertices_mm, float).reshape(-1, 3)
    seen = np.zeros(bins, bool)
    if len(v) < 4:
        return seen
    centre = v.mean(axis=0) if centre_mm is None else np.asarray(centre_mm, float)
    d = v - centre
    norm = np.linalg.norm(d, axis=1)
    d = d[norm > 1e-9] / norm[norm > 1e-9, None]
    directions = sphere_directions(bins)
    nearest = np.concatenate([np.argmax(chunk @ directions.T, axis=1) for chunk in np.array_split(d, max(1, len(d) // 20000))])
    seen[nearest] = True
    return seen


def surface_coverage(vertices_mm: np.ndarray, bins: int = DEFAULT_BINS, centre_mm=None) -> float:
    """The fraction of the target's surface seen (0..1): of :func:`seen_directions`."""
    return float(seen_directions(vertices_mm, bins, centre_mm).mean())
