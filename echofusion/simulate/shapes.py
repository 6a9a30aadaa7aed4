"""Implicit shapes with approximate signed distances (mm, < 0 inside) and their rasterisation.

Shapes live in a parent frame (the fetus frame or the mother's world frame); points are (N, 3)
(x, y, z) mm in that frame. The signed distance is exact on the surface (the zero level set) and a
first-order approximation elsewhere, good enough for shells of a few millimetres.
"""

from __future__ import annotations

import dataclasses

import numpy as np


def rotate(points: np.ndarray, R: np.ndarray) -> np.ndarray:
    """(N, 3) points rotated by the 3x3 ``R`` (``R @ p`` each). Written as ``(R @ P.T).T``: numpy's
    (N, 3) @ (3, 3) product is two orders of magnitude slower than this on large N."""
    return (np.asarray(R, points.dtype) @ points.T).T


def transform(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(N, 3) points mapped by the 4x4 pose ``T`` (float32 in, float32 out)."""
    T = np.asarray(T, points.dtype)
    return rotate(points, T[:3, :3]) + T[:3, 3]


@dataclasses.dataclass(frozen=True)
class Ellipsoid:
    """Ellipsoid with centre (mm), semi-axes (mm) and rotation (columns: local axes in the parent
    frame); ``deform`` (4,) bends the radius: r(q) = 1 + d0 qx + d1 qy + d2 qz + d3 (qx^2 - qz^2) on
    the unit direction q (head-shape variation: occiput broader than the brow, etc.)."""

    centre: tuple[float, float, float]
    axes: tuple[float, float, float]
    rotation: np.ndarray | None = None
    deform: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def local(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points)
        d = points - np.asarray(self.centre, points.dtype)
        return d if self.rotation is None else rotate(d, np.asarray(self.rotation, points.dtype).T)

    def signed(self, points: np.ndarray) -> np.ndarray:
        """(N,) approximate signed distance (mm) of (N, 3) points; < 0 inside."""
        points = np.asarray(points)
        a = np.asarray(self.axes, points.dtype)
        q = self.local(points) / a
        rho = np.sqrt(np.einsum("ij,ij->i", q, q)) + 1e-9
        qa = q / a
        grad = np.sqrt(np.einsum("ij,ij->i", qa, qa)) / rho + 1e-9
        d0, d1, d2, d3 = self.deform
        if d0 or d1 or d2 or d3:
            qh = q / rho[:, None]
            s = 1.0 + d0 * qh[:, 0] + d1 * qh[:, 1] + d2 * qh[:, 2] + d3 * (qh[:, 0] ** 2 - qh[:, 2] ** 2)
            return (rho - s) / grad
        return (rho - 1.0) / grad

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        scale = 1.0 + sum(abs(d) for d in self.deform)
        R = np.eye(3) if self.rotation is None else np.asarray(self.rotation, float)
        half = np.sqrt(((R * np.asarray(self.axes, float)) ** 2).sum(axis=1)) * scale + margin
        c = np.asarray(self.centre, float)
        return c - half, c + half


@dataclasses.dataclass(frozen=True)
class Capsule:
    """A segment from ``a`` to ``b`` (mm) swept by a radius tapering from ``ra`` to ``rb``."""

    a: tuple[float, float, float]
    b: tuple[float, float, float]
    ra: float
    rb: float

    def signed(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points)
        a, b = np.asarray(self.a, points.dtype), np.asarray(self.b, points.dtype)
        ab = b - a
        t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        closest = a + t[:, None] * ab
        dist = np.linalg.norm(points - closest, axis=1)
        return dist - (self.ra + (self.rb - self.ra) * t)

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        a, b = np.asarray(self.a, float), np.asarray(self.b, float)
        r = max(self.ra, self.rb) + margin
        return np.minimum(a, b) - r, np.maximum(a, b) + r


@dataclasses.dataclass(frozen=True)
class Union:
    """Union of shapes: the minimum of their signed distances."""

    parts: tuple

    def signed(self, points: np.ndarray) -> np.ndarray:
        return np.min([p.signed(points) for p in self.parts], axis=0)

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = zip(*(p.bounds(margin) for p in self.parts))
        return np.min(lo, axis=0), np.max(hi, axis=0)


@dataclasses.dataclass(frozen=True)
class Grid:
    """An axis-aligned grid in a parent frame: ``shape`` (Z, Y, X), ``origin`` (x, y, z) mm of
    voxel (0, 0, 0), isotropic ``spacing`` mm."""

    shape: tuple[int, int, int]
    origin: tuple[float, float, float]
    spacing: float

    def T_index_from_frame(self) -> np.ndarray:
        """4x4 map from the parent frame (x, y, z mm) to continuous (z, y, x) grid indices."""
        T = np.zeros((4, 4))
        T[3, 3] = 1.0
        for row, axis in enumerate((2, 1, 0)):
            T[row, axis] = 1.0 / self.spacing
            T[row, 3] = -self.origin[axis] / self.spacing
        return T

    def box(self, lo: np.ndarray, hi: np.ndarray) -> tuple[tuple[slice, slice, slice], np.ndarray] | None:
        """Index slices (z, y, x) covering the box [lo, hi] (x, y, z mm) and its voxel centres (N, 3)."""
        o, s = np.asarray(self.origin), self.spacing
        i0 = np.maximum(np.floor((lo - o) / s).astype(int), 0)
        i1 = np.minimum(np.ceil((hi - o) / s).astype(int) + 1, np.asarray(self.shape[::-1]))
        if np.any(i1 <= i0):
            return None
        axes = [o[k] + s * np.arange(i0[k], i1[k]) for k in range(3)]
        zz, yy, xx = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        points = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1).astype(np.float32)
        return (slice(i0[2], i1[2]), slice(i0[1], i1[1]), slice(i0[0], i1[0])), points


@dataclasses.dataclass(frozen=True)
class Halfspace:
    """Points with ``p . normal <= offset`` (normal need not be unit; distance is scaled)."""

    normal: tuple[float, float, float]
    offset: float

    def signed(self, points: np.ndarray) -> np.ndarray:
        n = np.asarray(self.normal, float)
        norm = float(np.linalg.norm(n))
        return (np.asarray(points) @ n.astype(np.asarray(points).dtype) - self.offset) / norm

    def bounds(self, margin: float = 0.0):
        n = np.asarray(self.normal, float)
        axis = np.flatnonzero(n)
        lo, hi = np.full(3, -np.inf), np.full(3, np.inf)
        if len(axis) == 1:                      # axis-aligned: bounded on one side
            k = int(axis[0])
            edge = self.offset / n[k]
            if n[k] > 0:
                hi[k] = edge + margin
            else:
                lo[k] = edge - margin
        return lo, hi


@dataclasses.dataclass(frozen=True)
class Slab:
    """Points within ``half`` mm of the plane ``p . normal = offset`` (unit normal)."""

    normal: tuple[float, float, float]
    offset: float
    half: float

    def signed(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points)
        return np.abs(points @ np.asarray(self.normal, points.dtype) - self.offset) - self.half

    def bounds(self, margin: float = 0.0):
        n = np.asarray(self.normal, float)
        axis = np.flatnonzero(n)
        lo, hi = np.full(3, -np.inf), np.full(3, np.inf)
        if len(axis) == 1:
            k = int(axis[0])
            c = self.offset / n[k]
            lo[k], hi[k] = c - self.half - margin, c + self.half + margin
        return lo, hi


@dataclasses.dataclass(frozen=True)
class Band:
    """The shell ``lo <= shape.signed <= hi`` of a shape."""

    shape: object
    lo: float
    hi: float = 0.0

    def signed(self, points: np.ndarray) -> np.ndarray:
        s = self.shape.signed(points)
        return np.maximum(self.lo - s, s - self.hi)

    def bounds(self, margin: float = 0.0):
        return self.shape.bounds(margin + max(self.hi, 0.0))


@dataclasses.dataclass(frozen=True)
class Intersect:
    """Intersection of shapes: the maximum of their signed distances."""

    parts: tuple

    def signed(self, points: np.ndarray) -> np.ndarray:
        return np.max([p.signed(points) for p in self.parts], axis=0)

    def bounds(self, margin: float = 0.0):
        lo, hi = zip(*(p.bounds(margin) for p in self.parts))
        return np.max(lo, axis=0), np.min(hi, axis=0)


def paint(grid_array: np.ndarray, grid: Grid, strokes) -> None:
    """Paint ``strokes`` [(tissue_id, shape)] in order into ``grid_array`` (Z, Y, X) uint8 in place:
    voxels whose centre lies inside ``shape`` (signed <= 0) take the tissue id."""
    for tissue, shape in strokes:
        box = shape.bounds(grid.spacing)
        if not (np.all(np.isfinite(box[0])) and np.all(np.isfinite(box[1]))):
            raise ValueError("a painted shape must be bounded")
        found = grid.box(*box)
        if found is None:
            continue
        sl, points = found
        inside = (shape.signed(points) <= 0.0).reshape(grid_array[sl].shape)
        grid_array[sl][inside] = tissue
