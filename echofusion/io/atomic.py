"""Outputs that never look complete when they are not: write to a temporary name, verify, then rename.

A temporary name is ``.NAME.partial-PID-XXXXXXXX`` beside the final name (the extension kept, so
that writers choosing the format by name still work); PID is the writing process, so that a later
command can tell the leftovers of a killed process (:func:`echofusion.io.output.clean_stale_partials`)
from the work of a live one. Every OS error while writing (disk full, permission denied, ...) is an
:class:`~echofusion.errors.OutputError` naming the file, and nothing is left under the final name.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import shutil
import uuid
from pathlib import Path
from typing import Callable

from echofusion.errors import OutputError

# .NAME.partial-PID-HEX(.ext): NAME is the final name up to its first dot
PARTIAL_RE = re.compile(r"^\.(?P<stem>.+?)\.(?P<kind>partial|replaced)-(?P<pid>\d+)-[0-9a-f]{8}(?:\..*)?$")


def partial_path(path: str | Path, kind: str = "partial") -> Path:
    """A fresh temporary name beside ``path``: ``.STEM.partial-PID-HEX.EXT`` (``kind`` "partial"
    for work in progress, "replaced" for an old output being swapped out)."""
    path = Path(path)
    stem, dot, ext = path.name.partition(".")
    return path.with_name(f".{stem}.{kind}-{os.getpid()}-{uuid.uuid4().hex[:8]}{dot}{ext}")


@contextlib.contextmanager
def os_errors(path: str | Path, action: str = "write"):
    """Turn an :class:`OSError` inside the block into one :class:`OutputError` line naming ``path``."""
    try:
        yield
    except OSError as exc:
        reason = exc.strerror or str(exc)
        where = f" ({exc.filename})" if exc.filename and Path(str(exc.filename)).name != Path(path).name else ""
        raise OutputError(f"cannot {action} {path}: {reason}{where}") from None


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path, ignore_errors=True)
    elif os.path.lexists(path):
        with contextlib.suppress(OSError):
            path.unlink()


@contextlib.contextmanager
def atomic_path(path: str | Path, verify: Callable[[Path], None] | None = None):
    """Yield a temporary path beside ``path``; when the block succeeds, call ``verify(tmp)`` (which
    raises when the file is not what was meant, e.g. from a writer that did not report a full disk)
    and rename it to ``path``; on any error delete it. OS errors become :class:`OutputError`.
    (No ``fsync``: the promise is against full disks, kills and errors, not power loss.)"""
    path = Path(path)
    tmp = partial_path(path)
    try:
        with os_errors(path):
            path.parent.mkdir(parents=True, exist_ok=True)
            yield tmp
            if not tmp.exists():
                raise OutputError(f"cannot write {path}: the writer produced no file")
            if verify is not None:
                verify(tmp)
            os.replace(tmp, path)
    finally:
        _remove(tmp)


def check_size(path: Path, expected: int, final: str | Path) -> None:
    """Raise :class:`OutputError` when ``path`` does not hold ``expected`` bytes (a short write)."""
    size = path.stat().st_size
    if size != expected:
        raise OutputError(f"cannot write {final}: {size} of {expected} bytes written (disk full?)")


def write_text(path: str | Path, text: str) -> None:
    """Write a text file (UTF-8) atomically, its length verified."""
    data = text.encode("utf-8")
    with atomic_path(path, verify=lambda tmp: check_size(tmp, len(data), path)) as tmp:
        Path(tmp).write_bytes(data)


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux ``renameat2(RENAME_EXCHANGE)``); False where unsupported."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    at_fdcwd, rename_exchange = -100, 2
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def replace_path(new: str | Path, out: str | Path) -> None:
    """Put the complete ``new`` (a file or folder) at ``out``. An existing ``out`` is swapped out in
    one step where the file system can (else moved aside to a ``.replaced-`` name first, which
    :func:`echofusion.io.output.clean_stale_partials` restores should the process die between
    the two renames) and deleted only once ``new`` is in place."""
    new, out = Path(new), Path(out)
    with os_errors(out):
        if not os.path.lexists(out):
            os.rename(new, out)
            return
        if _exchange(new, out):
            _remove(new)          # now the old output
            return
        old = partial_path(out, "replaced")
        os.rename(out, old)
        os.rename(new, out)
        _remove(old)
