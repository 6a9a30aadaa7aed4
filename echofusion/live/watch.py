"""Which files of a watched folder are complete volumes, in the order to read them.

A scanner (or a script) exports volumes into a folder while ``echofusion run --follow`` reads
them. A file is taken only when it is complete:

* its name is a volume's (:data:`echofusion.io.sequence.VOLUME_SUFFIXES`) and not a temporary one
  (a dot-file, ``*.part``, ``*.tmp``, ``*.partial``, ``*.crdownload``, ``*~``): a writer that
  writes under a temporary name and then renames is read the moment the final name appears
  (after the settle interval below);
* its size and modification time have not changed for ``settle_s`` seconds (a writer that
  writes under the final name): a file that still fails to read after that (a writer that paused
  longer than ``settle_s``) is tried again when it changes, and skipped with a warning if it stays
  unchanged and unreadable for ``give_up_s``.

Files are read once each, in the order of their names (natural order: ``frame2`` before
``frame10``) or of their modification times; a file not yet complete holds back those after it,
so that frames are never taken out of order. Two-file formats (``.mhd``/``.raw``, ``.nhdr``):
write the data file first and the header last.
"""

from __future__ import annotations

import dataclasses
import os
import re
import time
from pathlib import Path

from echofusion.errors import InputError
from echofusion.io.sequence import VOLUME_SUFFIXES

TEMPORARY_SUFFIXES = (".part", ".tmp", ".partial", ".crdownload", ".download", ".swp", "~")
ORDERS = ("name", "time")


def is_volume_name(name: str) -> bool:
    """A final (not temporary) name of a volume file."""
    lower = name.lower()
    return (not name.startswith(".") and not lower.endswith(TEMPORARY_SUFFIXES)
            and lower.endswith(VOLUME_SUFFIXES))


def natural_key(name: str) -> list:
    """Sort key reading digit runs as numbers (``f2`` < ``f10``)."""
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", name)]


@dataclasses.dataclass
class _Seen:
    signature: tuple[int, int]   # (size in bytes, mtime in ns)
    since: float                 # monotonic time the signature was first seen
    failed: str | None = None    # the read error of this signature, if a read failed


class FolderWatcher:
    """Polls ``folder`` and hands out its complete volume files in order, each once.

    ``settle_s``: how long size and modification time must stay the same; ``order``: ``"name"``
    or ``"time"``; ``give_up_s``: how long an unreadable, unchanged file holds back the next ones
    before it is skipped. ``clock``: a monotonic clock in seconds (tests pass their own)."""

    def __init__(self, folder: str | Path, settle_s: float = 0.5, order: str = "name", give_up_s: float = 10.0,
                 clock=time.monotonic):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise InputError(f"no such folder to follow: {self.folder}")
        if order not in ORDERS:
            raise InputError(f"the order of the files must be one of {', '.join(ORDERS)}, not {order!r}")
        if not (settle_s >= 0 and give_up_s > 0):
            raise InputError("the settle and give-up intervals must be positive numbers of seconds")
        self.settle_s, self.order, self.give_up_s, self.clock = float(settle_s), order, float(give_up_s), clock
        self.done: set[str] = set()
        self.skipped: list[tuple[str, str]] = []   # (name, why)
        self._seen: dict[str, _Seen] = {}

    def _candidates(self) -> list[tuple[str, tuple[int, int]]]:
        out = []
        try:
            entries = list(os.scandir(self.folder))
        except OSError as exc:
            raise InputError(f"cannot list {self.folder}: {exc.strerror}") from None
        for entry in entries:
            if entry.name in self.done or not is_volume_name(entry.name):
                continue
            try:
                st = entry.stat()
                if not entry.is_file():
                    continue
            except OSError:          # renamed or removed meanwhile
                continue
            out.append((entry.name, (st.st_size, st.st_mtime_ns)))
        key = (lambda c: (c[1][1], natural_key(c[0]))) if self.order == "time" else (lambda c: natural_key(c[0]))
        return sorted(out, key=key)

    def poll(self) -> list[Path]:
        """The files that are complete now and come next in order (possibly none). Each path
        handed out is marked done only by :meth:`taken` or :meth:`failed`."""
        now = self.clock()
        candidates = self._candidates()
        for name, signature in candidates:           # every file settles from when it was first seen
            seen = self._seen.get(name)
            if seen is None or seen.signature != signature:
                self._seen[name] = _Seen(signature, now)
        ready = []
        for name, _ in candidates:
            seen = self._seen[name]
            if seen.failed is not None:
                if now - seen.since >= self.give_up_s:
                    self.skipped.append((name, seen.failed))
                    self.done.add(name)
                    continue
                break                                  # unreadable and unchanged: wait for it to change
            if now - seen.since < self.settle_s:
                break                                  # not settled: holds back the ones after it
            ready.append(self.folder / name)
        return ready

    def taken(self, path: Path) -> None:
        """``path`` was read: never hand it out again."""
        self.done.add(path.name)
        self._seen.pop(path.name, None)

    def failed(self, path: Path, reason: str) -> None:
        """Reading ``path`` failed: try again when it changes, skip it after ``give_up_s`` unchanged."""
        seen = self._seen.get(path.name)
        if seen is not None:
            seen.failed = reason
