"""Clinical 3D/4D ultrasound DICOM (pydicom): Enhanced US Volume objects and other enhanced
multi-frame volumes, one file with one or many time frames, or a folder of such 3D files.

Geometry comes from the functional groups (PS3.3 C.7.6.16): Pixel Measures (``PixelSpacing`` =
row spacing, column spacing; ``SpacingBetweenSlices``), Plane Orientation (Volume) / (Patient)
(``ImageOrientationVolume`` / ``ImageOrientationPatient``: the row direction, then the column
direction) and Plane Position (Volume) / (Patient) of every frame (its first pixel's centre, mm), in
the shared or the per-frame groups. Frames are grouped into volumes by their temporal position
(``TemporalPositionIndex`` of the Frame Content, else ``TemporalPositionTimeOffset``) and sorted
along the slice normal. Positions in the Volume Frame of Reference are taken as the volume frame.

Times (seconds): ``TemporalPositionTimeOffset`` (s) when present, else ``FrameTime`` (0018,1063),
which DICOM defines in milliseconds, else ``FrameAcquisitionDateTime``; a file with none of them
gets frame numbers with a :class:`~echofusion.io.formats4d.TimeUnitWarning`.

Vendor-private 3D formats (Philips/GE volumes in private tags of a 2D ultrasound object, GE Kretz
``.vol``) are refused with an error that says what the file is and how to export it.
"""

from __future__ import annotations

import warnings
from datetime import datetime
from pathlib import Path

import numpy as np

from echofusion.errors import InputError, MissingDependencyError
from echofusion.io.volume import Volume

ENHANCED_US_VOLUME = "1.2.840.10008.5.1.4.1.1.6.2"
_KRETZ_MAGIC = b"KRETZFILE 1.0"
_EXPORT_HINT = ("export the volumes from the scanner or its workstation as DICOM Enhanced US Volume or as "
                "Cartesian NIfTI/NRRD (3D Slicer's SlicerHeart extension converts many vendor files)")


def _pydicom():
    try:
        import pydicom
    except ImportError:
        raise MissingDependencyError("reading DICOM ultrasound needs pydicom: pip install pydicom") from None
    return pydicom


def is_dicom_file(path: str | Path) -> bool:
    """A file with the DICOM preamble ('DICM' at byte 128)."""
    try:
        with open(path, "rb") as f:
            head = f.read(132)
    except OSError:
        return False
    return len(head) == 132 and head[128:132] == b"DICM"


def check_not_vendor_private(path: str | Path) -> None:
    """Raise InputError for a vendor-private 3D file this package cannot read (GE Kretz ``.vol``)."""
    try:
        with open(path, "rb") as f:
            head = f.read(len(_KRETZ_MAGIC))
    except OSError:
        return
    if head == _KRETZ_MAGIC:
        raise InputError(f"{path} is a GE Kretz (Voluson) .vol file: a vendor-private 3D format in scan "
                         f"(beam) coordinates, not readable here; {_EXPORT_HINT}")


def is_multiframe_volume(path: str | Path) -> bool:
    """A DICOM file with several frames (an enhanced volume, or a 2D cine / private 3D to refuse)."""
    if not is_dicom_file(path):
        return False
    ds = _pydicom().dcmread(str(path), stop_before_pixels=True, specific_tags=["NumberOfFrames"])
    return int(getattr(ds, "NumberOfFrames", 1) or 1) > 1


def read_dicom_volume(path: str | Path) -> Volume:
    """One 3D volume from a multi-frame DICOM file (an error when it holds several time frames)."""
    volumes, _ = read_dicom_file(path)
    if len(volumes) != 1:
        raise InputError(f"{path} holds {len(volumes)} volumes in time (4D): read it as a sequence")
    return volumes[0]


def read_dicom_file(path: str | Path) -> tuple[list[Volume], np.ndarray]:
    """``(volumes, times_s)`` of one enhanced multi-frame DICOM file (3D or 4D)."""
    pydicom = _pydicom()
    path = Path(path)
    try:
        ds = pydicom.dcmread(str(path))
    except Exception as exc:  # noqa: BLE001  (pydicom raises many types for broken files)
        raise InputError(f"cannot read DICOM {path}: {str(exc).splitlines()[0][:200]}") from None
    frames = _frame_geometry(ds, path)
    try:
        pixels = ds.pixel_array
    except Exception as exc:  # noqa: BLE001  (missing decoder, bad pixel data)
        raise InputError(f"cannot decode the pixel data of {path} ({ds.file_meta.get('TransferSyntaxUID', '?')}): "
                         f"{str(exc).splitlines()[0][:200]}") from None
    pixels = np.asarray(pixels).reshape(len(frames), int(ds.Rows), int(ds.Columns), -1)
    if pixels.shape[-1] > 1:
        pixels = pixels[..., :3].astype(np.float32).mean(axis=-1)  # colour: luminance
    else:
        pixels = pixels[..., 0]
    groups: dict = {}
    for k, f in enumerate(frames):
        groups.setdefault(f["time_key"], []).append(k)
    volumes, offsets = [], []
    for key in sorted(groups):
        ks = groups[key]
        volumes.append(_stack(pixels, [frames[k] for k in ks], ks, path))
        offsets.append(frames[ks[0]]["time_offset_s"])
    return volumes, _times(ds, offsets, [frames[groups[key][0]]["datetime"] for key in sorted(groups)], path)


def read_dicom_folder(path: str | Path) -> tuple[list[str], np.ndarray]:
    """The multi-frame 3D DICOM files of a folder (names) and their times (s), in time order.
    Each file must hold one volume; times from each file's own times or its acquisition time."""
    pydicom = _pydicom()
    path = Path(path)
    names = sorted(p.name for p in path.iterdir() if p.is_file() and is_dicom_file(p))
    if not names:
        raise InputError(f"{path} holds no DICOM files")
    keys = []
    for name in names:
        ds = pydicom.dcmread(str(path / name), stop_before_pixels=True)
        if int(getattr(ds, "NumberOfFrames", 1) or 1) < 2:
            raise InputError(f"{path / name} is a single 2D frame; a folder of 3D volumes needs one multi-frame "
                             "volume per file (a classic slice series is one volume: read the folder as a volume)")
        stamp = _datetime(ds, ds)
        keys.append((stamp, int(getattr(ds, "InstanceNumber", 0) or 0), name))
    keys.sort(key=lambda k: (k[0] is None, k[0] or datetime.min, k[1], k[2]))
    stamps = [k[0] for k in keys]
    if all(s is not None for s in stamps):
        times = np.array([(s - stamps[0]).total_seconds() for s in stamps])
    else:
        warnings.warn(f"{path}: the DICOM files carry no acquisition times; frames numbered 0, 1, ... s "
                      "(give the interval with --frame-interval-s)", _time_warning(), stacklevel=2)
        times = np.arange(len(keys), dtype=float)
    return [k[2] for k in keys], times


# --- the functional groups -------------------------------------------------------------------

def _frame_geometry(ds, path: Path) -> list[dict]:
    """Per frame: position (3,), row and column directions, spacings, temporal key and offset."""
    n = int(getattr(ds, "NumberOfFrames", 1) or 1)
    shared = ds.get("SharedFunctionalGroupsSequence")
    per_frame = ds.get("PerFrameFunctionalGroupsSequence")
    if per_frame is None or len(per_frame) != n:
        _refuse_private_or_2d(ds, path, n)
    shared_item = shared[0] if shared else None
    out = []
    for k in range(n):
        item = per_frame[k]
        position = _attr(item, shared_item, ("PlanePositionVolumeSequence", "ImagePositionVolume"),
                         ("PlanePositionSequence", "ImagePositionPatient"))
        orientation = _attr(item, shared_item, ("PlaneOrientationVolumeSequence", "ImageOrientationVolume"),
                            ("PlaneOrientationSequence", "ImageOrientationPatient"))
        spacing = _attr(item, shared_item, ("PixelMeasuresSequence", "PixelSpacing"))
        if position is None or orientation is None or spacing is None:
            missing = [name for name, v in (("plane position", position), ("plane orientation", orientation),
                                            ("pixel spacing", spacing)) if v is None]
            raise InputError(f"{path}: frame {k + 1} has no {', '.join(missing)} in its functional groups: "
                             f"no 3D geometry; {_EXPORT_HINT}")
        content = _item(item, shared_item, "FrameContentSequence")
        temporal = _item(item, shared_item, "TemporalPositionSequence")
        offset = float(temporal.TemporalPositionTimeOffset) if temporal is not None and \
            "TemporalPositionTimeOffset" in temporal else None
        index = int(content.TemporalPositionIndex) if content is not None and \
            "TemporalPositionIndex" in content else None
        out.append({"position": np.array([float(c) for c in position]),
                    "row_dir": np.array([float(c) for c in orientation[:3]]),
                    "col_dir": np.array([float(c) for c in orientation[3:6]]),
                    "spacing_rc": (float(spacing[0]), float(spacing[1])),
                    "time_key": index if index is not None else (offset if offset is not None else 0),
                    "time_offset_s": offset, "datetime": _datetime(content, ds)})
    return out


def _item(item, shared_item, sequence: str):
    for source in (item, shared_item):
        if source is not None and sequence in source and len(source[sequence].value):
            return source[sequence].value[0]
    return None


def _attr(item, shared_item, *choices):
    """The first (sequence, attribute) of ``choices`` found, per-frame before shared."""
    for sequence, keyword in choices:
        found = _item(item, shared_item, sequence)
        if found is not None and keyword in found:
            return list(found[keyword].value)
    return None


def _stack(pixels: np.ndarray, frames: list[dict], ks: list[int], path: Path) -> Volume:
    """The frames of one time point as a volume: sorted along the slice normal, evenly spaced."""
    row_dir, col_dir = frames[0]["row_dir"], frames[0]["col_dir"]
    for f in frames:
        if not (np.allclose(f["row_dir"], row_dir, atol=1e-6) and np.allclose(f["col_dir"], col_dir, atol=1e-6)
                and np.allclose(f["spacing_rc"], frames[0]["spacing_rc"], rtol=1e-6)):
            raise InputError(f"{path}: the frames of one volume differ in orientation or pixel spacing")
    normal = np.cross(row_dir, col_dir)
    order = np.argsort([f["position"] @ normal for f in frames])
    positions = np.array([frames[i]["position"] for i in order])
    dr, dc = frames[0]["spacing_rc"]
    if len(positions) < 2:
        raise InputError(f"{path}: a volume needs at least two frames (slices), got one")
    steps = np.diff(positions, axis=0)
    step = np.linalg.norm(steps, axis=1)
    if step.min() <= 0 or np.ptp(step) > 1e-4 * max(step.max(), 1.0) or \
            np.abs(steps / step[:, None] - steps[0] / step[0]).max() > 1e-4:
        raise InputError(f"{path}: the slices of a volume are not evenly spaced along one line")
    slice_dir = steps[0] / step[0]
    direction = np.stack([row_dir, col_dir, slice_dir], axis=1)
    array = pixels[[ks[i] for i in order]]
    return Volume(array=array, spacing_zyx_mm=(float(step.mean()), dr, dc), origin_xyz_mm=tuple(positions[0]),
                  direction=direction)


def _times(ds, offsets: list, stamps: list, path: Path) -> np.ndarray:
    n = len(offsets)
    if all(o is not None for o in offsets):
        return np.array(offsets, float)
    frame_time_ms = getattr(ds, "FrameTime", None)
    if frame_time_ms not in (None, "") and float(frame_time_ms) > 0:
        return np.arange(n) * float(frame_time_ms) / 1000.0   # DICOM Frame Time is in ms
    if n > 1 and all(s is not None for s in stamps):
        return np.array([(s - stamps[0]).total_seconds() for s in stamps])
    if n > 1:
        warnings.warn(f"{path}: no frame times (Temporal Position Time Offset, Frame Time); frames numbered "
                      "0, 1, ... s (give the interval with --frame-interval-s)", _time_warning(), stacklevel=3)
    return np.arange(n, dtype=float)


def _time_warning():
    from echofusion.io.formats4d import TimeUnitWarning

    return TimeUnitWarning


def _datetime(item, ds) -> datetime | None:
    """FrameAcquisitionDateTime of a frame, else the object's AcquisitionDateTime / date + time."""
    from pydicom.valuerep import DT

    for source, key in ((item, "FrameAcquisitionDateTime"), (ds, "AcquisitionDateTime")):
        value = getattr(source, key, None) if source is not None else None
        if value:
            try:
                return DT(str(value)).replace(tzinfo=None)
            except ValueError:
                pass
    date, time = getattr(ds, "AcquisitionDate", None) or getattr(ds, "ContentDate", None), \
        getattr(ds, "AcquisitionTime", None) or getattr(ds, "ContentTime", None)
    if date and time:
        try:
            return DT(f"{date}{time}").replace(tzinfo=None)
        except ValueError:
            return None
    return None


def _refuse_private_or_2d(ds, path: Path, n: int) -> None:
    """A multi-frame object without per-frame functional groups: say what it is and how to export."""
    creators = []
    for element in ds:
        if element.tag.is_private and element.tag.element < 0x100 and element.tag.element >= 0x10 \
                and element.VR == "LO":
            creators.append(str(element.value))
    vendor = " ".join(creators).lower()
    what = f"{getattr(ds, 'Manufacturer', '') or 'unknown vendor'} {ds.get('SOPClassUID', '')!s}".strip()
    if "philips" in vendor or any(ds.get((0x200D, e)) is not None for e in range(0x10, 0x20)):
        raise InputError(f"{path} is a Philips ultrasound DICOM ({what}) whose 3D/4D data sit in private tags "
                         f"(QLAB / iE33 / EPIQ 3D DICOM), not readable here; {_EXPORT_HINT}")
    if "gems_ultrasound" in vendor or "kretz" in vendor:
        raise InputError(f"{path} is a GE ultrasound DICOM ({what}) whose 3D/4D data sit in private tags "
                         f"(4D View / EchoPAC raw data), not readable here; {_EXPORT_HINT}")
    raise InputError(f"{path} holds {n} frames of {int(ds.Rows)}x{int(ds.Columns)} pixels without 3D geometry "
                     f"(a 2D cine loop, {what}), not a volume; {_EXPORT_HINT}")
