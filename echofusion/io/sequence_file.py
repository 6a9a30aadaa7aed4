"""A sequence in one file (4D NIfTI / NRRD / MHA, 3D Slicer ``.seq.nrrd``) with companion files
beside it, so that a conversion from a sequence folder loses nothing.

A 4D file holds the volumes (and, for NRRD, each frame's time); what it cannot hold goes beside it,
named after it (``STEM`` = the name without ``.seq.nrrd`` / ``.nrrd`` / ``.nii.gz`` / ``.nii`` / ``.mha``):

```
STEM.seq.nrrd              the volumes (Slicer volume sequence)
STEM.label.seq.nrrd        per-frame volumes, one file each (Slicer label-map sequence for NRRD)
STEM.weak_label.seq.nrrd
STEM.groundtruth.tum       T_target_from_volume of the frames with a known pose (TUM, mm)
STEM.target_surface.ply    sequence-level files named in sequence.json
STEM.sequence.json         the rest: target, probe geometry, per-frame index, time and keys, meta
```

``STEM.sequence.json`` (``"format": "echofusion-sequence-file"``) names every companion; a 4D
file without it is read as volumes alone. Frames missing a per-frame volume (a label only in some
frames) are stored as zeros and listed as absent in the sidecar, so they read back as absent.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry
from echofusion.io import formats4d
from echofusion.io.atomic import atomic_path, write_text
from echofusion.io.trajectory import read_tum, write_tum
from echofusion.io.volume import Volume

SIDECAR_FORMAT = "echofusion-sequence-file"
SIDECAR_VERSION = 1
ONE_FILE_SUFFIXES = (".seq.nrrd", ".nrrd", ".nii.gz", ".nii", ".mha")

# What each one-file format holds by itself (used in the warning of volumes_only writes).
_HOLDS_TIMES = {".seq.nrrd": "per-frame times", ".nrrd": "per-frame times",
                ".nii.gz": "one time step", ".nii": "one time step", ".mha": "one time step"}


@dataclasses.dataclass
class OneFileSequence:
    """What a one-file sequence and its companions hold, as plain data.

    volumes: the frames (same grid); times_s (N,); frames: the sidecar's per-frame entries (``index``,
    ``time_s`` and any scalar keys such as ``target_visible``; empty dicts without a sidecar);
    frame_volumes: key (``label``, ``weak_label``...) -> N volumes or None where a frame has none;
    groundtruth: frame index -> ``T_target_from_volume`` (4x4, mm); meta: other sequence-level keys,
    with sequence-level files as names relative to the file's folder.
    """

    volumes: list[Volume]
    times_s: np.ndarray
    frames: list[dict[str, Any]]
    target: str = "target"
    probe: SectorGeometry | None = None
    frame_volumes: dict[str, list[Volume | None]] = dataclasses.field(default_factory=dict)
    groundtruth: dict[int, np.ndarray] = dataclasses.field(default_factory=dict)
    meta: dict[str, Any] = dataclasses.field(default_factory=dict)


def split_name(path: str | Path) -> tuple[str, str]:
    """``(stem, suffix)`` of a one-file sequence name: ``"a.seq.nrrd"`` -> ``("a", ".seq.nrrd")``."""
    name = Path(path).name
    for suffix in ONE_FILE_SUFFIXES:
        if name.lower().endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)], name[-len(suffix):]
    raise InputError(f"{name}: a one-file sequence ends in " + ", ".join(ONE_FILE_SUFFIXES))


def sidecar_path(path: str | Path) -> Path:
    """``STEM.sequence.json`` beside a one-file sequence."""
    stem, _ = split_name(path)
    return Path(path).with_name(f"{stem}.sequence.json")


def companion_path(path: str | Path, key: str, suffix: str | None = None) -> Path:
    """``STEM.<key><suffix>`` beside a one-file sequence (suffix: the sequence's own by default)."""
    stem, own = split_name(path)
    return Path(path).with_name(f"{stem}.{key}{suffix if suffix is not None else own}")


def read_sequence_file(path: str | Path, frame_interval_s: float | None = None) -> OneFileSequence:
    """Read a one-file sequence and, when ``STEM.sequence.json`` is beside it, its companions
    (``frame_interval_s``: the time between frames when the file does not say, see ``read_4d``)."""
    path = Path(path)
    volumes, times = formats4d.read_4d(path, frame_interval_s)
    try:
        sidecar = sidecar_path(path)
    except InputError:  # another name (e.g. a 3D .mhd): no companions
        sidecar = None
    if sidecar is None or not sidecar.is_file():
        return OneFileSequence(volumes, np.asarray(times, float), [{} for _ in volumes])
    try:
        return _read_with_sidecar(path, sidecar, volumes)
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        raise InputError(f"{sidecar}: malformed entry ({type(exc).__name__}: {exc})") from None


def read_format_json(path: Path, fmt: str, version: int) -> dict:
    """A JSON object whose ``format`` is ``fmt`` and whose ``version`` is at most ``version``."""
    try:
        doc = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise InputError(f"{path} is not valid JSON: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != fmt:
        raise InputError(f"{path} is not an {fmt} file")
    if int(doc.get("version", 0)) > version:
        raise InputError(f"{path}: version {doc['version']} is newer than this EchoFusion reads")
    return doc


def _read_with_sidecar(path: Path, sidecar: Path, volumes: list[Volume]) -> OneFileSequence:
    doc = read_format_json(sidecar, SIDECAR_FORMAT, SIDECAR_VERSION)
    frames = [dict(f) for f in doc["frames"]]
    if len(frames) != len(volumes):
        raise InputError(f"{sidecar} lists {len(frames)} frames but {path.name} holds {len(volumes)}")
    frame_volumes: dict[str, list[Volume | None]] = {}
    for key, name in doc.get("frame_volumes", {}).items():
        held, _ = formats4d.read_4d(_inside(path, name, sidecar))
        if len(held) != len(volumes):
            raise InputError(f"{name} holds {len(held)} frames, {path.name} {len(volumes)}")
        frame_volumes[key] = [v if key in f.get("volumes", []) else None for v, f in zip(held, frames)]
    for f in frames:
        f.pop("volumes", None)
    groundtruth: dict[int, np.ndarray] = {}
    if doc.get("groundtruth"):
        gt_times, poses = read_tum(_inside(path, doc["groundtruth"], sidecar))
        by_time = {round(float(f["time_s"]), 6): int(f["index"]) for f in frames}
        for t, T in zip(gt_times, poses):
            if round(float(t), 6) not in by_time:
                raise InputError(f"{doc['groundtruth']}: time {t} matches no frame")
            groundtruth[by_time[round(float(t), 6)]] = T
    meta = dict(doc.get("meta", {}))
    for key, name in doc.get("files", {}).items():
        _inside(path, name, sidecar)
        meta[key] = name
    probe = SectorGeometry.from_json(doc["probe"]) if doc.get("probe") else None
    return OneFileSequence(volumes, np.array([float(f["time_s"]) for f in frames]), frames,
                           target=doc.get("target", "target"), probe=probe, frame_volumes=frame_volumes,
                           groundtruth=groundtruth, meta=meta)


def _inside(path: Path, name: str, sidecar: Path) -> Path:
    """A companion named in the sidecar: a plain file name beside the sequence, and present."""
    if Path(name).name != name:
        raise InputError(f"{sidecar}: companion {name!r} is not a file name beside {path.name}")
    full = path.with_name(name)
    if not full.is_file():
        raise InputError(f"{sidecar} names {name}, which is missing")
    return full


def write_sequence_file(sequence, path: str | Path, overwrite: bool = False, volumes_only: bool = False,
                        trajectory_units: str = "mm") -> list[str]:
    """Write ``sequence`` (an :class:`echofusion.io.sequence.Sequence`) as one 4D file plus the
    companions that carry what the file cannot hold; returns the names written.

    volumes_only: write the 4D file alone; a warning (``UserWarning``) names what is left out.
    trajectory_units: ``"mm"`` or ``"m"`` for ``STEM.groundtruth.tum`` (read back in mm either way).
    """
    path = Path(path)
    _, suffix = split_name(path)
    n = len(sequence)
    volumes = [sequence.volume(i) for i in range(n)]
    times = np.asarray(sequence.times_s, float)
    keys = sequence.frame_volume_keys()
    files = _sequence_files(sequence)
    gt_count = sum(sequence.groundtruth_pose(i) is not None for i in range(n))
    lost = _not_held(sequence, keys, files, gt_count)
    if volumes_only:
        if lost:
            warnings.warn(f"{path.name} holds the volumes and {_HOLDS_TIMES[suffix]} only; left out: "
                          + ", ".join(lost), UserWarning, stacklevel=2)
        _refuse_existing([path], overwrite)
        formats4d.write_4d(volumes, times, path)
        return [path.name]
    written: list[Path] = [path]
    stacks = {}
    for key in keys:
        stack = [sequence.label(i) if key == "label" else sequence.extra_volume(i, key) for i in range(n)]
        for i, v in enumerate(stack):
            if v is not None and not v.same_grid(volumes[i]):
                raise InputError(f"frame {i}'s {key} is not on the frame's grid; a 4D file needs one grid")
        stacks[key] = stack
        written.append(companion_path(path, key))
    gt_name = f"{split_name(path)[0]}.groundtruth.tum"
    if gt_count:
        written.append(path.with_name(gt_name))
    file_names = {key: f"{split_name(path)[0]}.{key}{_full_suffix(src)}" for key, src in files.items()}
    written += [path.with_name(name) for name in file_names.values()]
    sidecar = sidecar_path(path)
    written.append(sidecar)
    _refuse_existing(written, overwrite)
    formats4d.write_4d(volumes, times, path)
    for key, stack in stacks.items():
        template = next(v for v in stack if v is not None)
        filled = [v if v is not None else volumes[i].with_array(np.zeros(volumes[i].shape, template.array.dtype))
                  for i, v in enumerate(stack)]
        formats4d.write_4d(filled, times, companion_path(path, key), labelmap=True)
    if gt_count:
        pairs = [(sequence.frames[i].time_s, sequence.groundtruth_pose(i)) for i in range(n)
                 if sequence.groundtruth_pose(i) is not None]
        write_tum(path.with_name(gt_name), [t for t, _ in pairs], [T for _, T in pairs], units=trajectory_units)
    for key, src in files.items():
        with atomic_path(path.with_name(file_names[key])) as tmp:
            shutil.copyfile(src, tmp)
    frames = []
    for i, f in enumerate(sequence.frames):
        entry = {"index": f.index, "time_s": f.time_s, "volumes": [k for k in keys if stacks[k][i] is not None]}
        entry.update({k: v for k, v in f.extra.items() if k not in keys})
        frames.append(entry)
    doc = {"format": SIDECAR_FORMAT, "version": SIDECAR_VERSION, "sequence": path.name, "target": sequence.target,
           "probe": sequence.probe.to_json() if sequence.probe is not None else None,
           "groundtruth": gt_name if gt_count else None,
           "frame_volumes": {key: companion_path(path, key).name for key in keys},
           "files": file_names,
           "meta": {k: v for k, v in sequence.meta.items() if k not in files and k != "groundtruth"},
           "frames": frames}
    write_text(sidecar, json.dumps(doc, indent=1))  # last: the set is complete once it exists
    return [p.name for p in written]


def _sequence_files(sequence) -> dict[str, Path]:
    """Sequence-level files named in the metadata (e.g. ``target_surface``), key -> path."""
    if sequence.root is None:
        return {}
    return {key: sequence.root / value for key, value in sequence.meta.items()
            if key != "groundtruth" and isinstance(value, str) and value and (sequence.root / value).is_file()}


def _full_suffix(path: Path) -> str:
    name = path.name
    return name[name.index("."):] if "." in name else ""


def _not_held(sequence, keys: list[str], files: dict, gt_count: int) -> list[str]:
    """What a 4D file cannot hold of ``sequence``, in words."""
    lost = [k.replace("_", " ") + "s" for k in keys]
    if gt_count:
        lost.append(f"ground truth ({gt_count} poses)")
    if sequence.probe is not None:
        lost.append("probe geometry")
    if sequence.target != "target":
        lost.append(f"target name {sequence.target!r}")
    lost += [f"{k} ({p.name})" for k, p in files.items()]
    extras = sorted({k for f in sequence.frames for k in f.extra if k not in keys})
    if extras:
        lost.append("per-frame " + ", ".join(extras))
    meta = sorted(k for k in sequence.meta if k not in files and k != "groundtruth")
    if meta:
        lost.append("metadata " + ", ".join(meta))
    if [f.index for f in sequence.frames] != list(range(len(sequence))):
        lost.append("frame indices")
    return lost


def _refuse_existing(paths: list[Path], overwrite: bool) -> None:
    if overwrite:
        return
    there = [p.name for p in paths if p.exists()]
    if there:
        raise InputError(f"{', '.join(there)} exist(s) already (pass overwrite to replace)")
