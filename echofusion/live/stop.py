"""When a live run stops: a stop file, a frame budget, an idle timeout, or Ctrl-C / SIGTERM.

A first SIGINT (Ctrl-C) or SIGTERM asks the run to stop after the frame in hand; the run then
writes its run folder. A second one interrupts at once (``KeyboardInterrupt``): the run folder,
being built in a staging folder, is then not put in place, and OUT keeps what it held before.

The signal handler takes no lock and writes its message straight to file descriptor 2: Python runs
it in the main thread between two bytecodes, possibly while that thread holds a lock it would need
(a ``threading.Event``'s, which a loop waiting on it holds between its waits: ``Event.set`` there
waited for ever) or is inside a write to ``sys.stderr`` (a reentrant write raises). So a stop is a
plain flag, and :meth:`StopWatch.wait` sleeps in slices of ``SIGNAL_POLL_S``, looking at it.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import signal
import threading
import time
from pathlib import Path

SIGNAL_POLL_S = 0.05   # how soon a wait sees a requested stop


@dataclasses.dataclass
class StopConditions:
    """``stop_file``: stop once this file exists; ``max_frames``: stop after this many frames
    (None: no budget); ``idle_timeout_s``: stop when no new frame came for this long (None: wait
    for ever)."""

    stop_file: Path | None = None
    max_frames: int | None = None
    idle_timeout_s: float | None = None

    def __post_init__(self):
        from echofusion.errors import InputError

        if self.stop_file is not None:
            self.stop_file = Path(self.stop_file)
        if self.max_frames is not None and int(self.max_frames) < 1:
            raise InputError(f"the frame budget must be at least 1, got {self.max_frames}")
        if self.idle_timeout_s is not None and not float(self.idle_timeout_s) > 0:
            raise InputError(f"the idle timeout must be a positive number of seconds, got {self.idle_timeout_s}")


class StopWatch:
    """Tells a live loop whether to stop and why. ``frames``: frames processed so far (the loop
    calls :meth:`frame_done`); the idle time counts from the start or the last frame."""

    def __init__(self, conditions: StopConditions, clock=time.monotonic):
        self.conditions, self.clock = conditions, clock
        self.frames = 0
        self._last = clock()
        self.signalled: str | None = None      # set by the signal handler (or by another thread)

    def frame_done(self) -> None:
        self.frames += 1
        self._last = self.clock()

    def request(self, why: str) -> None:
        """Ask the loop to stop: a flag, no lock (safe in a signal handler and from another thread);
        a :meth:`wait` sees it within ``SIGNAL_POLL_S``."""
        self.signalled = self.signalled or why

    def reason(self) -> str | None:
        """Why the loop should stop now, or None to go on."""
        c = self.conditions
        if self.signalled:
            return self.signalled
        if c.max_frames is not None and self.frames >= c.max_frames:
            return f"frame budget of {c.max_frames} reached"
        if c.stop_file is not None and c.stop_file.exists():
            return f"stop file {c.stop_file} found"
        if c.idle_timeout_s is not None and self.clock() - self._last >= c.idle_timeout_s:
            return f"no new frame for {c.idle_timeout_s:g} s"
        return None

    def wait(self, seconds: float) -> None:
        """Sleep up to ``seconds`` (wall time), waking within ``SIGNAL_POLL_S`` of a :meth:`request`."""
        deadline = time.monotonic() + seconds
        while not self.signalled and (left := deadline - time.monotonic()) > 0:
            time.sleep(min(left, SIGNAL_POLL_S))


@contextlib.contextmanager
def stop_on_signals(watch: StopWatch):
    """While the block runs: the first SIGINT/SIGTERM asks ``watch`` to stop, the next raises
    ``KeyboardInterrupt``. Only in the main thread (signals cannot be caught elsewhere); the
    previous handlers come back afterwards."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    names = {signal.SIGINT: "Ctrl-C (SIGINT)", signal.SIGTERM: "SIGTERM"}

    def handler(signum, _frame):
        if watch.signalled:
            raise KeyboardInterrupt
        watch.request(f"{names.get(signum, signum)} received")
        message = (f"\nechofusion: {names.get(signum, signum)}: finishing the run "
                   "(again to abort without writing it)\n")
        with contextlib.suppress(OSError):
            os.write(2, message.encode())

    previous = {s: signal.signal(s, handler) for s in names}
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
