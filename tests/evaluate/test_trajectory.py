"""ATE / RPE against evo on the same TUM files, and against known perturbations."""

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.evaluate import associate, ate, rpe, umeyama_rigid
from echofusion.geometry import se3
from echofusion.io.trajectory import read_tum, write_tum

evo_sync = pytest.importorskip("evo.core.sync")
from evo.core import metrics  # noqa: E402
from evo.tools import file_interface  # noqa: E402


def sweep(n=40, seed=0):
    """A smooth probe sweep around a target: (times_s, T_target_from_volume (n, 4, 4))."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.1
    poses = []
    for k in range(n):
        angle = 90.0 * k / (n - 1) - 45.0
        R = se3.from_rotvec_deg([0, 0, angle]) @ se3.from_rotvec_deg(rng.normal(0, 2, 3))
        poses.append(R @ se3.make_pose(translation_mm=(0, -70, 0) + rng.normal(0, 1.0, 3)))
    return t, np.stack(poses)


def evo_numbers(ref_path, est_path, align=True, align_origin=False):
    ref = file_interface.read_tum_trajectory_file(str(ref_path))
    est = file_interface.read_tum_trajectory_file(str(est_path))
    ref, est = evo_sync.associate_trajectories(ref, est, max_diff=0.01)
    if align_origin:
        est.align_origin(ref)
    elif align:
        est.align(ref, correct_scale=False)
    out = {}
    for name, relation in (("mm", metrics.PoseRelation.translation_part), ("deg", metrics.PoseRelation.rotation_angle_deg)):
        ape = metrics.APE(relation)
        ape.process_data((ref, est))
        out[f"ate_{name}"] = ape.get_statistic(metrics.StatisticsType.rmse)
        out[f"ate_{name}_errors"] = ape.error
        r = metrics.RPE(relation, delta=1, delta_unit=metrics.Unit.frames, all_pairs=False)
        r.process_data((ref, est))
        out[f"rpe_{name}"] = r.get_statistic(metrics.StatisticsType.rmse)
        out[f"rpe_{name}_errors"] = r.error
    return out


def test_ate_and_rpe_match_evo_on_the_same_files(tmp_path):
    t, gt = sweep()
    rng = np.random.default_rng(3)
    T_model_from_target = se3.from_rotvec_deg([20, -35, 10], [15.0, -4.0, 30.0])
    noisy = [T_model_from_target @ T @ se3.from_rotvec_deg(rng.normal(0, 1.5, 3), rng.normal(0, 0.8, 3)) for T in gt]
    keep = np.ones(len(t), bool)
    keep[[5, 6, 7, 20]] = False  # lost frames: missing from the estimate
    write_tum(tmp_path / "gt.tum", t, gt)
    write_tum(tmp_path / "est.tum", t[keep] + 0.002, np.stack(noisy)[keep])  # small timestamp jitter
    t_ref, P_ref = read_tum(tmp_path / "gt.tum")
    t_est, P_est = read_tum(tmp_path / "est.tum")
    ours_a = ate(P_ref, P_est, t_ref, t_est)
    ours_r = rpe(P_ref, P_est, t_ref, t_est)
    theirs = evo_numbers(tmp_path / "gt.tum", tmp_path / "est.tum")
    assert ours_a["matched"] == keep.sum()
    assert ours_a["rmse_mm"] == pytest.approx(theirs["ate_mm"], rel=1e-6)
    assert ours_a["rmse_deg"] == pytest.approx(theirs["ate_deg"], rel=1e-6)
    np.testing.assert_allclose(ours_a["trans_mm"], theirs["ate_mm_errors"], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(ours_a["rot_deg"], theirs["ate_deg_errors"], rtol=1e-6, atol=1e-6)
    assert ours_r["rmse_mm"] == pytest.approx(theirs["rpe_mm"], rel=1e-6)
    assert ours_r["rmse_deg"] == pytest.approx(theirs["rpe_deg"], rel=1e-6)
    np.testing.assert_allclose(ours_r["trans_mm"], theirs["rpe_mm_errors"], rtol=1e-6, atol=1e-9)
    assert ours_a["rmse_mm"] > 0.3  # the noise is really there


def test_known_rigid_offset_gives_zero_ate_after_alignment():
    t, gt = sweep()
    T_model_from_target = se3.from_rotvec_deg([120, 30, -60], [100.0, -50.0, 20.0])
    est = T_model_from_target[None] @ gt
    a = ate(gt, est, t, t)
    assert a["rmse_mm"] < 1e-6 and a["rmse_deg"] < 1e-5
    np.testing.assert_allclose(np.array(a["T_ref_from_est"]), se3.invert(T_model_from_target), atol=1e-6)
    r = rpe(gt, est)
    assert r["rmse_mm"] < 1e-6 and r["rmse_deg"] < 1e-5
    unaligned = ate(gt, est, align=False)
    assert unaligned["rmse_mm"] > 50


def test_origin_alignment_shows_an_offset_taken_half_way_as_evo_does(tmp_path):
    """The estimate follows the truth for the first 20 frames, then keeps a 10 deg turn about the
    target's centre (a wrong relocalisation): aligned at the origin, the first half's error is 0
    and the second half's exactly 10 deg, as ``evo_ape --align_origin`` says; the least-squares
    fit spreads the offset over the whole trajectory and reports less."""
    t, gt = sweep()
    turn = se3.from_rotvec_deg([0, 0, 10.0])
    offset = np.stack([gt[0] @ se3.invert(gt[0])] * 20 + [turn] * 20)
    est = np.stack([se3.invert(o) @ T for o, T in zip(offset, gt)])   # T_model_from_volume, model = target
    write_tum(tmp_path / "gt.tum", t, gt)
    write_tum(tmp_path / "est.tum", t, est)
    origin = ate(gt, est, t, t, align_origin=True)
    np.testing.assert_allclose(origin["rot_deg"][:20], 0.0, atol=1e-5)
    np.testing.assert_allclose(origin["rot_deg"][20:], 10.0, atol=1e-5)
    assert origin["rmse_deg"] == pytest.approx(10.0 * np.sqrt(0.5), abs=1e-5)
    theirs = evo_numbers(tmp_path / "gt.tum", tmp_path / "est.tum", align_origin=True)
    assert origin["rmse_mm"] == pytest.approx(theirs["ate_mm"], rel=1e-6)
    assert origin["rmse_deg"] == pytest.approx(theirs["ate_deg"], rel=1e-6)
    assert ate(gt, est, t, t)["rmse_mm"] < origin["rmse_mm"]


def test_known_rotation_noise_gives_known_rmse():
    """Each estimate rotated by exactly 2 degrees about its own origin: positions are untouched, so
    the alignment is the true offset and the rotation ATE is 2 degrees, the translation ATE 0."""
    t, gt = sweep()
    rng = np.random.default_rng(5)
    offset = se3.from_rotvec_deg([0, 40, 0], [5.0, 5.0, 5.0])
    axes = rng.normal(size=(len(t), 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    est = np.stack([offset @ T @ se3.from_rotvec_deg(2.0 * a) for T, a in zip(gt, axes)])
    a = ate(gt, est, t, t)
    assert a["rmse_deg"] == pytest.approx(2.0, abs=1e-6)
    assert a["rmse_mm"] < 1e-6


def test_known_translation_noise_without_alignment():
    t, gt = sweep()
    shifts = np.zeros((len(t), 3))
    shifts[:, 2] = 0.7 * np.where(np.arange(len(t)) % 2, 1.0, -1.0)
    est = gt.copy()
    est[:, :3, 3] += shifts
    assert ate(gt, est, align=False)["rmse_mm"] == pytest.approx(0.7, abs=1e-9)


def test_umeyama_recovers_a_rotation_and_translation():
    rng = np.random.default_rng(0)
    src = rng.normal(size=(30, 3)) * 20
    T = se3.from_rotvec_deg([10, -170, 33], [1, 2, 3])
    np.testing.assert_allclose(umeyama_rigid(src, se3.apply(T, src)), T, atol=1e-9)


def test_association_picks_nearest_within_max_diff():
    i_ref, i_est = associate([0.0, 0.1, 0.2, 0.3], [0.095, 0.205, 0.5], max_diff_s=0.01)
    assert i_ref.tolist() == [1, 2] and i_est.tolist() == [0, 1]


def test_no_match_is_an_input_error():
    t, gt = sweep(5)
    with pytest.raises(InputError, match="matches"):
        ate(gt, gt, t, t + 100.0)
    with pytest.raises(InputError, match="4, 4"):
        ate(gt[:, :3], gt)
    with pytest.raises(InputError, match="one to one"):
        ate(gt, gt[:3])
    with pytest.raises(InputError, match="neither"):
        rpe(gt, gt, t, None)


def test_evo_ape_command_line_prints_our_rmse(tmp_path):
    """`evo_ape tum gt.tum est.tum --align [-r angle_deg]` prints ate_rmse_mm / ate_rmse_deg."""
    import re
    import subprocess
    import sys
    from pathlib import Path

    exe = Path(sys.executable).with_name("evo_ape")
    if not exe.exists():
        pytest.skip("evo_ape is not installed beside this Python")
    t, gt = sweep(20)
    rng = np.random.default_rng(1)
    est = np.stack([se3.from_rotvec_deg([0, 30, 0], [5, 0, 0]) @ T @ se3.from_rotvec_deg(rng.normal(0, 1, 3),
                                                                                            rng.normal(0, 0.5, 3))
                    for T in gt])
    write_tum(tmp_path / "gt.tum", t, gt)
    write_tum(tmp_path / "est.tum", t, est)
    ours = ate(*[read_tum(tmp_path / n)[1] for n in ("gt.tum", "est.tum")])
    for extra, key in (([], "rmse_mm"), (["-r", "angle_deg"], "rmse_deg")):
        out = subprocess.run([str(exe), "tum", str(tmp_path / "gt.tum"), str(tmp_path / "est.tum"), "--align", *extra,
                              "--no_warnings"], capture_output=True, text=True, timeout=120).stdout
        printed = float(re.search(r"rmse\s+([0-9.eE+-]+)", out).group(1))
        assert printed == pytest.approx(ours[key], rel=1e-5)
