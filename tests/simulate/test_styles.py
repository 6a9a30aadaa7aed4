"""Domain randomisation (appearance drawn per sequence) and the second image-formation style ("psf")."""

import dataclasses

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.simulate import ImagingConfig, SimulationConfig, build_scene, iter_frames
from echofusion.simulate.appearance import ECHO_SCALE_RANGES, draw_imaging
from echofusion.simulate.config import imaging_from_json
from echofusion.simulate.tissues import ECHO, ID

SMALL = dict(frames=1, size=64, spacing_mm=2.0)


def test_randomised_appearance_is_drawn_per_seed_within_its_ranges():
    a = build_scene(SimulationConfig(seed=5, appearance="randomised", **SMALL)).imaging
    b = build_scene(SimulationConfig(seed=6, appearance="randomised", **SMALL)).imaging
    again = build_scene(SimulationConfig(seed=5, appearance="randomised", **SMALL)).imaging
    fixed = build_scene(SimulationConfig(seed=5, **SMALL))
    assert a == again and a != b                                       # deterministic in the seed
    assert fixed.imaging == ImagingConfig()                            # the fixed world is unchanged
    for im in (a, b):
        assert 45 <= im.dynamic_range_db <= 70 and -18 <= im.gain_db <= -6
        assert im.lateral_psf_samples <= im.elevation_psf <= 1.8 * im.lateral_psf_samples
        for name, factor in im.echo_scales:
            lo, hi = ECHO_SCALE_RANGES[name]
            assert lo <= factor <= hi
    # the anatomy of a seed does not depend on its appearance (its own random stream)
    rand_scene = build_scene(SimulationConfig(seed=5, appearance="randomised", **SMALL))
    assert rand_scene.fetus.bpd_mm == fixed.fetus.bpd_mm


def test_echo_table_and_json_round_trip():
    im = draw_imaging(np.random.default_rng(0))
    table = im.echo_table()
    for name, factor in im.echo_scales:
        assert table[ID[name]] == pytest.approx(ECHO[ID[name]] * factor)
    assert imaging_from_json(dataclasses.asdict(im)) == im
    with pytest.raises(InputError):
        ImagingConfig(echo_scales=(("marble", 2.0),)).echo_table()
    with pytest.raises(InputError):
        SimulationConfig(style="photo").validate()
    with pytest.raises(InputError):
        SimulationConfig(appearance="wild").validate()


def _frame(style, appearance="fixed", seed=11):
    return next(iter_frames(SimulationConfig(seed=seed, style=style, appearance=appearance, frames=1, size=96,
                                             spacing_mm=4 / 3)))


def _lag_correlation(field, mask, axis, lag=2):
    a = np.take(field, range(lag, field.shape[axis]), axis=axis)
    b = np.take(field, range(0, field.shape[axis] - lag), axis=axis)
    m = np.take(mask, range(lag, field.shape[axis]), axis=axis) & np.take(mask, range(0, field.shape[axis] - lag), axis=axis)
    return float(np.corrcoef(a[m], b[m])[0, 1])


def test_psf_style_is_a_different_image_of_the_same_scene():
    beam, psf = _frame("beam"), _frame("psf")
    assert np.array_equal(beam.label.array, psf.label.array)                    # same scene, same truth
    inside = beam.volume.array > 0
    assert np.array_equal(inside, psf.volume.array > 0)                         # same sector, 0 outside
    head = beam.label.array > 0
    g = psf.volume.array.astype(float)
    assert g[inside & head].mean() > g[inside & ~head].mean() + 5               # the head stands out
    diff = np.abs(beam.volume.array[inside].astype(float) - g[inside]).mean()
    assert diff > 8                                                             # another image of it


def test_psf_widens_laterally_with_depth():
    """White noise through the depth-dependent PSF: neighbouring voxels across the beam (x, and z
    for elevation) are more alike deep in the sector than near the apex; along the beam (y) the
    width is the same at every depth."""
    from echofusion.simulate.imaging_psf import _depth_dependent_psf

    n = 64
    rng = np.random.default_rng(0)
    z, y, x = np.meshgrid(*(np.arange(n, dtype=np.float32),) * 3, indexing="ij")
    dist = y + 10.0                                   # the apex 10 voxels above the top face (1 mm voxels)
    inside = np.ones((n, n, n), bool)
    cfg = ImagingConfig(lateral_psf_samples=1.2, elevation_psf_samples=1.8, axial_psf_samples=0.8)
    out = _depth_dependent_psf(rng.standard_normal((n, n, n)).astype(np.float32), dist, inside, 1.0, cfg)
    near, deep = inside & (y < 16), inside & (y > 48)
    assert _lag_correlation(out, deep, 2) > _lag_correlation(out, near, 2) + 0.15          # azimuth
    assert _lag_correlation(out, deep, 0) > _lag_correlation(out, deep, 2)                  # elevation wider
    assert abs(_lag_correlation(out, deep, 1) - _lag_correlation(out, near, 1)) < 0.1      # axial constant
