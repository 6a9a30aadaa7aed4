"""One rule for every command's OUT: claim it, then write it.

:func:`claim_output` is the rule, the same for every command:

* OUT that exists is replaced only with ``--overwrite`` (``overwrite=True``); an empty folder
  counts as free. OUT is never one of the command's inputs, nor a folder holding one.
* One process at a time writes OUT: a lock file ``.OUT.lock`` beside it (``flock``; the kernel
  drops it when the process dies), and a second command into the same OUT refuses.
* Leftovers of killed processes beside OUT (``.OUT.partial-PID-*`` of a PID no longer alive) are
  removed; an old output moved aside by a process that died mid-swap (``.OUT.replaced-PID-*``) is
  put back when OUT is missing.

:func:`staged_folder` builds a folder output in a staging folder and puts it in place only when the
block completes, so a failing or killed rerun never deletes the previous results.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from pathlib import Path

from echofusion.errors import OutputError
from echofusion.io.atomic import PARTIAL_RE, _remove, os_errors, partial_path, replace_path


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale_partials(out: str | Path) -> list[Path]:
    """Remove the temporary files and folders a dead process left beside ``out`` (and, for a folder
    ``out``, inside it); return what was removed. A ``.replaced-`` old output is moved back to
    ``out`` when ``out`` is missing (the process died between the two renames of a swap)."""
    out = Path(out)
    removed = []
    folders = [out.parent] + ([out] if out.is_dir() and not out.is_symlink() else [])
    stem = out.name.partition(".")[0]
    for folder in folders:
        with contextlib.suppress(OSError):
            for entry in folder.iterdir():
                m = PARTIAL_RE.match(entry.name)
                if not m or _alive(int(m["pid"])) or (folder == out.parent and m["stem"] != stem):
                    continue
                if m["kind"] == "replaced" and folder == out.parent and not os.path.lexists(out):
                    with contextlib.suppress(OSError):
                        os.rename(entry, out)
                        continue
                _remove(entry)
                removed.append(entry)
    return removed


def _inside(child: Path, parent: Path) -> bool:
    try:
        child.resolve().relative_to(parent.resolve())
    except ValueError:
        return False
    return True


def check_not_input(out: Path, inputs) -> None:
    """Refuse an OUT that is one of the inputs or a folder holding one (replacing it would destroy it)."""
    for item in inputs:
        if item is not None and os.path.lexists(item) and _inside(Path(item), out):
            raise OutputError(f"{out} is (or holds) the input {item}: choose another OUT")


@contextlib.contextmanager
def _lock(out: Path):
    lock = out.parent / f".{out.name}.lock"
    with os_errors(out):
        while True:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = os.read(fd, 32).decode("ascii", "replace").strip() or "?"
                os.close(fd)
                raise OutputError(f"{out} is being written by another echofusion process (pid {holder}): "
                                  "wait for it to end, or choose another OUT") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(lock).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)   # the holder removed the file between our open and our lock: take a fresh one
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
    try:
        yield
    finally:
        with contextlib.suppress(OSError):
            os.unlink(lock)
        os.close(fd)


@contextlib.contextmanager
def claim_output(out: str | Path, overwrite: bool = False, folder: bool = True, inputs=()):
    """Hold OUT for the block by the rule of this module (exists -> ``overwrite`` needed; never an
    input; one process at a time; stale partials cleaned). ``folder``: OUT is a folder (else a file).
    Raises :class:`OutputError` with one line saying why OUT cannot be written."""
    out = Path(out)
    with os_errors(out):
        out.parent.mkdir(parents=True, exist_ok=True)
    if os.path.lexists(out):
        check_not_input(out, inputs)
        if folder and not out.is_dir():
            raise OutputError(f"{out} is a file, not an output folder")
        if not folder and out.is_dir():
            raise OutputError(f"{out} is a folder; name an output file")
        empty = folder and not any(out.iterdir())
        if not overwrite and not empty:
            raise OutputError(f"{out} exists already (pass --overwrite to replace it)")
    with _lock(out):
        clean_stale_partials(out)
        yield out


@contextlib.contextmanager
def staged_folder(out: str | Path, overwrite: bool = False, inputs=()):
    """Claim OUT (:func:`claim_output`), yield a fresh staging folder beside it, and when the block
    completes put the staging folder in place of OUT (:func:`~echofusion.io.atomic.replace_path`);
    on an error the staging folder is deleted and OUT is left as it was."""
    out = Path(out)
    with claim_output(out, overwrite, folder=True, inputs=inputs):
        staging = partial_path(out)
        try:
            with os_errors(out):
                staging.mkdir()
            try:
                yield staging
            except OutputError as exc:   # name the file by where it was meant to go, not the staging folder
                raise OutputError(str(exc).replace(str(staging), str(out))) from None
            replace_path(staging, out)
        finally:
            _remove(staging)
