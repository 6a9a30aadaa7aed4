"""StopWatch: the stop file, the frame budget, the idle timeout and a requested stop (a fake clock)."""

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
