"""End to end: ``echofusion run SEQ OUT --segmenter oracle`` on a small simulated sequence."""

import json

import numpy as np
import pytest

from echofusion.cli.main import main


@pytest.fixture(scope="module")
def small_sequence(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = tmp_path_factory.mktemp("seq") / "seq"
    simulate_sequence(SimulationConfig(preset="fetal-head", frames=8, seed=3, size=64, spacing_mm=1.5,
                                       absent_frames=1), out, progress=False)
    return out


def test_run_oracle_writes_every_output(small_sequence, tmp_path, capsys):
    out = tmp_path / "run"
    config = tmp_path / "config.toml"
    config.write_text("image_size_px = 96\n[compound]\nspacing_mm = 1.5\n")
    rc = main(["run", str(small_sequence), str(out), "--segmenter", "oracle", "--config", str(config)])
    assert rc == 0
    for name in ("trajectory.tum", "fragments.json", "mesh.ply", "compounded.nii.gz", "metrics.json", "report.html"):
        assert (out / name).is_file(), name
    fragments = json.loads((out / "fragments.json").read_text())
    metrics = json.loads((out / "metrics.json").read_text())
    assert fragments["policy"] == "relocalise" and fragments["main_fragment"] == 0
    assert len(fragments["frames"]) == metrics["frames"] == 8
    statuses = [f["status"] for f in fragments["frames"]]
    assert set(statuses) <= {"initial", "tracked", "relocalised", "lost", "reset"}
    assert "lost" in statuses  # the absent frame (target not in view) is lost, not integrated
    for key in ("tracked_frames", "tracking_losses", "longest_tracked_run", "relocalisations", "peak_memory_mb"):
        assert key in metrics
    assert set(metrics["seconds_per_frame"]) >= {"segment", "geometry", "depth", "track", "integrate", "raycast", "total"}
    lines = [l for l in (out / "trajectory.tum").read_text().splitlines() if l.strip()]
    in_main = [f for f in fragments["frames"] if f["fragment"] == 0]
    assert len(lines) == len(in_main) == metrics["tracked_frames"]
    # timestamps are the frames' time_s
    times = sorted(float(l.split()[0]) for l in lines)
    np.testing.assert_allclose(times, sorted(f["time_s"] for f in in_main), atol=1e-6)
    # the first localised frame defines the model frame: T_model_from_volume = identity
    first = np.array(lines[0].split()[1:], float)
    np.testing.assert_allclose(first, [0, 0, 0, 0, 0, 0, 1], atol=1e-6)
    err = capsys.readouterr().err
    assert "frames/s" in err


def test_run_reset_policy(small_sequence, tmp_path):
    out = tmp_path / "run"
    config = tmp_path / "config.toml"
    config.write_text("image_size_px = 96\ncompound_enabled = false\nreport = false\n")
    assert main(["run", str(small_sequence), str(out), "--segmenter", "oracle", "--on-loss", "reset",
                 "--config", str(config), "--quiet", "--trajectory-units", "m"]) == 0
    fragments = json.loads((out / "fragments.json").read_text())
    assert fragments["policy"] == "reset"
    for fragment in fragments["fragments"]:
        assert (out / fragment["trajectory"]).is_file()
        assert "translation unit: m" in (out / fragment["trajectory"]).read_text().splitlines()[0]
        if fragment["id"] != 0:
            assert fragment["trajectory"] == f"fragments/fragment_{fragment['id']}.tum"


@pytest.mark.parametrize("argv", [
    ["run", "/nonexistent/sequence", "OUT", "--segmenter", "oracle"],
])
def test_bad_input_exits_2_with_one_line(argv, tmp_path, capsys):
    argv = [a.replace("OUT", str(tmp_path / "o")) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("echofusion run: error:")


def test_bad_config_and_unlabelled_sequence_exit_2(small_sequence, tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    for text in ("[tracking]\nvoxel = 3\n", "[tracking.tsdf]\nvoxel_size_mm = -1\n", "[tracking]\non_loss = 'x'\n",
                 "image_size_px = 4\n"):
        bad.write_text(text)
        assert main(["run", str(small_sequence), str(tmp_path / "o"), "--segmenter", "oracle", "--config", str(bad)]) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
    plain = tmp_path / "plain"
    plain.mkdir()
    import shutil

    shutil.copy(next((small_sequence / "volumes").iterdir()), plain / "0000.nii.gz")
    assert main(["run", str(plain), str(tmp_path / "o2"), "--segmenter", "oracle"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "labels" in err[0]


def test_a_run_that_never_localises_the_target_says_so_and_exits_3(small_sequence, tmp_path, capsys):
    """Labels without the target (the oracle then sees nothing): the run folder is complete, the
    summary and a plain line say that no frame was localised, exit status 3 (not 0, not 2)."""
    import shutil

    from echofusion.cli.run import NOT_LOCALISED_EXIT
    from echofusion.io.run_folder import read_run
    from echofusion.io.volume import read_volume, write_volume

    seq = tmp_path / "seq"
    shutil.copytree(small_sequence, seq)
    for label in sorted((seq / "labels").iterdir()):
        volume = read_volume(label)
        write_volume(volume.with_array(np.zeros_like(volume.array)), label)
    config = tmp_path / "config.toml"
    config.write_text("image_size_px = 64\nreport = false\n")
    out = tmp_path / "run"
    rc = main(["run", str(seq), str(out), "--segmenter", "oracle", "--config", str(config), "--quiet"])
    captured = capsys.readouterr()
    assert rc == NOT_LOCALISED_EXIT == 3
    assert "8 frames, 0 localised" in captured.out
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and "not localised in any of the 8 frames" in err[0]
    assert read_run(out).record.frames == 8 and json.loads((out / "metrics.json").read_text())["tracked_frames"] == 0
