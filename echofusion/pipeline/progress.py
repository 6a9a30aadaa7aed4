"""Per-frame progress on stderr: a tqdm bar (rate, time left, last status) on a terminal, a plain
line every few frames otherwise (logs, CI), nothing when off (``--quiet``)."""

from __future__ import annotations

import sys
import time

PLAIN_EVERY = 5


class Progress:
    """``update(result)`` once per decided frame; ``close()`` at the end. ``total``: the frames
    expected (None: unknown, e.g. live)."""

    def __init__(self, enabled: bool, total: int | None = None, stream=None):
        self.enabled, self.total = enabled, total
        self.stream = stream or sys.stderr
        self.done = 0
        self.localised = 0
        self._start = None
        self._bar = None
        if enabled and getattr(self.stream, "isatty", lambda: False)():
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc="tracking", unit="frame", file=self.stream, dynamic_ncols=True,
                             leave=True)

    def update(self, result) -> None:
        if not self.enabled:
            return
        if self._start is None:
            self._start = time.perf_counter()
        self.done += 1
        self.localised += int(result.localised)
        if self._bar is not None:
            self._bar.set_postfix_str(f"localised {self.localised}, last: {result.status}", refresh=False)
            self._bar.update(1)
            return
        if self.done % PLAIN_EVERY == 0 or self.done == self.total:
            rate = self.done / max(time.perf_counter() - self._start, 1e-9)
            of = f"/{self.total}" if self.total else ""
            print(f"tracking: {self.done}{of} frames ({rate:.1f} frames/s), {self.localised} localised, "
                  f"last: {result.status}", file=self.stream, flush=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
