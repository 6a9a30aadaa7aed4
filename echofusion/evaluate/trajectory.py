"""Trajectory errors, computed as evo computes them (``evo_ape tum REF EST --align``, ``evo_rpe``).

* Association: nearest timestamps within ``max_diff_s``, driven by the trajectory with fewer poses
  (evo's ``sync.associate_trajectories``).
* Alignment: Umeyama's least-squares rigid fit (no scale) of the estimated positions onto the
  reference positions, applied to the estimated poses on the left (evo's ``--align``); or the
  first associated pose of the estimate placed on the reference's (evo's ``--align_origin``),
  which shows what a least-squares fit hides: a constant offset the tracker took on half way
  (a wrong relocalisation) is shared out over the whole trajectory by Umeyama, not by this.
* ATE: RMSE over frames of the translation error (mm) and of the rotation angle (degrees) of
  ``inv(T_ref) @ T_est_aligned``.
* RPE: for consecutive associated pairs (delta 1 frame), ``E = inv(inv(Q_i) Q_j) @ inv(P_i) P_j``;
  translation norm (mm) and rotation angle (degrees) per pair.

Poses are 4x4 ``T_dst_from_src`` with positions in mm: the reference is ``T_target_from_volume``,
the estimate ``T_model_from_volume``; the alignment is ``T_target_from_model``.
"""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3

DEFAULT_MAX_DIFF_S = 0.01


def _check_poses(poses, name: str) -> np.ndarray:
    P = np.asarray(poses, dtype=np.float64)
    if P.ndim != 3 or P.shape[1:] != (4, 4):
        raise InputError(f"{name}: expected (N, 4, 4) poses, got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise InputError(f"{name}: poses contain NaN or infinite values")
    return P


def associate(times_ref_s, times_est_s, max_diff_s: float = DEFAULT_MAX_DIFF_S) -> tuple[np.ndarray, np.ndarray]:
    """Indices ``(i_ref, i_est)`` of associated poses: for each stamp of the shorter list, the
    nearest stamp of the longer within ``max_diff_s`` (ties go to the earlier stamp), as evo does."""
    a, b = np.asarray(times_ref_s, float), np.asarray(times_est_s, float)
    swap = len(b) < len(a)
    short, long_ = (b, a) if swap else (a, b)
    i_short, i_long = [], []
    if len(long_) and len(short):
        order = np.argsort(long_, kind="stable")
        sorted_long = long_[order]
        for i, t in enumerate(short):
            k = int(np.searchsorted(sorted_long, t, side="right"))
            cands = [c for c in (k - 1, k) if 0 <= c < len(sorted_long)]
            best = min(cands, key=lambda c: (abs(sorted_long[c] - t), c))
            if abs(sorted_long[best] - t) <= max_diff_s:
                i_short.append(i)
                i_long.append(int(order[best]))
    i_short, i_long = np.array(i_short, int), np.array(i_long, int)
    return (i_long, i_short) if swap else (i_short, i_long)


def umeyama_rigid(source_xyz: np.ndarray, target_xyz: np.ndarray) -> np.ndarray:
    """4x4 rigid ``T`` minimising ``sum |T(source) - target|^2`` (Umeyama 1991, no scale).

    source_xyz, target_xyz: (N, 3) corresponding points (mm). A single point gives a translation.
    """
    src = np.asarray(source_xyz, float)
    dst = np.asarray(target_xyz, float)
    if src.shape != dst.shape or src.ndim != 2 or src.shape[1] != 3 or len(src) == 0:
        raise InputError("umeyama_rigid needs two (N, 3) arrays of equal shape with N >= 1")
    mu_s, mu_d = src.mean(axis=0), dst.mean(axis=0)
    cov = (dst - mu_d).T @ (src - mu_s) / len(src)
    U, _, Vt = np.linalg.svd(cov)
    S = np.eye(3)
    if np.linalg.det(U) * np.linalg.det(Vt) < 0:
        S[2, 2] = -1.0
    R = U @ S @ Vt
    return se3.make_pose(R, mu_d - R @ mu_s)


def _angles_deg(R: np.ndarray) -> np.ndarray:
    """Rotation angles (degrees) of (N, 3, 3) rotations, as evo's ``so3_log_angle``."""
    from scipy.spatial.transform import Rotation

    return np.degrees(np.linalg.norm(Rotation.from_matrix(R).as_rotvec(), axis=1))


def _rmse(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if len(x) else float("nan")


def _pairs(P_ref, P_est, times_ref_s, times_est_s, max_diff_s: float):
    """Associated indices and the reference times: by timestamp, or one to one without times."""
    if times_ref_s is None and times_est_s is None:
        if len(P_ref) != len(P_est):
            raise InputError(f"without timestamps the trajectories must pair one to one "
                             f"({len(P_ref)} vs {len(P_est)} poses)")
        idx = np.arange(len(P_ref))
        return idx, idx, idx.astype(float)
    if times_ref_s is None or times_est_s is None:
        raise InputError("give the timestamps of both trajectories, or of neither")
    times_ref_s = np.asarray(times_ref_s, float)
    if len(times_ref_s) != len(P_ref) or len(np.asarray(times_est_s)) != len(P_est):
        raise InputError("each trajectory needs one timestamp per pose")
    i_ref, i_est = associate(times_ref_s, times_est_s, max_diff_s)
    return i_ref, i_est, times_ref_s


def ate(T_ref, T_est, times_ref_s=None, times_est_s=None, align: bool = True,
        max_diff_s: float = DEFAULT_MAX_DIFF_S, align_origin: bool = False) -> dict:
    """Absolute trajectory error after rigid alignment (``evo_ape tum REF EST --align``; with
    ``align_origin``, ``--align_origin``: the first associated poses made equal, ``align`` unused).

    T_ref: (N, 4, 4) reference poses (e.g. ``T_target_from_volume``); T_est: (M, 4, 4) estimates
    (``T_model_from_volume``); times_ref_s (N,) / times_est_s (M,): their timestamps, used to
    associate the poses (None for both: the poses pair one to one, N == M). ``times_s`` of the
    result are the reference times (the pose indices without timestamps). Returns ``rmse_mm``, ``rmse_deg``, ``mean_mm``, ``median_mm``,
    ``max_mm``, per-frame ``trans_mm`` / ``rot_deg`` / ``times_s``, ``matched`` and
    ``T_ref_from_est`` (the alignment, 4x4 list; e.g. ``T_target_from_model``).
    """
    P_ref, P_est = _check_poses(T_ref, "reference"), _check_poses(T_est, "estimate")
    i_ref, i_est, times_ref_s = _pairs(P_ref, P_est, times_ref_s, times_est_s, max_diff_s)
    if len(i_ref) == 0:
        raise InputError("no pose of the estimate matches a reference timestamp")
    ref, est = P_ref[i_ref], P_est[i_est]
    if align_origin:
        A = ref[0] @ se3.invert(est[0])
    else:
        A = umeyama_rigid(est[:, :3, 3], ref[:, :3, 3]) if align else np.eye(4)
    aligned = A[None] @ est
    E = np.linalg.inv(ref) @ aligned
    trans = np.linalg.norm(E[:, :3, 3], axis=1)
    rot = _angles_deg(E[:, :3, :3])
    return {"rmse_mm": _rmse(trans), "rmse_deg": _rmse(rot), "mean_mm": float(trans.mean()),
            "median_mm": float(np.median(trans)), "max_mm": float(trans.max()),
            "trans_mm": trans.tolist(), "rot_deg": rot.tolist(),
            "times_s": times_ref_s[i_ref].tolist(), "matched": int(len(i_ref)),
            "T_ref_from_est": A.tolist()}


def rpe(T_ref, T_est, times_ref_s=None, times_est_s=None, delta: int = 1,
        max_diff_s: float = DEFAULT_MAX_DIFF_S) -> dict:
    """Relative pose error between associated poses ``delta`` frames apart (``evo_rpe --delta``,
    frames of the associated list, consecutive pairs ``(0, d), (d, 2d), ...`` as evo forms them);
    arguments as :func:`ate`. Returns ``rmse_mm``, ``rmse_deg``, ``mean_mm``, ``mean_deg``
    and per-pair ``trans_mm`` / ``rot_deg`` / ``times_s`` (time of the second pose of each pair)."""
    P_ref, P_est = _check_poses(T_ref, "reference"), _check_poses(T_est, "estimate")
    i_ref, i_est, times_ref_s = _pairs(P_ref, P_est, times_ref_s, times_est_s, max_diff_s)
    if delta < 1:
        raise InputError(f"RPE delta must be >= 1 frame, got {delta}")
    ids = np.arange(0, len(i_ref), delta)  # evo: consecutive pairs of every delta-th pose
    first, second = ids[:-1], ids[1:]
    ref, est = P_ref[i_ref], P_est[i_est]
    if len(first) == 0:
        empty: list = []
        return {"rmse_mm": float("nan"), "rmse_deg": float("nan"), "mean_mm": float("nan"),
                "mean_deg": float("nan"), "trans_mm": empty, "rot_deg": empty, "times_s": empty, "pairs": 0}
    Q_rel = np.linalg.inv(ref[first]) @ ref[second]
    P_rel = np.linalg.inv(est[first]) @ est[second]
    E = np.linalg.inv(Q_rel) @ P_rel
    trans = np.linalg.norm(E[:, :3, 3], axis=1)
    rot = _angles_deg(E[:, :3, :3])
    return {"rmse_mm": _rmse(trans), "rmse_deg": _rmse(rot), "mean_mm": float(trans.mean()),
            "mean_deg": float(rot.mean()), "trans_mm": trans.tolist(), "rot_deg": rot.tolist(),
            "times_s": times_ref_s[i_ref][second].tolist(), "pairs": int(len(trans))}
