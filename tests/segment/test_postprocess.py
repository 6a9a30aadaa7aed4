"""Post-processing: the kernels against SciPy's answers, the modes on analytic shapes."""

import numpy as np
import pytest
from scipy import ndimage

from echofusion.segment.postprocess import (clean_mask, components_at_least, dilate_cross, erode_cross, fill_holes,
                                           largest_component, through_wide_contact)


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_dilate_cross_is_scipys_binary_dilation(iterations):
    rng = np.random.default_rng(iterations)
    mask = rng.random((17, 23, 19)) > 0.97
    mask[0, 5, 5] = mask[-1, -1, -1] = True                     # touching the faces: outside is False
    ours = dilate_cross(mask, iterations)
    assert ours.dtype == bool and ours.sum() > mask.sum()
    assert np.array_equal(ours, ndimage.binary_dilation(mask, iterations=iterations))


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_erode_cross_is_scipys_binary_erosion(iterations):
    rng = np.random.default_rng(10 + iterations)
    mask = ndimage.binary_dilation(rng.random((17, 23, 19)) > 0.9, iterations=2)
    mask[:, :, 0] = True                                        # a full face erodes: outside is False
    ours = erode_cross(mask, iterations)
    assert ours.dtype == bool and 0 < ours.sum() < mask.sum()
    assert np.array_equal(ours, ndimage.binary_erosion(mask, iterations=iterations))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fill_holes_is_scipys_binary_fill_holes(seed):
    rng = np.random.default_rng(seed)
    mask = rng.random((21, 18, 25)) > 0.45 + 0.1 * seed                  # many holes and face-touching cavities
    shell = np.zeros((21, 18, 25), bool)
    shell[3:15, 3:14, 3:20] = True
    shell[5:13, 5:12, 5:18] = False                                      # one large closed cavity
    for m in (mask, shell, mask | shell):
        expected = ndimage.binary_fill_holes(m)
        assert np.array_equal(fill_holes(m), expected)
    assert fill_holes(shell).sum() == shell[3:15, 3:14, 3:20].size
    assert not fill_holes(np.zeros((4, 4, 4), bool)).any() and fill_holes(np.ones((4, 4, 4), bool)).all()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_components_are_scipys_26_connected_ones(seed):
    rng = np.random.default_rng(seed)
    mask = rng.random((21, 18, 25)) > 0.86 + 0.03 * seed                 # many components, some diagonal only
    mask[2:9, 2:9, 2:9] = True                                           # one clearly the largest
    labels, n = ndimage.label(mask, structure=np.ones((3, 3, 3), bool))
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    assert n > 20
    assert np.array_equal(largest_component(mask), labels == np.argmax(sizes))
    kept = sizes >= 0.1 * sizes.max()
    kept[0] = False
    assert np.array_equal(components_at_least(mask, 0.1), kept[labels])
    assert not largest_component(np.zeros((3, 4, 5), bool)).any()


def _grid_mm(shape, spacing_zyx_mm):
    """(z, y, x) voxel centres in mm of a (Z, Y, X) grid, as broadcastable arrays."""
    return np.meshgrid(*(np.arange(n) * d for n, d in zip(shape, spacing_zyx_mm)), indexing="ij", sparse=True)


def _head_and_body(spacing_zyx_mm, shape):
    """A head (ball of radius 20 mm) and a body (ball of radius 14 mm, 40 mm away along X) joined
    by a neck of radius 7 mm: as the network joins the fetal body to the head."""
    z, y, x = _grid_mm(shape, spacing_zyx_mm)
    head = (z - 30) ** 2 + (y - 30) ** 2 + (x - 28) ** 2 <= 20 ** 2
    body = (z - 30) ** 2 + (y - 30) ** 2 + (x - 68) ** 2 <= 14 ** 2
    neck = ((z - 30) ** 2 + (y - 30) ** 2 <= 7 ** 2) & (x >= 28) & (x <= 68)
    far_from_head = (z - 30) ** 2 + (y - 30) ** 2 + (x - 28) ** 2 > 26 ** 2
    return head, head | body | neck, far_from_head


def _dice(a, b):
    return 2 * np.sum(a & b) / (np.sum(a) + np.sum(b))


@pytest.mark.parametrize("spacing", [(1.0, 1.0, 1.0), (1.5, 0.75, 0.75)])
def test_ball_opens_a_body_joined_by_a_neck_away(spacing):
    """The neck is too thick for ``clean`` (which keeps it all); ``ball`` keeps the head and none
    of the body beyond 6 mm from it, in mm whatever the voxel size."""
    shape = tuple(int(round(n / d)) for n, d in zip((60, 60, 90), spacing))
    head, mask, far = _head_and_body(spacing, shape)
    assert np.array_equal(clean_mask(mask, "clean", spacing), mask)
    kept = clean_mask(mask, "ball", spacing)
    assert not (kept & far).any()
    assert _dice(kept, head) > 0.98


def test_ball_keeps_a_round_head_whole_also_cut_by_the_sector():
    """An ellipsoid of the fetal head's proportions (semi-axes 24, 28, 32 mm), whole and cut by a
    plane through it (the head partly outside the sector), comes back within Dice 0.99."""
    z, y, x = _grid_mm((72, 72, 80), (1.0, 1.0, 1.0))
    head = ((z - 36) / 24) ** 2 + ((y - 36) / 28) ** 2 + ((x - 40) / 32) ** 2 <= 1
    for mask in (head, head & (x <= 52), head & (x + y <= 90)):
        assert _dice(clean_mask(mask, "ball"), mask) > 0.99


def test_ball_gives_back_what_meets_the_head_along_a_wide_front():
    """A head (ball of radius 20 mm) with a flange 6 mm thick and 10 mm wide around the half of its
    equator away from the body, which meets the head along that whole front (as the network's
    ragged labels where a head fills the sector's narrow end), and a body through a neck: the
    opening trims the flange, but it comes back whole; the body does not. (A flange that touched
    the neck would bring the body back with it: one removed component.)"""
    spacing = (1.0, 1.0, 1.0)
    head, with_body, far = _head_and_body(spacing, (60, 60, 100))
    z, y, x = _grid_mm((60, 60, 100), spacing)
    flange = (np.abs(z - 30) <= 3) & ((y - 30) ** 2 + (x - 28) ** 2 <= 30 ** 2) & ~head & (x <= 26)
    mask = with_body | flange
    kept, cleaned = clean_mask(mask, "ball", spacing), clean_mask(mask, "clean", spacing)
    assert flange.sum() > 3000 and cleaned[flange].mean() > 0.99
    assert kept[flange & cleaned].all()                         # all that clean keeps of the flange
    assert not (kept & far & ~flange).any()
    assert _dice(kept, head | flange) > 0.98


def test_through_wide_contact_measures_the_front_against_the_size():
    """A slab meeting the kept cube over a whole face comes back (front 400 voxels against
    1600^(2/3) = 137: ratio 2.9); a plate on a stalk of one voxel's cross-section does not (front 1
    against 2603^(2/3) = 189); nothing comes back when nothing was removed."""
    kept = np.zeros((40, 40, 60), bool)
    kept[10:30, 10:30, 5:25] = True
    wide = np.zeros_like(kept)
    wide[10:30, 10:30, 25:29] = True                            # 20 x 20 front, 1600 voxels
    body = np.zeros_like(kept)
    body[2:38, 2:38, 40:42] = True                              # a plate of 2592 voxels ...
    body[20, 20, 29:40] = True                                  # ... on an 11-voxel stalk from the slab
    assert np.array_equal(through_wide_contact(wide, kept), wide)
    assert not through_wide_contact(body, kept | wide).any()
    assert not through_wide_contact(np.zeros_like(kept), kept).any()


def test_parts_keeps_a_target_in_two_pieces_and_drops_what_is_small():
    """A phantom's head (ball of radius 18 mm) and body (ellipsoid 14 x 14 x 24 mm) joined by a neck
    of radius 1.5 mm, thinner than the opening, and a false blob (radius 5 mm, under 3% of the head)
    beside them; a second body, not joined at all: ``clean`` keeps the head alone in both, ``parts``
    keeps head and body and never the blob."""
    z, y, x = _grid_mm((60, 60, 110), (1.0, 1.0, 1.0))
    head = (z - 30) ** 2 + (y - 30) ** 2 + (x - 25) ** 2 <= 18 ** 2
    body = ((z - 30) / 14) ** 2 + ((y - 30) / 14) ** 2 + ((x - 75) / 24) ** 2 <= 1
    neck = ((z - 30) ** 2 + (y - 30) ** 2 <= 1.5 ** 2) & (x >= 25) & (x <= 75)
    blob = (z - 8) ** 2 + (y - 50) ** 2 + (x - 60) ** 2 <= 5 ** 2
    assert 0.01 < blob.sum() / head.sum() < 0.1 and body.sum() > 0.1 * head.sum()
    apart = body & (x >= 56)                                    # a body not touching the head
    for joined, whole in ((head | neck | body, head | body), (head | apart, head | apart)):
        mask = joined | blob
        assert _dice(clean_mask(mask, "clean"), head) > 0.98
        kept = clean_mask(mask, "parts")
        assert not (kept & blob).any()
        assert _dice(kept, whole) > 0.98
    assert np.array_equal(clean_mask(head, "parts"), clean_mask(head, "clean"))  # one piece: the same
