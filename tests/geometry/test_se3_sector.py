import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry, sector_axes


def test_invert_and_chain(rng):
    for _ in range(10):
        T = se3.from_rotvec_deg(rng.normal(0, 90, 3), rng.normal(0, 50, 3))
        np.testing.assert_allclose(se3.invert(T) @ T, np.eye(4), atol=1e-12)
        assert se3.is_pose(T)
    T_a_from_b = se3.from_rotvec_deg([0, 0, 90], [1, 0, 0])
    T_b_from_c = se3.make_pose(None, [0, 2, 0])
    p_c = np.array([0.0, 0.0, 0.0])
    # c's origin is at (0, 2, 0) in b, which the 90 degree z-rotation takes to (-2, 0, 0), plus (1, 0, 0)
    np.testing.assert_allclose(se3.apply(T_a_from_b @ T_b_from_c, p_c), [-1.0, 0.0, 0.0], atol=1e-12)


def test_rotation_angle_and_tum_quaternion_sign():
    T = se3.from_rotvec_deg([0, 30, 0])
    assert se3.rotation_angle_deg(T) == pytest.approx(30.0)
    _, q = se3.to_tum(se3.from_rotvec_deg([0, 0, 350]))
    assert q[3] >= 0


def test_look_at_points_z_at_target():
    T = se3.look_at([0, -30, 0], [0, 0, 0])
    np.testing.assert_allclose(T[:3, 2], [0, 1, 0], atol=1e-12)
    assert se3.is_rotation(T[:3, :3])


@pytest.mark.parametrize("axis", ["+x", "-x", "+y", "-y", "+z", "-z"])
def test_sector_axes_right_handed(axis):
    b, u, v = sector_axes(axis)
    assert abs(abs(np.dot(np.cross(u, v), b)) - 1.0) < 1e-12
    assert np.dot(u, b) == 0 and np.dot(v, b) == 0


@pytest.mark.parametrize("az_off,el_off,axis", [(0, 0, "+y"), (0, 18, "+y"), (12, 0, "-z"), (0, 25, "+x")])
def test_beam_space_round_trip(rng, az_off, el_off, axis):
    s = SectorGeometry(apex_mm=(3.0, -20.0, 1.0), beam_axis=axis, azimuth_fov_deg=80, elevation_fov_deg=60,
                       azimuth_offset_mm=az_off, elevation_offset_mm=el_off)
    az = rng.uniform(-0.6, 0.6, 200)
    el = rng.uniform(-0.5, 0.5, 200)
    r = rng.uniform(30, 120, 200)
    p = s.points_from_beam(az, el, r)
    az2, el2, r2 = s.beam_coordinates(p)
    np.testing.assert_allclose(az2, az, atol=1e-9)
    np.testing.assert_allclose(el2, el, atol=1e-9)
    np.testing.assert_allclose(r2, r, atol=1e-9)


def test_contains_edges_of_pyramid():
    s = SectorGeometry(apex_mm=(0.0, -20.0, 0.0), azimuth_fov_deg=60, elevation_fov_deg=40,
                       radius_min_mm=10, radius_max_mm=200)
    # in the central xy-plane (z = 0) the azimuth edge is the line x = (y + 20) tan(30 deg)
    y = 50.0
    edge_x = (y + 20) * np.tan(np.radians(30))
    inside = s.contains(np.array([[edge_x - 0.1, y, 0.0], [edge_x + 0.1, y, 0.0], [0, y, (y + 20) * np.tan(np.radians(20)) + 0.1]]))
    assert inside.tolist() == [True, False, False]


def test_sector_validation():
    with pytest.raises(InputError):
        SectorGeometry(azimuth_fov_deg=190)
    with pytest.raises(InputError):
        SectorGeometry(azimuth_offset_mm=5, elevation_offset_mm=5)
    with pytest.raises(InputError):
        SectorGeometry(beam_axis="up")


def test_sector_json_round_trip():
    s = SectorGeometry(apex_mm=(1.0, -22.0, 0.5), elevation_offset_mm=15.0)
    d = s.to_json()
    d["camera"] = {"focal_px": 300}  # extra keys are tolerated
    assert SectorGeometry.from_json(d) == s


@pytest.mark.parametrize("bad", [{"azimuth_fov_deg": "wide"}, {"apex_mm": [0, 1]}, {"apex_mm": 5},
                                 {"elevation_fov_deg": float("nan")}, "not an object"])
def test_sector_from_json_rejects_bad_values(bad):
    d = SectorGeometry().to_json()
    d = bad if isinstance(bad, str) else {**d, **bad}
    with pytest.raises(InputError):
        SectorGeometry.from_json(d)


def test_grid_beam_coordinates_match_the_pointwise_ones_on_an_oblique_grid():
    """The separable per-grid computation equals beam_coordinates/contains of every voxel centre
    (float32 against float64), on a rotated, anisotropic grid and a curvilinear, tilted sector."""
    from scipy.spatial.transform import Rotation

    from echofusion.io.volume import Volume

    direction = Rotation.from_euler("xyz", [12, -25, 40], degrees=True).as_matrix()
    volume = Volume(np.zeros((20, 24, 28), np.float32), (1.5, 1.0, 0.8), (-10.0, 3.0, 5.0), direction)
    sector = SectorGeometry(apex_mm=(2.0, -4.0, 8.0), beam_axis="+y", azimuth_fov_deg=70.0, elevation_fov_deg=50.0,
                            azimuth_offset_mm=0.0, elevation_offset_mm=6.0, azimuth_tilt_deg=5.0,
                            radius_min_mm=3.0, radius_max_mm=30.0)
    nz, ny, nx = volume.shape
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    points = volume.physical_points(np.stack([i, j, k], -1).reshape(-1, 3).astype(float)).reshape(nz, ny, nx, 3)
    expected = sector.beam_coordinates(points)
    got = sector.grid_beam_coordinates(volume.T_volume_from_index(), volume.shape)
    for e, g, atol in zip(expected, got, (1e-5, 1e-5, 1e-4)):
        assert g.shape == (nz, ny, nx) and g.dtype == np.float32
        np.testing.assert_allclose(g, e, atol=atol)
    inside = sector.contains(points)
    assert 0.05 < inside.mean() < 0.95
    assert np.mean(sector.grid_contains(volume.T_volume_from_index(), volume.shape) != inside) < 1e-3


def test_orthonormalised_projects_onto_the_nearest_rotation():
    R = se3.from_rotvec_deg([10.0, -20.0, 5.0])[:3, :3]
    T = se3.make_pose(R, [1.0, 2.0, 3.0])
    bent = T.copy()
    bent[:3, :3] += 1e-5 * np.array([[1.0, 2.0, 0.0], [0.0, -1.0, 3.0], [2.0, 0.0, 1.0]])
    assert not se3.is_pose(bent, atol=1e-6)
    fixed = se3.orthonormalised(bent)
    assert se3.is_pose(fixed, atol=1e-12)
    assert np.allclose(fixed[:3, :3], R, atol=1e-4) and np.array_equal(fixed[:3, 3], T[:3, 3])
    assert np.allclose(se3.orthonormalised(T), T, atol=1e-14)      # a rotation is its own projection
