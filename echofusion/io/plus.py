"""PLUS toolkit tracked sequences (``.igs.mha``): 2D (or 3D) frames with per-frame transforms.

A PLUS sequence file is a MetaImage whose last axis lists the frames; each frame ``k`` has header
fields ``Seq_FrameKKKK_<From>To<To>Transform`` (4x4, row-major, mm), their ``...TransformStatus``
and ``Seq_FrameKKKK_Timestamp``. The Image-to-Probe calibration comes from a PLUS configuration
XML (``CoordinateDefinitions/Transform From="Image" To="Probe"``). The pose of each frame's image
in the reference frame is ``T_reference_from_image = inv(ReferenceToTracker) @ ProbeToTracker @
ImageToProbe``, where the image frame is in pixels (x = column, y = row, z = 0 on the frame).

A file that holds ``Seq_FrameKKKK_ImageToReferenceTransform`` (as :func:`write_plus_sequence`
writes) is read without a calibration: pass ``T_probe_from_image=None``.

:func:`write_plus_sequence` writes EchoFusion's volumes and poses as such a file (``.igs.mha``, or
``.igs.nrrd`` with the same fields as NRRD ``key:=value`` pairs): every z-slice of every volume is
one 2D frame, ``ImageToReference`` = ``T_model_from_volume @ T_volume_from_index @ shift(z)``
(pixels -> mm), so PLUS's VolumeReconstructor compounds them in the model frame;
:func:`write_volume_reconstructor_config` writes the configuration it needs beside it.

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
from echofusion.io.atomic import atomic_path
from echofusion.io.volume import Volume, read_sitk_image


@dataclasses.dataclass
class PlusConfig:
    """What EchoFusion uses of a PLUS configuration: calibration and reconstruction settings."""

    T_probe_from_image: np.ndarray | None  # 4x4 affine, image pixels -> probe mm; None: the frames carry ImageToReference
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
    """Read the Image-to-Probe calibration and the VolumeReconstruction settings of a PLUS XML.
    A configuration without the calibration (as :func:`write_volume_reconstructor_config` writes, for
    files whose frames carry ``ImageToReference``) gives ``T_probe_from_image = None``."""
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
    rec = next(root.iter("VolumeReconstruction"), None)
    if T is None and (rec is None or rec.get("ImageCoordinateFrame") != "Image"):
        raise InputError(f"{path} has no Image-to-Probe transform in CoordinateDefinitions")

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


def read_plus_sequence(path: str | Path, T_probe_from_image: np.ndarray | None, slab_thickness_mm: float = 0.5,
                       reference: str = "Reference", tool: str = "Probe", shrink: int = 1) -> PlusSequence:
    """Read a PLUS ``.igs.mha`` / ``.seq.mha``: frames as thin volumes placed in the reference frame.

    T_probe_from_image: the calibration (4x4, pixels -> mm), e.g. ``read_plus_config(xml).T_probe_from_image``;
    None for a file with ``ImageTo<reference>Transform`` per frame (pixels -> mm, already calibrated).
    slab_thickness_mm: the thickness given to each 2D frame (one voxel). reference / tool: the
    frame names of ``<tool>ToTracker`` and ``<reference>ToTracker`` (``Tracker`` as reference uses
    ``ProbeToTracker`` alone). shrink: average ``shrink x shrink`` pixel blocks first (SimpleITK
    ``BinShrink``), to bring the pixels near the output spacing.
    """
    path = Path(path)
    image = read_sitk_image(path)
    if image.GetDimension() == 2 and image.GetNumberOfComponentsPerPixel() > 1:  # NRRD: ITK takes the list axis as pixel
        array = np.moveaxis(sitk.GetArrayFromImage(image), -1, 0)
    elif image.GetDimension() == 3:
        array = sitk.GetArrayFromImage(image)  # (frames, rows, columns)
    else:
        raise InputError(f"{path}: a PLUS sequence is a 3D MetaImage (frames along the last axis)")
    calibrated = T_probe_from_image is None
    if not calibrated:
        T_probe_from_image = np.asarray(T_probe_from_image, float)
        if T_probe_from_image.shape != (4, 4):
            raise InputError("T_probe_from_image must be 4x4")
        scale_xyz = np.linalg.norm(T_probe_from_image[:3, :3], axis=0)  # mm per pixel along image x, y, z
        if not np.all(scale_xyz > 0):
            raise InputError("the Image-to-Probe calibration has a zero column")
    if shrink < 1:
        raise InputError("shrink must be >= 1")
    n_frames = array.shape[0]
    volumes, times, poses, numbers = [], [], [], []
    worst = 0.0
    for k in range(n_frames):
        prefix = f"Seq_Frame{k:04d}_"
        if (_field(image, prefix + "ImageStatus") or "OK") != "OK":
            continue
        if calibrated:
            key = f"{prefix}ImageTo{reference}Transform"
            if _field(image, key) is None:
                raise InputError(f"{path}: frame {k} has no ImageTo{reference}Transform (give the calibration)")
            if (_field(image, key + "Status") or "OK") != "OK":
                continue
            T_reference_from_image = _matrix(_field(image, key), f"{path} {key}")
            scale_xyz = np.linalg.norm(T_reference_from_image[:3, :3], axis=0)
            if not np.all(scale_xyz > 0):
                raise InputError(f"{path}: frame {k}'s {key} has a zero column")
        else:
            T_reference_from_image = _calibrated_pose(image, path, k, prefix, reference, tool, T_probe_from_image)
            if T_reference_from_image is None:
                continue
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


def _calibrated_pose(image, path: Path, k: int, prefix: str, reference: str, tool: str,
                     T_probe_from_image: np.ndarray) -> np.ndarray | None:
    """``inv(ReferenceToTracker) @ ToolToTracker @ ImageToProbe`` of frame k; None when a status is not OK."""
    tool_key = f"{prefix}{tool}ToTrackerTransform"
    ref_key = f"{prefix}{reference}ToTrackerTransform"
    if _field(image, tool_key) is None:
        raise InputError(f"{path}: frame {k} has no {tool}ToTrackerTransform")
    if (_field(image, tool_key + "Status") or "OK") != "OK":
        return None
    T_tracker_from_probe = _matrix(_field(image, tool_key), f"{path} {tool_key}")
    if reference == "Tracker":
        T_tracker_from_reference = np.eye(4)
    else:
        if _field(image, ref_key) is None:
            raise InputError(f"{path}: frame {k} has no {reference}ToTrackerTransform")
        if (_field(image, ref_key + "Status") or "OK") != "OK":
            return None
        T_tracker_from_reference = _matrix(_field(image, ref_key), f"{path} {ref_key}")
    try:
        return np.linalg.inv(T_tracker_from_reference) @ T_tracker_from_probe @ T_probe_from_image
    except np.linalg.LinAlgError:
        raise InputError(f"{path}: frame {k}'s {ref_key} is singular") from None


def is_plus_sequence(path: str | Path) -> bool:
    """True for a file named like a PLUS sequence (``.igs.mha``, ``.seq.mha``, ``.igs.mhd``...)."""
    name = Path(path).name.lower()
    return name.endswith((".igs.mha", ".igs.mhd", ".igs.nrrd", ".seq.mha", ".seq.mhd"))


def plus_frames_of_volumes(volumes: list[Volume], T_model_from_volume: list[np.ndarray], times_s,
                           slice_step: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every ``slice_step``-th z-slice of every volume as PLUS 2D frames.

    Returns ``(frames (F, rows=Y, columns=X), T_reference_from_image (F, 4, 4) pixels -> mm,
    times_s (F,))``: image pixel (x, y, 0) of slice z is index (x, y, z) of its volume, so
    ``T_reference_from_image = T_model_from_volume @ T_volume_from_index @ shift(0, 0, z)``.
    Slices of one volume share its time.
    """
    if slice_step < 1:
        raise InputError("slice_step must be >= 1")
    if len(volumes) != len(T_model_from_volume) or len(volumes) != len(times_s):
        raise InputError("one pose and one time per volume")
    frames, poses, times = [], [], []
    for volume, T, t in zip(volumes, T_model_from_volume, times_s):
        if volume.shape[1:] != volumes[0].shape[1:]:
            raise InputError("a PLUS sequence needs one frame size: the volumes' (y, x) sizes differ")
        base = np.asarray(T, float) @ volume.T_volume_from_index()
        for z in range(0, volume.shape[0], slice_step):
            shift = np.eye(4)
            shift[2, 3] = z
            frames.append(volume.array[z])
            poses.append(base @ shift)
            times.append(float(t))
    return np.stack(frames), np.stack(poses), np.array(times)


def write_plus_sequence(path: str | Path, frames: np.ndarray, T_reference_from_image: np.ndarray, times_s,
                        reference: str = "Reference") -> None:
    """Write a PLUS tracked sequence: ``frames`` (F, rows, columns), ``T_reference_from_image``
    (F, 4, 4; pixels -> mm) as ``Seq_FrameKKKK_ImageTo<reference>Transform``, ``times_s`` (F,) as
    ``Seq_FrameKKKK_Timestamp``. ``.igs.mha`` (MetaImage, SimpleITK) or ``.igs.nrrd`` (pynrrd,
    fields as ``key:=value``); atomic."""
    path = Path(path)
    frames = np.asarray(frames)
    T_reference_from_image = np.asarray(T_reference_from_image, float)
    if frames.ndim != 3 or T_reference_from_image.shape != (len(frames), 4, 4) or len(times_s) != len(frames):
        raise InputError("write_plus_sequence needs frames (F, rows, columns), F 4x4 transforms and F times")
    fields = {"UltrasoundImageOrientation": "MF", "UltrasoundImageType": "BRIGHTNESS"}
    for k, (T, t) in enumerate(zip(T_reference_from_image, times_s)):
        prefix = f"Seq_Frame{k:04d}_"
        fields[f"{prefix}ImageTo{reference}Transform"] = " ".join(f"{v:.10g}" for v in T.flatten())
        fields[f"{prefix}ImageTo{reference}TransformStatus"] = "OK"
        fields[f"{prefix}Timestamp"] = f"{float(t):.6f}"
        fields[f"{prefix}ImageStatus"] = "OK"
    with atomic_path(path) as tmp:
        if path.name.lower().endswith(".nrrd"):
            import nrrd

            nrrd.write(str(tmp), np.ascontiguousarray(frames.transpose(2, 1, 0)),
                       {"kinds": ["domain", "domain", "list"], "encoding": "gzip", **fields}, index_order="F")
        else:
            image = sitk.GetImageFromArray(frames)
            image.SetMetaData("Kinds", "domain domain list")
            for key, value in fields.items():
                image.SetMetaData(key, value)
            sitk.WriteImage(image, str(tmp), True)


def write_volume_reconstructor_config(path: str | Path, output_spacing_mm: float, frame_size_px: tuple[int, int],
                                      reference: str = "Reference", compounding: str = "MEAN",
                                      interpolation: str = "LINEAR") -> None:
    """A PLUS configuration for ``VolumeReconstructor --image-to-reference-transform=ImageTo<reference>``
    on a file of :func:`write_plus_sequence` (no calibration needed: ImageToReference is given per frame).
    frame_size_px: (columns, rows), the clip rectangle (the whole frame)."""
    root = ET.Element("PlusConfiguration", version="2.1")
    collection = ET.SubElement(root, "DataCollection", StartupDelaySec="1.0")
    ET.SubElement(collection, "DeviceSet", Name="EchoFusion: reconstruction from ImageToReference",
                  Description="Volumes and poses written by EchoFusion; each frame carries its ImageToReference transform")
    ET.SubElement(root, "CoordinateDefinitions")
    ET.SubElement(root, "VolumeReconstruction", ImageCoordinateFrame="Image", ReferenceCoordinateFrame=reference,
                  OutputSpacing=" ".join([f"{output_spacing_mm:g}"] * 3), ClipRectangleOrigin="0 0",
                  ClipRectangleSize=f"{frame_size_px[0]} {frame_size_px[1]}", Interpolation=interpolation,
                  Optimization="FULL", CompoundingMode=compounding, FillHoles="OFF", NumberOfThreads="1")
    ET.indent(root)
    with atomic_path(path) as tmp:
        ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
