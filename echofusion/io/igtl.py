"""OpenIGTLink messages (pyigtl) <-> volumes and poses: the one place where their geometry is converted.

An IMAGE message carries its voxels as (k, j, i) = (Z, Y, X) and a 4x4 ``ijk_to_world`` matrix
(columns: the i, j, k axes scaled by the spacing, mm; last column: the position of voxel (0, 0, 0))
in the world frame the message names: RAS (what 3D Slicer and PLUS send) or LPS. EchoFusion's
volume frame is ITK's LPS (:mod:`echofusion.io.volume`), so

    T_lps_from_ijk = LPS_FROM_RAS @ T_ras_from_ijk        (LPS_FROM_RAS = diag(-1, -1, 1, 1))

and the volume's spacing is the columns' lengths, its direction the normalised columns, its origin
the last column. Poses go back the other way: a pose between two LPS frames ``T`` is
``LPS_FROM_RAS @ T @ LPS_FROM_RAS`` between the matching RAS frames
(:func:`echofusion.io.slicer.ras_from_lps`), which is what Slicer's transform nodes hold.

The messages a live run sends (:func:`transform_message`, :func:`status_message`) are described
in docs/live.md.
"""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError, MissingDependencyError
from echofusion.io.slicer import LPS_FROM_RAS, ras_from_lps
from echofusion.io.volume import ORTHONORMAL_TOLERANCE, Volume

WORLDS = ("ras", "lps")
INSTALL = "pip install 'echofusion[live]' (or: pip install pyigtl)"


def pyigtl():
    """The pyigtl module (imported on first use), or a :class:`MissingDependencyError` saying how to install it."""
    try:
        import pyigtl as module
    except ImportError:
        raise MissingDependencyError(f"OpenIGTLink needs the pyigtl package: {INSTALL}") from None
    return module


def _lps_from(world: str) -> np.ndarray:
    if world not in WORLDS:
        raise InputError(f"unknown world coordinate system {world!r} (ras or lps)")
    return LPS_FROM_RAS if world == "ras" else np.eye(4)


def volume_from_image(voxels_kji: np.ndarray, ijk_to_world: np.ndarray, world: str = "ras",
                      where: str = "IMAGE message") -> Volume:
    """A :class:`Volume` (LPS) from an IMAGE message's voxels (K, J, I) or (K, J, I, C) (colour
    images: the mean of the first three components) and its ``ijk_to_world`` 4x4 in ``world``."""
    voxels = np.asarray(voxels_kji)
    if voxels.ndim == 4:
        voxels = voxels.astype(np.float32)[..., :3].mean(axis=-1)
    if voxels.ndim != 3 or min(voxels.shape) < 2:
        raise InputError(f"{where}: expected a 3D image, got voxels of shape {voxels.shape}")
    if np.issubdtype(voxels.dtype, np.floating) and not np.all(np.isfinite(voxels)):
        raise InputError(f"{where}: the image contains NaN or infinite values")
    T = _lps_from(world) @ np.asarray(ijk_to_world, np.float64).reshape(4, 4)
    spacing_xyz = np.linalg.norm(T[:3, :3], axis=0)
    if not np.all(spacing_xyz > 0) or not np.all(np.isfinite(T)):
        raise InputError(f"{where}: the ijk-to-world matrix has a zero or non-finite axis")
    direction = T[:3, :3] / spacing_xyz
    if not np.allclose(direction.T @ direction, np.eye(3), atol=ORTHONORMAL_TOLERANCE):
        raise InputError(f"{where}: the image axes are not orthogonal (a sheared grid)")
    return Volume(np.ascontiguousarray(voxels), spacing_zyx_mm=tuple(spacing_xyz[::-1]),
                  origin_xyz_mm=tuple(T[:3, 3]), direction=direction)


def ijk_to_world(volume: Volume, world: str = "ras") -> np.ndarray:
    """The ``ijk_to_world`` 4x4 of ``volume`` in ``world`` (the inverse of :func:`volume_from_image`)."""
    return _lps_from(world) @ volume.T_volume_from_index()   # diag(-1, -1, 1, 1) is its own inverse


def volume_from_message(message) -> Volume:
    """The :class:`Volume` of a pyigtl ``ImageMessage``."""
    return volume_from_image(message.image, message.ijk_to_world_matrix, message.world_coordinate_system,
                             where=f"IMAGE message '{message.device_name}'")


def image_message(volume: Volume, device_name: str = "Image", timestamp: float | None = None):
    """A pyigtl ``ImageMessage`` of ``volume`` in RAS, as Slicer and PLUS send them (what a test or
    a replay sends to ``run --igtl``)."""
    return pyigtl().ImageMessage(np.ascontiguousarray(volume.array), ijk_to_world_matrix=ijk_to_world(volume, "ras"),
                                 world_coordinate_system="ras", timestamp=timestamp, device_name=device_name)


def transform_message(T_lps: np.ndarray, device_name: str, timestamp: float | None = None):
    """A pyigtl ``TransformMessage`` holding the LPS pose ``T_lps`` (4x4, mm) in RAS (Slicer's frame)."""
    return pyigtl().TransformMessage(ras_from_lps(T_lps), timestamp=timestamp, device_name=device_name)


def pose_from_transform_message(message) -> np.ndarray:
    """The LPS pose (4x4 float64, mm) a ``TransformMessage`` holds in RAS."""
    return ras_from_lps(np.asarray(message.matrix, np.float64))


def status_message(text: str, device_name: str, timestamp: float | None = None):
    """A pyigtl ``StringMessage``."""
    return pyigtl().StringMessage(text, timestamp=timestamp, device_name=device_name)
