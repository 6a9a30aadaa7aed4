"""Rigid transforms as 4x4 float64 matrices ``T_dst_from_src`` (mm), and conversions.

Quaternions follow the TUM order ``(qx, qy, qz, qw)`` (scalar last), as in scipy.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation


def make_pose(rotation: np.ndarray | None = None, translation_mm=None) -> np.ndarray:
    """4x4 pose from a 3x3 rotation and a translation (mm). Missing parts are identity/zero."""
    T = np.eye(4)
    if rotation is not None:
        T[:3, :3] = np.asarray(rotation, dtype=np.float64)
    if translation_mm is not None:
        T[:3, 3] = np.asarray(translation_mm, dtype=np.float64)
    return T


def invert(T: np.ndarray) -> np.ndarray:
    """Inverse of a rigid 4x4 pose: ``T_b_from_a`` from ``T_a_from_b``."""
    T = np.asarray(T, dtype=np.float64)
    R = T[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


def apply(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Map (N, 3) points (or one (3,) point) with pose ``T``."""
    points = np.asarray(points, dtype=np.float64)
    return points @ T[:3, :3].T + T[:3, 3]


def is_rotation(R: np.ndarray, atol: float = 1e-6) -> bool:
    """True when ``R`` is a proper rotation (orthonormal, determinant +1)."""
    R = np.asarray(R, dtype=np.float64)
    return bool(np.allclose(R.T @ R, np.eye(3), atol=atol) and abs(np.linalg.det(R) - 1.0) < atol)


def is_pose(T: np.ndarray, atol: float = 1e-6) -> bool:
    """True when ``T`` is a 4x4 rigid transform with a proper rotation and last row (0, 0, 0, 1)."""
    T = np.asarray(T)
    return T.shape == (4, 4) and is_rotation(T[:3, :3], atol) and np.allclose(T[3], [0, 0, 0, 1], atol=atol)


def orthonormalised(T: np.ndarray) -> np.ndarray:
    """``T`` (4x4) with its rotation replaced by the nearest proper rotation (SVD, Frobenius norm)
    and its last row by (0, 0, 0, 1). Poses composed from other poses lose orthonormality by
    rounding, and ``invert`` (which transposes) amplifies that loss: a chain of constant-velocity
    predictions grows it about 2.4x per frame."""
    T = np.asarray(T, dtype=np.float64)
    U, _, Vt = np.linalg.svd(T[:3, :3])
    if np.linalg.det(U @ Vt) < 0:
        U[:, -1] = -U[:, -1]
    return make_pose(U @ Vt, T[:3, 3])


def from_tum(translation_mm, quaternion_xyzw) -> np.ndarray:
    """Pose from a TUM translation (mm) and quaternion ``(qx, qy, qz, qw)``."""
    q = np.asarray(quaternion_xyzw, dtype=np.float64)
    return make_pose(Rotation.from_quat(q / np.linalg.norm(q)).as_matrix(), translation_mm)


def to_tum(T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """TUM translation (mm) and quaternion ``(qx, qy, qz, qw)`` with ``qw >= 0`` of a pose."""
    q = Rotation.from_matrix(np.asarray(T)[:3, :3]).as_quat()
    if q[3] < 0:
        q = -q
    return np.asarray(T)[:3, 3].copy(), q


def from_rotvec_deg(rotvec_deg, translation_mm=None) -> np.ndarray:
    """Pose from a rotation vector in degrees (axis * angle) and a translation (mm)."""
    return make_pose(Rotation.from_rotvec(np.deg2rad(np.asarray(rotvec_deg, float))).as_matrix(), translation_mm)


def rotation_angle_deg(T: np.ndarray) -> float:
    """Angle of the rotation part of a pose (or 3x3 matrix), in degrees, in [0, 180]."""
    R = np.asarray(T)[:3, :3]
    cos = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    return float(np.degrees(np.arccos(cos)))


def translation_norm_mm(T: np.ndarray) -> float:
    """Length of the translation part of a pose, mm."""
    return float(np.linalg.norm(np.asarray(T)[:3, 3]))


def look_at(position_mm, target_mm, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """``T_world_from_camera`` of a camera at ``position_mm`` whose +z axis points at ``target_mm``.

    Camera axes follow the pinhole convention: x right, y down, z forward.
    """
    position = np.asarray(position_mm, float)
    z = np.asarray(target_mm, float) - position
    z /= np.linalg.norm(z)
    up = np.asarray(up, float)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-9:
        x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return make_pose(np.stack([x, y, z], axis=1), position)
