"""Depth of the simulator's label against the depth of its true target surface (known pose)."""

import numpy as np

from depth_helpers import true_surface_depth
from echofusion.probe.depth import DepthConfig, DepthRenderer
from echofusion.probe.camera import camera_from_sector
from echofusion.simulate import SimulationConfig, iter_frames


def test_label_depth_matches_the_true_surface():
    cfg = SimulationConfig(preset="phantom", frames=1, seed=1, size=64, breathing=False)
    frame = next(iter(iter_frames(cfg)))
    camera = camera_from_sector(frame.sector, 160)
    truth, inside = true_surface_depth(cfg, frame, camera)
    assert inside.sum() > 5000
    for config in (DepthConfig(), DepthConfig(step_size=1, smooth_sigma_vox=0.0)):
        image = DepthRenderer(camera, config).render(frame.label.array, frame.label)
        both = image.valid & inside
        assert both.sum() >= 0.99 * inside.sum()
        error = np.abs(image.depth_mm[both] - truth.depth_mm[both])
        assert np.median(error) <= 0.5 * cfg.spacing_mm      # half a voxel
        assert np.percentile(error, 90) <= 1.0 * cfg.spacing_mm
