"""The Open3D adapter's conventions, each workaround with a test that fails without it."""

import numpy as np
import pytest

from echofusion.geometry import se3
from echofusion.slam.config import TSDFConfig
from echofusion.slam.engine import OdometryFailed, TSDFEngine
from tests.slam.analytic import head_mesh, intrinsics, orbit_pose, render_depth, sphere_mesh

W = 120
K = intrinsics(W, W)
RADIUS, CENTRE = 30.0, np.array([2.0, -1.0, 3.0])
VIEWS = [(0, 0), (90, 0), (180, 0), (270, 0), (0, 80), (0, -80), (45, 30), (225, -30)]


def _unproject(depth, T):
    v, u = np.nonzero(depth > 0)
    z = depth[v, u].astype(float)
    return se3.apply(T, np.stack([(u - K[0, 2]) / K[0, 0] * z, (v - K[1, 2]) / K[1, 1] * z, z], 1))


def _sphere_engine(correction: bool, voxel=0.5):
    mesh = sphere_mesh(RADIUS, CENTRE)
    engine = TSDFEngine(K, W, W, TSDFConfig(voxel_size_mm=voxel, half_voxel_correction=correction))
    poses = [orbit_pose(a, e, 100.0, CENTRE) for a, e in VIEWS]
    for T in poses:
        engine.integrate(render_depth(mesh, K, W, W, T), T)
    return engine, poses


def _fitted_centre(points):
    c = points.mean(0)
    for _ in range(10):  # Gauss-Newton on |p - c| = R with the known radius
        d = points - c
        dist = np.linalg.norm(d, axis=1)
        c = c - np.linalg.lstsq(-d / dist[:, None], dist - RADIUS, rcond=None)[0]
    return c


@pytest.mark.parametrize("voxel", [0.5, 1.0])
def test_raycast_half_voxel_correction_puts_sphere_back(voxel):
    offsets = {}
    for correction in (True, False):
        engine, poses = _sphere_engine(correction, voxel)
        points = np.concatenate([_unproject(engine.render(T), T) for T in poses])
        offsets[correction] = np.linalg.norm(_fitted_centre(points) - CENTRE) / voxel
        radius_error = np.median(np.linalg.norm(points - CENTRE, axis=1) - RADIUS)
        assert abs(radius_error) < 0.15 * voxel + 0.05
    # Measured: about 0.75 voxel without the correction (x and y shifted by half a voxel), <= 0.35 with it.
    assert offsets[False] > 0.6
    assert offsets[True] < 0.45


def test_mesh_is_not_shifted_and_in_mm():
    engine, _ = _sphere_engine(True)
    vertices, triangles = engine.extract_mesh()
    assert len(triangles) > 1000
    r = np.linalg.norm(vertices - CENTRE, axis=1)
    assert abs(np.median(r) - RADIUS) < 0.1
    offset = _fitted_centre(vertices) - CENTRE
    # x and y within 0.1 mm; z measured about -0.3 mm in this 8-view scene (under one voxel).
    assert np.all(np.abs(offset[:2]) < 0.1) and abs(offset[2]) < 0.4


def test_render_extrinsic_direction_and_depth_units():
    """A camera moved 10 mm towards the sphere sees it 10 mm nearer (T_model_from_camera, mm)."""
    engine, _ = _sphere_engine(True)
    T = orbit_pose(0, 0, 100.0, CENTRE)
    near = orbit_pose(0, 0, 90.0, CENTRE)
    d_far, d_near = engine.render(T), engine.render(near)
    c = W // 2
    assert d_far[c, c] == pytest.approx(100.0 - RADIUS, abs=0.3)
    assert d_near[c, c] == pytest.approx(90.0 - RADIUS, abs=0.3)
    # pixel convention: the sphere's silhouette is centred on (cx, cy) = ((W-1)/2, (W-1)/2)
    v, u = np.nonzero(d_far > 0)
    # (a pixel-centre convention, rays through u + 0.5, would put it 0.5 px off)
    assert u.mean() == pytest.approx(K[0, 2], abs=0.25) and v.mean() == pytest.approx(K[1, 2], abs=0.25)


def test_first_frame_weight_threshold():
    """One frame gives voxel weights of 1: Open3D's default raycast threshold (3) renders nothing of a
    one-frame model; 0.5 renders most of it (the rest: grazing pixels at the silhouette, 120 px image)."""
    mesh = head_mesh()
    T = orbit_pose()
    depth = render_depth(mesh, K, W, W, T)
    seen = {}
    for threshold in (0.5, 3.0):
        engine = TSDFEngine(K, W, W, TSDFConfig(raycast_weight_threshold=threshold))
        engine.integrate(depth, T)
        seen[threshold] = np.count_nonzero(engine.render(T)) / np.count_nonzero(depth)
    assert seen[0.5] > 0.7
    assert seen[3.0] == 0.0


def test_odometry_recovers_known_motion_in_mm():
    """ICP on exact depth images recovers T_reference_from_live (direction and mm) of a 3 degree orbit step."""
    mesh = head_mesh()
    T_ref, T_live = orbit_pose(0, 0), orbit_pose(3.0, 1.0)
    engine = TSDFEngine(K, W, W)
    odo = engine.odometry(render_depth(mesh, K, W, W, T_live), render_depth(mesh, K, W, W, T_ref))
    error = se3.invert(se3.invert(T_ref) @ T_live) @ odo.T_reference_from_live
    assert se3.rotation_angle_deg(error) < 0.1
    assert se3.translation_norm_mm(error) < 0.2


def test_odometry_on_empty_depth_raises():
    engine = TSDFEngine(K, W, W)
    empty = np.zeros((W, W), np.float32)
    with pytest.raises(OdometryFailed):
        engine.odometry(empty, empty)


def test_mesh_of_a_model_without_surface_is_empty_not_an_error():
    """One frame at weight 1 under a mesh threshold of 2: Open3D raises on the empty mesh."""
    engine = TSDFEngine(K, W, W, TSDFConfig(mesh_weight_threshold=2.0))
    engine.integrate(render_depth(sphere_mesh(), K, W, W, orbit_pose(0.0, 0.0, 100.0)), orbit_pose(0.0, 0.0, 100.0))
    vertices, triangles = engine.extract_mesh()
    assert vertices.shape == (0, 3) and triangles.shape == (0, 3)
    assert len(engine.extract_mesh(weight_threshold=0.5)[0]) > 100
