"""Depth images of analytic shapes against ray-traced ground truth; empty inputs; vertex/normal maps."""

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.probe.camera import camera_from_sector
from echofusion.geometry.sector import SectorGeometry
from echofusion.probe.depth import DepthConfig, DepthRenderer, DepthImage, render_depth, surface_mesh, vertex_map, normal_map
from echofusion.io.volume import Volume
from echofusion.segment.base import SegmentationResult

N = 64
WIDTH = 160


def grid(spacing=(1.0, 1.0, 1.0), direction=None) -> Volume:
    sz, sy, sx = spacing
    return Volume(np.zeros((N, N, N), np.uint8), spacing_zyx_mm=spacing,
                  origin_xyz_mm=(-(N - 1) / 2 * sx, 0.0, -(N - 1) / 2 * sz),
                  direction=np.eye(3) if direction is None else direction)


def voxel_points(volume: Volume) -> np.ndarray:
    """(Z, Y, X, 3) physical points (x, y, z) of the voxel centres."""
    z, y, x = np.mgrid[0:N, 0:N, 0:N]
    return volume.physical_points(np.stack([x, y, z], -1).reshape(-1, 3)).reshape(N, N, N, 3)


def ellipsoid_truth(camera, centre_mm, radii_mm, R_volume_from_ellipsoid=np.eye(3)):
    """Analytic z-depth (H, W) of an ellipsoid, nan where a ray misses it."""
    rays_cam = camera.pixel_rays().reshape(-1, 3)
    R = camera.T_volume_from_camera[:3, :3]
    o = camera.position_mm - centre_mm
    # into the ellipsoid's unit-sphere frame
    S = np.diag(1.0 / np.asarray(radii_mm)) @ R_volume_from_ellipsoid.T
    o_e = S @ o
    d_e = rays_cam @ (S @ R).T
    a = np.sum(d_e * d_e, 1)
    b = 2 * d_e @ o_e
    c = o_e @ o_e - 1.0
    disc = b * b - 4 * a * c
    t = (-b - np.sqrt(np.where(disc >= 0, disc, np.nan))) / (2 * a)   # z-depth: rays have z = 1
    return t.reshape(camera.height_px, camera.width_px)


@pytest.fixture
def camera():
    return camera_from_sector(SectorGeometry(apex_mm=(0.0, -20.0, 0.0), azimuth_fov_deg=70.0,
                                             elevation_fov_deg=60.0), width_px=WIDTH)


def check_depth(image: DepthImage, truth: np.ndarray, voxel_mm: float):
    hit = np.isfinite(truth)
    both = hit & image.valid
    assert not image.empty
    # nearly every pixel that sees the shape has a depth, and almost no other pixel
    assert both.sum() >= 0.97 * hit.sum()
    assert image.valid.sum() <= 1.05 * hit.sum()
    error = np.abs(image.depth_mm[both] - truth[both])
    assert np.median(error) <= 0.5 * voxel_mm
    assert np.all(image.depth_mm[~image.valid] == 0)
    assert image.depth_mm.dtype == np.float32 and image.depth_mm.shape == truth.shape


def test_sphere_mask_depth(camera):
    volume = grid()
    centre, radius = np.array([4.0, 38.0, -3.0]), 16.0
    mask = (np.linalg.norm(voxel_points(volume) - centre, axis=-1) <= radius).astype(np.uint8)
    truth = ellipsoid_truth(camera, centre, [radius] * 3)
    check_depth(DepthRenderer(camera).render(mask, volume), truth, 1.0)   # default: step 2, smoothed
    for step, sigma in ((1, 0.0), (2, 0.0), (1, 1.0)):
        config = DepthConfig(step_size=step, smooth_sigma_vox=sigma)
        check_depth(DepthRenderer(camera, config).render(mask, volume), truth, 1.0)


def test_rotated_ellipsoid_probability_on_an_anisotropic_oblique_grid(camera):
    """Probability map (smooth, threshold 0.5), spacing (0.8, 0.6, 0.7) mm, a rotated direction."""
    direction = se3.from_rotvec_deg([0.0, 8.0, 0.0])[:3, :3]
    volume = grid(spacing=(0.8, 0.6, 0.7), direction=direction)
    centre, radii = np.array([2.0, 20.0, 1.0]), np.array([12.0, 8.0, 10.0])
    R = se3.from_rotvec_deg([20.0, -30.0, 10.0])[:3, :3]
    local = (voxel_points(volume) - centre) @ R          # ellipsoid frame coordinates
    level = np.sqrt(np.sum((local / radii) ** 2, axis=-1))
    probability = (1.0 / (1.0 + np.exp((level - 1.0) * 12.0))).astype(np.float32)   # 0.5 on the surface
    image = render_depth(SegmentationResult(probability, (probability >= 0.5).astype(np.uint8)), volume, camera)
    check_depth(image, ellipsoid_truth(camera, centre, radii, R), 0.6)


def test_plane_gives_z_depth_not_ray_length(camera):
    volume = grid()
    mask = np.zeros((N, N, N), np.uint8)
    mask[:, 40:, :] = 1                      # half space y >= 40: its surface is the plane y = 39.5
    # step 1 without smoothing puts the plane exactly half-way between the voxel centres
    image = DepthRenderer(camera, DepthConfig(step_size=1, smooth_sigma_vox=0.0)).render(mask, volume)
    # pixels whose ray meets the plane inside the box (not the caps where the box cuts it)
    hit = camera.unproject(np.full((WIDTH, WIDTH), 59.5))
    inner = image.valid & (np.abs(hit[..., 0]) < 30) & (np.abs(hit[..., 1]) < 30)
    assert inner.sum() > 0.5 * WIDTH * WIDTH
    # z-depth is the same over the whole plane: 39.5 - (-20)
    np.testing.assert_allclose(image.depth_mm[inner], 59.5, atol=1e-3)
    # the default (step 2 on the smoothed mask) within a quarter voxel, away from the box faces
    # where the smoothing bends the cut surface
    default = DepthRenderer(camera).render(mask, volume)
    away = default.valid & (np.abs(hit[..., 0]) < 26) & (np.abs(hit[..., 1]) < 26)
    np.testing.assert_allclose(default.depth_mm[away], 59.5, atol=0.25)
    assert np.median(np.abs(default.depth_mm[away] - 59.5)) < 0.15


def test_pixel_convention_against_an_exact_mesh(camera):
    """A plane mesh in the camera frame: depth at (u, v) is the plane's depth along K^-1 [u, v, 1]."""
    normal, offset = np.array([0.3, -0.2, 1.0]), 50.0        # n . p = offset
    a = np.array([[-200, -200], [200, -200], [200, 200], [-200, 200]], float)
    z = (offset - a @ normal[:2]) / normal[2]
    vertices = np.column_stack([a, z])
    image = DepthRenderer(camera).render_mesh(vertices, np.array([[0, 1, 2], [0, 2, 3]]))
    rays = camera.pixel_rays()
    truth = offset / (rays @ normal)
    assert image.valid.all()
    np.testing.assert_allclose(image.depth_mm, truth, rtol=1e-5)
    # half a pixel off (Open3D's create_rays_pinhole convention) would be this far away:
    shifted = offset / ((rays + [0.5 / camera.focal_px, 0.5 / camera.focal_px, 0]) @ normal)
    assert np.abs(shifted - truth).max() > 20 * np.abs(image.depth_mm - truth).max()


@pytest.mark.parametrize("kind", ["zeros", "one voxel", "behind the camera", "outside the view", "camera inside"])
def test_empty_and_tiny_segmentations_are_flagged(kind, camera):
    volume = grid()
    mask = np.zeros((N, N, N), np.uint8)
    if kind == "one voxel":
        mask[30, 30, 30] = 1
    elif kind == "behind the camera":
        volume = Volume(mask, origin_xyz_mm=(-31.5, -100.0, -31.5))   # whole grid at y < -20
        mask[20:40, 20:40, 20:40] = 1
    elif kind == "camera inside":   # the camera (y = -20) sits inside the segmented block: no surface ahead
        volume = Volume(mask, origin_xyz_mm=(-31.5, -40.0, -31.5))
        mask[10:50, 5:40, 10:50] = 1
    elif kind == "outside the view":
        mask[28:34, 2:6, 0:4] = 1    # near the top face, far to the side: outside the 70 degree view
    image = DepthRenderer(camera).render(mask, volume)
    assert image.empty and image.valid_pixels == 0
    assert image.depth_mm.shape == (WIDTH, WIDTH) and not image.depth_mm.any()


def test_bad_segmentation_raises_input_error(camera):
    volume = grid()
    with pytest.raises(InputError):
        render_depth(np.zeros((N, N)), volume, camera)
    with pytest.raises(InputError):
        render_depth(np.zeros((N, N, N - 1)), volume, camera)
    with pytest.raises(InputError):
        render_depth(np.full((N, N, N), np.nan, np.float32), volume, camera)


def test_surface_mesh_crop_keeps_index_coordinates():
    mask = np.zeros((20, 30, 40), np.uint8)
    mask[5:9, 10:15, 20:31] = 1
    vertices, triangles = surface_mesh(mask)
    assert len(triangles) > 0
    np.testing.assert_allclose(vertices.min(0), [19.5, 9.5, 4.5])   # (x, y, z) index order
    np.testing.assert_allclose(vertices.max(0), [30.5, 14.5, 8.5])


def test_vertex_and_normal_maps_of_a_sphere(camera):
    """Binary mask smoothed by one voxel before marching cubes at step 1 (the terraces of a raw
    binary surface tilt the per-pixel normals by 10-20 degrees)."""
    volume = grid()
    centre, radius = np.array([0.0, 36.0, 2.0]), 15.0
    mask = (np.linalg.norm(voxel_points(volume) - centre, axis=-1) <= radius).astype(np.uint8)
    image = DepthRenderer(camera, DepthConfig(step_size=1, smooth_sigma_vox=1.0)).render(mask, volume)
    V = vertex_map(image, camera)
    assert V.shape == (WIDTH, WIDTH, 3)
    np.testing.assert_allclose(V[~image.valid], 0.0)
    # round trip: the vertices project back onto their pixels
    v, u = np.nonzero(image.valid)
    np.testing.assert_allclose(camera.project(V[v, u]), np.stack([u, v], 1), atol=1e-6)
    # vertices lie on the sphere (camera frame centre)
    centre_cam = se3.apply(camera.T_camera_from_volume, centre)
    distance = np.linalg.norm(V[v, u] - centre_cam, axis=1)
    assert np.median(np.abs(distance - radius)) <= 0.5
    n = normal_map(V)
    ok = np.linalg.norm(n, axis=-1) > 0
    assert ok.sum() > 0.9 * image.valid.sum()
    np.testing.assert_allclose(np.linalg.norm(n[ok], axis=-1), 1.0, atol=1e-5)
    truth = (V[ok] - centre_cam) / np.linalg.norm(V[ok] - centre_cam, axis=1, keepdims=True)
    angle = np.degrees(np.arccos(np.clip(np.sum(n[ok] * truth, 1), -1, 1)))
    assert np.median(angle) < 5.0
    assert np.all(np.sum(n[ok] * V[ok], 1) < 0)      # facing the camera


def test_renderer_reuses_its_rays_across_frames(camera):
    renderer = DepthRenderer(camera)
    volume = grid()
    points = voxel_points(volume)
    depths = []
    for y in (30.0, 40.0):
        mask = (np.linalg.norm(points - [0.0, y, 0.0], axis=-1) <= 10.0).astype(np.uint8)
        depths.append(renderer.render(mask, volume).depth_mm[WIDTH // 2, WIDTH // 2])
    # the centre pixel sees the sphere's near pole: y - 10 - (-20)
    assert depths[0] == pytest.approx(40.0, abs=0.6) and depths[1] == pytest.approx(50.0, abs=0.6)


@pytest.mark.parametrize("flip", [False, True])
def test_back_face_culling_changes_no_depth(camera, flip):
    """Same depth with and without culling, also on a grid with a mirrored direction (det -1)."""
    direction = np.diag([-1.0, 1.0, 1.0]) if flip else np.eye(3)
    volume = Volume(np.zeros((N, N, N), np.uint8), origin_xyz_mm=((N - 1) / 2 if flip else -(N - 1) / 2, 0.0,
                                                                  -(N - 1) / 2), direction=direction)
    points = voxel_points(volume)
    mask = ((np.linalg.norm(points - [3.0, 30.0, 0.0], axis=-1) <= 12.0)
            | (np.linalg.norm(points - [-8.0, 45.0, 4.0], axis=-1) <= 14.0)).astype(np.uint8)   # non-convex
    culled = DepthRenderer(camera).render(mask, volume)
    full = DepthRenderer(camera, DepthConfig(cull_back_faces=False)).render(mask, volume)
    assert culled.valid_pixels > 1000
    np.testing.assert_array_equal(culled.valid, full.valid)
    np.testing.assert_allclose(culled.depth_mm, full.depth_mm, atol=1e-4)
