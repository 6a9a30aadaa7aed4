"""Intensity normalisation: any encoding of a volume gives the same network input and the same labels."""

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.io.volume import Volume
from echofusion.segment.inference import load_segmenter
from echofusion.segment.intensity import Normalisation, encodings, outside_value, sector_mask
from echofusion.simulate import SimulationConfig, iter_frames


def _dice(a, b):
    a, b = a > 0, b > 0
    return 2 * (a & b).sum() / max(1, a.sum() + b.sum())


def _fan(rng, n=40):
    """A (n, n, n) uint8 volume: speckle-like values 1-255 inside a fan, 0 outside, and the fan mask."""
    z, y, x = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    inside = (np.abs(x - n / 2) < 0.45 * y + 2) & (np.abs(z - n / 2) < 0.4 * y + 2)
    vol = np.zeros((n, n, n), np.uint8)
    vol[inside] = rng.integers(1, 256, inside.sum())
    return vol, inside


def test_outside_constant_and_sector_mask(rng):
    vol, inside = _fan(rng)
    assert outside_value(vol) == 0.0
    assert np.array_equal(sector_mask(vol), inside)
    shifted = np.where(inside, vol.astype(np.int16), -7).astype(np.int16)
    assert outside_value(shifted) == -7.0
    assert np.array_equal(sector_mask(shifted), inside)
    full = rng.integers(0, 255, (20, 20, 20)).astype(np.uint8)           # no constant outside: all inside
    assert outside_value(full) is None and sector_mask(full).all()


def test_percentile_normalisation_is_affine_invariant(rng):
    vol, inside = _fan(rng)
    norm = Normalisation(kind="percentile", lower_value=0.0, upper_value=1.0, outside_value=0.0)
    ref = norm.apply(vol)
    values = vol[inside].astype(float)
    lo, hi = np.percentile(values[::3], [1, 99])
    assert np.allclose(ref[inside], (values - lo) / (hi - lo), atol=1e-5)
    assert (ref[~inside] == 0).all()
    for name, enc in encodings(vol).items():
        out = norm.apply(enc)
        tol = 2e-3 if name == "uint16 12-bit" else 1e-5            # 12-bit rounding
        assert np.abs(out - ref).max() < tol, name


@pytest.mark.parametrize("case", ["fan", "no outside", "constant", "empty"])
def test_uint8_table_gives_exactly_the_generic_numbers(rng, case):
    vol = {"fan": lambda: _fan(rng)[0], "no outside": lambda: rng.integers(0, 256, (20, 21, 22)).astype(np.uint8),
           "constant": lambda: np.full((12, 12, 12), 7, np.uint8),
           "empty": lambda: np.zeros((12, 12, 12), np.uint8)}[case]()
    norm = Normalisation(kind="percentile", lower_percentile=2.5, upper_percentile=97.0, lower_value=-1.0,
                         upper_value=2.0, outside_value=-3.0)
    fast = norm.apply(vol)                                   # the uint8 path (a table)
    generic = norm.apply(vol.astype(np.uint16))              # the same values through the gathered path
    assert fast.dtype == np.float32 and np.array_equal(fast, generic)


def test_linear_normalisation_and_json_round_trip():
    lin = Normalisation()
    assert np.allclose(lin.apply(np.array([0, 255], np.uint8)), [0.0, 1.0])
    pct = Normalisation(kind="percentile", lower_percentile=2, upper_percentile=98, lower_value=0.1, upper_value=0.9)
    for n in (lin, pct):
        assert Normalisation.from_json(n.to_json()) == n
    assert Normalisation.from_json({"offset": 0.0, "scale": 255.0}) == lin       # the first weights' JSON
    with pytest.raises(InputError):
        Normalisation(kind="zscore")
    with pytest.raises(InputError):
        Normalisation.from_json({"kind": "percentile", "lower_value": "abc"})
    with pytest.raises(InputError):
        Normalisation(kind="percentile", lower_percentile=60, upper_percentile=40)


@pytest.fixture(scope="module")
def head_frame():
    frame = list(iter_frames(SimulationConfig(frames=2, seed=4321)))[1]
    assert frame.label.array.sum() > 10000
    return frame


def test_five_encodings_give_the_same_labels(head_frame):
    """The issue's test: one volume in five encodings, labels within Dice 0.99 of each other (shipped
    fetal-head network, as the pipeline runs it)."""
    seg = load_segmenter(target="fetal-head")
    vol = head_frame.volume
    masks = {name: seg.segment(Volume(enc, vol.spacing_zyx_mm, vol.origin_xyz_mm, vol.direction)).mask
             for name, enc in encodings(vol.array).items()}
    ref = masks["uint8"]
    assert _dice(ref, head_frame.label.array) > 0.85                 # it finds the head at all
    for name, mask in masks.items():
        assert _dice(mask, ref) >= 0.99, name
