"""Our own tracking-loss detector (Open3D's fitness cannot tell a wrong alignment from a right one).

A frame is judged on plain data: the live depth image, the model depth image it was aligned to
(raycast at the reference pose) and the alignment ``T_reference_from_live``. Gates:

* too little valid depth (the target is not seen);
* ICP failure (Open3D's singular system; reported by the tracker);
* overlap: too few live pixels land on model surface after alignment;
* residual/inlier test: the live points, moved into the reference camera and projected, must lie
  within ``inlier_mm`` (z-depth) of the model surface for most overlapping pixels, with a small median;
* pose jump: the motion between consecutive frames must stay below ``max_jump_deg`` / ``max_jump_mm``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.geometry import se3
from echofusion.slam.config import LossConfig


@dataclasses.dataclass
class AlignmentCheck:
    """Result of :func:`alignment_residual`: fractions in [0, 1], residual in mm."""

    live_pixels: int
    overlap: float              # sampled live pixels that land on model surface / sampled live pixels
    inlier_ratio: float         # residual below inlier_mm / overlapping pixels
    median_residual_mm: float   # median |z_live - z_model| over overlapping pixels

    def to_json(self) -> dict:
        return {k: (float(v) if isinstance(v, float) else v) for k, v in dataclasses.asdict(self).items()}


def valid_depth_ok(depth_mm: np.ndarray, config: LossConfig) -> bool:
    """Enough valid depth pixels (> 0) for tracking: the target is seen."""
    n = int(np.count_nonzero(np.asarray(depth_mm) > 0))
    return n >= config.min_valid_pixels and n >= config.min_valid_fraction * np.asarray(depth_mm).size


def alignment_residual(live_depth_mm: np.ndarray, reference_depth_mm: np.ndarray, K: np.ndarray,
                       T_reference_from_live: np.ndarray, inlier_mm: float, stride: int = 2,
                       K_reference: np.ndarray | None = None) -> AlignmentCheck:
    """Compare a live (H, W) depth image (mm) with a reference (model) depth image after alignment.

    Live pixels (every ``stride``-th) are back-projected with ``K`` (pixel (u, v) -> K^-1 [u, v, 1] z),
    moved by ``T_reference_from_live`` (mm) and projected into the reference image (``K_reference``,
    default ``K``); the residual is the z-depth difference to the reference surface at the nearest pixel.
    """
    live = np.asarray(live_depth_mm, np.float32)[::stride, ::stride]
    ref = np.asarray(reference_depth_mm, np.float32)
    Kr = np.asarray(K if K_reference is None else K_reference, np.float64)
    v, u = np.nonzero(live > 0)
    n = len(v)
    if n == 0:
        return AlignmentCheck(0, 0.0, 0.0, float("inf"))
    z = live[v, u].astype(np.float64)
    u = u * stride
    v = v * stride
    K = np.asarray(K, np.float64)
    points = np.stack([(u - K[0, 2]) / K[0, 0] * z, (v - K[1, 2]) / K[1, 1] * z, z], axis=1)
    p = se3.apply(T_reference_from_live, points)
    front = p[:, 2] > 1e-6
    pu = np.full(n, -1, np.int64)
    pv = np.full(n, -1, np.int64)
    pu[front] = np.rint(Kr[0, 0] * p[front, 0] / p[front, 2] + Kr[0, 2]).astype(np.int64)
    pv[front] = np.rint(Kr[1, 1] * p[front, 1] / p[front, 2] + Kr[1, 2]).astype(np.int64)
    inside = front & (pu >= 0) & (pv >= 0) & (pu < ref.shape[1]) & (pv < ref.shape[0])
    z_ref = np.zeros(n)
    z_ref[inside] = ref[pv[inside], pu[inside]]
    overlapping = inside & (z_ref > 0)
    m = int(np.count_nonzero(overlapping))
    if m == 0:
        return AlignmentCheck(n, 0.0, 0.0, float("inf"))
    residual = np.abs(p[overlapping, 2] - z_ref[overlapping])
    return AlignmentCheck(n, m / n, float(np.mean(residual < inlier_mm)), float(np.median(residual)))


def threshold_gate(overlap: float, inlier_ratio: float, median_mm: float, min_overlap: float,
                   min_inlier_ratio: float, max_median_mm: float, what: str = "") -> tuple[bool, str]:
    """The residual gate shared by the depth and the label alignments: overlap, inlier ratio and
    median residual (mm) against their bounds, ``(ok, reason)``; ``what`` prefixes the reason."""
    if overlap < min_overlap:
        return False, f"{what}overlap {overlap:.2f} < {min_overlap}"
    if inlier_ratio < min_inlier_ratio:
        return False, f"{what}inliers {inlier_ratio:.2f} < {min_inlier_ratio}"
    if median_mm > max_median_mm:
        return False, f"{what}median residual {median_mm:.2f} mm > {max_median_mm} mm"
    return True, ""


def residual_ok(check: AlignmentCheck, config: LossConfig) -> tuple[bool, str]:
    """The residual/inlier gate of a depth alignment: ``(ok, reason)``."""
    return threshold_gate(check.overlap, check.inlier_ratio, check.median_residual_mm, config.min_overlap,
                          config.min_inlier_ratio, config.max_median_residual_mm)


def jump_ok(T_previous_from_current: np.ndarray, config: LossConfig) -> tuple[bool, str]:
    """The pose-jump gate on the motion between consecutive frames: ``(ok, reason)``."""
    angle = se3.rotation_angle_deg(T_previous_from_current)
    shift = se3.translation_norm_mm(T_previous_from_current)
    if angle > config.max_jump_deg:
        return False, f"pose jump {angle:.1f} deg > {config.max_jump_deg}"
    if shift > config.max_jump_mm:
        return False, f"pose jump {shift:.1f} mm > {config.max_jump_mm}"
    return True, ""
