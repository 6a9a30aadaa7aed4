"""Shape-based interpolation of annotated slices, checked on shapes with known answers."""

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.segment.interpolate import (choose_slices, interpolate_slices, signed_distance,
                                            slices_from_sparse_label, weak_label_from_full)


def dice(a, b):
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    return 2.0 * (a & b).sum() / (a.sum() + b.sum())


def _grid(n=64):
    return np.mgrid[:n, :n, :n].astype(np.float64)


def sphere(n=64, r=20.0):
    z, y, x = _grid(n)
    c = (n - 1) / 2
    return (z - c) ** 2 + (y - c) ** 2 + (x - c) ** 2 <= r ** 2


def ellipsoid(n=64):
    z, y, x = _grid(n)
    return ((z - 32) / 22) ** 2 + ((y - 30) / 14) ** 2 + ((x - 33) / 18) ** 2 <= 1.0


def disk(n, r, cy=None, cx=None):
    y, x = np.mgrid[:n, :n].astype(float)
    cy = (n - 1) / 2 if cy is None else cy
    cx = (n - 1) / 2 if cx is None else cx
    return (y - cy) ** 2 + (x - cx) ** 2 <= r ** 2


def test_signed_distance_of_a_disk_is_radial():
    sd = signed_distance(disk(65, 20.0, 32, 32))
    # at the centre: about -r; 10 pixels outside the edge: about +10 (half-pixel boundary shift)
    assert sd[32, 32] == pytest.approx(-20.0, abs=1.0)
    assert sd[32, 62] == pytest.approx(10.0, abs=1.0)
    assert (sd < 0).sum() == disk(65, 20.0, 32, 32).sum()


def test_interpolating_two_concentric_disks_gives_the_mean_radius():
    """Signed distance of a disk is |p| - r, so the linear interpolation between radii r0 and r1 is
    the disk of radius (1 - t) r0 + t r1: a cone frustum."""
    n = 65
    out = interpolate_slices({0: disk(n, 8.0), 20: disk(n, 24.0)}, (21, n, n), axis=0)
    for k in (5, 10, 15):
        r = 8.0 + (24.0 - 8.0) * k / 20
        area = out[k].sum()
        assert area == pytest.approx(np.pi * r ** 2, rel=0.06), k
    # Annotated slices are copied unchanged
    assert np.array_equal(out[0], disk(n, 8.0))
    assert np.array_equal(out[20], disk(n, 24.0))


def test_nothing_beyond_the_first_and_last_slice():
    n = 32
    out = interpolate_slices({10: disk(n, 6.0), 20: disk(n, 6.0)}, (n, n, n), axis=0)
    assert not out[:10].any() and not out[21:].any()
    assert out[10:21].all(axis=0).sum() == disk(n, 6.0).sum()   # a cylinder between them


@pytest.mark.parametrize("axis", [0, 1, 2])
@pytest.mark.parametrize("n_slices, sphere_min, ellipsoid_min", [(3, 0.72, 0.60), (5, 0.92, 0.89), (7, 0.96, 0.94)])
def test_dice_on_sphere_and_ellipsoid(axis, n_slices, sphere_min, ellipsoid_min):
    """With 3 slices (two tips and the equator) the shape is a double cone (Dice about 0.7); with
    5 and 7 it approaches the truth."""
    s, e = sphere(), ellipsoid()
    assert dice(weak_label_from_full(s, n_slices, axis), s) > sphere_min
    assert dice(weak_label_from_full(e, n_slices, axis), e) > ellipsoid_min


def test_more_slices_are_better():
    e = ellipsoid()
    d = [dice(weak_label_from_full(e, k, 0), e) for k in (3, 5, 7, 11)]
    assert d == sorted(d)


def test_sparse_label_round_trip_and_choose_slices():
    s = sphere()
    idx = choose_slices(s, 5, axis=1)
    assert idx[0] == 12 and idx[-1] == 51 and len(idx) == 5
    sparse = np.zeros_like(s)
    sparse[:, idx, :] = s[:, idx, :]
    slices = slices_from_sparse_label(sparse, axis=1)
    assert sorted(slices) == idx
    out = interpolate_slices(slices, s.shape, axis=1)
    assert np.array_equal(out, weak_label_from_full(s, 5, axis=1))


def test_bad_input_raises_input_error():
    with pytest.raises(InputError):
        interpolate_slices({}, (8, 8, 8))
    with pytest.raises(InputError):
        interpolate_slices({0: np.ones((4, 4), bool)}, (8, 8, 8))
    with pytest.raises(InputError):
        interpolate_slices({9: np.ones((8, 8), bool)}, (8, 8, 8))
    with pytest.raises(InputError):
        weak_label_from_full(np.zeros((8, 8, 8), bool), 5)


def test_negative_axis_is_the_same_axis():
    e = ellipsoid()
    assert choose_slices(e, 5, axis=-1) == choose_slices(e, 5, axis=2)
    assert np.array_equal(weak_label_from_full(e, 5, axis=-1), weak_label_from_full(e, 5, axis=2))


def test_shape_next_to_an_empty_slice_shrinks_the_same_at_any_spacing():
    """The stand-in distance for an empty slice is in mm: a coarse spacing (distances far beyond
    the slice's pixel count) shrinks the disk as a fine one does."""
    n = 32
    slices = {0: disk(n, 10.0), 4: np.zeros((n, n), bool)}
    fine = interpolate_slices(slices, (5, n, n), axis=0, spacing_mm=(1.0, 1.0, 1.0))
    coarse = interpolate_slices(slices, (5, n, n), axis=0, spacing_mm=(1.0, 50.0, 50.0))
    assert np.array_equal(fine, coarse)
    areas = fine.sum(axis=(1, 2))
    assert areas[0] > areas[1] > areas[3] >= areas[4] == 0
