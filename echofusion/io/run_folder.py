"""The run folder of ``echofusion run SEQ OUT`` as a type: its file names, its completion record,
the one way to write one (:func:`write_run`) and the one way to read one (:func:`read_run`).

Layout (DESIGN.md)::

    OUT/
      trajectory.tum              T_model_from_volume of the main fragment (TUM, mm)
      fragments/fragment_K.tum    the other fragments (reset policy)
      fragments.json              status of every frame, the fragments
      mesh.ply                    TSDF iso-surface (mm, model frame)
      compounded.nii.gz           the compounded volume (model frame), when compounding is on
      compounded_covered.nii.gz   uint8, 1 where a volume reached
      segmentations/NNNN.nii.gz   the network's label of frame NNNN (not with the oracle)
      metrics.json                frames, tracked frames, losses, seconds per frame, the settings
      run.json                    the completion record, written last
      report.html                 derived from the complete run (rewritten by the report)
      evaluation.json             derived, written by ``echofusion evaluate``

The contract: a run folder is complete only when its completion record ``run.json`` exists and
every file it lists has the size it records; readers (:func:`read_run`: ``evaluate``, the report)
refuse anything else. The record is written after every other output of the run; the derived files
(``report.html``, ``evaluation.json``) are not listed in it, since they are rewritten later.
A run is built in a staging folder beside OUT and put in place of OUT only once complete
(:func:`echofusion.io.output.staged_folder`), so a failing, killed or concurrent rerun never
deletes or mixes with a complete run.

Usage::

    with write_run(out, overwrite=True, inputs=[sequence.root]) as run:   # run: RunFolder (staging)
        write_tum(run.trajectory, times, poses)
        ...
        seal(run, frame_indices=[0, 1, 2], mesh_vertices=len(v), mesh_triangles=len(t))
    complete = read_run(out)            # RunFolder with its CompletionRecord
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import json
import os
from pathlib import Path

from echofusion.errors import InputError, OutputError
from echofusion.io.atomic import write_text
from echofusion.io.output import staged_folder

RUN_FORMAT = "echofusion-run"
RUN_VERSION = 1

TRAJECTORY = "trajectory.tum"
FRAGMENT_FOLDER = "fragments"
FRAGMENTS = "fragments.json"
MESH = "mesh.ply"
COMPOUNDED = "compounded.nii.gz"
COVERED = "compounded_covered.nii.gz"
SEGMENTATION_FOLDER = "segmentations"
METRICS = "metrics.json"
RECORD = "run.json"
REPORT = "report.html"
EVALUATION = "evaluation.json"
DERIVED = (REPORT, EVALUATION)
# what every complete run has (compounded volume and segmentations depend on the settings)
REQUIRED = (TRAJECTORY, FRAGMENTS, MESH, METRICS)


@dataclasses.dataclass(frozen=True)
class CompletionRecord:
    """``run.json``: what a complete run holds. ``files`` maps every file of the run (relative
    POSIX path, derived files excepted) to its size in bytes; ``frame_indices`` are the sequence's
    frame indices (``sequence.json``) in the order they were tracked."""

    frame_indices: tuple[int, ...]
    mesh_vertices: int
    mesh_triangles: int
    files: dict[str, int]
    echofusion_version: str = ""
    finished_utc: str = ""

    @property
    def frames(self) -> int:
        return len(self.frame_indices)

    def to_json(self) -> dict:
        return {"format": RUN_FORMAT, "version": RUN_VERSION, "frames": self.frames,
                "frame_indices": list(self.frame_indices), "mesh_vertices": self.mesh_vertices,
                "mesh_triangles": self.mesh_triangles, "files": dict(self.files),
                "echofusion_version": self.echofusion_version, "finished_utc": self.finished_utc}

    @classmethod
    def from_json(cls, doc, where: str) -> "CompletionRecord":
        if not isinstance(doc, dict) or doc.get("format") != RUN_FORMAT:
            raise InputError(f"{where} is not an {RUN_FORMAT} completion record")
        if not isinstance(doc.get("version"), int) or doc["version"] > RUN_VERSION:
            raise InputError(f"{where}: version {doc.get('version')!r} is not one this EchoFusion reads")
        try:
            files = {str(k): int(v) for k, v in doc["files"].items()}
            record = cls(frame_indices=tuple(int(i) for i in doc["frame_indices"]),
                         mesh_vertices=int(doc["mesh_vertices"]), mesh_triangles=int(doc["mesh_triangles"]),
                         files=files, echofusion_version=str(doc.get("echofusion_version", "")),
                         finished_utc=str(doc.get("finished_utc", "")))
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise InputError(f"{where}: malformed completion record ({type(exc).__name__}: {exc})") from None
        if doc.get("frames") != record.frames:
            raise InputError(f"{where}: 'frames' ({doc.get('frames')!r}) does not match its frame_indices")
        return record


@dataclasses.dataclass(frozen=True)
class RunFolder:
    """A run folder on disk: the paths of its files. ``record`` is the completion record of a run
    read by :func:`read_run` (None for a run being written by :func:`write_run`); ``name`` is the
    run's name (OUT's, also while it is built in its staging folder)."""

    path: Path
    record: CompletionRecord | None = None
    name: str = ""

    def __post_init__(self):
        object.__setattr__(self, "path", Path(self.path))
        if not self.name:
            object.__setattr__(self, "name", self.path.name)

    @property
    def trajectory(self) -> Path:
        return self.path / TRAJECTORY

    @property
    def fragments(self) -> Path:
        return self.path / FRAGMENTS

    @property
    def mesh(self) -> Path:
        return self.path / MESH

    @property
    def compounded(self) -> Path:
        return self.path / COMPOUNDED

    @property
    def covered(self) -> Path:
        return self.path / COVERED

    @property
    def metrics(self) -> Path:
        return self.path / METRICS

    @property
    def report(self) -> Path:
        return self.path / REPORT

    @property
    def evaluation(self) -> Path:
        return self.path / EVALUATION

    @property
    def record_path(self) -> Path:
        return self.path / RECORD

    @staticmethod
    def fragment_trajectory_name(fragment_id: int) -> str:
        """The relative name of a fragment's trajectory: ``trajectory.tum`` for the main fragment 0."""
        return TRAJECTORY if fragment_id == 0 else f"{FRAGMENT_FOLDER}/fragment_{fragment_id}.tum"

    def segmentation(self, frame_index: int) -> Path:
        """``segmentations/NNNN.nii.gz``: the network's label of the sequence's frame ``frame_index``."""
        return self.path / SEGMENTATION_FOLDER / f"{frame_index:04d}.nii.gz"

    def file(self, relative: str) -> Path:
        """A file of the run named by a relative path (e.g. in ``fragments.json``); refuses a path that
        leaves the run folder."""
        root = self.path.resolve()
        path = (self.path / relative).resolve()
        if not path.is_relative_to(root):
            raise InputError(f"{self.path}: '{relative}' lies outside the run folder")
        return self.path / relative


def _files(folder: Path) -> dict[str, int]:
    """Relative POSIX path -> size of every file of a run (not the record, derived files or hidden files)."""
    sizes = {}
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        for name in sorted(filenames):
            rel = Path(dirpath, name).relative_to(folder).as_posix()
            if name.startswith(".") or rel in (RECORD, *DERIVED):
                continue
            sizes[rel] = Path(dirpath, name).stat().st_size
    return sizes


def seal(run: RunFolder, frame_indices, mesh_vertices: int | None = None,
         mesh_triangles: int | None = None) -> CompletionRecord:
    """Write the completion record of ``run`` (after every other output of the run is written):
    the frame indices, the mesh's size (read from ``mesh.ply`` when not given) and every file's
    size. Returns the record."""
    from echofusion import __version__

    missing = [name for name in REQUIRED if not (run.path / name).is_file()]
    if missing:
        raise OutputError(f"{run.path}: cannot complete the run without {', '.join(missing)}")
    if mesh_vertices is None or mesh_triangles is None:
        from echofusion.io.mesh import read_mesh

        vertices, triangles = read_mesh(run.mesh)
        mesh_vertices, mesh_triangles = len(vertices), len(triangles)
    record = CompletionRecord(frame_indices=tuple(int(i) for i in frame_indices), mesh_vertices=int(mesh_vertices),
                              mesh_triangles=int(mesh_triangles), files=_files(run.path),
                              echofusion_version=__version__,
                              finished_utc=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"))
    write_text(run.record_path, json.dumps(record.to_json(), indent=1) + "\n")
    return record


def read_run(path: str | Path | RunFolder) -> RunFolder:
    """Open a complete run folder (a path, or a :class:`RunFolder` to check again): its completion
    record read and every file it lists present with the recorded size. Raises :class:`InputError`
    saying what is missing otherwise (an unfinished, killed or truncated run, or one written before
    run folders had a record)."""
    name = path.name if isinstance(path, RunFolder) else ""
    path = path.path if isinstance(path, RunFolder) else Path(path)
    if not path.is_dir():
        raise InputError(f"no such run folder: {path}")
    record_path = path / RECORD
    if not record_path.is_file():
        raise InputError(f"{path} is not a complete run: it has no completion record {RECORD} (the run did not "
                         "finish, or an EchoFusion without run records wrote it): run 'echofusion run' again")
    try:
        doc = json.loads(record_path.read_text())
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(f"{record_path} is not valid JSON: {str(exc)[:120]}") from None
    except OSError as exc:
        raise InputError(f"cannot read {record_path}: {exc.strerror}") from None
    record = CompletionRecord.from_json(doc, str(record_path))
    run = RunFolder(path, record, name)
    for rel, size in record.files.items():
        file = run.file(rel)
        if not file.is_file():
            raise InputError(f"{path} is not a complete run: {rel}, listed in {RECORD}, is missing")
        actual = file.stat().st_size
        if actual != size:
            raise InputError(f"{path} is not a complete run: {rel} has {actual} bytes, the run wrote {size} "
                             "(truncated or replaced)")
    return run


@contextlib.contextmanager
def write_run(out: str | Path, overwrite: bool = False, inputs=()):
    """Build a run in a staging folder beside ``out`` and yield its :class:`RunFolder`; the block
    must end with :func:`seal`. Then the run replaces ``out`` (an existing ``out`` only with
    ``overwrite``; never one of ``inputs``; one writer at a time: :func:`~echofusion.io.output.claim_output`).
    On an error, or a block that did not seal, ``out`` is left as it was."""
    with staged_folder(out, overwrite, inputs) as staging:
        run = RunFolder(staging, name=Path(out).name)
        yield run
        if not run.record_path.is_file():
            raise OutputError(f"{out}: the run ended without its completion record")
