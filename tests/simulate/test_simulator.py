"""The simulator against its known truth: sector, poses, labels, determinism, sweep, contrast."""

import numpy as np
import pytest
from scipy import ndimage
from scipy.spatial import cKDTree

from echofusion.geometry import se3
from echofusion.simulate import SimulationConfig, build_scene, iter_frames, target_surface_mesh
from echofusion.simulate.imaging import volume_points
from echofusion.simulate.tissues import ID

SMALL = dict(size=64, spacing_mm=2.0)


@pytest.fixture(scope="module")
def frames():
    cfg = SimulationConfig(preset="fetal-head", frames=4, seed=3, keep_tissue=True, **SMALL)
    return cfg, list(iter_frames(cfg))


def _inside(cfg, sector):
    pts = volume_points((cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm())
    return sector.contains(pts)


def test_zero_outside_the_sector_and_nonzero_inside(frames):
    cfg, fr = frames
    inside = _inside(cfg, fr[0].sector)
    assert 0.2 < inside.mean() < 0.9
    for f in fr:
        assert f.volume.array.dtype == np.uint8 and f.volume.shape == (64, 64, 64)
        assert np.all(f.volume.array[~inside] == 0)
        assert np.all(f.volume.array[inside] > 0)
        assert not np.any(f.label.array[~inside]) and not np.any(f.weak_label.array[~inside])


def test_volume_grid_follows_the_contract(frames):
    cfg, fr = frames
    v = fr[0].volume
    assert v.spacing_zyx_mm == (2.0, 2.0, 2.0)
    assert v.origin_xyz_mm == pytest.approx((-63.0, 0.0, -63.0))
    assert np.allclose(v.direction, np.eye(3))
    assert fr[0].sector.apex_mm[1] < 0 and fr[0].sector.beam_axis == "+y"


def test_poses_are_rigid_and_head_in_view(frames):
    _, fr = frames
    for f in fr:
        assert se3.is_pose(f.T_target_from_volume)
        assert f.target_visible
        assert f.label.array.sum() > 1000


def test_fluid_darker_than_soft_tissue_darker_than_bone(frames):
    _, fr = frames
    grey = np.concatenate([f.volume.array.ravel() for f in fr]).astype(float)
    tissue = np.concatenate([f.tissue.ravel() for f in fr])
    inside = grey > 0
    mean = {name: grey[inside & (tissue == ID[name])].mean() for name in ("fluid", "fetal_soft")}
    # the near skull: the first bone voxel along each beam-axis (y) column, not shadowed by other bone
    near_bone = []
    for f in fr:
        bone = (f.tissue == ID["bone"]) & (f.volume.array > 0)
        cols = bone.any(axis=1)
        first = np.argmax(bone, axis=1)
        zz, xx = np.nonzero(cols)
        near_bone.append(f.volume.array[zz, first[cols], xx].astype(float))
    mean["bone"] = np.concatenate(near_bone).mean()
    # 25 grey levels are about 5.4 dB at the 55 dB display range
    assert mean["fluid"] + 25 < mean["fetal_soft"]
    assert mean["fetal_soft"] + 25 < mean["bone"]


def test_label_boundary_lies_on_the_analytic_surface(frames):
    cfg, fr = frames
    vertices, _ = target_surface_mesh(cfg)
    tree = cKDTree(vertices)
    inside = _inside(cfg, fr[0].sector)
    pts = volume_points((cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm())
    deep_inside = ndimage.binary_erosion(inside, iterations=2)
    for f in fr:
        lab = f.label.array > 0
        boundary = lab & ~ndimage.binary_erosion(lab) & deep_inside
        assert boundary.sum() > 100
        p = se3.apply(f.T_target_from_volume, pts[boundary])
        d, _ = tree.query(p)
        # voxel centres of the boundary lie within half a voxel diagonal of the surface
        assert np.median(d) < 0.6 * cfg.spacing_mm
        assert np.percentile(d, 95) < 1.0 * cfg.spacing_mm


def test_weak_label_accurate_near_the_probe_approximate_behind(frames):
    _, fr = frames
    for f in fr:
        lab, weak = f.label.array > 0, f.weak_label.array > 0
        dice = 2 * (lab & weak).sum() / (lab.sum() + weak.sum())
        assert 0.8 < dice < 0.995
        # near surface: first label voxel along each beam column (y) agrees to within 1 voxel on most columns
        cols = lab.any(axis=1) & weak.any(axis=1)
        first_true = np.argmax(lab, axis=1)[cols]
        first_weak = np.argmax(weak, axis=1)[cols]
        last_true = lab.shape[1] - 1 - np.argmax(lab[:, ::-1], axis=1)[cols]
        last_weak = weak.shape[1] - 1 - np.argmax(weak[:, ::-1], axis=1)[cols]
        near_err = np.abs(first_true - first_weak)
        far_err = np.abs(last_true - last_weak)
        assert np.median(near_err) <= 1
        assert near_err.mean() < far_err.mean()


def test_same_seed_same_arrays_different_seed_different_fetus():
    cfg = SimulationConfig(frames=2, seed=11, **SMALL)
    a, b = list(iter_frames(cfg)), list(iter_frames(cfg))
    for fa, fb in zip(a, b):
        assert np.array_equal(fa.volume.array, fb.volume.array)
        assert np.array_equal(fa.label.array, fb.label.array)
        assert np.array_equal(fa.weak_label.array, fb.weak_label.array)
        assert np.array_equal(fa.T_target_from_volume, fb.T_target_from_volume)
    s1, s2 = build_scene(cfg), build_scene(SimulationConfig(frames=2, seed=12, **SMALL))
    assert abs(s1.fetus.bpd_mm - s2.fetus.bpd_mm) > 0.1 or abs(s1.fetus.ofd_mm - s2.fetus.ofd_mm) > 0.1
    c = list(iter_frames(SimulationConfig(frames=1, seed=12, **SMALL)))
    assert not np.array_equal(a[0].volume.array, c[0].volume.array)


def test_sizes_scale_with_gestational_age():
    bpd = [build_scene(SimulationConfig(frames=2, seed=s, gestational_age_weeks=ga, **SMALL)).fetus.bpd_mm
           for ga in (23, 34) for s in (0, 1)]
    assert max(bpd[:2]) < min(bpd[2:])
    assert 50 < np.mean(bpd[:2]) < 62 and 78 < np.mean(bpd[2:]) < 92


def _angles(poses):
    R = poses[:, :3, :3]
    return np.array([[se3.rotation_angle_deg(R[i].T @ R[j]) for j in range(len(R))] for i in range(len(R))])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sweep_covers_ninety_degrees_in_steps_of_a_few_degrees(seed):
    scene = build_scene(SimulationConfig(frames=40, seed=seed))
    m = scene.motion
    assert _angles(m.T_world_from_volume).max() >= 90.0
    T_tv = np.array([se3.invert(Tf) @ Tv for Tf, Tv in zip(m.T_world_from_fetus, m.T_world_from_volume)])
    assert _angles(T_tv).max() >= 90.0
    steps = np.array([se3.rotation_angle_deg(se3.invert(a) @ b) for a, b in zip(T_tv[:-1], T_tv[1:])])
    assert 1.0 < np.median(steps) < 6.0
    assert steps.max() > 1.8 * np.median(steps)                # some faster moves
    moves = np.linalg.norm(np.diff(m.T_world_from_volume[:, :3, 3], axis=0), axis=1)
    assert 1.0 < np.median(moves) < 10.0


def test_fetus_moves_and_limbs_kick_phantom_static():
    m = build_scene(SimulationConfig(frames=40, seed=4)).motion
    rel = [se3.rotation_angle_deg(se3.invert(m.T_world_from_fetus[0]) @ T) for T in m.T_world_from_fetus]
    assert max(rel) > 5.0
    assert np.ptp(m.limb_angles_deg, axis=0).max() > 25.0
    neck = [se3.rotation_angle_deg(T) for T in m.T_head_from_body]          # the head turns on the neck
    assert 2.0 < max(neck) < 40.0
    p = build_scene(SimulationConfig(preset="phantom", frames=8, seed=4)).motion
    assert np.allclose(p.T_world_from_fetus, p.T_world_from_fetus[0])
    assert np.ptp(p.limb_angles_deg, axis=0).max() == 0.0
    assert np.allclose(p.T_head_from_body, np.eye(4))


def test_absent_frames_have_no_visible_target():
    cfg = SimulationConfig(frames=5, seed=5, absent_frames=2, **SMALL)
    fr = list(iter_frames(cfg))
    absent = build_scene(cfg).motion.turned_away
    assert absent.sum() == 2
    for f, a in zip(fr, absent):
        assert f.target_visible == (not a)
        if a:
            assert f.label.array.sum() < 0.02 * fr[0].label.array.sum() + 50


def test_structure_mask_keeps_bright_structures_eyes_and_deep_csf_only():
    """structure_mask on a known scene: a ball of radius 30 mm (signed distance r - 30) whose tissue
    is falx for x < -20, CSF for -20 <= x < 0, fluid (the eyes) for 0 <= x < 10, brain elsewhere."""
    from echofusion.simulate.labels import structure_mask

    n = 64
    pts = volume_points((n, n, n), 1.0, (-32.0, -32.0, -32.0))
    r = np.linalg.norm(pts, axis=-1)
    truth = r <= 30.0

    def tissue_at(p):
        x = p[:, 0]
        return np.select([x < -20, x < 0, x < 10], [ID["falx"], ID["csf"], ID["fluid"]], ID["brain"]).astype(np.uint8)

    mask = structure_mask(truth, pts, tissue_at, lambda p: np.linalg.norm(p, axis=1) - 30.0, deep_mm=8.0)
    x = pts[..., 0]
    expected = truth & ((x < -20) | ((x < 0) & (r < 22.0)) | ((x >= 0) & (x < 10)))
    assert np.array_equal(mask, expected)


def test_structure_label_lies_inside_the_target_without_the_csf_under_the_skull(frames):
    """The simulator's structure label: inside the target label, present in every frame showing the
    head, and not on the thin CSF layer under the skull."""
    cfg, fs = frames
    for f in fs:
        s, label = f.structure_label.array > 0, f.label.array > 0
        if not label.any():
            continue
        assert s.any() and not (s & ~label).any()
        depth = ndimage.distance_transform_edt(label, sampling=cfg.spacing_mm)
        shallow_csf = label & (f.tissue == ID["csf"]) & (depth < 4.0)
        assert shallow_csf.any() and (s & shallow_csf).sum() < 0.05 * shallow_csf.sum()


def test_structure_labels_without_images_equal_the_frames(frames):
    """structure_labels_of_scene (labels only, for sequences written before) gives the frames' own."""
    from echofusion.simulate.simulator import structure_labels_of_scene

    cfg, fs = frames
    for (i, label), f in zip(structure_labels_of_scene(build_scene(cfg)), fs):
        assert i == f.index and np.array_equal(label.array, f.structure_label.array)
