"""Relocalisation: find the pose of a frame against the kept model after a tracking loss.

Candidates (``T_model_from_camera``): the last good poses, a constant-velocity prediction, and
rotations sampled about the last pose (about the centre of the live surface placed with that pose,
so the camera swings around the target as a probe does). Each candidate is screened by ICP on
images ``screen_downsample`` times smaller; the best few are refined at full size and accepted only
when the residual test of :mod:`echofusion.slam.loss` passes (no pose-jump gate: a jump is what is
being recovered from).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.geometry import se3
from echofusion.slam.config import LossConfig, RelocaliseConfig
from echofusion.slam.engine import OdometryFailed, TSDFEngine, downsample_depth, scaled_intrinsics
from echofusion.slam.loss import AlignmentCheck, alignment_residual, residual_ok


@dataclasses.dataclass
class Relocalisation:
    """``T_model_from_camera`` when found (else None), the residual check of the accepted (or best)
    candidate and how many candidates were tried."""

    T_model_from_camera: np.ndarray | None
    check: AlignmentCheck | None
    candidates: int


def surface_centre_camera(depth_mm: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Centroid (3,) of the valid pixels' points in the camera frame (mm)."""
    v, u = np.nonzero(depth_mm > 0)
    z = depth_mm[v, u].astype(np.float64)
    return np.array([np.mean((u - K[0, 2]) / K[0, 0] * z), np.mean((v - K[1, 2]) / K[1, 1] * z), np.mean(z)])


def candidate_poses(good_poses: list[np.ndarray], centre_model_mm: np.ndarray,
                    config: RelocaliseConfig) -> list[np.ndarray]:
    """Candidate ``T_model_from_camera``: last good poses (newest first), the constant-velocity
    prediction and rotations of the newest pose about ``centre_model_mm`` by ``rotation_steps_deg``
    about each model axis, both signs."""
    if not good_poses:
        return []
    last = good_poses[-1]
    candidates = [last]
    if len(good_poses) >= 2:
        velocity = se3.invert(good_poses[-2]) @ last
        candidates.append(last @ velocity)
    candidates += list(reversed(good_poses[-config.history:-1]))
    to_centre = se3.make_pose(None, centre_model_mm)
    from_centre = se3.make_pose(None, -np.asarray(centre_model_mm, float))
    for step in config.rotation_steps_deg:
        for axis in range(3):
            for sign in (1.0, -1.0):
                rotvec = np.zeros(3)
                rotvec[axis] = sign * step
                candidates.append(to_centre @ se3.from_rotvec_deg(rotvec) @ from_centre @ last)
    return candidates


def relocalise(engine: TSDFEngine, live_depth_mm: np.ndarray, good_poses: list[np.ndarray],
               loss: LossConfig, config: RelocaliseConfig) -> Relocalisation:
    """Search the pose of ``live_depth_mm`` (H, W, mm) in ``engine``'s model; see the module doc."""
    if engine.frames_integrated == 0 or not good_poses:
        return Relocalisation(None, None, 0)
    K = engine.K
    f = max(1, int(config.screen_downsample))
    K_small = scaled_intrinsics(K, f)
    live_small = downsample_depth(live_depth_mm, f)
    h_small, w_small = live_small.shape
    centre_model = se3.apply(good_poses[-1], surface_centre_camera(live_depth_mm, K))
    candidates = candidate_poses(good_poses, centre_model, config)
    screened = []
    for T in candidates:
        reference = engine.render(T, K_small, w_small, h_small)
        if np.count_nonzero(reference) < 16:
            continue
        try:
            odo = engine.odometry(live_small, reference, K=K_small)
        except OdometryFailed:
            continue
        check = alignment_residual(live_small, reference, K_small, odo.T_reference_from_live,
                                   loss.inlier_mm * 2.0, stride=1)
        screened.append((check.inlier_ratio * check.overlap, T @ odo.T_reference_from_live))
    screened.sort(key=lambda item: -item[0])
    best_check = None
    for _, T in screened[:config.keep_best]:
        reference = engine.render(T)
        try:
            odo = engine.odometry(live_depth_mm, reference)
        except OdometryFailed:
            continue
        check = alignment_residual(live_depth_mm, reference, K, odo.T_reference_from_live, loss.inlier_mm)
        if best_check is None or check.inlier_ratio > best_check.inlier_ratio:
            best_check = check
        ok, _ = residual_ok(check, loss)
        if ok:
            return Relocalisation(T @ odo.T_reference_from_live, check, len(candidates))
    return Relocalisation(None, best_check, len(candidates))
