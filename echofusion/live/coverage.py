"""How much of the target's surface has been seen: the coverage of a live run.

Live there is no ground truth, so the reference surface is a sphere fitted to what has been
fused: the fetal head (or a phantom) is a closed, roughly round object, and the fused mesh (the
TSDF iso-surface, :meth:`Pipeline.snapshot`) holds exactly the surface that the depth images saw.

Definition (what ``coverage`` means in ``status.json``, the coverage picture and the status line):

1. Reference: the sphere (centre ``c``, radius ``R``, model frame, mm) fitted by least squares to
   the fused mesh's triangle centroids, weighted by triangle area, once refitted without the
   triangles farther than ``band`` x R from it.
2. The sphere is cut into ``cells`` cells of equal area (the Voronoi cells of a Fibonacci lattice
   of directions around ``c``; 1000 cells: 0.4 % of the surface, about 4 mm across on a 35 mm
   radius head).
3. A cell is *seen* when the fused mesh holds, in the cell's cone of directions and within
   ``band`` x R of the sphere, at least ``min_fill`` (half) of the cell's own area.
4. Coverage = seen cells / all cells: the fraction of the reference sphere's area seen by at least
   one depth image (fused into the model). 0 before anything is fused.

On a sphere this is the seen fraction of its area (tests/live/test_coverage.py: caps of known solid
angle); on an ellipsoidal head the cells are near-equal in area and the fraction is that of the
sphere's directions seen from its centre.
"""

from __future__ import annotations

import dataclasses

import numpy as np

DEFAULT_CELLS = 1000
BAND = 0.3
MIN_FILL = 0.5
MIN_TRIANGLES = 20
FIT_TRIANGLES = 20000


def fibonacci_directions(n: int) -> np.ndarray:
    """(n, 3) unit vectors spread evenly over the sphere (a Fibonacci lattice): their Voronoi cells
    have near-equal areas."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    phi = np.pi * (1.0 + 5.0 ** 0.5) * i
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def fit_sphere(points_mm: np.ndarray, weights: np.ndarray | None = None) -> tuple[np.ndarray, float]:
    """Least-squares sphere through (N, 3) points: ``(centre (3,) mm, radius mm)``; the algebraic
    fit ``|p|^2 = 2 c.p + (R^2 - |c|^2)``, each point weighted by ``weights``."""
    p = np.asarray(points_mm, float).reshape(-1, 3)
    w = np.ones(len(p)) if weights is None else np.asarray(weights, float)
    A = np.hstack([2.0 * p, np.ones((len(p), 1))]) * np.sqrt(w)[:, None]
    b = (p * p).sum(axis=1) * np.sqrt(w)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    centre = sol[:3]
    return centre, float(np.sqrt(max(sol[3] + centre @ centre, 0.0)))


def _robust_fit(points: np.ndarray, weights: np.ndarray, band: float, rounds: int = 4):
    """:func:`fit_sphere` refitted on the core of the points: each round keeps the three quarters
    (by weight) nearest to the last sphere, and at the end those within ``band`` x R, so that fused
    clutter beside the target does not pull the sphere. ``(None, None)`` with too few points."""
    keep = np.ones(len(points), bool)
    centre, radius = fit_sphere(points, weights)
    for k in range(rounds + 1):
        residual = np.abs(np.linalg.norm(points - centre, axis=1) - radius)
        if k < rounds:
            order = np.argsort(residual)
            cumulative = np.cumsum(weights[order]) / weights.sum()
            limit = residual[order][min(np.searchsorted(cumulative, 0.75), len(order) - 1)]
            keep = residual <= limit
        else:
            keep = residual <= band * radius
        if keep.sum() < MIN_TRIANGLES:
            return None, None
        centre, radius = fit_sphere(points[keep], weights[keep])
    return centre, radius


@dataclasses.dataclass
class Coverage:
    """The coverage of a fused surface. ``fraction`` in [0, 1]; ``seen`` (cells,) bool;
    ``directions`` (cells, 3) the cells' unit directions; ``centre_mm`` and ``radius_mm`` the
    reference sphere (model frame; None when nothing is fused yet)."""

    fraction: float
    seen: np.ndarray
    directions: np.ndarray
    centre_mm: np.ndarray | None = None
    radius_mm: float | None = None

    def to_json(self) -> dict:
        return {"fraction": self.fraction, "cells": int(len(self.seen)), "seen_cells": int(self.seen.sum()),
                "reference": "sphere fitted to the fused mesh",
                "centre_mm": None if self.centre_mm is None else [float(v) for v in self.centre_mm],
                "radius_mm": self.radius_mm}


def surface_coverage(vertices_mm: np.ndarray, triangles: np.ndarray, cells: int = DEFAULT_CELLS,
                     band: float = BAND, min_fill: float = MIN_FILL) -> Coverage:
    """The coverage (module docstring) of the fused mesh ``vertices_mm`` (N, 3) mm, ``triangles``
    (M, 3) int, any one frame (the model frame)."""
    from scipy.spatial import cKDTree

    directions = fibonacci_directions(cells)
    v = np.asarray(vertices_mm, float).reshape(-1, 3)
    t = np.asarray(triangles, np.int64).reshape(-1, 3)
    empty = Coverage(0.0, np.zeros(cells, bool), directions)
    if len(t) < MIN_TRIANGLES:
        return empty
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    centroids = (a + b + c) / 3.0
    areas = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    keep = areas > 0
    centroids, areas = centroids[keep], areas[keep]
    if len(areas) < MIN_TRIANGLES:
        return empty
    step = max(1, len(areas) // FIT_TRIANGLES)          # the sphere from a subsample: a large mesh fits as well
    centre, radius = _robust_fit(centroids[::step], areas[::step], band)
    if centre is None:
        return empty
    offset = centroids - centre
    distance = np.linalg.norm(offset, axis=1)
    near = (np.abs(distance - radius) <= band * radius) & (distance > 0)
    # each triangle's area as the reference sphere sees it: scaled to the sphere (R/r)^2
    sphere_area = areas[near] * (radius / distance[near]) ** 2
    _, cell = cKDTree(directions).query(offset[near] / distance[near, None])
    filled = np.bincount(cell, weights=sphere_area, minlength=cells)
    seen = filled >= min_fill * (4.0 * np.pi * radius ** 2 / cells)
    return Coverage(float(seen.mean()), seen, directions, centre, radius)
