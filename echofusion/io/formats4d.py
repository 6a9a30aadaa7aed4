"""Sequences stored in one file: 4D NIfTI / NRRD / MHA (SimpleITK) and 3D Slicer ``.seq.nrrd``
(NRRD with a ``list`` axis and per-item index values, read and written with pynrrd).

A ``.seq.nrrd`` is written as Slicer's ``vtkMRMLVolumeSequenceStorageNode`` writes one: sizes
(I, J, K, frames), ``kinds: domain domain domain list``, the list axis's ``labels`` entry is the
index name (``time``) and its ``units`` entry the unit (``s``) -- Slicer's
``vtkITKImageSequenceReader`` takes the index name and unit from exactly these two fields --
``axis 3 index type:=numeric``, ``axis 3 index values:=t0 t1 ...`` and ``DataNodeClassName:=``
``vtkMRMLScalarVolumeNode`` (``vtkMRMLLabelMapVolumeNode`` for a label-map sequence).

Every frame must share one grid. Times: the index values of a ``.seq.nrrd``; the 4th spacing of a
4D NIfTI otherwise (``pixdim[4]`` in the unit of ``xyzt_units``: s, ms or us, which SimpleITK turns
into seconds; an unset unit is taken as seconds with a :class:`TimeUnitWarning`), unless the caller
gives the frame interval (``--frame-interval-s``).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError, OutputError
from echofusion.io.atomic import atomic_path
from echofusion.io.volume import Volume, read_sitk_image, verify_image_file

_RAS_TO_LPS = np.diag([-1.0, -1.0, 1.0])


def is_nrrd(path: Path) -> bool:
    return path.name.lower().endswith((".nrrd", ".nhdr"))


class TimeUnitWarning(UserWarning):
    """A file's frame times have no unit; they were taken as seconds."""


def read_4d(path: str | Path, frame_interval_s: float | None = None) -> tuple[list[Volume], np.ndarray]:
    """Read a one-file sequence: ``(volumes, times_s)``. A 3D file is a sequence of one frame.
    ``frame_interval_s``: the time between frames (s), replacing the file's own times."""
    path = Path(path)
    if frame_interval_s is not None and not (np.isfinite(frame_interval_s) and frame_interval_s > 0):
        raise InputError(f"the frame interval must be a positive number of seconds, got {frame_interval_s}")
    volumes, times = _read_any(path, frame_interval_s is None)
    if frame_interval_s is not None:
        times = np.arange(len(volumes)) * float(frame_interval_s)
    return volumes, times


def _read_any(path: Path, warn_unit: bool) -> tuple[list[Volume], np.ndarray]:
    from echofusion.io import dicom

    if is_nrrd(path):
        return _read_nrrd(path)
    dicom.check_not_vendor_private(path)
    if dicom.is_multiframe_volume(path):
        return dicom.read_dicom_file(path)
    image = read_sitk_image(path)
    if image.GetDimension() == 3:
        return [Volume.from_sitk(image, where=str(path))], np.zeros(1)
    if image.GetDimension() != 4:
        raise InputError(f"{path}: expected a 3D or 4D image, got {image.GetDimension()}D")
    array = sitk.GetArrayFromImage(image)  # (T, Z, Y, X)
    spacing, origin = image.GetSpacing(), image.GetOrigin()
    direction = np.array(image.GetDirection()).reshape(4, 4)[:3, :3]
    volumes = [_checked(Volume(array[t], tuple(reversed(spacing[:3])), origin[:3], direction), path, t)
               for t in range(array.shape[0])]
    dt = spacing[3] if spacing[3] > 0 else 1.0
    if warn_unit and array.shape[0] > 1 and nifti_time_unit(path) == "unset":
        warnings.warn(f"{path}: the NIfTI time unit (xyzt_units) is unset; frames taken as {dt:g} s apart "
                      "(give the interval with --frame-interval-s)", TimeUnitWarning, stacklevel=3)
    return volumes, origin[3] + np.arange(array.shape[0]) * dt


# NIfTI-1 xyzt_units, bits 3-5: the unit of pixdim[4]
_NIFTI_TIME_UNITS = {0: "unset", 8: "s", 16: "ms", 24: "us", 32: "Hz", 40: "ppm", 48: "rad/s"}


def nifti_time_unit(path: str | Path) -> str | None:
    """The time unit a NIfTI-1 file's ``xyzt_units`` declares (``"unset"``, ``"s"``, ``"ms"``,
    ``"us"``, ...), or None when the file is no NIfTI-1."""
    import gzip

    path = Path(path)
    if not path.name.lower().endswith((".nii", ".nii.gz")):
        return None
    try:
        with (gzip.open(path, "rb") if path.name.lower().endswith(".gz") else open(path, "rb")) as f:
            header = f.read(348)
    except OSError:
        return None
    if len(header) < 348 or 348 not in (int.from_bytes(header[:4], "little"), int.from_bytes(header[:4], "big")):
        return None
    return _NIFTI_TIME_UNITS.get(header[123] & 0x38, "unset")


def _checked(volume: Volume, path: Path, t: int) -> Volume:
    if np.issubdtype(volume.array.dtype, np.floating) and not np.all(np.isfinite(volume.array)):
        raise InputError(f"{path}: frame {t} contains NaN or infinite values")
    return volume


def _read_nrrd(path: Path) -> tuple[list[Volume], np.ndarray]:
    import nrrd

    try:
        data, header = nrrd.read(str(path), index_order="F")
    except Exception as exc:  # pynrrd raises several types for broken files
        raise InputError(f"cannot read NRRD {path}: {str(exc).splitlines()[0][:200]}") from None
    if data.ndim == 3:
        return [Volume.from_sitk(read_sitk_image(path), where=str(path))], np.zeros(1)
    if data.ndim != 4:
        raise InputError(f"{path}: expected a 3D or 4D NRRD, got {data.ndim}D")
    kinds = [str(k).lower() for k in header.get("kinds", ["domain"] * 4)]
    list_axes = [a for a, k in enumerate(kinds) if k in ("list", "vector", "time", "sequence")]
    list_axis = list_axes[0] if list_axes else 3
    spatial = [a for a in range(4) if a != list_axis]
    n = data.shape[list_axis]
    try:
        directions = np.asarray(header.get("space directions"), dtype=float)
    except (TypeError, ValueError):
        directions = np.zeros(0)
    if directions.ndim != 2 or directions.shape[1] != 3 or directions.shape[0] not in (3, 4):
        raise InputError(f"{path}: a 4D NRRD needs 'space directions' for its three spatial axes")
    if directions.shape[0] == 4:
        directions = directions[spatial]
    spacing_xyz = np.linalg.norm(directions, axis=1)
    if not np.all(spacing_xyz > 0):
        raise InputError(f"{path}: NRRD space directions are missing or zero")
    direction = (directions / spacing_xyz[:, None]).T  # columns = index axes
    origin = np.asarray(header.get("space origin", np.zeros(3)), float)
    if "right" in str(header.get("space", "left-posterior-superior")).lower():
        direction, origin = _RAS_TO_LPS @ direction, _RAS_TO_LPS @ origin
    values = header.get(f"axis {list_axis} index values")
    try:
        times = np.array([float(v) for v in str(values).split()]) if values is not None else np.arange(n, dtype=float)
    except ValueError:
        times = np.arange(n, dtype=float)
    if len(times) != n:
        raise InputError(f"{path}: {len(times)} index values for {n} frames")
    frames = np.moveaxis(data, list_axis, 0)  # (T, I, J, K)
    volumes = [_checked(Volume(np.ascontiguousarray(frames[t].transpose(2, 1, 0)), tuple(spacing_xyz[::-1]),
                               tuple(origin), direction), path, t) for t in range(n)]
    return volumes, times


SCALAR_NODE = "vtkMRMLScalarVolumeNode"
LABELMAP_NODE = "vtkMRMLLabelMapVolumeNode"


def write_4d(volumes: list[Volume], times_s, path: str | Path, labelmap: bool = False) -> None:
    """Write frames that share one grid as a 4D file: ``.seq.nrrd`` (3D Slicer), other ``.nrrd``
    the same way, or a 4D NIfTI/MHA through SimpleITK (evenly spaced times only).

    labelmap: mark a ``.seq.nrrd`` as a label-map sequence (Slicer shows it as a segmentation
    overlay, not as a grey-scale volume)."""
    path = Path(path)
    if not volumes:
        raise InputError("refusing to write an empty sequence")
    first = volumes[0]
    for v in volumes[1:]:
        if not first.same_grid(v):
            raise InputError("frames of a 4D file must share one grid; write a sequence folder instead")
    times_s = np.asarray(times_s, dtype=float)
    if is_nrrd(path):
        _write_seq_nrrd(volumes, times_s, path, LABELMAP_NODE if labelmap else SCALAR_NODE)
        return
    steps = np.diff(times_s)
    if len(steps) and np.ptp(steps) > 1e-6 * max(1.0, float(np.abs(steps).max())):
        raise InputError("a 4D NIfTI/MHA keeps only one time step and these frames are unevenly spaced: "
                         "write a .seq.nrrd (per-frame times) or a sequence folder")
    dt = float(steps[0]) if len(steps) else 1.0
    image = sitk.JoinSeries([v.to_sitk() for v in volumes], 0.0, dt if dt > 0 else 1.0)
    direction = np.eye(4)
    direction[:3, :3] = first.direction
    image.SetDirection(direction.flatten().tolist())
    image.SetOrigin((*first.origin_xyz_mm, float(times_s[0])))
    shape = (len(volumes), *first.shape)
    with atomic_path(path, verify=lambda tmp: verify_image_file(tmp, shape, path)) as tmp:
        sitk.WriteImage(image, str(tmp), True)


def _write_seq_nrrd(volumes: list[Volume], times_s: np.ndarray, path: Path, node_class: str) -> None:
    import nrrd

    first = volumes[0]
    data = np.stack([v.array.transpose(2, 1, 0) for v in volumes], axis=-1)  # (I, J, K, T)
    directions = (first.direction * np.array(first.spacing_xyz_mm)[None, :]).T  # rows = index axes
    header = {
        "space": "left-posterior-superior",
        "kinds": ["domain", "domain", "domain", "list"],
        "labels": ["", "", "", "time"],
        "units": ["", "", "", "s"],
        "space directions": np.vstack([directions, np.full((1, 3), np.nan)]),
        "space origin": np.asarray(first.origin_xyz_mm, float),
        "encoding": "gzip",
        "axis 3 index type": "numeric",
        "axis 3 index values": " ".join(f"{t:.9g}" for t in times_s),
        "DataNodeClassName": node_class,
    }
    def verify(tmp: Path) -> None:   # pynrrd does not report a short write (a full disk): read it back
        try:
            back, _ = nrrd.read(str(tmp), index_order="F")
        except Exception as exc:  # pynrrd raises several kinds (NRRDError, zlib.error, ValueError)
            raise OutputError(f"cannot write {path}: the written file does not read back whole (disk full?): "
                              f"{type(exc).__name__}") from None
        if back.shape != data.shape:
            raise OutputError(f"cannot write {path}: the written file holds {back.shape}, not {data.shape}")

    with atomic_path(path, verify=verify) as tmp:
        nrrd.write(str(tmp), np.asfortranarray(data), header, index_order="F")
