"""The observation grid's sector-edge distance (echofusion.slam.label_observation)."""

import numpy as np
import pytest

from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.slam.config import VolumetricConfig
from echofusion.slam.label_observation import coarse_edge, observation_edge_mm, sector_edge_distance_mm

SECTOR = SectorGeometry(apex_mm=(32.0, -10.0, 32.0), azimuth_fov_deg=70.0, elevation_fov_deg=60.0,
                        radius_min_mm=15.0, radius_max_mm=72.0)


@pytest.mark.parametrize("spacing_zyx, rotvec_deg, bound_mm", [
    ((1.0, 1.0, 1.0), (0.0, 0.0, 0.0), 1.2),       # measured -0.87..+1.13 mm
    ((0.8, 1.0, 1.2), (6.0, -4.0, 9.0), 1.7),      # anisotropic, rotated: measured up to +1.52 mm
])
def test_observation_edge_on_the_coarse_grid_matches_the_blocks_minimum(spacing_zyx, rotvec_deg, bound_mm):
    """The sector-edge distance computed on the 2 mm observation grid stays within about a coarse
    voxel less its half diagonal of the minimum over each block of the fine distances, whatever the
    grid's direction and spacing."""
    n = 64
    spacing_xyz = np.asarray(spacing_zyx, float)[::-1]
    T_index = se3.make_pose(se3.from_rotvec_deg(rotvec_deg)[:3, :3] @ np.diag(spacing_xyz), (-2.0, 1.0, -1.5))
    k, j, i = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    points = se3.apply(T_index, np.stack([i, j, k], -1).reshape(-1, 3).astype(float))
    inside = SECTOR.contains(points).reshape(n, n, n)
    fine = coarse_edge(sector_edge_distance_mm(inside, spacing_zyx), 2)
    coarse = observation_edge_mm(SECTOR.contains, T_index, (n, n, n), spacing_zyx, VolumetricConfig(label_spacing_mm=2.0 * min(spacing_zyx)))
    assert coarse.shape == fine.shape == (n // 2,) * 3
    assert (fine > 0).sum() > 2000
    assert np.max(np.abs(coarse - fine)) < bound_mm and abs(float(np.median(coarse - fine))) < 0.5
