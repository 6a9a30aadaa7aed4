"""Sequences of volumes: the ``echofusion-sequence`` folder format (DESIGN.md), plain folders of
volumes, 4D NIfTI/NRRD files, 3D Slicer ``.seq.nrrd`` files and clinical 4D DICOM (an Enhanced US
Volume file with several time frames, or a folder of 3D DICOM volumes: :mod:`echofusion.io.dicom`).

A :class:`Sequence` loads volumes lazily, one frame at a time, so a long recording streams.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import shutil
from pathlib import Path
from typing import Any, Callable

import numpy as np

from echofusion.conventions import SEQUENCE_FORMAT, SEQUENCE_VERSION
from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.atomic import os_errors, partial_path, replace_path, write_text
from echofusion.io.sequence_file import read_format_json, read_sequence_file
from echofusion.io.trajectory import check_units, format_tum, read_tum
from echofusion.io.volume import Volume, read_volume, write_volume

VOLUME_SUFFIXES = (".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".dcm", ".vtk", ".tif", ".tiff")
_SAFE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


@dataclasses.dataclass
class Frame:
    """One entry of ``sequence.json``'s ``frames``; paths are relative to the sequence folder."""

    index: int
    time_s: float
    volume: str | None = None
    label: str | None = None
    extra: dict[str, Any] = dataclasses.field(default_factory=dict)

    def to_json(self) -> dict:
        d = {"index": self.index, "time_s": self.time_s, "volume": self.volume}
        if self.label is not None:
            d["label"] = self.label
        d.update(self.extra)
        return d


@dataclasses.dataclass
class Sequence:
    """A sequence of 3D volumes with optional labels, ground-truth poses and probe geometry.

    ``groundtruth`` maps a frame index to ``T_target_from_volume`` (4x4, mm); frames whose target
    is not visible have no entry. ``meta`` keeps every other key of ``sequence.json``.
    A sequence read from one 4D file holds its volumes (and its companions' per-frame volumes,
    key -> one volume or None per frame) in memory.
    """

    frames: list[Frame]
    root: Path | None = None
    target: str = "target"
    probe: SectorGeometry | None = None
    groundtruth: dict[int, np.ndarray] = dataclasses.field(default_factory=dict)
    meta: dict[str, Any] = dataclasses.field(default_factory=dict)
    _in_memory: list[Volume] | None = None
    _in_memory_frame_volumes: dict[str, list[Volume | None]] = dataclasses.field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.frames)

    @property
    def times_s(self) -> np.ndarray:
        return np.array([f.time_s for f in self.frames], dtype=np.float64)

    def volume(self, i: int) -> Volume:
        """The i-th volume (read from disk on each call)."""
        if self._in_memory is not None:
            return self._in_memory[i]
        return read_volume(self._path(self.frames[i].volume))

    def label(self, i: int) -> Volume | None:
        """The i-th target label (uint8, 1 = target), or None when the sequence has none."""
        return self._frame_volume(i, "label", self.frames[i].label)

    def extra_volume(self, i: int, key: str) -> Volume | None:
        """A per-frame volume named by an extra key of ``sequence.json`` (e.g. ``weak_label``)."""
        return self._frame_volume(i, key, self.frames[i].extra.get(key))

    def has_labels(self) -> bool:
        if "label" in self._in_memory_frame_volumes:
            return all(v is not None for v in self._in_memory_frame_volumes["label"])
        return all(f.label is not None for f in self.frames)

    def frame_volume_keys(self) -> list[str]:
        """Keys of the per-frame volumes beside each frame's own: ``label`` and extras such as
        ``weak_label``, in first-seen order (a key may be absent in some frames)."""
        keys = list(self._in_memory_frame_volumes)
        for f in self.frames:
            named = ([("label", f.label)] if f.label is not None else []) + list(f.extra.items())
            keys += [k for k, v in named if k not in keys and isinstance(v, str) and v.lower().endswith(VOLUME_SUFFIXES)]
        return keys

    def _frame_volume(self, i: int, key: str, relative: str | None) -> Volume | None:
        held = self._in_memory_frame_volumes.get(key)
        return held[i] if held is not None else self._optional(relative)

    def groundtruth_pose(self, i: int) -> np.ndarray | None:
        return self.groundtruth.get(self.frames[i].index)

    def groundtruth_trajectory(self) -> tuple[np.ndarray, np.ndarray]:
        """The ground truth in frame-index order: times (N,) s and ``T_target_from_volume`` (N, 4, 4)."""
        order = sorted(self.groundtruth)
        by_index = {f.index: f.time_s for f in self.frames}
        if not order:
            return np.zeros(0), np.zeros((0, 4, 4))
        return np.array([by_index[i] for i in order]), np.stack([self.groundtruth[i] for i in order])

    def file(self, relative: str) -> Path:
        """Path of a file named in ``sequence.json`` (e.g. the true target surface)."""
        return self._path(relative)

    def _optional(self, relative: str | None) -> Volume | None:
        return None if relative is None else read_volume(self._path(relative))

    def _path(self, relative: str) -> Path:
        if self.root is None:
            raise InputError("this sequence has no folder on disk")
        return confined(self.root, relative)


def confined(root: Path, relative) -> Path:
    """``root / relative``, refused (:class:`InputError`) unless it resolves inside ``root``
    (symbolic links followed): a path in ``sequence.json`` never leaves the sequence folder."""
    if not isinstance(relative, str) or not relative:
        raise InputError(f"{root / 'sequence.json'}: a file entry must be a relative path, got {relative!r}")
    path = root / relative
    if Path(relative).is_absolute() or not path.resolve().is_relative_to(root.resolve()):
        raise InputError(f"{root}: '{relative}' lies outside the sequence folder (refused)")
    return path


def read_sequence(path: str | Path, frame_interval_s: float | None = None) -> Sequence:
    """Read a sequence: an ``echofusion-sequence`` folder, a plain folder of volumes (sorted by
    name), a 4D NIfTI/NRRD file, a 3D Slicer ``.seq.nrrd``, a 4D DICOM file or a folder of 3D DICOM
    volumes (in time order). ``frame_interval_s``: the time
    between frames (s), replacing the times the files give (``--frame-interval-s``)."""
    path = Path(path)
    if not path.exists():
        raise InputError(f"no such sequence: {path}")
    if frame_interval_s is not None and not path.is_file():
        if not (np.isfinite(frame_interval_s) and frame_interval_s > 0):
            raise InputError(f"the frame interval must be a positive number of seconds, got {frame_interval_s}")
        seq = read_sequence(path)
        for i, frame in enumerate(seq.frames):
            frame.time_s = i * float(frame_interval_s)
        return seq
    if path.is_file():
        held = read_sequence_file(path, frame_interval_s)
        frames = [Frame(index=int(f.pop("index", i)), time_s=float(t), extra={k: v for k, v in f.items() if k != "time_s"})
                  for i, (f, t) in enumerate(zip(held.frames, held.times_s))]
        return Sequence(frames=frames, root=path.parent, target=held.target, probe=held.probe,
                        groundtruth=held.groundtruth, meta=held.meta, _in_memory=held.volumes,
                        _in_memory_frame_volumes=held.frame_volumes)
    if (path / "sequence.json").is_file():
        return _read_sequence_json(path)
    from echofusion.io import dicom

    if any(dicom.is_multiframe_volume(p) for p in path.iterdir() if p.is_file()):
        names, times = dicom.read_dicom_folder(path)  # a folder of 3D DICOM volumes, in time order
        return Sequence(frames=[Frame(index=i, time_s=float(t), volume=n) for i, (n, t) in enumerate(zip(names, times))],
                        root=path)
    files = sorted(p for p in path.iterdir() if p.is_file() and p.name.lower().endswith(VOLUME_SUFFIXES))
    if not files:
        raise InputError(f"{path} holds no sequence.json and no volume files")
    for p in files:
        confined(path, p.name)    # a symbolic link out of the folder is refused too
    frames = [Frame(index=i, time_s=float(i), volume=p.name) for i, p in enumerate(files)]
    return Sequence(frames=frames, root=path)


def _read_sequence_json(root: Path) -> Sequence:
    try:
        return _parse_sequence_json(root)
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        raise InputError(f"{root / 'sequence.json'}: malformed entry ({type(exc).__name__}: {exc})") from None
    except RecursionError:
        raise InputError(f"{root / 'sequence.json'} is nested too deeply to be a sequence") from None


def _parse_sequence_json(root: Path) -> Sequence:
    doc = read_format_json(root / "sequence.json", SEQUENCE_FORMAT, SEQUENCE_VERSION)
    raw_frames = doc.get("frames") or []
    if not raw_frames:
        raise InputError(f"{root / 'sequence.json'} lists no frames")
    frames = []
    for n, f in enumerate(raw_frames):
        if "volume" not in f:
            raise InputError(f"{root / 'sequence.json'}: frame {n} has no 'volume'")
        extra = {k: v for k, v in f.items() if k not in ("index", "time_s", "volume", "label")}
        frames.append(Frame(index=int(f.get("index", n)), time_s=float(f.get("time_s", n)),
                            volume=f["volume"], label=f.get("label"), extra=extra))
        if not np.isfinite(frames[-1].time_s):
            raise InputError(f"{root / 'sequence.json'}: frame {n}'s time_s is not a finite number")
        for key, value in [("volume", f["volume"]), ("label", f.get("label")), *extra.items()]:
            if key == "volume" or (isinstance(value, str) and value.lower().endswith(VOLUME_SUFFIXES)):
                if value is not None:
                    confined(root, value)
        if not (root / f["volume"]).is_file():
            raise InputError(f"{root}: frame {n}'s volume {f['volume']} is missing")
    probe = SectorGeometry.from_json(doc["probe"]) if doc.get("probe") else None
    groundtruth: dict[int, np.ndarray] = {}
    if doc.get("groundtruth"):
        times, poses = read_tum(confined(root, doc["groundtruth"]))
        by_time = {round(f.time_s, 6): f.index for f in frames}
        for t, T in zip(times, poses):
            key = round(float(t), 6)
            if key not in by_time:
                raise InputError(f"{root / doc['groundtruth']}: time {t} matches no frame")
            groundtruth[by_time[key]] = T
    meta = {k: v for k, v in doc.items() if k not in ("format", "version", "frames", "probe", "target")}
    return Sequence(frames=frames, root=root, target=doc.get("target", "target"), probe=probe,
                    groundtruth=groundtruth, meta=meta)


class SequenceWriter:
    """Write an ``echofusion-sequence`` folder frame by frame; the folder appears only when complete.

    Use as a context manager::

        with SequenceWriter(out, target="fetal-head", probe=sector) as w:
            w.add_frame(volume, time_s=0.0, label=label, T_target_from_volume=T,
                        extra_volumes={"weak_label": weak})
            w.add_file("target_surface.ply", lambda p: write_mesh(p, ...), key="target_surface")

    Files go to a hidden temporary folder beside ``out``, which is renamed to ``out`` on success and
    removed on error. An existing ``out`` is replaced only with ``overwrite=True``.
    """

    def __init__(self, out: str | Path, target: str = "target", probe: SectorGeometry | None = None,
                 meta: dict[str, Any] | None = None, overwrite: bool = False, suffix: str = ".nii.gz",
                 trajectory_units: str = "mm"):
        self.out = Path(out)
        if self.out.exists() and not overwrite:
            raise InputError(f"{self.out} exists already (pass overwrite to replace it)")
        self.target, self.probe, self.meta, self.suffix = target, probe, dict(meta or {}), suffix
        self.overwrite = overwrite
        check_units(trajectory_units)
        self.trajectory_units = trajectory_units  # of groundtruth.tum: "mm" (default) or "m" (for evo)
        self.tmp = partial_path(self.out)
        self.frames: list[Frame] = []
        self.gt_times: list[float] = []
        self.gt_poses: list[np.ndarray] = []

    def __enter__(self) -> "SequenceWriter":
        with os_errors(self.out):
            self.tmp.mkdir(parents=True)
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)

    def add_frame(self, volume: Volume, time_s: float, label: Volume | None = None,
                  T_target_from_volume: np.ndarray | None = None,
                  extra_volumes: dict[str, Volume] | None = None, extra: dict[str, Any] | None = None) -> Frame:
        i = len(self.frames)
        name = f"{i:04d}{self.suffix}"
        write_volume(volume, self.tmp / "volumes" / name)
        frame = Frame(index=i, time_s=float(time_s), volume=f"volumes/{name}", extra=dict(extra or {}))
        if label is not None:
            write_volume(label, self.tmp / "labels" / name)
            frame.label = f"labels/{name}"
        for key, vol in (extra_volumes or {}).items():
            if not _SAFE_KEY.match(key):
                raise InputError(f"a frame's extra volume key must be a plain name (letters, digits, _ -), got {key!r}")
            folder = key + "s" if not key.endswith("s") else key
            write_volume(vol, self.tmp / folder / name)
            frame.extra[key] = f"{folder}/{name}"
        if T_target_from_volume is not None:
            self.gt_times.append(float(time_s))
            self.gt_poses.append(np.asarray(T_target_from_volume, float))
        self.frames.append(frame)
        return frame

    def add_file(self, relative: str, write: Callable[[Path], None], key: str | None = None) -> None:
        """Write a sequence-level file with ``write(path)``; ``key`` names it in ``sequence.json``
        (``relative`` must stay inside the sequence folder)."""
        path = confined(self.tmp, relative)
        path.parent.mkdir(parents=True, exist_ok=True)
        write(path)
        if key:
            self.meta[key] = relative

    def close(self) -> None:
        try:
            self._finish()
        except BaseException:
            shutil.rmtree(self.tmp, ignore_errors=True)
            raise

    def _finish(self) -> None:
        if not self.frames:
            shutil.rmtree(self.tmp, ignore_errors=True)
            raise InputError("refusing to write an empty sequence")
        doc: dict[str, Any] = {"format": SEQUENCE_FORMAT, "version": SEQUENCE_VERSION, "target": self.target,
                               "frames": [f.to_json() for f in self.frames]}
        if self.gt_times:
            write_text(self.tmp / "groundtruth.tum", format_tum(self.gt_times, self.gt_poses, self.trajectory_units))
            doc["groundtruth"] = "groundtruth.tum"
        if self.probe is not None:
            doc["probe"] = self.probe.to_json()
        doc.update(self.meta)
        write_text(self.tmp / "sequence.json", json.dumps(doc, indent=1))
        if os.path.lexists(self.out) and not self.overwrite:
            raise InputError(f"{self.out} exists already (pass overwrite to replace it)")
        replace_path(self.tmp, self.out)   # the old sequence goes only once the new one is complete


def write_sequence(sequence: Sequence, out: str | Path, overwrite: bool = False, trajectory_units: str = "mm") -> None:
    """Write any :class:`Sequence` (e.g. one read from a 4D file) as an ``echofusion-sequence`` folder,
    with every per-frame volume, the ground truth, probe geometry, metadata and sequence-level files."""
    meta = dict(sequence.meta)
    files = {key: value for key, value in meta.items() if isinstance(value, str) and sequence.root is not None
             and value != "groundtruth.tum" and (sequence.root / value).is_file()}
    for relative in files.values():
        sequence.file(relative)    # refuses a path outside the sequence folder
    with SequenceWriter(out, target=sequence.target, probe=sequence.probe,
                        meta={k: v for k, v in meta.items() if k not in files and k != "groundtruth"},
                        overwrite=overwrite, trajectory_units=trajectory_units) as writer:
        volume_keys = [k for k in sequence.frame_volume_keys() if k != "label"]
        for i, frame in enumerate(sequence.frames):
            extra_volumes = {k: sequence.extra_volume(i, k) for k in volume_keys}
            writer.add_frame(sequence.volume(i), frame.time_s, label=sequence.label(i),
                             T_target_from_volume=sequence.groundtruth_pose(i),
                             extra_volumes={k: v for k, v in extra_volumes.items() if v is not None},
                             extra={k: v for k, v in frame.extra.items() if k not in volume_keys})
        for key, relative in files.items():  # sequence-level files, e.g. the true target surface
            writer.add_file(relative, lambda path, src=sequence.file(relative): shutil.copyfile(src, path), key=key)
