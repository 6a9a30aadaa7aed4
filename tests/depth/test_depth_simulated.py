"""Depth of the simulator's label against the depth of its true target surface (known pose)."""

import numpy as np

from echofusion.depth import DepthConfig, DepthRenderer
from echofusion.geometry import se3
from echofusion.geometry.camera import camera_from_sector
from echofusion.simulate import SimulationConfig, iter_frames, target_surface_mesh

WIDTH = 160


def test_label_depth_matches_the_true_surface():
    cfg = SimulationConfig(preset="phantom", frames=1, seed=1, size=64, breathing=False)
    frame = next(iter(iter_frames(cfg)))
    vertices_target, triangles = target_surface_mesh(cfg)
    camera = camera_from_sector(frame.sector, WIDTH)
    T_camera_from_target = camera.T_camera_from_volume @ se3.invert(frame.T_target_from_volume)
    truth = DepthRenderer(camera, DepthConfig(cull_back_faces=False)).render_mesh(
        se3.apply(T_camera_from_target, vertices_target), triangles)
    # pixels whose true surface point lies well inside the sector and the box (the label is cut there)
    hit = se3.apply(camera.T_volume_from_camera, camera.unproject(truth.depth_mm).reshape(-1, 3))
    hit = hit.reshape(WIDTH, WIDTH, 3)
    sector, half = frame.sector, (cfg.size - 1) / 2
    az, el, radius = sector.beam_coordinates(hit)
    inside = (truth.valid & (np.abs(az) < np.radians(sector.azimuth_fov_deg / 2) - 0.05)
              & (np.abs(el) < np.radians(sector.elevation_fov_deg / 2) - 0.05) & (radius > sector.radius_min_mm + 2)
              & (np.abs(hit[..., 0]) < half - 2) & (np.abs(hit[..., 2]) < half - 2)
              & (hit[..., 1] > 2) & (hit[..., 1] < cfg.size - 3))
    assert inside.sum() > 5000
    for config in (DepthConfig(), DepthConfig(step_size=1, smooth_sigma_vox=0.0)):
        image = DepthRenderer(camera, config).render(frame.label.array, frame.label)
        both = image.valid & inside
        assert both.sum() >= 0.99 * inside.sum()
        error = np.abs(image.depth_mm[both] - truth.depth_mm[both])
        assert np.median(error) <= 0.5 * cfg.spacing_mm      # half a voxel
        assert np.percentile(error, 90) <= 1.0 * cfg.spacing_mm
