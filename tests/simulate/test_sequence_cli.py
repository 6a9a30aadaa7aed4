"""Simulated sequences on disk: shared format, plain SimpleITK, meshes, the CLI and its bad input."""

import json

import numpy as np
import pytest
import SimpleITK as sitk

from echofusion.cli.main import main
from echofusion.geometry import se3
from echofusion.io.mesh import read_mesh, write_mesh
from echofusion.io.sequence import read_sequence
from echofusion.io.trajectory import read_tum
from echofusion.simulate import SimulationConfig, iter_frames, simulate_sequence


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("sim") / "seq"
    cfg = SimulationConfig(preset="fetal-head", frames=4, seed=8, size=48, spacing_mm=2.5, absent_frames=1)
    simulate_sequence(cfg, out, progress=False)
    return cfg, out


def test_sequence_follows_the_shared_format(written):
    cfg, out = written
    doc = json.loads((out / "sequence.json").read_text())
    assert doc["format"] == "echofusion-sequence" and doc["version"] == 1 and doc["target"] == "fetal-head"
    assert doc["groundtruth"] == "groundtruth.tum" and doc["target_surface"] == "target_surface.ply"
    assert doc["simulation"]["seed"] == 8 and 23 <= doc["simulation"]["gestational_age_weeks"] <= 34
    assert set(doc["probe"]) >= {"apex_mm", "beam_axis", "azimuth_fov_deg", "elevation_fov_deg"}
    visible = [f["target_visible"] for f in doc["frames"]]
    assert visible.count(False) == 1
    for f in doc["frames"]:
        assert f["weak_label"] == f"weak_labels/{f['index']:04d}.nii.gz"
    lines = [line.split() for line in (out / "groundtruth.tum").read_text().splitlines()]
    assert len(lines) == sum(visible) and all(len(line) == 8 for line in lines)
    times, poses = read_tum(out / "groundtruth.tum")
    assert all(se3.is_pose(T, 1e-6) for T in poses)
    frame_times = [f["time_s"] for f in doc["frames"] if f["target_visible"]]
    assert np.allclose(times, frame_times)


def test_config_round_trips_through_sequence_json(written):
    cfg, out = written
    doc = json.loads((out / "sequence.json").read_text())
    assert SimulationConfig.from_json(doc["simulation"]["config"]) == cfg
    sector = read_sequence(out).probe
    cfg2 = SimulationConfig(frames=1, sector=sector, size=48, spacing_mm=2.5)
    assert SimulationConfig.from_json(json.loads(json.dumps(cfg2.to_json()))) == cfg2


def test_files_load_with_plain_simpleitk_and_match_memory(written):
    cfg, out = written
    frames = list(iter_frames(cfg))
    seq = read_sequence(out)
    assert len(seq) == cfg.frames
    for i, f in enumerate(frames):
        img = sitk.ReadImage(str(out / "volumes" / f"{i:04d}.nii.gz"))
        assert img.GetSize() == (48, 48, 48) and img.GetSpacing() == (2.5, 2.5, 2.5)
        assert np.allclose(img.GetOrigin(), cfg.origin_xyz_mm())
        assert np.array_equal(sitk.GetArrayFromImage(img), f.volume.array)
        assert np.array_equal(seq.label(i).array, f.label.array)
        assert np.array_equal(seq.extra_volume(i, "weak_label").array, f.weak_label.array)
        if f.target_visible:
            assert np.allclose(seq.groundtruth_pose(i), f.T_target_from_volume, atol=1e-5)
        else:
            assert seq.groundtruth_pose(i) is None
    vertices, triangles = read_mesh(seq.file(seq.meta["target_surface"]))
    assert len(vertices) > 1000 and triangles.max() < len(vertices)
    # head-sized, centred on the target frame's origin
    extent = vertices.max(axis=0) - vertices.min(axis=0)
    assert 50 < extent.min() and extent.max() < 140


def test_mesh_round_trip(tmp_path):
    v = np.array([[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, 0, 10]], float)
    t = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
    write_mesh(tmp_path / "m.ply", v, t)
    v2, t2 = read_mesh(tmp_path / "m.ply")
    assert np.allclose(v, v2) and np.array_equal(t, t2)


def test_cli_simulate_with_preview_and_dataset(tmp_path, capsys):
    out = tmp_path / "s"
    assert main(["simulate", str(out), "--preset", "phantom", "--frames", "2", "--seed", "1", "--size", "32",
                 "--spacing-mm", "4", "--preview", "--probe", "curvilinear"]) == 0
    assert (out / "preview.png").stat().st_size > 1000
    seq = read_sequence(out)
    assert seq.target == "phantom" and seq.probe.azimuth_offset_mm > 0
    ds = tmp_path / "ds"
    assert main(["simulate-dataset", str(ds), "--sequences", "2", "--frames", "1", "--first-seed", "5",
                 "--size", "24", "--spacing-mm", "5"]) == 0
    doc = json.loads((ds / "dataset.json").read_text())
    assert [s["seed"] for s in doc["sequences"]] == [5, 6]
    assert all((ds / s["path"] / "sequence.json").is_file() for s in doc["sequences"])


@pytest.mark.parametrize("argv", [["--frames", "0"], ["--preset", "uterus"], ["--probe", "linear"],
                                  ["--size", "3"], ["--absent-frames", "5", "--frames", "2"]])
def test_cli_bad_input_exits_2_with_one_line(tmp_path, capsys, argv):
    assert main(["simulate", str(tmp_path / "x"), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("echofusion simulate: error:")
    assert not (tmp_path / "x").exists()


def test_cli_refuses_existing_output(tmp_path, capsys):
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "notes.txt").write_text("the user's")   # an empty folder counts as free
    assert main(["simulate", str(tmp_path / "x"), "--frames", "1"]) == 2
    assert "exists" in capsys.readouterr().err
    assert main(["simulate-dataset", str(tmp_path / "x"), "--sequences", "1", "--frames", "1"]) == 2
