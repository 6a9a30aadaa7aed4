"""The --follow loop with a recording stand-in for the Pipeline: a folder filled by a writer thread
while it runs (renamed files, a slow write under the final name), the stop file, the idle timeout,
the frame budget; each time a complete run folder and the live view."""

import json

import numpy as np
import pytest

from echofusion.io.run_folder import read_run
from echofusion.live.folder import FolderSource
from echofusion.live.session import LiveRun, run_live
from echofusion.live.stop import StopConditions, StopWatch
from echofusion.live.watch import FolderWatcher

from .helpers import Exporter, RecordingPipeline, random_volumes


def follow(folder, out, conditions, view_every=2):
    pipeline = RecordingPipeline()
    run = LiveRun(pipeline, out, live_dir=out.with_name("view"), view_every=view_every, progress=False,
                  inputs=[folder])
    source = FolderSource(FolderWatcher(folder, settle_s=0.2), frame_interval_s=0.25)
    metrics, why = run_live(source, run, StopWatch(conditions), poll_s=0.02)
    return pipeline, run, metrics, why


def test_a_folder_filled_while_it_is_followed(tmp_path):
    folder, out = tmp_path / "export", tmp_path / "run"
    folder.mkdir()
    volumes = random_volumes(6)
    writer = Exporter(folder, volumes, slow=2, pause_s=1.0)   # 0003 lands complete while 0002 is half written
    writer.start()
    pipeline, run, metrics, why = follow(folder, out, StopConditions(max_frames=6, idle_timeout_s=60))
    writer.join()
    assert writer.error is None
    assert why == "frame budget of 6 reached" and metrics["frames"] == 6
    assert len(pipeline.volumes) == 6
    for got, sent in zip(pipeline.volumes, volumes):       # every volume whole, in order, once
        np.testing.assert_array_equal(got.array, sent.array)
        assert got.same_grid(sent)
    assert pipeline.times == [0.0, 0.25, 0.5, 0.75, 1.0, 1.25]
    record = read_run(out).record
    assert record.frame_indices == tuple(range(6))
    view = out.with_name("view")
    status = json.loads((view / "status.json").read_text())
    assert status["frames"] == 6 and status["localised_frames"] == 6
    assert status["coverage"]["fraction"] == pytest.approx(run.coverage.fraction) and run.coverage.fraction > 0.5
    assert (view / "coverage.png").read_bytes()[:4] == b"\x89PNG" and (view / "mesh.ply").is_file()
    assert "coverage.png" in (view / "index.html").read_text()
    assert len((view / "trajectory.tum").read_text().strip().splitlines()) == 6
    assert not [p for p in view.iterdir() if p.name.startswith(".")]    # no temporary file left


def test_the_stop_file_ends_the_run(tmp_path):
    import threading
    import time

    folder, out = tmp_path / "export", tmp_path / "run"
    folder.mkdir()
    Exporter(folder, random_volumes(3)).run()
    pipeline = RecordingPipeline()

    def stop_after_three():          # a user who sees three frames done and stops the scan
        deadline = time.monotonic() + 120
        while len(pipeline.volumes) < 3 and time.monotonic() < deadline:
            time.sleep(0.02)
        (folder / "STOP").touch()

    threading.Thread(target=stop_after_three, daemon=True).start()
    run = LiveRun(pipeline, out, view_every=2, progress=False, inputs=[folder])
    source = FolderSource(FolderWatcher(folder, settle_s=0.2))
    metrics, why = run_live(source, run, StopWatch(StopConditions(stop_file=folder / "STOP")), poll_s=0.02)
    assert why == f"stop file {folder / 'STOP'} found"
    assert metrics["frames"] == 3 and read_run(out).record.frames == 3
    assert (tmp_path / "run.live" / "coverage.png").is_file()     # the default live view: OUT.live


def test_the_idle_timeout_ends_the_run_with_what_came(tmp_path):
    folder, out = tmp_path / "export", tmp_path / "run"
    folder.mkdir()
    writer = Exporter(folder, random_volumes(2))
    writer.run()                       # written before the follower starts
    (folder / "notes.txt").write_text("not a volume")
    pipeline, run, metrics, why = follow(folder, out, StopConditions(idle_timeout_s=1.0), view_every=5)
    assert why == "no new frame for 1 s" and metrics["frames"] == 2
    assert read_run(out).record.frames == 2
    # finish() refreshed the view once more although 2 frames are fewer than view_every
    assert json.loads((out.with_name("view") / "status.json").read_text())["frames"] == 2


def test_out_is_checked_before_the_run_starts(tmp_path):
    from echofusion.errors import OutputError

    folder = tmp_path / "export"
    folder.mkdir()
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "x").write_text("old")
    with pytest.raises(OutputError, match="exists already"):
        LiveRun(RecordingPipeline(), tmp_path / "taken", progress=False)
    with pytest.raises(OutputError, match="holds"):
        LiveRun(RecordingPipeline(), tmp_path, progress=False, inputs=[folder])


def test_a_run_in_which_no_frame_came_writes_nothing_and_says_so(tmp_path):
    from echofusion.errors import InputError

    folder = tmp_path / "export"
    folder.mkdir()
    with pytest.raises(InputError, match="no frame came before the run stopped"):
        follow(folder, tmp_path / "run", StopConditions(idle_timeout_s=0.3))
    assert not (tmp_path / "run").exists()


class InterruptedWhileWriting(RecordingPipeline):
    """Ctrl-C twice while the run folder is being written (after some of its files, before its seal)."""

    def finish(self, out, overwrite=False):
        import os
        import signal

        from echofusion.io.run_folder import write_run
        from echofusion.io.trajectory import write_tum

        with write_run(out, overwrite=overwrite) as run:
            write_tum(run.trajectory, [0.0], [np.eye(4)])
            os.kill(os.getpid(), signal.SIGINT)      # the first: "finishing the run"
            os.kill(os.getpid(), signal.SIGINT)      # the second: abort
            raise AssertionError("not interrupted")


def test_ctrl_c_twice_while_the_run_is_written_leaves_no_run(tmp_path, capfd):
    folder, out = tmp_path / "export", tmp_path / "run"
    folder.mkdir()
    Exporter(folder, random_volumes(2)).run()
    run = LiveRun(InterruptedWhileWriting(), out, progress=False, inputs=[folder])
    source = FolderSource(FolderWatcher(folder, settle_s=0))
    with pytest.raises(KeyboardInterrupt):
        run_live(source, run, StopWatch(StopConditions(max_frames=2)), poll_s=0.01)
    assert not out.exists()                                    # nothing that could pass for a run
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".run")] == []   # no staging left
    assert "again to abort" in capfd.readouterr().err        # written to fd 2 (no lock in a handler)
