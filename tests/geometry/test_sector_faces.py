"""Sector detection on real-looking fans: tilted and asymmetric faces, oblique beams, coarse voxels,
the issue's iE33 export; the sector's extended geometry (beam direction, tilts) and its JSON."""

import json
import math

import numpy as np
import pytest

from echofusion.errors import InputError, SectorNotFoundError
from echofusion.probe.camera import camera_from_sector
from echofusion.geometry.sector import SectorGeometry, parse_beam_direction, sector_axes
from echofusion.probe.sector_detect import detect_sector, fan_overlap
from sector_helpers import fan_grid, fill_sector, ie33_case, rotation, signed_axis_rotation, turned

APEX_TOL_MM, ANGLE_TOL_DEG = 1.0, 1.0   # the figures


def assert_matches(found: SectorGeometry, truth: SectorGeometry, volume) -> None:
    b = truth.axes()[0]
    d = np.subtract(found.apex_mm, truth.apex_mm)
    along = d @ b
    assert abs(along) <= APEX_TOL_MM and np.linalg.norm(d - along * b) <= APEX_TOL_MM
    np.testing.assert_allclose(found.face_angles_deg(), truth.face_angles_deg(), atol=ANGLE_TOL_DEG)
    assert math.degrees(math.acos(min(1.0, found.axes()[0] @ b))) <= ANGLE_TOL_DEG
    assert found.azimuth_offset_mm == pytest.approx(truth.azimuth_offset_mm, abs=APEX_TOL_MM)
    assert found.elevation_offset_mm == pytest.approx(truth.elevation_offset_mm, abs=APEX_TOL_MM)
    assert fan_overlap(volume, found) >= 0.95


def test_tilted_asymmetric_fan(rng):
    """Azimuth faces at -31 and +39 deg, elevation faces at -33 and +29 deg from the beam."""
    truth = SectorGeometry(apex_mm=(3.0, -12.0, -2.0), azimuth_fov_deg=70.0, azimuth_tilt_deg=4.0,
                           elevation_fov_deg=62.0, elevation_tilt_deg=-2.0, radius_min_mm=14.0, radius_max_mm=110.0)
    volume = fill_sector(fan_grid(truth, (1.0, 1.0, 1.0)), truth, rng, blob_mm=6.0)
    found = detect_sector(volume)
    assert_matches(found, truth, volume)
    assert found.azimuth_tilt_deg == pytest.approx(4.0, abs=0.5)


@pytest.mark.parametrize("axis,off_deg", [("+y", 25.0), ("-x", 12.0), ("+z", 30.0)])
def test_oblique_beam_found_from_the_data(rng, axis, off_deg):
    base = SectorGeometry(apex_mm=(0.0, -15.0, 0.0), azimuth_fov_deg=68.0, elevation_fov_deg=56.0,
                          radius_min_mm=16.0, radius_max_mm=105.0, elevation_offset_mm=10.0 if axis == "-x" else 0.0)
    R = signed_axis_rotation(axis) @ rotation([1.0, 0.0, 0.6], math.radians(off_deg))
    truth = turned(base, R)
    assert math.degrees(math.acos(abs(truth.axes()[0] @ np.array(sector_axes(truth.beam_axis)[0])))) > off_deg / 3
    volume = fill_sector(fan_grid(truth, (1.1, 0.9, 1.0)), truth, rng)
    assert_matches(detect_sector(volume), truth, volume)


def test_rotated_direction_matrix(rng):
    from scipy.spatial.transform import Rotation

    truth = SectorGeometry(apex_mm=(1.0, -14.0, 2.0), azimuth_fov_deg=72.0, elevation_fov_deg=58.0,
                           radius_min_mm=15.0, radius_max_mm=100.0)
    direction = Rotation.from_euler("zyx", [35, -20, 50], degrees=True).as_matrix()
    volume = fill_sector(fan_grid(truth, (1.0, 1.2, 0.9), direction, cut=0.0), truth, rng, blob_mm=5.0)
    assert_matches(detect_sector(volume), truth, volume)


@pytest.mark.parametrize("case", [0, 1])
def test_ie33_export(case, rng):
    """The issue's iE33 export (56x52x56 at 3.78/3.72/3.29 mm; 38x35x38 at 5.57/5.53/4.84 mm),
    direction diag(-1, -1, 1), azimuth faces at 37.0 / 39.2 deg, far surface 175 mm on the axis and
    184 mm at the corners: apex within 1 mm (it was 1.96 mm off), no refusal (overlap >= 0.95)."""
    truth, volume, _ = ie33_case(case, rng)
    assert volume.shape == ((56, 52, 56) if case == 0 else (38, 35, 38))
    found = detect_sector(volume, "+z")
    assert_matches(found, truth, volume)
    assert found.face_angles_deg()[:2] == pytest.approx((-37.0, 39.2), abs=ANGLE_TOL_DEG)


def test_fine_voxels(rng):
    truth = SectorGeometry(apex_mm=(0.5, -3.0, -0.4), azimuth_fov_deg=66.0, elevation_fov_deg=54.0,
                           radius_min_mm=3.5, radius_max_mm=34.0)
    volume = fill_sector(fan_grid(truth, (0.3, 0.33, 0.3)), truth, rng)
    assert_matches(detect_sector(volume), truth, volume)


def test_given_beam_must_agree(rng):
    truth = SectorGeometry(apex_mm=(0.0, -12.0, 0.0), radius_min_mm=14.0, radius_max_mm=90.0)
    volume = fill_sector(fan_grid(truth, (1.0, 1.0, 1.0)), truth, rng)
    found = detect_sector(volume, (0.2, 0.97, 0.1))  # a direction near the beam: fine
    assert np.subtract(found.apex_mm, truth.apex_mm) == pytest.approx(np.zeros(3), abs=APEX_TOL_MM)
    with pytest.raises(SectorNotFoundError, match="--beam-axis"):
        detect_sector(volume, "+z")


# --- the extended geometry --------------------------------------------------------------------

def test_named_axis_and_direction_agree():
    for name in ("+x", "-x", "+y", "-y", "+z", "-z"):
        named = SectorGeometry(beam_axis=name)
        general = SectorGeometry(beam_direction=sector_axes(name)[0])
        assert general.beam_axis == name
        for a, b in zip(named.axes(), general.axes()):
            np.testing.assert_allclose(a, b, atol=1e-12)


def test_tilted_sector_contains_its_faces():
    s = SectorGeometry(apex_mm=(0.0, 0.0, 0.0), azimuth_fov_deg=60.0, azimuth_tilt_deg=5.0,
                       elevation_fov_deg=40.0, radius_min_mm=1.0, radius_max_mm=200.0)
    assert s.face_angles_deg() == pytest.approx((-25.0, 35.0, -20.0, 20.0))
    inside = s.points_from_beam(np.radians([34.9, -24.9, 35.1, -25.1]), np.zeros(4), np.full(4, 50.0))
    assert s.contains(inside).tolist() == [True, True, False, False]
    with pytest.raises(InputError):
        SectorGeometry(azimuth_fov_deg=120.0, azimuth_tilt_deg=35.0)   # a face beyond 90 deg


def test_extended_json_round_trip_and_old_json_unchanged():
    s = SectorGeometry(apex_mm=(1.0, 2.0, 3.0), beam_direction=(0.1, 0.2, 0.97), azimuth_direction=(1.0, 0.0, 0.0),
                       azimuth_tilt_deg=1.1, elevation_tilt_deg=-0.4, elevation_offset_mm=4.0)
    again = SectorGeometry.from_json(json.loads(json.dumps(s.to_json())))
    for a, b in zip(again.axes(), s.axes()):
        np.testing.assert_allclose(a, b, atol=1e-12)
    assert again.beam_axis == "+z" and again.elevation_offset_mm == 4.0
    assert (again.azimuth_tilt_deg, again.elevation_tilt_deg) == (1.1, -0.4)
    assert set(SectorGeometry().to_json()) == {
        "apex_mm", "beam_axis", "azimuth_fov_deg", "elevation_fov_deg", "radius_min_mm", "radius_max_mm",
        "azimuth_offset_mm", "elevation_offset_mm", "azimuth_tilt_deg", "elevation_tilt_deg"}


def test_camera_of_an_oblique_tilted_sector():
    s = SectorGeometry(apex_mm=(1.0, -20.0, 0.0), beam_direction=(0.0, 0.94, 0.342), azimuth_fov_deg=70.0,
                       azimuth_tilt_deg=2.0, elevation_fov_deg=60.0)
    cam = camera_from_sector(s, width_px=100)
    b, u, _ = s.axes()
    np.testing.assert_allclose(cam.T_volume_from_camera[:3, 2], b, atol=1e-12)
    np.testing.assert_allclose(cam.T_volume_from_camera[:3, 0], u, atol=1e-12)
    assert cam.view_angle_deg == pytest.approx(74.0)   # covers the face at 37 deg


@pytest.mark.parametrize("text,expected", [("-z", "-z"), ("z", "+z"), ("auto", "auto"),
                                           ("0,0,-2", (0.0, 0.0, -1.0))])
def test_parse_beam_direction(text, expected):
    assert parse_beam_direction(text) == expected


def test_parse_beam_direction_rejects_junk():
    for bad in ("up", "1,2", "0,0,0", "nan,0,1"):
        with pytest.raises(InputError):
            parse_beam_direction(bad)
