"""Analytic test scenes for the tracker: a head-like surface with features, rendered to exact
z-depth images from pinhole cameras at known poses (Open3D RaycastingScene)."""

from __future__ import annotations

import numpy as np

from echofusion.geometry import se3

WIDTH = HEIGHT = 160
FOV_DEG = 70.0


def intrinsics(width=WIDTH, height=HEIGHT, fov_deg=FOV_DEG) -> np.ndarray:
    """Pinhole K whose principal point is the image centre in the pixel-index convention."""
    f = (width / 2) / np.tan(np.radians(fov_deg) / 2)
    return np.array([[f, 0, (width - 1) / 2], [0, f, (height - 1) / 2], [0, 0, 1.0]])


def head_mesh(radii=(45.0, 38.0, 52.0), bumps=(((0.3, -0.9, 0.3), 0.12, 0.35), ((-0.5, -0.7, -0.4), 0.08, 0.3),
                                               ((0.0, -0.6, 0.8), 0.10, 0.3)), resolution=100):
    """An ellipsoid (radii mm, centred at 0) with Gaussian bumps (direction, height, width rad):
    head-sized, with features facing -y where the test cameras look from."""
    import open3d as o3d
    import open3d.core as o3c

    mesh = o3d.t.geometry.TriangleMesh.create_sphere(radius=1.0, resolution=resolution)
    v = mesh.vertex.positions.numpy().astype(np.float64)
    s = np.ones(len(v))
    for direction, height, width in bumps:
        d = np.asarray(direction, float) / np.linalg.norm(direction)
        s += height * np.exp(-(np.arccos(np.clip(v @ d, -1, 1)) / width) ** 2)
    v = v * s[:, None] * np.asarray(radii)
    mesh.vertex.positions = o3c.Tensor(v.astype(np.float32))
    return mesh


def sphere_mesh(radius_mm=30.0, centre_mm=(0.0, 0.0, 0.0), resolution=200):
    import open3d as o3d
    import open3d.core as o3c

    mesh = o3d.t.geometry.TriangleMesh.create_sphere(radius=radius_mm, resolution=resolution)
    mesh.vertex.positions = o3c.Tensor((mesh.vertex.positions.numpy() + np.asarray(centre_mm)).astype(np.float32))
    return mesh


def render_depth(mesh, K, width, height, T_world_from_camera) -> np.ndarray:
    """(H, W) float32 exact z-depth (mm) of ``mesh`` through pixel rays K^-1 [u, v, 1]."""
    import open3d as o3d
    import open3d.core as o3c

    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(mesh)
    u, v = np.meshgrid(np.arange(width), np.arange(height))
    pix = np.stack([u, v, np.ones_like(u)], -1).reshape(-1, 3).astype(np.float64)
    d_cam = pix @ np.linalg.inv(K).T          # z component 1: t_hit is the z-depth
    d_world = d_cam @ np.asarray(T_world_from_camera)[:3, :3].T
    origin = np.broadcast_to(np.asarray(T_world_from_camera)[:3, 3], d_world.shape)
    rays = o3c.Tensor(np.concatenate([origin, d_world], 1).astype(np.float32))
    t = scene.cast_rays(rays)["t_hit"].numpy().reshape(height, width)
    t[~np.isfinite(t)] = 0.0
    return t.astype(np.float32)


def orbit_pose(azimuth_deg=0.0, elevation_deg=0.0, distance_mm=120.0, target=(0.0, 0.0, 0.0)) -> np.ndarray:
    """``T_world_from_camera`` of a camera on a sphere about ``target`` looking at it; azimuth
    about world z, elevation about world x; at 0/0 the camera sits at -y looking along +y."""
    base = se3.look_at([0.0, -distance_mm, 0.0], [0.0, 0.0, 0.0], up=(0.0, 0.0, 1.0))
    R = se3.from_rotvec_deg([0.0, 0.0, azimuth_deg]) @ se3.from_rotvec_deg([elevation_deg, 0.0, 0.0])
    return se3.make_pose(None, target) @ R @ base


def sweep(frames=20, total_deg=40.0, elevation_amp_deg=8.0, distance_mm=120.0):
    """Known camera trajectory: an azimuth sweep with an elevation wobble, ``T_world_from_camera`` list."""
    t = np.linspace(0.0, 1.0, frames)
    return [orbit_pose(total_deg * (ti - 0.5), elevation_amp_deg * np.sin(2 * np.pi * ti), distance_mm) for ti in t]
