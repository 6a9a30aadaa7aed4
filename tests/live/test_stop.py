"""StopWatch: the stop file, the frame budget, the idle timeout and a requested stop (a fake clock); its
wait and the signal handler (a signal while the wait holds its lock)."""

import subprocess
import sys
import threading
import time

import pytest

from echofusion.errors import InputError
from echofusion.live.stop import StopConditions, StopWatch


def test_each_condition_stops_and_says_why(tmp_path):
    t = [0.0]
    clock = lambda: t[0]  # noqa: E731
    w = StopWatch(StopConditions(stop_file=tmp_path / "STOP", max_frames=3, idle_timeout_s=10), clock=clock)
    assert w.reason() is None
    t[0] = 9.0
    w.frame_done()                      # a frame resets the idle time
    t[0] = 18.0
    assert w.reason() is None
    t[0] = 19.5
    assert "no new frame for 10 s" in w.reason()
    w.frame_done()
    assert w.reason() is None
    (tmp_path / "STOP").touch()
    assert "stop file" in w.reason()
    (tmp_path / "STOP").unlink()
    w.frame_done()
    assert "frame budget of 3" in w.reason()
    w2 = StopWatch(StopConditions(), clock=clock)
    t[0] = 1e9
    assert w2.reason() is None          # no condition: runs until asked
    w2.request("Ctrl-C (SIGINT) received")
    assert w2.reason() == "Ctrl-C (SIGINT) received"


@pytest.mark.parametrize("kwargs", [{"max_frames": 0}, {"idle_timeout_s": 0}, {"idle_timeout_s": -1}])
def test_bad_conditions_are_input_errors(kwargs):
    with pytest.raises(InputError):
        StopConditions(**kwargs)


# The main thread holds the lock of the Event that StopWatch.wait waits on when the signal arrives
# (Python runs the handler there, between two bytecodes): the handler must neither take that lock
# (Event.set would wait for ever) nor print through sys.stderr's buffer. Run apart: a deadlock
# there is a hung child, killed by the timeout, not a hung test session.
_SIGNAL_WHILE_LOCKED = """
import os, signal, sys, time
from echofusion.live.stop import StopConditions, StopWatch, stop_on_signals
watch = StopWatch(StopConditions())
with stop_on_signals(watch):
    with watch._event._cond:                      # as inside Event.wait, between its waits
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(100000):
            pass                                  # the handler runs here
    t0 = time.monotonic()
    watch.wait(120.0)                             # wakes on the handler's flag, not after 120 s
    print(watch.reason(), round(time.monotonic() - t0, 1))
"""


def test_a_signal_that_comes_while_the_wait_holds_its_lock_stops_the_run():
    proc = subprocess.run([sys.executable, "-c", _SIGNAL_WHILE_LOCKED], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    reason, waited_s = proc.stdout.rsplit(" ", 1)
    assert reason == "Ctrl-C (SIGINT) received"
    assert float(waited_s) < 60.0
    assert "Ctrl-C (SIGINT): finishing the run" in proc.stderr


def test_wait_returns_at_once_on_a_request_from_another_thread_and_sleeps_otherwise():
    w = StopWatch(StopConditions())
    t0 = time.monotonic()
    w.wait(0.2)
    assert time.monotonic() - t0 >= 0.2           # nothing asked: the whole wait
    threading.Timer(0.1, w.request, args=("asked",)).start()
    t0 = time.monotonic()
    w.wait(60.0)
    assert time.monotonic() - t0 < 30.0 and w.reason() == "asked"
