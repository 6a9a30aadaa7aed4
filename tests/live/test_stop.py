"""StopWatch: the stop file, the frame budget, the idle timeout and a requested stop (a fake clock); its
wait and the signal handler (a signal during the wait)."""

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


# A signal while the main thread sleeps in StopWatch.wait (Python runs the handler there, between
# two bytecodes): the handler takes no lock and does not print through sys.stderr's buffer (it once
# called Event.set while the waiting thread held that Event's lock, and hung). Run apart: a hang
# there is a child killed by the timeout, not a hung test session.
_SIGNAL_DURING_WAIT = """
import os, signal, threading, time
from echofusion.live.stop import StopConditions, StopWatch, stop_on_signals
watch = StopWatch(StopConditions())
with stop_on_signals(watch):
    threading.Timer(0.2, os.kill, args=(os.getpid(), signal.SIGINT)).start()
    t0 = time.monotonic()
    watch.wait(120.0)                             # wakes on the handler's flag, not after 120 s
    print(watch.reason(), round(time.monotonic() - t0, 1))
"""


def test_a_signal_during_the_wait_stops_the_run():
    proc = subprocess.run([sys.executable, "-c", _SIGNAL_DURING_WAIT], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    reason, waited_s = proc.stdout.rsplit(" ", 1)
    assert reason == "Ctrl-C (SIGINT) received"
    assert float(waited_s) < 60.0
    assert "Ctrl-C (SIGINT): finishing the run" in proc.stderr


def test_wait_returns_early_on_a_request_from_another_thread_and_sleeps_otherwise():
    w = StopWatch(StopConditions())
    t0 = time.monotonic()
    w.wait(0.2)
    assert time.monotonic() - t0 >= 0.2           # nothing asked: the whole wait
    threading.Timer(0.1, w.request, args=("asked",)).start()
    t0 = time.monotonic()
    w.wait(60.0)
    assert time.monotonic() - t0 < 30.0 and w.reason() == "asked"
