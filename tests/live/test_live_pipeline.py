"""Live mode end to end with the real Pipeline on a simulated sequence (oracle labels): a folder
filled by a writer while ``echofusion run --follow`` runs in a subprocess, Ctrl-C, and the
OpenIGTLink loop on loopback; poses checked against the ground truth and against ``echofusion run``
on the same sequence (one code path: the same poses)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from echofusion.evaluate import evaluate_run
from echofusion.evaluate.trajectory import ate
from echofusion.geometry import se3
from echofusion.io.run_folder import read_run
from echofusion.io.sequence import read_sequence
from echofusion.io.trajectory import read_tum

from .helpers import Exporter

ROOT = Path(__file__).resolve().parents[2]
ATE_MM, ATE_DEG = 1.0, 2.0        # the oracle's tolerance on these small sequences (README: 0.15 mm / 0.34 deg at 128^3)


def echofusion(*args, **kwargs):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.Popen([sys.executable, "-m", "echofusion", *args], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)


def export_labels(seq, folder: Path) -> None:
    from echofusion.io.volume import write_volume

    folder.mkdir()
    for i, frame in enumerate(seq.frames):
        write_volume(seq.label(i), folder / f"{i:04d}.nii.gz")


POSE_MM, POSE_DEG = 0.15, 0.1    # as the pipeline's own tests (test_pipeline_api.assert_same_run): Open3D's tracking is not bit-reproducible


def assert_same_poses(run_dir: Path, batch_dir: Path) -> None:
    """The same poses as ``run`` gave on the sequence (the same code; ``run`` prepares frames ahead
    in a thread, and Open3D's tracking is reproducible only to float noise)."""
    t_live, T_live = read_tum(run_dir / "trajectory.tum")
    t_batch, T_batch = read_tum(batch_dir / "trajectory.tum")
    np.testing.assert_allclose(t_live, t_batch, atol=1e-5)
    for A, B in zip(T_live, T_batch):
        D = se3.invert(B) @ A
        assert np.linalg.norm(D[:3, 3]) < POSE_MM
        assert np.degrees(np.arccos(np.clip((np.trace(D[:3, :3]) - 1) / 2, -1, 1))) < POSE_DEG


def test_follow_a_folder_filled_while_it_runs(simulated, tmp_path):
    seq_dir, batch, config = simulated
    seq = read_sequence(seq_dir)
    export, labels, out = tmp_path / "export", tmp_path / "labels", tmp_path / "run"
    export.mkdir()
    export_labels(seq, labels)
    interval = seq.frames[1].time_s - seq.frames[0].time_s
    proc = echofusion("run", "--follow", str(export), str(out), "--segmenter", "oracle", "--labels", str(labels),
                      "--sector", str(seq_dir / "sequence.json"), "--config", str(config), "--frame-interval-s",
                      str(interval), "--max-frames", str(len(seq)), "--settle-s", "0.2", "--view-every", "3")
    writer = Exporter(export, [seq.volume(i) for i in range(len(seq))], slow=3, pause_s=1.5, gap_s=0.1)
    writer.start()
    stdout, stderr = proc.communicate(timeout=600)
    writer.join()
    assert writer.error is None
    assert proc.returncode == 0, stderr
    assert f"{len(seq)} frames" in stdout and "stopped: frame budget" in stdout
    status_lines = [l for l in stderr.splitlines() if l.startswith("live: frame ")]
    assert len(status_lines) == len(seq) and "frames/s" in status_lines[-1]
    assert "0004.nii.gz" in status_lines[4]                       # in order, the slow 0003 before it
    run = read_run(out)
    assert run.record.frame_indices == tuple(f.index for f in seq.frames)
    assert_same_poses(out, batch)                                  # what `run` gives on the sequence
    r = evaluate_run(seq, out)
    assert r["ate_rmse_mm"] < ATE_MM and r["ate_rmse_deg"] < ATE_DEG, r
    view = out.with_name("run.live")
    status = json.loads((view / "status.json").read_text())
    assert status["frames"] == len(seq) and 0 < status["coverage"]["fraction"] < 1
    assert (view / "coverage.png").read_bytes()[:4] == b"\x89PNG"


def follow_until(seq_dir, config, export, labels, out, frames_given, *extra):
    """``run --follow`` in a subprocess, returned once it has been given ``frames_given`` frames."""
    proc = echofusion("run", "--follow", str(export), str(out), "--segmenter", "oracle", "--labels", str(labels),
                      "--sector", str(seq_dir / "sequence.json"), "--config", str(config), "--settle-s", "0.1",
                      "--view-every", "1", *extra)
    status = out.with_name(out.name + ".live") / "status.json"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if status.is_file() and json.loads(status.read_text())["frames_given"] >= frames_given:
            break
        time.sleep(0.1)
    return proc


def communicate_or_kill(proc, timeout_s: float = 120.0):
    """``proc.communicate()``; a child that has not ended within ``timeout_s`` is killed (so that a
    hang cannot outlive the test) and the ``TimeoutExpired`` raised."""
    try:
        return proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        raise


def test_ctrl_c_finishes_the_run_and_a_second_signal_aborts_it(simulated, tmp_path):
    seq_dir, batch, config = simulated
    seq = read_sequence(seq_dir)
    export, labels = tmp_path / "export", tmp_path / "labels"
    export.mkdir()
    export_labels(seq, labels)
    Exporter(export, [seq.volume(i) for i in range(4)]).run()     # four frames, then the scanner pauses
    out = tmp_path / "run"
    proc = follow_until(seq_dir, config, export, labels, out, 4)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = communicate_or_kill(proc)
    assert proc.returncode == 0, stderr
    assert "stopped: Ctrl-C (SIGINT) received" in stdout
    assert read_run(out).record.frames == 4
    # SIGTERM twice: the run is aborted, or (had it finished first) complete; never a partial OUT
    out2 = tmp_path / "run2"
    proc = follow_until(seq_dir, config, export, labels, out2, 4, "--stop-file", str(tmp_path / "never"))
    proc.send_signal(signal.SIGTERM)
    time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = communicate_or_kill(proc)
    assert proc.returncode in (0, 130), stderr
    if proc.returncode == 130:
        assert "interrupted" in stderr
    if out2.exists():   # the second signal may land just after the run was put in place: then it is complete
        assert read_run(out2).record.frames == 4
    else:
        assert proc.returncode == 130
    leftovers = [p.name for p in tmp_path.iterdir() if ".partial-" in p.name or p.name.endswith(".lock")]
    assert leftovers == []


def test_openigtlink_loop_poses_against_the_truth(simulated, tmp_path, igtl_server):
    import dataclasses

    from echofusion import Pipeline, PipelineConfig
    from echofusion.config import load_config
    from echofusion.live.igtl_link import IgtlSource
    from echofusion.live.session import LiveRun, run_live
    from echofusion.live.stop import StopConditions, StopWatch
    from echofusion.segment.oracle import OracleSegmenter

    from .helpers import Scanner

    seq_dir, batch, config_file = simulated
    seq = read_sequence(seq_dir)
    server, port = igtl_server
    stamps = [1.7e9 + f.time_s for f in seq.frames]          # the scanner's clock (s since 1970)
    scanner = Scanner(server, [seq.volume(i) for i in range(len(seq))], stamps)
    scanner.start()
    config = dataclasses.replace(load_config(PipelineConfig(), config_file), sector=str(seq_dir / "sequence.json"),
                                 progress=False)
    run = LiveRun(Pipeline(config, OracleSegmenter(seq)), tmp_path / "run", view_every=4, progress=False)
    metrics, why = run_live(IgtlSource("127.0.0.1", port), run, StopWatch(StopConditions(max_frames=len(seq),
                                                                                             idle_timeout_s=300)))
    scanner.join(60)
    assert scanner.error is None and why == f"frame budget of {len(seq)} reached"
    assert [k for k, _, _ in scanner.replies] == list(range(len(seq)))
    assert all(text.startswith(f"frame={k} status=") for k, text, _ in scanner.replies)
    # the poses that came back over the wire: TRANSFORM HeadToVolume = T_volume_from_model in RAS
    times, T_model_from_volume = [], []
    for k, _, transform in scanner.replies:
        if transform is not None:
            _, T_volume_from_model, stamp = transform
            assert stamp == pytest.approx(stamps[k], abs=1e-3)
            times.append(seq.frames[k].time_s)
            T_model_from_volume.append(se3.invert(T_volume_from_model))
    t_batch, T_batch = read_tum(batch / "trajectory.tum")
    np.testing.assert_allclose(times, t_batch, atol=1e-6)
    np.testing.assert_allclose(np.stack(T_model_from_volume)[:, :3, 3], T_batch[:, :3, 3], atol=POSE_MM)
    times_ref, T_ref = seq.groundtruth_trajectory()
    a = ate(T_ref, np.stack(T_model_from_volume), times_ref, np.array(times))
    assert a["rmse_mm"] < ATE_MM and a["rmse_deg"] < ATE_DEG
    assert read_run(tmp_path / "run").record.frames == len(seq)
    assert_same_poses(tmp_path / "run", batch)
    assert all(r.segmentation is None for r in run.pipeline.results)   # memory stays bounded on a long scan


def test_igtl_command_with_the_network(simulated, tmp_path, igtl_server):
    """``echofusion run --igtl`` as a user runs it (its own process, the shipped network): a status
    for every frame sent, a complete run folder."""
    from .helpers import Scanner

    seq_dir, _, config = simulated
    seq = read_sequence(seq_dir)
    server, port = igtl_server
    scanner = Scanner(server, [seq.volume(i) for i in range(3)], [100.0, 100.5, 101.0])
    scanner.start()
    proc = echofusion("run", "--igtl", f"127.0.0.1:{port}", str(tmp_path / "run"), "--config", str(config),
                      "--sector", str(seq_dir / "sequence.json"), "--max-frames", "3", "--idle-timeout-s", "300")
    stdout, stderr = proc.communicate(timeout=600)
    scanner.join(60)
    assert proc.returncode in (0, 3), stderr          # 3: the network found the target in no frame
    assert scanner.error is None and [k for k, _, _ in scanner.replies] == [0, 1, 2]
    assert "receiving from OpenIGTLink" in stderr and "3 frames" in stdout
    assert read_run(tmp_path / "run").record.frames == 3


@pytest.mark.parametrize("argv, message", [
    (["run", "--follow", "/nonexistent/export", "OUT"], "no such folder to follow"),
    (["run", "--igtl", "localhost:notaport", "OUT"], "HOST:PORT"),
    (["run", "--igtl", "localhost:18944", "OUT", "--segmenter", "oracle"], "--labels"),
    (["run", "--follow", "EXPORT", "OUT", "--max-frames", "0"], "frame budget"),
])
def test_bad_live_options_exit_2_with_one_line(argv, message, tmp_path, capsys):
    from echofusion.cli.main import main

    (tmp_path / "export").mkdir()
    argv = [a.replace("OUT", str(tmp_path / "o")).replace("EXPORT", str(tmp_path / "export")) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("echofusion run: error:") and message in err[0], err
