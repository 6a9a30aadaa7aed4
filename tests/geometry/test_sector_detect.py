"""Sector detection against synthetic sectors of known apex, fields of view and beam axis."""

import json

import numpy as np
import pytest

from echofusion.errors import InputError, SectorNotFoundError
from echofusion.geometry.sector import SectorGeometry
from echofusion.probe.sector_detect import detect_sector, estimate_sequence_sector, infer_beam_axis
from echofusion.io.volume import Volume
from sector_helpers import assert_sector_close

APEX_TOL_MM = 1.0   # the accuracy (assert_sector_close)
FOV_TOL_DEG = 1.0

CASES = {
    # pyramid, apex above the box, the box cuts the sector at the sides and the bottom
    "pyramid": SectorGeometry(apex_mm=(0.0, -15.0, 0.0), azimuth_fov_deg=70.0, elevation_fov_deg=60.0,
                              radius_min_mm=20.0, radius_max_mm=200.0),
    # pyramid off the centre line, narrow, whole sector (both arcs) inside the box
    "off-centre": SectorGeometry(apex_mm=(4.0, -8.0, -3.0), azimuth_fov_deg=48.0, elevation_fov_deg=40.0,
                                 radius_min_mm=14.0, radius_max_mm=66.0),
    # curvilinear: the elevation fan's apex 12 mm behind the azimuth apex
    "curvilinear": SectorGeometry(apex_mm=(0.0, -10.0, 0.0), azimuth_fov_deg=75.0, elevation_fov_deg=55.0,
                                  radius_min_mm=15.0, radius_max_mm=90.0, elevation_offset_mm=12.0),
    # curvilinear the other way round
    "curvilinear-az": SectorGeometry(apex_mm=(0.0, -6.0, 0.0), azimuth_fov_deg=50.0, elevation_fov_deg=70.0,
                                     radius_min_mm=18.0, radius_max_mm=90.0, azimuth_offset_mm=9.0),
    # other beam axes
    "+z": SectorGeometry(apex_mm=(0.0, 0.0, -20.0), beam_axis="+z", azimuth_fov_deg=65.0, elevation_fov_deg=45.0,
                         radius_min_mm=22.0, radius_max_mm=200.0),
    "-x": SectorGeometry(apex_mm=(20.0, 2.0, 0.0), beam_axis="-x", azimuth_fov_deg=58.0, elevation_fov_deg=66.0,
                         radius_min_mm=20.0, radius_max_mm=200.0),
    "-y": SectorGeometry(apex_mm=(0.0, 15.0, 0.0), beam_axis="-y", azimuth_fov_deg=62.0, elevation_fov_deg=52.0,
                         radius_min_mm=15.0, radius_max_mm=200.0),
}


@pytest.mark.parametrize("name", list(CASES))
def test_known_sector_with_fluid_at_the_edge(name, make_sector_volume):
    truth = CASES[name]
    volume = make_sector_volume(truth, blob_mm=7.0, seed=3)
    # the dark blob really cuts into the sector mask at the edge
    inside = truth.contains(volume.physical_points(np.argwhere(np.ones(volume.shape, bool))[:, ::-1])
                            ).reshape(volume.shape)
    assert np.count_nonzero(inside & (volume.array == 0)) > 300
    found = detect_sector(volume)  # beam axis "auto"
    assert_sector_close(found, truth)
    # the radii found bound the non-zero voxels
    assert found.radius_min_mm <= truth.radius_min_mm + 1.5
    assert found.radius_max_mm <= truth.radius_max_mm + 1.5


def test_explicit_beam_axis_and_wrong_axis(make_sector_volume):
    truth = CASES["pyramid"]
    volume = make_sector_volume(truth, seed=1)
    assert_sector_close(detect_sector(volume, "+y"), truth)
    with pytest.raises(SectorNotFoundError):
        detect_sector(volume, "+x")
    with pytest.raises(InputError):
        detect_sector(volume, "sideways")


def test_flipped_direction(make_sector_volume):
    """The same physical content stored with a flipped x axis (direction diag(-1, 1, 1))."""
    truth = CASES["off-centre"]
    volume = make_sector_volume(truth, n=64, spacing_mm=1.0, seed=2)
    flipped = Volume(volume.array[:, :, ::-1].copy(), spacing_zyx_mm=volume.spacing_zyx_mm,
                     origin_xyz_mm=(volume.origin_xyz_mm[0] + 63.0, *volume.origin_xyz_mm[1:]),
                     direction=np.diag([-1.0, 1.0, 1.0]))
    np.testing.assert_allclose(flipped.physical_points([[63, 0, 0]]), volume.physical_points([[0, 0, 0]]))
    assert_sector_close(detect_sector(flipped), truth)


def test_anisotropic_spacing(rng):
    """0.6 mm along the beam, 1.2 mm across it."""
    from sector_helpers import fill_sector

    truth = CASES["pyramid"]
    grid = Volume(np.zeros((40, 100, 40), np.uint8), spacing_zyx_mm=(1.2, 0.6, 1.2),
                  origin_xyz_mm=(-39 * 0.6, 0.0, -39 * 0.6))
    assert_sector_close(detect_sector(fill_sector(grid, truth, rng, blob_mm=5.0)), truth)


def test_infer_beam_axis_on_all_axes(make_sector_volume):
    for name in ("pyramid", "+z", "-x", "-y"):
        truth = CASES[name]
        volume = make_sector_volume(truth, seed=4)
        points = volume.physical_points(np.argwhere(volume.array > 0)[:, ::-1])
        assert infer_beam_axis(points) == truth.beam_axis


@pytest.mark.parametrize("kind", ["empty", "noise", "box", "ball"])
def test_no_sector_raises(kind, rng):
    n = 48
    array = np.zeros((n, n, n), np.uint8)
    if kind == "noise":
        array = rng.integers(0, 255, (n, n, n), dtype=np.uint8)
    elif kind == "box":
        array[8:40, 5:45, 10:30] = 100
    elif kind == "ball":
        z, y, x = np.mgrid[0:n, 0:n, 0:n]
        array[(x - 24) ** 2 + (y - 24) ** 2 + (z - 24) ** 2 < 18 ** 2] = 80
    with pytest.raises(SectorNotFoundError):
        detect_sector(Volume(array))


@pytest.mark.parametrize("name", ["resect/Case3_US.nii.gz", "resect/Case4_US.nii.gz",
                                  "plus/SpinePhantomFreehandReconstructed.mha"])
def test_real_freehand_reconstructions_have_no_sector(name, real_data):
    """RESECT brain US and the PLUS spine-phantom reconstruction: compounded freehand sweeps with no
    fan apex; the right answer is a clear SectorNotFoundError (the CLI's exit 2)."""
    from echofusion.io.volume import read_volume

    path = real_data / name
    with pytest.raises(SectorNotFoundError, match="no ultrasound sector"):
        detect_sector(read_volume(path))


def test_sequence_estimate_is_consistent(make_sector_volume):
    truth = CASES["curvilinear"]
    volumes = [make_sector_volume(truth, blob_mm=b, seed=s) for s, b in ((0, 0.0), (1, 6.0), (2, 9.0))]
    found = estimate_sequence_sector(volumes)
    assert_sector_close(found, truth)
    # one frame without a sector (probe lifted) is skipped
    found = estimate_sequence_sector([volumes[0], Volume(np.zeros((32, 32, 32), np.uint8)), volumes[1]])
    assert_sector_close(found, truth)


def test_sequence_estimate_rejects_inconsistent_frames(make_sector_volume):
    a = make_sector_volume(CASES["pyramid"], seed=0)
    b = make_sector_volume(CASES["off-centre"], seed=0)
    with pytest.raises(SectorNotFoundError, match="differs between frames"):
        estimate_sequence_sector([a, b], max_frames=2)
    with pytest.raises(SectorNotFoundError):
        estimate_sequence_sector([])


def test_cli_prints_the_geometry_json(make_sector_volume, tmp_path, capsys):
    from echofusion.cli.main import main
    from echofusion.io.volume import write_volume

    truth = CASES["pyramid"]
    write_volume(make_sector_volume(truth, seed=5), tmp_path / "v.nii.gz")
    assert main(["probe-geometry", str(tmp_path / "v.nii.gz"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"apex_mm", "azimuth_fov_deg", "elevation_fov_deg", "beam_axis", "camera"} <= set(out)
    assert set(out["camera"]) >= {"position_mm", "view_angle_deg", "focal_px", "width_px", "height_px",
                                  "T_volume_from_camera"}
    np.testing.assert_allclose(out["apex_mm"], truth.apex_mm, atol=APEX_TOL_MM)
    np.testing.assert_allclose(out["camera"]["position_mm"], out["apex_mm"])
    assert out["camera"]["view_angle_deg"] == pytest.approx(70.0, abs=FOV_TOL_DEG)
    # the view angle covers the faces as found: the wider fan, widened by twice its (here ~0) tilt
    sector = out["sector"]
    widest = max(sector["azimuth_fov_deg"] + 2 * abs(sector["azimuth_tilt_deg"]),
                 sector["elevation_fov_deg"] + 2 * abs(sector["elevation_tilt_deg"]))
    assert out["camera"]["view_angle_deg"] == pytest.approx(widest)
    assert out["camera"]["focal_px"] == pytest.approx(240 / np.tan(np.radians(out["camera"]["view_angle_deg"] / 2)))
    assert out["beam_axis"] == "+y" and out["camera"]["width_px"] == out["camera"]["height_px"] == 480


def test_cli_no_sector_is_one_line_exit_2(tmp_path, capsys, rng):
    from echofusion.cli.main import main
    from echofusion.io.volume import write_volume

    write_volume(Volume(rng.random((24, 24, 24)).astype(np.float32)), tmp_path / "noise.nii.gz")
    assert main(["probe-geometry", str(tmp_path / "noise.nii.gz")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "no ultrasound sector" in err


def test_non_finite_volume_is_an_input_error():
    array = np.ones((24, 24, 24), np.float32)
    array[3, 4, 5] = np.nan
    with pytest.raises(InputError, match="finite"):
        detect_sector(Volume(array))


def test_annotation_outside_and_noise_floor(make_sector_volume, rng):
    """A burnt-in annotation block outside the sector is ignored; a noise floor outside the sector
    is cut by the threshold."""
    from echofusion.probe.sector_detect import SectorDetectConfig

    truth = CASES["pyramid"]
    volume = make_sector_volume(truth, blob_mm=6.0, seed=8)
    annotated = volume.array.copy()
    annotated[2:10, 2:6, 2:14] = 200
    assert not truth.contains(volume.physical_points([[8, 4, 6]]))[0]
    assert_sector_close(detect_sector(volume.with_array(annotated)), truth)
    noisy = volume.array.copy()
    outside = noisy == 0
    noisy[outside] = rng.integers(0, 4, int(outside.sum()))
    assert_sector_close(detect_sector(volume.with_array(noisy), config=SectorDetectConfig(threshold=4)), truth)


def test_pyramid_is_detected_as_one_apex(make_sector_volume):
    """Two apexes within the pyramid tolerance are one apex: no offset on either fan."""
    found = detect_sector(make_sector_volume(CASES["pyramid"]))
    assert found.is_pyramid
    assert found.azimuth_offset_mm == 0.0 and found.elevation_offset_mm == 0.0


def test_spread_indices_cover_the_sequence():
    from echofusion.probe.sector_detect import spread_indices

    assert spread_indices(60, 3) == [0, 30, 59]   # np.round: 29.5 -> 30
    assert spread_indices(2, 3) == [0, 1]
    assert spread_indices(5, 0) == [0]
