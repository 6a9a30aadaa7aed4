"""Post-processing of the network's mask: remove what cannot be the target.

* ``largest``: the largest 26-connected component only (the target is one object).
* ``clean``: an opening with a 3x3x3 cross (2 iterations) first, so blobs of fluid or tissue joined
  to the target by a thin bridge come apart, then the largest component, then the holes filled.
* ``parts``: ``clean``, keeping every component at least ``PART_FRACTION`` of the largest instead of
  the largest alone: a target of parts (the phantom's head and body) whose mask the network often
  joins through a neck thinner than the opening, or not at all. What the network wrongly labels
  beside the target is far smaller (at most 4% of the largest on the phantom frames looked at piece
  by piece; its own parts cut off there were 18% and more; docs/segmentation.md).
* ``ball``: ``clean``, then an opening by a ball whose radius is half the mask's largest inscribed
  radius, the largest component of what it keeps and the 2 mm the opening shaved off its surface
  given back. A head is round: every part of it lies in a ball half as wide as the head itself,
  while what the network wrongly joins to it (the fetal body through the neck, the shadowed tissue
  under the skull) meets it through a narrower neck. What the opening removed comes back where it
  meets the kept head along a wide front rather than a neck (:func:`through_wide_contact`): the
  head's own parts that the network labelled raggedly, where the head fills the sector's narrow end.
  The opening runs on a grid of about 2 mm (a coarse voxel inside only when all its fine voxels
  are: necks thin, never thicken), where its two distance transforms cost a few tens of ms.

Each target has its own default (:func:`default_for`): ``ball`` for the fetal head, ``parts`` for
the phantom (its target is the whole fetus, whose body the ball opening would cut off), ``clean``
for any other.
Measured in ``benchmarks/postprocess.py`` and ``benchmarks/generalisation.py`` (docs/segmentation.md).
"""

from __future__ import annotations

import itertools

import cc3d
import numpy as np
from scipy import ndimage

from echofusion.errors import InputError

MODES = ("none", "largest", "clean", "parts", "ball")
DEFAULT = "clean"                                   # a target without its own entry below
DEFAULT_BY_TARGET = {"fetal-head": "ball", "phantom": "parts"}
PART_FRACTION = 0.1         # ``parts`` keeps the components at least this fraction of the largest
BALL_FRACTION = 0.5         # the opening's radius over the mask's largest inscribed radius
BALL_GRID_MM = 2.0          # the opening's grid spacing (about)
BALL_GIVE_BACK_MM = 2.0     # the kept component's surface given back after the opening
NECK_RATIO = 0.7            # what the opening removed comes back when its contact is this wide


def default_for(target: str | None) -> str:
    """The post-processing that suits ``target``'s shape (see the module docstring)."""
    return DEFAULT_BY_TARGET.get(target, DEFAULT)


def _component_sizes(mask: np.ndarray) -> tuple[np.ndarray, int, np.ndarray]:
    """The 26-connected components of ``mask``: (labels (Z, Y, X), their number, each label's voxel
    count with label 0, the background, counted as 0). cc3d's labelling: ``ndimage.label``'s
    components about 6x faster (3 against 22 ms on a 128^3 mask here), and it runs several times
    on every frame."""
    labels, n = cc3d.connected_components(np.asarray(mask, bool), connectivity=26, return_N=True)
    sizes = np.bincount(labels.ravel(), minlength=n + 1)
    sizes[0] = 0
    return labels, n, sizes


def largest_component(mask: np.ndarray) -> np.ndarray:
    """(Z, Y, X) bool: the largest 26-connected component of ``mask`` (all False when empty)."""
    labels, n, sizes = _component_sizes(mask)
    if n <= 1:
        return labels > 0
    return labels == int(np.argmax(sizes))


def components_at_least(mask: np.ndarray, fraction: float = PART_FRACTION) -> np.ndarray:
    """(Z, Y, X) bool: the 26-connected components of ``mask`` with at least ``fraction`` times the
    voxels of its largest (all False when empty)."""
    labels, n, sizes = _component_sizes(mask)
    if n <= 1:
        return labels > 0
    kept = sizes >= fraction * sizes.max()
    kept[0] = False
    return kept[labels]


def clean_mask(mask: np.ndarray, mode: str = DEFAULT, spacing_zyx_mm=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(Z, Y, X) bool ``mask`` after the post-processing ``mode`` (see the module docstring);
    ``spacing_zyx_mm``: the voxel size (mm, Z, Y, X), which ``ball`` measures its radius in."""
    if mode not in MODES:
        raise InputError(f"unknown post-processing {mode!r} (choose {', '.join(MODES)})")
    mask = np.asarray(mask) > 0
    if mode == "none" or not mask.any():
        return mask
    if mode == "largest":
        return largest_component(mask)
    keep = components_at_least if mode == "parts" else largest_component
    out = np.zeros_like(mask)
    box = _bounding_box(mask, margin=3)                 # the morphology runs on the mask's box only
    sub = mask[box]
    opened = dilate_cross(erode_cross(sub, 2), 2)       # ndimage.binary_opening(sub, iterations=2)
    core = keep(opened if opened.any() else sub)
    # give back what the opening shaved off the kept components' surface (not the detached blobs)
    grown = sub & dilate_cross(core, 2)
    out[box] = fill_holes(keep(grown))
    if mode == "ball":
        out[box] = ball_opened(out[box], spacing_zyx_mm)
    return out


def ball_opened(mask: np.ndarray, spacing_zyx_mm=(1.0, 1.0, 1.0), fraction: float = BALL_FRACTION) -> np.ndarray:
    """(Z, Y, X) bool: a hole-free ``mask`` (:func:`clean_mask`'s ``clean``) opened by a ball of
    ``fraction`` times its largest inscribed radius (mm, ``spacing_zyx_mm``): the largest component
    of the opening, with ``BALL_GIVE_BACK_MM`` of its surface given back from ``mask``. The opening
    and its components run on a grid ``f`` times coarser (``f`` voxels making about
    ``BALL_GRID_MM``; a coarse voxel is inside when all its voxels are)."""
    mask = np.asarray(mask, bool)
    spacing = np.asarray(spacing_zyx_mm, np.float64)
    f = max(1, int(round(BALL_GRID_MM / float(spacing.min()))))
    shape = mask.shape
    padded = np.pad(mask, [(0, (-n) % f) for n in shape])
    coarse = padded[::f, ::f, ::f].copy()               # the AND of the f^3 strided views: the blocks' .all(),
    for dz, dy, dx in itertools.product(range(f), repeat=3):    # 20x faster than NumPy's over reshaped axes
        coarse &= padded[dz::f, dy::f, dx::f]
    if not coarse.any():
        return mask
    inscribed = ndimage.distance_transform_edt(np.pad(coarse, 1), sampling=spacing * f)[1:-1, 1:-1, 1:-1]
    radius = fraction * float(inscribed.max())
    opened = ndimage.distance_transform_edt(inscribed < radius, sampling=spacing * f) <= radius
    core = largest_component(opened & coarse)
    for axis in range(3):
        core = np.repeat(core, f, axis=axis)
    give_back = max(1, int(round(BALL_GIVE_BACK_MM / float(spacing.min()))))
    kept = largest_component(mask & dilate_cross(core[:shape[0], :shape[1], :shape[2]], give_back))
    return kept | through_wide_contact(mask & ~kept, kept)


def through_wide_contact(removed: np.ndarray, kept: np.ndarray, ratio: float = NECK_RATIO) -> np.ndarray:
    """(Z, Y, X) bool: the 26-connected components of ``removed`` that meet ``kept`` over a wide
    contact: the voxels of the component next to ``kept`` (6-neighbours) number at least ``ratio``
    times its size to the power 2/3 (an area against the scale of the component's own surface, so
    the ratio does not change with the voxel size). What the network wrongly joins to a head meets
    it through a neck (the fetal body, the shadowed tissue under the skull: at most 0.39 on the
    held-out seeds), while a part of the head the opening trims because the network labelled it
    raggedly (where the head fills the sector's narrow end) meets the rest along a wide front
    (2.97 and more)."""
    removed, kept = np.asarray(removed, bool), np.asarray(kept, bool)
    out = np.zeros(removed.shape, bool)
    if not removed.any():
        return out
    box = _bounding_box(removed, margin=1)              # the labelling runs on what was removed only
    labels, n, sizes = _component_sizes(removed[box])
    front = labels[dilate_cross(kept[box], 1) & removed[box]]
    contact = np.bincount(front, minlength=n + 1)
    wide = contact >= ratio * np.power(sizes, 2.0 / 3.0)
    wide[0] = False
    out[box] = wide[labels]
    return out


def dilate_cross(mask: np.ndarray, iterations: int) -> np.ndarray:
    """(Z, Y, X) bool: ``mask`` dilated ``iterations`` times by the 6-neighbour cross, outside the
    array counting as False: ``ndimage.binary_dilation(mask, iterations=iterations)``'s answer by
    shifted ORs (about 4x faster on a 100^3 box here, and it runs on every frame)."""
    out = np.asarray(mask, bool)
    for _ in range(iterations):
        grown = out.copy()
        for lo, hi, _ in _cross_neighbours(out.ndim):
            grown[lo] |= out[hi]
            grown[hi] |= out[lo]
        out = grown
    return out


def erode_cross(mask: np.ndarray, iterations: int) -> np.ndarray:
    """(Z, Y, X) bool: ``mask`` eroded ``iterations`` times by the 6-neighbour cross, outside the
    array counting as False (so the faces erode): ``ndimage.binary_erosion(mask, iterations=...)``'s
    answer by shifted ANDs."""
    out = np.asarray(mask, bool)
    for _ in range(iterations):
        shrunk = out.copy()
        for lo, hi, faces in _cross_neighbours(out.ndim):
            shrunk[lo] &= out[hi]
            shrunk[hi] &= out[lo]
            for face in faces:
                shrunk[face] = False
        out = shrunk
    return out


def _cross_neighbours(ndim: int) -> list[tuple[tuple, tuple, tuple]]:
    """Per axis: the index tuples (``lo``, ``hi``) that pair each voxel with its neighbour along the
    axis (``a[lo]`` and ``a[hi]`` are the two sides of every neighbour pair), and the axis's two faces."""
    pairs = []
    for axis in range(ndim):
        lo, hi = [slice(None)] * ndim, [slice(None)] * ndim
        lo[axis], hi[axis] = slice(1, None), slice(None, -1)
        faces = []
        for face in (0, -1):
            edge = [slice(None)] * ndim
            edge[axis] = face
            faces.append(tuple(edge))
        pairs.append((tuple(lo), tuple(hi), tuple(faces)))
    return pairs


def fill_holes(mask: np.ndarray) -> np.ndarray:
    """(Z, Y, X) bool: ``mask`` with its holes filled (background not 6-connected to the array's
    faces): ``ndimage.binary_fill_holes(mask)``'s answer from one labelling of the background
    instead of SciPy's repeated dilation (about 2x faster on a head's box; cc3d's labelling)."""
    mask = np.asarray(mask, bool)
    labels, n = cc3d.connected_components(~mask, connectivity=6, return_N=True)
    if n == 0:
        return mask
    faces = np.zeros(n + 1, bool)
    for axis in range(mask.ndim):
        faces[np.take(labels, 0, axis=axis)] = True
        faces[np.take(labels, -1, axis=axis)] = True
    faces[0] = True                                     # label 0 is the mask itself
    return mask | ~faces[labels]


def _bounding_box(mask: np.ndarray, margin: int) -> tuple[slice, ...]:
    """The slices of ``mask``'s bounding box grown by ``margin`` voxels (clipped to the array)."""
    box = []
    for axis in range(mask.ndim):
        hit = np.flatnonzero(mask.any(axis=tuple(a for a in range(mask.ndim) if a != axis)))
        box.append(slice(max(int(hit[0]) - margin, 0), min(int(hit[-1]) + margin + 1, mask.shape[axis])))
    return tuple(box)


def restrict_probability(probability: np.ndarray, threshold: float = 0.5, mode: str = DEFAULT,
                         spacing_zyx_mm=(1.0, 1.0, 1.0)) -> tuple[np.ndarray, np.ndarray]:
    """(probability, mask): the mask ``probability >= threshold`` after :func:`clean_mask`, and the
    probability zeroed farther than 2 voxels from it and held just below the threshold on removed
    voxels nearer than that, so that ``mask == (probability >= threshold)`` and a depth renderer
    thresholding the probability sees the same surface. The work runs on the bounding box of the raw mask (grown
    by the 2-voxel neighbourhood); outside it the mask is empty and the probability below the
    threshold is set to 0 as well: the same result as on the whole grid, at the box's cost."""
    raw = probability >= threshold
    if not raw.any():
        return probability, raw.astype(np.uint8)
    box = _bounding_box(raw, margin=3)
    keep_box = clean_mask(raw[box], mode, spacing_zyx_mm)
    keep = np.zeros(raw.shape, np.uint8)
    keep[box] = keep_box
    if np.array_equal(keep_box, raw[box]):
        return probability, keep
    near = dilate_cross(keep_box, 2)
    prob = np.zeros(probability.shape, np.float32)
    prob[box] = np.where(near, probability[box], 0.0)
    inner = prob[box]
    inner[keep_box] = np.maximum(inner[keep_box], np.float32(threshold))       # filled holes count as target
    dropped = ~keep_box & (inner >= threshold)                    # removed voxels next to the kept
    inner[dropped] = np.nextafter(np.float32(threshold), np.float32(0))        # mask: just below the threshold
    return prob, keep
