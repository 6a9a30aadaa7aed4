"""Coverage against analytic surfaces: caps of a sphere of known solid angle, an ellipsoid, nothing."""

import numpy as np
import pytest

from echofusion.live.coverage import fibonacci_directions, fit_sphere, surface_coverage


def sphere_mesh(radius_mm=35.0, centre=(10.0, -20.0, 5.0), resolution=96):
    import open3d as o3d

    m = o3d.geometry.TriangleMesh.create_sphere(radius=radius_mm, resolution=resolution)
    return np.asarray(m.vertices) + np.asarray(centre), np.asarray(m.triangles)


def cap(vertices, triangles, centre, axis, half_angle_deg):
    """The triangles whose centroid lies within ``half_angle_deg`` of ``axis`` seen from ``centre``."""
    c = vertices[triangles].mean(axis=1) - centre
    cos = c @ (axis / np.linalg.norm(axis)) / np.linalg.norm(c, axis=1)
    return triangles[cos >= np.cos(np.radians(half_angle_deg))]


def test_fibonacci_cells_are_near_equal_and_the_sphere_fit_is_exact():
    d = fibonacci_directions(1000)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0)
    np.testing.assert_allclose(d.mean(axis=0), 0.0, atol=2e-3)
    rng = np.random.default_rng(0)
    p = rng.normal(size=(500, 3))
    p = 30.0 * p[p[:, 2] > 0.3] / np.linalg.norm(p[p[:, 2] > 0.3], axis=1, keepdims=True) + [1.0, 2.0, 3.0]
    centre, radius = fit_sphere(p)   # a cap only
    np.testing.assert_allclose(centre, [1, 2, 3], atol=1e-6)
    assert radius == pytest.approx(30.0, abs=1e-6)


@pytest.mark.parametrize("half_angle_deg", [40.0, 90.0, 130.0])
def test_a_cap_covers_its_share_of_the_sphere(half_angle_deg):
    centre = np.array([10.0, -20.0, 5.0])
    v, t = sphere_mesh(centre=centre)
    part = cap(v, t, centre, np.array([0.3, -1.0, 0.2]), half_angle_deg)
    c = surface_coverage(v, part)
    expected = (1 - np.cos(np.radians(half_angle_deg))) / 2    # the cap's share of the sphere's area
    assert c.fraction == pytest.approx(expected, abs=0.02)
    np.testing.assert_allclose(c.centre_mm, centre, atol=0.3)
    assert c.radius_mm == pytest.approx(35.0, rel=0.01)


def test_a_whole_ellipsoidal_head_is_covered_and_clutter_is_ignored():
    v, t = sphere_mesh(radius_mm=1.0, centre=(0, 0, 0))
    v = v * [48.0, 40.0, 36.0]          # a head-like ellipsoid: 96 x 80 x 72 mm
    assert surface_coverage(v, t).fraction > 0.97
    # half of it, plus a far blob (fused clutter): the half, not more
    half = t[v[t].mean(axis=1)[:, 1] < 0]
    blob_v, blob_t = sphere_mesh(radius_mm=5.0, centre=(0, 150.0, 0), resolution=20)
    vv = np.vstack([v, blob_v])
    tt = np.vstack([half, blob_t + len(v)])
    assert surface_coverage(vv, tt).fraction == pytest.approx(0.5, abs=0.08)


def test_nothing_fused_is_no_coverage():
    c = surface_coverage(np.zeros((0, 3)), np.zeros((0, 3), int))
    assert c.fraction == 0.0 and c.radius_mm is None and not c.seen.any()
    assert c.to_json()["seen_cells"] == 0


def test_the_ground_truth_counterpart_agrees_on_a_cap():
    from echofusion.evaluate.surface import seen_fraction
    from echofusion.geometry import se3

    centre = np.array([10.0, -20.0, 5.0])
    v, t = sphere_mesh(centre=centre)
    part = cap(v, t, centre, np.array([0.3, -1.0, 0.2]), 70.0)
    T_reference_from_mesh = se3.from_rotvec_deg([10, 20, -30], [5.0, 1.0, -2.0])
    mesh_v = se3.apply(se3.invert(T_reference_from_mesh), v)      # the reconstruction in its own frame
    truth = seen_fraction(v, t, mesh_v, part, T_reference_from_mesh, tolerance_mm=1.0)
    assert truth == pytest.approx((1 - np.cos(np.radians(70))) / 2, abs=0.02)
    assert truth == pytest.approx(surface_coverage(mesh_v, part).fraction, abs=0.02)
    assert seen_fraction(v, t, np.zeros((0, 3)), np.zeros((0, 3), int)) == 0.0
