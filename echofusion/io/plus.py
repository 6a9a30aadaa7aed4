"""PLUS toolkit tracked sequences (``.igs.mha``): 2D (or 3D) frames with per-frame transforms.

A PLUS sequence file is a MetaImage whose last axis lists the frames; each frame ``k`` has header
fields ``Seq_FrameKKKK_<From>To<To>Transform`` (4x4, row-major, mm), their ``...TransformStatus``
and ``Seq_FrameKKKK_Timestamp``. The Image-to-Probe calibration comes from a PLUS configuration
XML (``CoordinateDefinitions/Transform From="Image" To="Probe"``). The pose of each frame's image
in the reference frame is ``T_reference_from_image = inv(ReferenceToTracker) @ ProbeToTracker @
ImageToProbe``, where the image frame is in pixels (x = column, y = row, z = 0 on the frame).

Each frame is returned as a :class:`Volume` one voxel thick whose grid is its exact place in the
reference frame: spacing = the calibration's pixel size (mm), direction = the calibrated image axes
(unit length; the calibration is not exactly orthogonal, so neither is the direction), origin = the
first pixel's centre. Its pose ``T_reference_from_volume`` is therefore the identity.
"""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError
from echofusion.io.volume import Volume, read_sitk_image


@dataclasses.dataclass
class PlusConfig:
    """What EchoFusion uses of a PLUS configuration: calibration and reconstruction settings."""

    T_probe_from_image: np.ndarray  # 4x4 affine, image pixels -> probe mm
    output_spacing_mm: tuple[float, float, float] | None = None  # (x, y, z)
    compounding_mode: str | None = None  # MEAN | MAXIMUM | LATEST
    interpolation: str | None = None  # LINEAR | NEAREST_NEIGHBOR
    clip_origin_px: tuple[int, int] | None = None
    clip_size_px: tuple[int, int] | None = None


@dataclasses.dataclass
class PlusSequence:
    """Frames of a PLUS tracked sequence as thin volumes whose grids lie in the reference frame.

    The calibration is affine (scale and a little shear), so each volume's grid (origin, spacing,
    direction) carries the exact Image-to-Reference map and ``T_reference_from_volume`` is the
    identity for every frame; SimpleITK resamples such grids exactly.
    """

    volumes: list[Volume]
    times_s: np.ndarray  # (N,)
    T_reference_from_volume: np.ndarray  # (N, 4, 4): identity (the grids are in the reference frame)
    frame_numbers: list[int]  # frame numbers in the file (frames with a bad status are dropped)
    orthogonality_error: float  # max |A^T A - I| of the calibrated axes scaled to unit length


def _matrix(text: str, where: str) -> np.ndarray:
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        raise InputError(f"{where}: not a 4x4 matrix") from None
    if len(values) != 16 or not np.all(np.isfinite(values)):
        raise InputError(f"{where}: expected 16 finite numbers, got {len(values)}")
    return np.array(values).reshape(4, 4)


def read_plus_config(path: str | Path) -> PlusConfig:
    """Read the Image-to-Probe calibration and the VolumeReconstruction settings of a PLUS XML."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such PLUS configuration file: {path}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path} is not valid XML: {exc}") from None
    T = None
    for node in root.iter("Transform"):
        if node.get("From") == "Image" and node.get("To") == "Probe":
            T = _matrix(node.get("Matrix", ""), f"{path} Image-to-Probe")
        elif node.get("From") == "Probe" and node.get("To") == "Image" and T is None:
            try:
                T = np.linalg.inv(_matrix(node.get("Matrix", ""), f"{path} Probe-to-Image"))
            except np.linalg.LinAlgError:
                raise InputError(f"{path}: the Probe-to-Image transform is singular") from None
    if T is None:
        raise InputError(f"{path} has no Image-to-Probe transform in CoordinateDefinitions")
    rec = next(root.iter("VolumeReconstruction"), None)

    def numbers(key, kind=float):
        if rec is None or rec.get(key) is None:
            return None
        try:
            return tuple(kind(float(v)) for v in rec.get(key).split())
        except ValueError:
            raise InputError(f"{path}: VolumeReconstruction {key}={rec.get(key)!r} is not a list of numbers") from None

    return PlusConfig(T_probe_from_image=T, output_spacing_mm=numbers("OutputSpacing"),
                      compounding_mode=rec.get("CompoundingMode") if rec is not None else None,
                      interpolation=rec.get("Interpolation") if rec is not None else None,
                      clip_origin_px=numbers("ClipRectangleOrigin", int), clip_size_px=numbers("ClipRectangleSize", int))


def _orthogonality_error(R: np.ndarray) -> float:
    return float(np.abs(R.T @ R - np.eye(3)).max())


def _thin_volume(frame: np.ndarray, T_reference_from_image: np.ndarray, scale_xyz: np.ndarray, shrink: int,
                 slab_thickness_mm: float) -> Volume:
    """A (1, rows, columns) volume whose grid is the frame's exact (affine) place in the reference
    frame: spacing = pixel size (mm), direction = the calibrated axes (unit length, as calibrated,
    not forced orthogonal), origin = the first (shrunk) pixel's centre."""
    axes = T_reference_from_image[:3, :3] / scale_xyz  # unit columns
    centre_px = np.array([(shrink - 1) / 2.0, (shrink - 1) / 2.0, 0.0, 1.0])
    origin = (T_reference_from_image @ centre_px)[:3]
    spacing_zyx = (slab_thickness_mm, scale_xyz[1] * shrink, scale_xyz[0] * shrink)
    return Volume(frame[None], spacing_zyx, tuple(origin), axes)


def _field(image: sitk.Image, key: str) -> str | None:
    return image.GetMetaData(key) if image.HasMetaDataKey(key) else None


def read_plus_sequence(path: str | Path, T_probe_from_image: np.ndarray, slab_thickness_mm: float = 0.5,
                       reference: str = "Reference", tool: str = "Probe", shrink: int = 1) -> PlusSequence:
    """Read a PLUS ``.igs.mha`` / ``.seq.mha``: frames as thin volumes placed in the reference frame.

    T_probe_from_image: the calibration (4x4, pixels -> mm), e.g. ``read_plus_config(xml).T_probe_from_image``.
    slab_thickness_mm: the thickness given to each 2D frame (one voxel). reference / tool: the
    frame names of ``<tool>ToTracker`` and ``<reference>ToTracker`` (``Tracker`` as reference uses
    ``ProbeToTracker`` alone). shrink: average ``shrink x shrink`` pixel blocks first (SimpleITK
    ``BinShrink``), to bring the pixels near the output spacing.
    """
    path = Path(path)
    image = read_sitk_image(path)
    if image.GetDimension() != 3:
        raise InputError(f"{path}: a PLUS sequence is a 3D MetaImage (frames along the last axis)")
    T_probe_from_image = np.asarray(T_probe_from_image, float)
    if T_probe_from_image.shape != (4, 4):
        raise InputError("T_probe_from_image must be 4x4")
    if shrink < 1:
        raise InputError("shrink must be >= 1")
    n_frames = image.GetSize()[2]
    array = sitk.GetArrayFromImage(image)  # (frames, rows, columns)
    scale_xyz = np.linalg.norm(T_probe_from_image[:3, :3], axis=0)  # mm per pixel along image x, y, z
    if not np.all(scale_xyz > 0):
        raise InputError("the Image-to-Probe calibration has a zero column")
    volumes, times, poses, numbers = [], [], [], []
    worst = 0.0
    for k in range(n_frames):
        prefix = f"Seq_Frame{k:04d}_"
        if (_field(image, prefix + "ImageStatus") or "OK") != "OK":
            continue
        tool_key = f"{prefix}{tool}ToTrackerTransform"
        ref_key = f"{prefix}{reference}ToTrackerTransform"
        if _field(image, tool_key) is None:
            raise InputError(f"{path}: frame {k} has no {tool}ToTrackerTransform")
        if (_field(image, tool_key + "Status") or "OK") != "OK":
            continue
        T_tracker_from_probe = _matrix(_field(image, tool_key), f"{path} {tool_key}")
        if reference == "Tracker":
            T_tracker_from_reference = np.eye(4)
        else:
            if _field(image, ref_key) is None:
                raise InputError(f"{path}: frame {k} has no {reference}ToTrackerTransform")
            if (_field(image, ref_key + "Status") or "OK") != "OK":
                continue
            T_tracker_from_reference = _matrix(_field(image, ref_key), f"{path} {ref_key}")
        try:
            T_reference_from_image = np.linalg.inv(T_tracker_from_reference) @ T_tracker_from_probe @ T_probe_from_image
        except np.linalg.LinAlgError:
            raise InputError(f"{path}: frame {k}'s {ref_key} is singular") from None
        frame = array[k].astype(np.float32)
        if shrink > 1:
            frame = sitk.GetArrayFromImage(sitk.BinShrink(sitk.GetImageFromArray(frame), [shrink, shrink]))
        volumes.append(_thin_volume(frame, T_reference_from_image, scale_xyz, shrink, slab_thickness_mm))
        worst = max(worst, _orthogonality_error(T_reference_from_image[:3, :3] / scale_xyz))
        try:
            times.append(float(_field(image, prefix + "Timestamp") or k))
        except ValueError:
            raise InputError(f"{path}: frame {k} has a malformed Timestamp {_field(image, prefix + 'Timestamp')!r}") from None
        poses.append(np.eye(4))
        numbers.append(k)
    if not volumes:
        raise InputError(f"{path}: no frame with a valid image and transform")
    return PlusSequence(volumes, np.array(times), np.stack(poses), numbers, worst)


def is_plus_sequence(path: str | Path) -> bool:
    """True for a file named like a PLUS sequence (``.igs.mha``, ``.seq.mha``, ``.igs.mhd``...)."""
    name = Path(path).name.lower()
    return name.endswith((".igs.mha", ".igs.mhd", ".seq.mha", ".seq.mhd"))
