"""The observation grid's sector-edge distance (echofusion.slam.label_observation)."""

import numpy as np
import pytest

from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.slam.config import VolumetricConfig
from echofusion.slam.label_observation import (boundary_confidence, coarse_edge, observation_edge_mm, observe_label,
                                               sector_edge_distance_mm)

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


def _logistic_ball(n=64, radius_mm=20.0, width_mm=0.2):
    """A ball's probability (Z, Y, X) on a 1 mm grid: 1 / (1 + exp((r - R) / w)), the boundary's
    blur ``width_mm`` (a sharp network's is a fraction of a voxel, a blurred one's millimetres)."""
    k, j, i = np.meshgrid(*(np.arange(n, dtype=float),) * 3, indexing="ij")
    r = np.sqrt((i - n / 2) ** 2 + (j - n / 2) ** 2 + (k - n / 2) ** 2)
    return (1.0 / (1.0 + np.exp((r - radius_mm) / width_mm))).astype(np.float32)


@pytest.mark.parametrize("width_mm, low, expected", [
    (0.2, 0.8, 1.0),                                     # drop tanh(2 / 0.4) = 0.9999: full weight
    (2.0, 0.3, (np.tanh(0.5) - 0.3) / 0.7),              # drop tanh(2 / 4) = 0.462
    (2.0, 0.8, 0.0),                                     # below the floor: no weight
])
def test_boundary_confidence_is_the_probability_drop_across_the_boundary(width_mm, low, expected):
    """Across a logistic boundary of width w the probability drops by tanh(h / 2w) over +-h mm;
    the weight ramps from ``confidence_low`` to 1."""
    n, radius = 64, 20.0
    p = _logistic_ball(n, radius, width_mm)
    rng = np.random.default_rng(0)
    directions = rng.normal(size=(200, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    points = n / 2 + radius * directions                  # on the 0.5 level, x, y, z mm (index = mm)
    config = VolumetricConfig(confidence=True, confidence_low=low, confidence_mm=2.0)
    w = boundary_confidence(p, np.eye(4), points, config)
    assert w.shape == (200,)
    np.testing.assert_allclose(w, expected, atol=0.03)


def test_observed_label_points_weigh_by_the_probability_only_when_asked():
    p = _logistic_ball(width_mm=0.2)
    mask = p > 0.5
    edge = sector_edge_distance_mm(np.ones(mask.shape, bool), (1.0, 1.0, 1.0))
    on = observe_label(mask, edge, np.eye(4), (1.0, 1.0, 1.0), VolumetricConfig(confidence=True), p)
    off = observe_label(mask, edge, np.eye(4), (1.0, 1.0, 1.0), VolumetricConfig(), p)
    assert off.weights is None
    assert on.weights.shape == (len(on.points_volume_mm),) and len(on.points_volume_mm) > 200
    assert np.all(on.weights > 0.9)                        # a sharp boundary: full confidence


def _thin_slab_expected_half_width_mm(thickness_mm: float, sigma_mm: float) -> float:
    """Where a slab's blurred occupancy (a box of ``thickness_mm`` convolved with a Gaussian of
    ``sigma_mm``) crosses 0.5: the half width of its iso-surface (mm from the mid-plane)."""
    from scipy.optimize import brentq
    from scipy.stats import norm

    h = 0.5 * thickness_mm
    return brentq(lambda x: norm.cdf((x + h) / sigma_mm) - norm.cdf((x - h) / sigma_mm) - 0.5, 0.0, h + 3 * sigma_mm)


def test_the_structures_grid_keeps_a_thin_falx_that_a_2_mm_grid_loses():
    """A midline falx 2 mm thick (two 1 mm voxels) inside an open sector: the structures' default
    grid (1 mm, as the voxels) finds both of its faces where the analytic blurred slab puts them;
    on a 2 mm grid its block mean (one layer of 2 mm) blurred by one 2 mm voxel peaks at
    0.37 and no surface is left, so the alignment lost the structure that pins the head's tilt."""
    from echofusion.slam.config import structure_defaults

    n = 64
    mask = np.zeros((n, n, n), bool)
    mask[8:56, 8:56, 30:32] = True                       # voxels x = 30, 31 (index = mm): mid-plane x = 30.5 mm
    edge = sector_edge_distance_mm(np.ones((n, n, n), bool), (1.0,) * 3)
    config = structure_defaults()
    assert config.label_spacing_mm == 1.0
    obs = observe_label(mask, edge, np.eye(4), (1.0,) * 3, config)
    faces = obs.points_volume_mm[np.abs(obs.points_volume_mm[:, 1] - 31.5) < 12]      # away from the slab's rim
    faces = faces[np.abs(faces[:, 2] - 31.5) < 12]
    assert len(faces) > config.min_points
    sigma = float(np.sqrt(config.smoothing_vox ** 2 + 1.0 / 12.0))         # the blur and the voxels' own
    expected = _thin_slab_expected_half_width_mm(2.0, sigma)
    half_width = np.abs(faces[:, 0] - 30.5)              # index = mm; the slab's voxels 30, 31 -> mid-plane 30.5
    assert np.median(half_width) == pytest.approx(expected, abs=0.1), (np.median(half_width), expected)
    coarse = observe_label(mask, coarse_edge(edge, 2), np.eye(4), (1.0,) * 3,
                           VolumetricConfig(**{**vars(config), "label_spacing_mm": 2.0}))
    assert coarse.empty
