"""Volumetric label alignment (echofusion.slam.volumetric) on analytic labels with known poses."""

import numpy as np
import pytest
from scipy import ndimage

from echofusion.geometry import se3
from echofusion.slam.config import VolumetricConfig
from echofusion.slam.label_observation import observe_label, sector_edge_distance_mm
from echofusion.slam.volumetric import SDFModel, VolumetricCheck, volumetric_ok

N, SPACING = 64, 1.5
T_INDEX = np.diag([SPACING, SPACING, SPACING, 1.0])        # volume frame: origin at voxel 0, axes = index axes
CENTRE = np.array([48.0, 48.0, 48.0])                      # mm


def _points_zyx():
    k, j, i = np.meshgrid(*(np.arange(N),) * 3, indexing="ij")
    return np.stack([i, j, k], -1).reshape(-1, 3) * SPACING   # (N^3, 3) x, y, z mm


def head_label(T_head_from_volume=np.eye(4)):
    """(Z, Y, X) bool: a triaxial ellipsoid with a 'face' bump, placed by ``T_head_from_volume``."""
    p = se3.apply(T_head_from_volume, _points_zyx()) - CENTRE
    q = (p[:, 0] / 30.0) ** 2 + (p[:, 1] / 36.0) ** 2 + (p[:, 2] / 27.0) ** 2
    bump = np.sum(((p - [0.0, 30.0, -10.0]) / [9.0, 9.0, 7.0]) ** 2, axis=1)
    return ((q <= 1.0) | (bump <= 1.0)).reshape(N, N, N)


def _err(T, T_true):
    E = se3.invert(T_true) @ T
    return se3.rotation_angle_deg(E), se3.translation_norm_mm(E)


@pytest.fixture(scope="module")
def edge():
    return sector_edge_distance_mm(np.ones((N, N, N), bool), (SPACING,) * 3)


@pytest.fixture(scope="module")
def model(edge):
    cfg = VolumetricConfig(spacing_mm=1.5)
    obs = observe_label(head_label(), edge, T_INDEX, (SPACING,) * 3, cfg)
    m = SDFModel.around(obs, (N, N, N), np.eye(4), cfg)
    assert m.integrate(obs, np.eye(4)) > 1000
    return m


def test_sdf_is_signed_distance_to_the_surface(edge):
    """Inside negative, outside positive; on a sphere the distance is exact to a fraction of a voxel."""
    r = np.linalg.norm(_points_zyx() - CENTRE, axis=1).reshape(N, N, N)
    obs = observe_label(r <= 25.0, edge, T_INDEX, (SPACING,) * 3, VolumetricConfig())
    near = obs.valid & (np.abs(r - 25.0) < 2.5)
    assert near.sum() > 1000
    assert np.max(np.abs(obs.sdf_mm[near] - (r[near] - 25.0))) < 0.35 * SPACING
    assert np.allclose(np.linalg.norm(obs.points_volume_mm - CENTRE, axis=1), 25.0, atol=0.3 * SPACING)


@pytest.mark.parametrize("rotvec_deg, t_mm", [((4.0, -3.0, 5.0), (3.0, -2.0, 2.5)), ((0.0, 0.0, 8.0), (0.0, 0.0, 0.0))])
def test_alignment_recovers_a_known_pose(model, edge, rotvec_deg, t_mm):
    # the head as seen from a moved volume: T_model_from_volume = T_true
    T_true = se3.make_pose(None, CENTRE) @ se3.from_rotvec_deg(rotvec_deg, t_mm) @ se3.make_pose(None, -CENTRE)
    obs = observe_label(head_label(T_true), edge, T_INDEX, (SPACING,) * 3, model.config)
    T, check = model.align(obs, np.eye(4))
    deg, mm = _err(T, T_true)
    assert deg < 0.3 and mm < 0.3, (deg, mm)
    assert volumetric_ok(check, model.config)[0]
    before = model.check(obs.points_volume_mm, np.eye(4))
    assert before.median_abs_mm > 3 * check.median_abs_mm
    if np.linalg.norm(t_mm) > 2.0:   # a few mm off: the gate refuses the unaligned pose
        assert not volumetric_ok(before, model.config)[0]


def test_sector_edge_cuts_are_not_surface(edge):
    """A label cut by the sector's edge: no boundary point lies on the cut, no signed distance is
    trusted across it, and the cut view still aligns."""
    inside = np.ones((N, N, N), bool)
    inside[:, :, 34:] = False                                  # the sector ends at x = 51 mm
    edge_cut = sector_edge_distance_mm(inside, (SPACING,) * 3)
    cfg = VolumetricConfig(spacing_mm=1.5)
    label = head_label() & inside
    obs = observe_label(label, edge_cut, T_INDEX, (SPACING,) * 3, cfg)
    assert obs.points_volume_mm[:, 0].max() < 34 * SPACING - cfg.edge_margin_mm - 3 * SPACING * cfg.smoothing_vox + SPACING
    assert not obs.valid[:, :, 33:].any()
    full = SDFModel.around(obs, (N, N, N), np.eye(4), cfg)
    full.integrate(observe_label(head_label(), sector_edge_distance_mm(np.ones((N, N, N), bool), (SPACING,) * 3),
                                 T_INDEX, (SPACING,) * 3, cfg), np.eye(4))
    T_true = se3.make_pose(None, CENTRE) @ se3.from_rotvec_deg((3.0, 2.0, -3.0), (2.0, 1.0, -2.0)) @ \
        se3.make_pose(None, -CENTRE)
    moved = observe_label(head_label(T_true) & inside, edge_cut, T_INDEX, (SPACING,) * 3, cfg)
    T, _ = full.align(moved, np.eye(4))
    deg, mm = _err(T, T_true)
    assert deg < 0.5 and mm < 0.5, (deg, mm)


def test_gate_refuses_empty_and_poor_alignments():
    cfg = VolumetricConfig()
    assert not volumetric_ok(VolumetricCheck(10, 1.0, 1.0, 0.0, 0.0), cfg)[0]
    assert not volumetric_ok(VolumetricCheck(5000, 0.2, 1.0, 0.0, 0.0), cfg)[0]
    assert not volumetric_ok(VolumetricCheck(5000, 1.0, 0.5, 0.0, 0.0), cfg)[0]
    assert not volumetric_ok(VolumetricCheck(5000, 1.0, 1.0, 1.0, 1.0), cfg)[0]
    assert volumetric_ok(VolumetricCheck(5000, 0.95, 0.99, 0.05, 0.08), cfg)[0]
    empty = observe_label(np.zeros((8, 8, 8), bool), np.ones((8, 8, 8), np.float32), np.eye(4), (1.0,) * 3, cfg)
    assert empty.empty


def test_profile_alone_gives_the_distance_on_a_2mm_grid():
    """On the default 2 mm observation grid the blurred label's profile covers the whole 8 mm
    truncation (no chamfer far field). On a sphere of radius 25 mm: within 3 mm of the surface the
    distance is biased by the curvature (the blurred ball's 0.5 level moves in by about
    sigma^2 / R = 0.18 mm; model and frames share it) and within 0.4 voxel; out to 7 mm it stays
    within 0.6 voxel and every voxel has a distance (measured: 0.70 and 0.97 mm)."""
    n, spacing, radius = 96, 1.0, 25.0
    k, j, i = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    r = np.linalg.norm(np.stack([i, j, k], -1) * spacing - 48.0, axis=-1)
    cfg = VolumetricConfig()                                          # label_spacing_mm 2: factor 2
    edge = sector_edge_distance_mm(np.ones((n, n, n), bool), (spacing,) * 3)
    obs = observe_label(r <= radius, edge, np.diag([spacing] * 3 + [1.0]), (spacing,) * 3, cfg)
    kc, jc, ic = np.meshgrid(*(np.arange(n // 2),) * 3, indexing="ij")
    centres = se3.apply(obs.T_volume_from_index, np.stack([ic, jc, kc], -1).reshape(-1, 3))
    true = (np.linalg.norm(centres - 48.0, axis=-1) - radius).reshape((n // 2,) * 3)
    err = obs.sdf_mm - true
    near = obs.valid & (np.abs(true) < 3.0)
    assert near.sum() > 4000
    assert 0.1 < float(np.mean(err[near])) < 0.3 and np.max(np.abs(err[near])) < 0.4 * 2.0
    far = obs.valid & (np.abs(true) >= 3.0) & (np.abs(true) < 7.0)
    assert far.sum() > 4000 and np.max(np.abs(err[far])) < 0.6 * 2.0
    assert obs.valid[np.abs(true) < 7.0].all()


def test_alignments_rank_by_points_on_the_model_not_by_the_median_alone():
    """The ranking of alignments from several starts (relocalisation). The checks are those measured
    at frame 4 of held-out seed 9401 (network labels; the head had turned 5 deg while the probe
    looked away): the true basin (2-3 deg from the truth) against a pose 25.8 deg off that keeps
    only 39% of the points on the model and has the lower median there."""
    true_basin = VolumetricCheck(1608, 0.64, 0.60, 0.830, 1.0)
    wrong = VolumetricCheck(1608, 0.39, 0.65, 0.782, 1.0)
    assert wrong.median_abs_mm < true_basin.median_abs_mm           # the former rule took this one
    assert true_basin.consensus == pytest.approx(0.64 * 0.60)
    assert true_basin.beats(wrong) and not wrong.beats(true_basin)
    assert wrong.beats(None)
    tie = VolumetricCheck(1608, 0.64, 0.60, 0.700, 1.0)              # equal consensus: the smaller median
    assert tie.beats(true_basin) and not true_basin.beats(tie)


@pytest.mark.parametrize("weighted", [False, True])
def test_points_of_no_confidence_do_not_pull_the_alignment(model, edge, weighted):
    """A label whose far third is wrong (grown outwards by 6 mm, as a blurred far side is): with
    every point weighing 1 the alignment is pulled off the truth; with the wrong points' weights
    at 0 it lands where the right ones say."""
    import dataclasses

    T_true = se3.make_pose(None, CENTRE) @ se3.from_rotvec_deg((3.0, -2.0, 4.0), (2.0, -1.0, 1.5)) @ se3.make_pose(None, -CENTRE)
    obs = observe_label(head_label(T_true), edge, T_INDEX, (SPACING,) * 3, model.config)
    points = obs.points_volume_mm.copy()
    far = points[:, 1] > np.quantile(points[:, 1], 2 / 3)             # the far third along y
    centre = points.mean(axis=0)
    outward = (points[far] - centre) / np.linalg.norm(points[far] - centre, axis=1, keepdims=True)
    points[far] += 6.0 * outward
    weights = np.where(far, 0.0, 1.0) if weighted else None
    wrong = dataclasses.replace(obs, points_volume_mm=points, weights=weights)
    T, _ = model.align(wrong, np.eye(4))
    deg, mm = _err(T, T_true)
    if weighted:
        assert deg < 0.5 and mm < 0.5, (deg, mm)
    else:
        assert mm > 1.0, (deg, mm)


def _plain_sample(sdf_zyx, weight_zyx, index_xyz):
    """The sampling that SDFModel.sample stands for, written per axis with SciPy: the distance where
    the point's cell lies in the grid and all 8 corners have weight (else unknown); along each axis
    e the difference of the distance's interpolant between ``index +- e / 2`` where both cells lie
    in the grid (else 0). (N, 3) x, y, z indices; gradients in steps per voxel."""
    shape_xyz = np.array(sdf_zyx.shape[::-1])
    at = lambda field, idx: ndimage.map_coordinates(field, idx[:, ::-1].T, order=1, mode="nearest", output=np.float64)
    inside = np.all((index_xyz >= 0) & (index_xyz < shape_xyz - 1), axis=1)
    cell = np.where(inside[:, None], np.floor(index_xyz), 0).astype(int)
    corners = [cell + (dx, dy, dz) for dx in (0, 1) for dy in (0, 1) for dz in (0, 1)]
    known = inside & np.all([weight_zyx[c[:, 2], c[:, 1], c[:, 0]] > 0 for c in corners], axis=0)
    value = np.where(known, at(sdf_zyx, np.where(inside[:, None], index_xyz, 0)), 0.0)
    gradient = np.zeros_like(index_xyz)
    for e in range(3):
        half = 0.5 * np.eye(3)[e]
        both = inside & (index_xyz[:, e] >= 0.5) & (index_xyz[:, e] < shape_xyz[e] - 1.5)
        p = np.where(both[:, None], index_xyz, 1.0)
        gradient[:, e] = np.where(both, at(sdf_zyx, p + half) - at(sdf_zyx, p - half), 0.0)
    return value, known, gradient


def _index_near_faces(shape_zyx, n, rng):
    """(n, 3) x, y, z indices: uniform over the grid and a voxel beyond it, a third of them on or
    next to the planes where the cells and the gradients end (0, 0.5, n - 1.5, n - 1) and on voxel
    centres and half voxels, and a few NaN / infinite."""
    hi = np.array(shape_zyx[::-1], float) - 1
    index = rng.uniform(-1.0, hi + 1.0, size=(n, 3))
    planes = np.stack([np.zeros(3), np.full(3, 0.5), hi - 0.5, hi], 0)            # (4, 3)
    near = rng.random((n, 3)) < 0.35
    jitter = rng.choice([0.0, 0.0, -1e-9, 1e-9, -0.01, 0.01], size=(n, 3))
    index = np.where(near, planes[rng.integers(0, 4, size=(n, 3)), np.arange(3)] + jitter, index)
    grid_points = rng.random((n, 3)) < 0.1
    index = np.where(grid_points, np.round(2 * index) / 2, index)
    index[:3] = [[np.nan, 2.0, 2.0], [2.0, np.inf, 2.0], [2.0, 2.0, -np.inf]]
    return index


@pytest.mark.parametrize("seed", [0, 1])
def test_sample_is_the_plain_trilinear_distance_and_its_half_voxel_differences(seed):
    """SDFModel.sample (one gather of the distance and its neighbour differences) against the
    plain formulation on a random field with unfused holes, at points near the faces."""
    rng = np.random.default_rng(seed)
    shape = (11, 14, 17)
    m = SDFModel(np.array([-3.0, 1.0, 2.0]), shape, VolumetricConfig(spacing_mm=1.5))
    m.sdf_mm[:] = rng.normal(scale=4.0, size=shape).astype(np.float32)
    m.weight[:] = np.where(rng.random(shape) < 0.1, 0.0, rng.integers(1, 5, size=shape)).astype(np.float32)
    m.sdf_mm[m.weight == 0] = 0.0                                     # as fusion leaves unfused voxels
    m._refresh((0, 0, 0), shape)
    index = _index_near_faces(shape, 6000, rng)
    with np.errstate(all="raise"):
        d, known, g = m.sample(m.origin_model_mm + 1.5 * index)
        d_only, known_only = m.residuals(m.origin_model_mm + 1.5 * index)
    value, known_ref, gradient = _plain_sample(m.sdf_mm, m.weight, index)
    assert np.array_equal(known, known_ref) and 0.15 < known.mean() < 0.8
    assert np.array_equal(known_only, known) and np.array_equal(d_only, d)
    assert np.allclose(d, value, rtol=0, atol=1e-5) and not d[~known].any()
    assert np.allclose(g * 1.5, gradient, rtol=0, atol=1e-5)
    assert (g == 0).any(axis=1).mean() > 0.2 and (g != 0).all(axis=1).mean() > 0.1   # both kinds are tested


def test_box_updates_keep_the_sampled_field_consistent(edge):
    """Fusing frames updates boxes of the model; what the alignment samples then equals a refresh
    of the whole grid."""
    cfg = VolumetricConfig(spacing_mm=1.5)
    obs = observe_label(head_label(), edge, T_INDEX, (SPACING,) * 3, cfg)
    m = SDFModel.around(obs, (N, N, N), np.eye(4), cfg)
    for T in (np.eye(4), se3.from_rotvec_deg((3.0, 0.0, 5.0), (4.0, -2.0, 1.0)), se3.make_pose(None, (30.0, 0.0, 0.0))):
        m.integrate(obs, T)
    boxed = m._field.copy()
    m._refresh((0, 0, 0), m.shape)
    assert np.array_equal(boxed, m._field, equal_nan=True)


def test_a_joint_weight_left_auto_is_refused_with_a_clear_error(model, edge):
    """``structures.joint_weight`` ``"auto"`` is decided from the target (``decided_for_target``)
    before any alignment; a model built straight from the undecided defaults is refused by name."""
    import dataclasses

    from echofusion.errors import ConfigError
    from echofusion.slam.volumetric import align_jointly

    obs = observe_label(head_label(), edge, T_INDEX, (SPACING,) * 3, model.config)
    undecided = SDFModel.around(obs, (N, N, N), np.eye(4), dataclasses.replace(model.config, joint_weight="auto"))
    with pytest.raises(ConfigError, match="joint_weight 'auto'"):
        align_jointly([(model, obs), (undecided, obs)], np.eye(4))
    T, _ = align_jointly([(model, obs), (model, obs)], np.eye(4))
    assert _err(T, np.eye(4))[0] < 0.3
