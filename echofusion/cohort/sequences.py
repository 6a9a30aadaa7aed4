"""The sequences of a cohort: a ``dataset.json`` (``echofusion simulate-dataset``), a folder holding
one, or a folder of sequences in any form ``echofusion run`` reads (sequence folders, folders of
volumes, 4D NIfTI/NRRD/MHA files, 3D Slicer ``.seq.nrrd`` files)."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

from echofusion.errors import InputError
from echofusion.io.sequence import VOLUME_SUFFIXES

SEQUENCE_FILE_SUFFIXES = (".seq.nrrd",) + VOLUME_SUFFIXES


@dataclasses.dataclass(frozen=True)
class CohortEntry:
    """One sequence of a cohort: ``name`` (unique; its run folder is ``OUT/runs/<name>/``) and
    ``path`` (what ``echofusion run`` is given)."""

    name: str
    path: Path


def _stem(path: Path) -> str:
    lower = path.name.lower()
    for suffix in SEQUENCE_FILE_SUFFIXES:
        if path.is_file() and lower.endswith(suffix):
            return path.name[: -len(suffix)]
    return path.name


def _safe(name: str) -> str:
    """A name usable as one folder name: path separators and odd characters become '_'."""
    return re.sub(r"[^A-Za-z0-9._+-]", "_", name).strip(".") or "sequence"


def find_cohort_sequences(seqs: str | Path, exclude: str | Path | None = None) -> list[CohortEntry]:
    """The cohort's sequences in a stable order (the dataset's order, else sorted by name).

    Nothing is opened here: a broken sequence is found by its task and becomes a row with its
    error. Raises :class:`InputError` when ``seqs`` does not exist, is itself one sequence, lists
    nothing, or two sequences would share a run folder name. ``exclude``: a path that is not a
    sequence even inside ``seqs`` (the cohort's own output folder)."""
    from echofusion.segment.data import read_dataset

    seqs = Path(seqs)
    if not seqs.exists():
        raise InputError(f"no such sequences folder or dataset.json: {seqs}")
    if seqs.is_file() and seqs.name == "dataset.json":
        entries = [CohortEntry(_safe(Path(e.name).name), e.path) for e in read_dataset(seqs)]
    elif seqs.is_dir() and (seqs / "dataset.json").is_file():
        entries = [CohortEntry(_safe(Path(e.name).name), e.path) for e in read_dataset(seqs / "dataset.json")]
    elif seqs.is_dir() and (seqs / "sequence.json").is_file():
        raise InputError(f"{seqs} is one sequence, not a folder of sequences (use 'echofusion run')")
    elif seqs.is_dir():
        skip = Path(exclude).resolve() if exclude is not None else None
        children = sorted(p for p in seqs.iterdir() if not p.name.startswith(".") and p.resolve() != skip
                          and (p.is_dir() or p.name.lower().endswith(SEQUENCE_FILE_SUFFIXES)))
        entries = [CohortEntry(_safe(_stem(p)), p) for p in children]
    else:
        raise InputError(f"{seqs} is neither a folder of sequences nor a dataset.json")
    if not entries:
        raise InputError(f"{seqs} holds no sequences (sequence folders, folders of volumes or 4D files)")
    names = [e.name for e in entries]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise InputError(f"{seqs}: several sequences would share the run folder name(s) {', '.join(twice)}")
    return entries
