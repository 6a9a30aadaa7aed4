"""Ground truth for depth images of simulated frames; shared by the tests and benchmarks/depth.py."""

import numpy as np

from echofusion.probe.depth import DepthConfig, DepthImage, DepthRenderer
from echofusion.geometry import se3


def true_surface_depth(cfg, frame, camera) -> tuple[DepthImage, np.ndarray]:
    """The depth image of the simulator's true target surface (``target_surface_mesh``) seen by
    ``camera`` at the frame's known pose, and the (H, W) mask of pixels whose surface point lies well
    inside the sector and the volume box (elsewhere the label is cut by the sector or the box)."""
    from echofusion.simulate import target_surface_mesh

    vertices_target, triangles = target_surface_mesh(cfg)
    T_camera_from_target = camera.T_camera_from_volume @ se3.invert(frame.T_target_from_volume)
    truth = DepthRenderer(camera, DepthConfig(cull_back_faces=False)).render_mesh(
        se3.apply(T_camera_from_target, vertices_target), triangles)
    h, w = truth.depth_mm.shape
    hit = se3.apply(camera.T_volume_from_camera, camera.unproject(truth.depth_mm).reshape(-1, 3)).reshape(h, w, 3)
    sector = frame.sector
    extent = (np.array(frame.label.shape[::-1]) - 1) * np.array(frame.label.spacing_xyz_mm)
    lo = np.array(frame.label.origin_xyz_mm) + 2.0
    hi = np.array(frame.label.origin_xyz_mm) + extent - 2.0
    az, el, radius = sector.beam_coordinates(hit)
    inside = (truth.valid & (np.abs(az) < np.radians(sector.azimuth_fov_deg / 2) - 0.05)
              & (np.abs(el) < np.radians(sector.elevation_fov_deg / 2) - 0.05)
              & (radius > sector.radius_min_mm + 2) & np.all((hit > lo) & (hit < hi), axis=-1))
    return truth, inside
