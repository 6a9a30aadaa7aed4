"""Compounding while the frames come, with the grid only known at the end.

The run's compounded volume lies on a grid around the fused surface (plus a margin), which is
known only once the last frame is fused. :class:`IncrementalCompounder` compounds each localised
frame as it comes into a *canvas*: a box of a fixed lattice (voxel centres at ``origin + k *
spacing``, model frame, identity direction) around where the target was seen first, grown by a
slack. At the end (:meth:`IncrementalCompounder.result`) the final grid is the lattice box around
the fused surface plus the margin; the canvas's part of it is copied, and what each frame reaches
of the final grid outside the part it was compounded into is resampled then (up to six boxes per
frame, from the volume kept or read again). A grid voxel's value depends only on where it lies,
so the answer is that of compounding every frame into the final grid in one pass (the sums taken
in another order: float32 rounding). ``latest`` depends on the order of the frames: it is
compounded in one pass at the end, and so is every mode when the poses are refined at the end
(``deferred``, the pipeline's ``tracking.refine``).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from echofusion.compound.compounder import Compounder
from echofusion.compound.config import CompoundConfig, with_spacing_of
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.volume import Volume

SLACK_MM = 0.0    # the canvas: the first frame's target box + the margin + this (more: fewer boxes at the end, more voxels per frame)


def box_difference(need: tuple[slice, ...], done: tuple[slice, ...] | None) -> list[tuple[slice, ...]]:
    """The part of box ``need`` outside box ``done`` ((Z, Y, X) slices), as at most six boxes."""
    if done is None:
        return [need]
    overlap = tuple(slice(max(n.start, d.start), min(n.stop, d.stop)) for n, d in zip(need, done))
    if any(o.stop <= o.start for o in overlap):
        return [need]
    boxes, rest = [], list(need)
    for axis, o in enumerate(overlap):
        for part in (slice(rest[axis].start, o.start), slice(o.stop, rest[axis].stop)):
            if part.stop > part.start:
                box = list(rest)
                box[axis] = part
                boxes.append(tuple(box))
        rest[axis] = o
    return boxes


class IncrementalCompounder:
    """See the module docstring. ``config``: the compounding settings (``spacing_mm``,
    ``margin_mm``, ``mode``); the lattice is anchored at the first frame added. ``deferred``: the
    frames are only recorded as they come and all compounded in :meth:`result` (the poses will be
    refined at the end: :meth:`move`)."""

    def __init__(self, config: CompoundConfig, sector=None, deferred: bool = False):
        self.config, self.sector, self.deferred = config, sector, bool(deferred)
        self.canvas: Compounder | None = None
        self.done: dict[int, tuple[slice, ...] | None] = {}     # frame number -> canvas slices compounded
        self.poses: dict[int, np.ndarray] = {}

    @property
    def incremental(self) -> bool:
        return self.config.mode != "latest" and not self.deferred

    def add(self, number: int, volume: Volume, T_model_from_volume: np.ndarray, target_lo_mm=None,
            target_hi_mm=None) -> None:
        """Frame ``number`` localised at ``T_model_from_volume``; ``target_lo/hi_mm``: the box (model
        frame, x, y, z) where its target lies, which places the canvas on the first call."""
        self.poses[number] = np.asarray(T_model_from_volume, float)
        self.config = with_spacing_of(self.config, volume)        # the lattice's spacing, from the first frame
        if not self.incremental:
            return
        if self.canvas is None:
            if target_lo_mm is None:
                return                     # no target box yet: compounded at the end
            pad = self.config.margin_mm + SLACK_MM
            s = self.config.spacing_mm
            lo = np.asarray(target_lo_mm, float) - pad
            size = np.ceil((np.asarray(target_hi_mm, float) + pad - lo) / s).astype(int) + 1
            if int(np.prod(size)) > self.config.max_voxels:
                raise InputError(f"compounding canvas of {size.tolist()} voxels exceeds {self.config.max_voxels}")
            self.canvas = Compounder(Volume(np.zeros(tuple(size[::-1]), np.uint8), (s,) * 3, tuple(lo), np.eye(3)),
                                     self.config)
        self.done[number] = self.canvas.add(volume, self.poses[number], self.sector)

    def move(self, number: int, T_model_from_volume: np.ndarray) -> None:
        """Frame ``number`` (added before) is at ``T_model_from_volume`` after all (a refined pose):
        what the canvas holds of the frames is dropped, and :meth:`result` compounds every frame
        from its volume at its latest pose (a weighted or max compounding cannot take one frame
        out again)."""
        if number not in self.poses:
            raise KeyError(f"frame {number} was not added to the compounding")
        self.poses[number] = np.asarray(T_model_from_volume, float)
        self.canvas, self.done = None, {}

    def result(self, points_model_mm: np.ndarray, volume: Callable[[int], Volume]) -> Compounder:
        """The compounder of the final grid: the lattice box around ``points_model_mm`` (the fused
        surface's vertices) plus the margin; ``volume(number)`` gives a frame's volume again."""
        final = Compounder(self._final_grid(points_model_mm), self.config)
        offset = None
        if self.canvas is not None:
            final._geometry_cache = self.canvas._geometry_cache      # the same volume grid and sector
            offset = np.rint((np.asarray(self.canvas.grid.origin_xyz_mm) - final.grid.origin_xyz_mm)
                             / self.config.spacing_mm).astype(int)[::-1]          # canvas index 0 in final (z, y, x)
            src, dst = _overlap(self.canvas.grid.shape, final.grid.shape, offset)
            if src is not None:
                final._value[dst] = self.canvas._value[src]
                final._weight[dst] = self.canvas._weight[src]
        for number in sorted(self.poses):
            frame, T = volume(number), self.poses[number]
            need = final.reach(frame, T, self.sector)
            if need is None:
                continue
            done = self.done.get(number) if offset is not None else None
            if done is not None:
                done = tuple(slice(d.start + o, d.stop + o) for d, o in zip(done, offset))
            for box in box_difference(need, done):
                final.add(frame, T, self.sector, within=box)
        return final

    def _final_grid(self, points_model_mm: np.ndarray) -> Volume:
        """``grid_around(points, spacing, margin)`` snapped onto the lattice."""
        pts = np.asarray(points_model_mm, float).reshape(-1, 3)
        if len(pts) == 0:
            raise InputError("no points to place the compounding grid around")
        s, m = self.config.spacing_mm, self.config.margin_mm
        anchor = np.asarray(self.canvas.grid.origin_xyz_mm) if self.canvas is not None else pts.min(axis=0) - m
        lo = anchor + np.floor((pts.min(axis=0) - m - anchor) / s) * s
        size = np.ceil((pts.max(axis=0) + m - lo) / s - 1e-9).astype(int) + 1
        if int(np.prod(size)) > self.config.max_voxels:
            raise InputError(f"compounding grid of {size.tolist()} voxels ({int(np.prod(size))}) exceeds "
                             f"{self.config.max_voxels}: use a larger spacing or a smaller margin")
        return Volume(np.zeros(tuple(size[::-1]), np.uint8), (s,) * 3, tuple(lo), np.eye(3))


def _overlap(shape_a, shape_b, offset_a_in_b):
    """Slices (in a, in b) of the overlap of array a placed at ``offset_a_in_b`` (z, y, x) in b."""
    src, dst = [], []
    for n_a, n_b, o in zip(shape_a, shape_b, offset_a_in_b):
        lo, hi = max(0, o), min(n_b, o + n_a)
        if hi <= lo:
            return None, None
        dst.append(slice(lo, hi))
        src.append(slice(lo - o, hi - o))
    return tuple(src), tuple(dst)


def target_box_mm(mask: np.ndarray, volume: Volume, T_model_from_volume: np.ndarray):
    """The box (lo, hi; model frame, mm) around the foreground of a (Z, Y, X) ``mask`` on
    ``volume``'s grid placed at ``T_model_from_volume``; None when the mask is empty."""
    mask = np.asarray(mask) > 0
    hits = [np.flatnonzero(mask.any(axis=tuple(a for a in range(3) if a != k))) for k in range(3)]
    if any(len(h) == 0 for h in hits):
        return None
    (z0, z1), (y0, y1), (x0, x1) = [(h[0], h[-1]) for h in hits]
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)], float)
    pts = se3.apply(np.asarray(T_model_from_volume, float), volume.physical_points(corners))
    return pts.min(axis=0), pts.max(axis=0)
