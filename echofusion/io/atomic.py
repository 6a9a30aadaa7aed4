"""Outputs that never look complete when they are not: write to a temporary name, then rename."""

from __future__ import annotations

import contextlib
import os
import shutil
import uuid
from pathlib import Path


def _partial_name(path: Path) -> Path:
    # Keep the full extension (".nii.gz") so that writers that choose the format by name still work.
    name = path.name
    stem, dot, ext = name.partition(".")
    return path.with_name(f".{stem}.partial-{uuid.uuid4().hex[:8]}{dot}{ext}")


@contextlib.contextmanager
def atomic_path(path: str | Path):
    """Yield a temporary path beside ``path``; on success rename it to ``path``, on error delete it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _partial_name(path)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            if tmp.is_dir():
                shutil.rmtree(tmp, ignore_errors=True)
            else:
                tmp.unlink()


def write_text(path: str | Path, text: str) -> None:
    """Write a text file atomically."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(text)
