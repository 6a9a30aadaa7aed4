"""evaluate_run and the evaluate/compound commands on a fabricated sequence and run folder with
known perturbations: a rigid model-frame offset (ATE 0), a mesh 0.5 mm outside the true surface,
a compounded volume over half the target, one tracking loss."""

import json

import numpy as np
import pytest

from echofusion.cli.main import main
from echofusion.errors import InputError
from echofusion.evaluate import evaluate_run
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.run_folder import RunFolder, seal
from echofusion.io.sequence import SequenceWriter, read_sequence
from echofusion.io.trajectory import write_tum
from echofusion.io.volume import Volume, write_volume

R_MM = 8.0
T_MODEL_FROM_TARGET = se3.from_rotvec_deg([10, 70, -20], [30.0, -12.0, 5.0])
N = 24


def write_sphere(path, radius_mm, T=np.eye(4)):
    import open3d as o3d

    m = o3d.geometry.TriangleMesh.create_sphere(radius=radius_mm, resolution=80)
    m.vertices = o3d.utility.Vector3dVector(se3.apply(T, np.asarray(m.vertices)))
    assert o3d.io.write_triangle_mesh(str(path), m)


def gt_pose(i):
    # the volume's centre (12, 12, 12) mm looks at the target from around it
    return se3.from_rotvec_deg([0, 0, 15.0 * i]) @ se3.make_pose(translation_mm=(-12.0, -12.0, -12.0))


def label_of(T_target_from_volume):
    v = Volume(np.zeros((N, N, N), np.uint8))
    k, j, i = np.meshgrid(*[np.arange(N)] * 3, indexing="ij")
    pts = v.physical_points(np.stack([i, j, k], -1).reshape(-1, 3).astype(float))
    inside = np.linalg.norm(se3.apply(T_target_from_volume, pts), axis=1) <= R_MM
    return v.with_array(inside.reshape(N, N, N).astype(np.uint8))


@pytest.fixture
def seq_and_run(tmp_path):
    seq_dir, run_dir = tmp_path / "seq", tmp_path / "run"
    probe = SectorGeometry(apex_mm=(12.0, -10.0, 12.0), radius_min_mm=5.0, radius_max_mm=60.0)
    with SequenceWriter(seq_dir, target="fetal-head", probe=probe) as w:
        for i in range(6):
            visible = i < 5
            T = gt_pose(i)
            lab = label_of(T) if visible else Volume(np.zeros((N, N, N), np.uint8))
            vol = lab.with_array((lab.array * 150 + 30).astype(np.uint8))
            w.add_frame(vol, 0.1 * i, label=lab, T_target_from_volume=T if visible else None,
                        extra={"target_visible": visible})
        w.add_file("target_surface.ply", lambda p: write_sphere(p, R_MM), key="target_surface")
    run_dir.mkdir()
    tracked = [0, 1, 2, 3]  # frame 4 lost (target visible), frame 5 lost (no target)
    write_tum(run_dir / "trajectory.tum", [0.1 * i for i in tracked],
              [T_MODEL_FROM_TARGET @ gt_pose(i) for i in tracked])
    statuses = ["initial", "tracked", "tracked", "tracked", "lost", "lost"]
    (run_dir / "fragments.json").write_text(json.dumps({
        "policy": "relocalise", "main_fragment": 0,
        "frames": [{"index": i, "time_s": 0.1 * i, "status": s, "fragment": 0 if s != "lost" else None}
                   for i, s in enumerate(statuses)],
        "fragments": [{"id": 0, "first": 0, "last": 3, "frames": 4, "trajectory": "trajectory.tum"}]}))
    write_sphere(run_dir / "mesh.ply", R_MM + 0.5, T_MODEL_FROM_TARGET)
    # compounded volume in the model frame, non-zero over the half of the target with x_target > 0
    # (0.5 mm voxels whose centres sit at +-0.25 mm around the cut, so sampling splits it evenly)
    grid = Volume(np.zeros((61, 61, 61), np.float32), (0.5, 0.5, 0.5), (-15.25, -15.25, -15.25))  # target frame
    k, j, i = np.meshgrid(*[np.arange(61)] * 3, indexing="ij")
    x_target = grid.physical_points(np.stack([i, j, k], -1).reshape(-1, 3).astype(float))[:, 0]
    # express the same grid in the model frame: origin and direction moved by T_model_from_target
    R, t = T_MODEL_FROM_TARGET[:3, :3], T_MODEL_FROM_TARGET[:3, 3]
    comp = Volume((x_target > 0).reshape(61, 61, 61).astype(np.float32) * 9.0, (0.5, 0.5, 0.5),
                  tuple(R @ np.array(grid.origin_xyz_mm) + t), R)
    write_volume(comp, run_dir / "compounded.nii.gz")
    (run_dir / "segmentations").mkdir()
    seq = read_sequence(seq_dir)
    for f in tracked:
        lab = seq.label(f)
        if f == 1:
            lab = lab.with_array(np.zeros_like(lab.array))  # a missed segmentation: Dice 0
        write_volume(lab, run_dir / "segmentations" / f"{f:04d}.nii.gz")
    (run_dir / "metrics.json").write_text("{}")
    seal(RunFolder(run_dir), range(6))
    return seq_dir, run_dir


def test_evaluate_run_known_answers(seq_and_run):
    seq_dir, run_dir = seq_and_run
    r = evaluate_run(read_sequence(seq_dir), run_dir)
    assert r["ate_rmse_mm"] < 1e-4 and r["ate_rmse_deg"] < 1e-3
    assert r["ate_origin_rmse_mm"] < 1e-4 and r["ate_origin_rmse_deg"] < 1e-3   # the same offset at every frame
    assert r["rpe_trans_mm"] < 1e-4 and r["rpe_rot_deg"] < 1e-3
    np.testing.assert_allclose(np.array(r["T_target_from_model"]), se3.invert(T_MODEL_FROM_TARGET), atol=1e-5)
    assert r["surface_error_mm"] == pytest.approx(0.5, abs=0.05)
    assert r["surface_error_p95_mm"] == pytest.approx(0.5, abs=0.08)
    assert r["compounding_coverage"] == pytest.approx(0.5, abs=0.03)
    assert r["frames"] == 6 and r["tracking_losses"] == 1 and r["longest_tracked_run"] == 4
    assert r["fraction_localised_in_main_model"] == pytest.approx(4 / 5)  # 5 target-visible frames
    assert r["dice_mean"] == pytest.approx(0.75)
    assert len(r["ate_per_frame"]["trans_mm"]) == 4 and len(r["rpe_per_frame"]["trans_mm"]) == 3
    assert r["ate_per_fragment"][0]["matched"] == 4 and r["ate_per_fragment"][0]["rmse_mm"] < 1e-4
    json.dumps(r, allow_nan=False)  # valid JSON


def test_reset_run_fragments_each_aligned_alone(seq_and_run):
    """Two fragments with different model frames: each fragment's ATE is 0 under its own alignment."""
    seq_dir, run_dir = seq_and_run
    other = se3.from_rotvec_deg([0, 0, 90], [1.0, 2.0, 3.0])
    (run_dir / "fragments").mkdir()
    write_tum(run_dir / "fragments" / "fragment_1.tum", [0.4], [other @ gt_pose(4)])
    doc = json.loads((run_dir / "fragments.json").read_text())
    doc["policy"] = "reset"
    doc["frames"][4].update(status="reset", fragment=1)
    doc["fragments"].append({"id": 1, "first": 4, "last": 4, "frames": 1, "trajectory": "fragments/fragment_1.tum"})
    (run_dir / "fragments.json").write_text(json.dumps(doc))
    seal(RunFolder(run_dir), range(6))
    r = evaluate_run(read_sequence(seq_dir), run_dir)
    assert [f["id"] for f in r["ate_per_fragment"]] == [0, 1]
    assert all(f["rmse_mm"] < 1e-4 for f in r["ate_per_fragment"])
    # tracked -> reset (a loss; frame 4 starts fragment 1), then frame 5 lost after it (another)
    assert r["tracking_losses"] == 2 and r["fraction_localised_in_main_model"] == pytest.approx(4 / 5)
    (run_dir / "fragments" / "fragment_1.tum").unlink()
    with pytest.raises(InputError, match="fragment_1.tum"):    # the record lists it: not a complete run
        evaluate_run(read_sequence(seq_dir), run_dir)
    seal(RunFolder(run_dir), range(6))
    with pytest.raises(InputError, match="fragment_1.tum"):    # fragments.json names it
        evaluate_run(read_sequence(seq_dir), run_dir)


def test_evaluate_cli_writes_evaluation_json(seq_and_run, capsys):
    seq_dir, run_dir = seq_and_run
    assert main(["evaluate", str(seq_dir), str(run_dir)]) == 0
    doc = json.loads((run_dir / "evaluation.json").read_text())
    for key in ("ate_rmse_mm", "ate_rmse_deg", "rpe_trans_mm", "rpe_rot_deg", "tracking_losses",
                "longest_tracked_run", "frames", "fraction_localised_in_main_model", "dice_mean",
                "surface_error_mm", "surface_error_p95_mm", "compounding_coverage"):
        assert key in doc
    assert "ate_rmse_mm" in capsys.readouterr().out


def test_missing_run_file_names_it(seq_and_run, capsys):
    seq_dir, run_dir = seq_and_run
    (run_dir / "mesh.ply").unlink()
    with pytest.raises(InputError, match="mesh.ply"):
        evaluate_run(read_sequence(seq_dir), run_dir)
    assert main(["evaluate", str(seq_dir), str(run_dir)]) == 2
    err = capsys.readouterr().err
    assert "mesh.ply" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_compound_cli_with_ground_truth_poses(seq_and_run, tmp_path, capsys):
    """Compounding the labels' grey values with the true poses puts the bright sphere back in the
    target frame: the compounded volume is bright inside the true sphere and dark outside."""
    seq_dir, _ = seq_and_run
    out = tmp_path / "comp.nii.gz"
    assert main(["compound", str(seq_dir), str(out), "--poses", str(seq_dir / "groundtruth.tum"),
                 "--mode", "mean", "--spacing-mm", "1.0", "--margin-mm", "3"]) == 0
    from echofusion.io.volume import read_volume

    v = read_volume(out)
    k, j, i = np.meshgrid(*[np.arange(s) for s in v.shape], indexing="ij")
    r = np.linalg.norm(v.physical_points(np.stack([i, j, k], -1).reshape(-1, 3).astype(float)), axis=1).reshape(v.shape)
    a = v.array
    assert np.all(np.abs(a[r < R_MM - 1.5] - 180.0) < 1.0)
    seen = a > 0
    assert np.all(np.abs(a[seen & (r > R_MM + 1.5)] - 30.0) < 1.0)
    # bad input: one line, exit 2
    assert main(["compound", str(seq_dir), str(out)]) == 2
    assert "--poses" in capsys.readouterr().err


def test_empty_mesh_and_empty_trajectory(seq_and_run):
    """A run that fused nothing: figures it cannot have are None, the rest is still reported."""
    seq_dir, run_dir = seq_and_run
    (run_dir / "mesh.ply").write_text("ply\nformat ascii 1.0\nelement vertex 0\nelement face 0\n"
                                      "property list uchar int vertex_indices\nend_header\n")
    seal(RunFolder(run_dir), range(6), mesh_vertices=0, mesh_triangles=0)
    r = evaluate_run(read_sequence(seq_dir), run_dir)
    assert r["surface_error_mm"] is None and "no mesh vertices" in r["surface_error_note"]
    assert r["ate_rmse_mm"] < 1e-4
    (run_dir / "trajectory.tum").write_text("")
    seal(RunFolder(run_dir), range(6), mesh_vertices=0, mesh_triangles=0)
    r = evaluate_run(read_sequence(seq_dir), run_dir)
    assert r["ate_rmse_mm"] is None and r["compounding_coverage"] is None and r["frames"] == 6


def test_compound_cli_sector_choice(seq_and_run, tmp_path, capsys):
    """--sector none compounds whole volumes (more of the grid covered than with sequence.json's sector)."""
    seq_dir, _ = seq_and_run
    covered = {}
    for policy in ("auto", "none"):
        out = tmp_path / f"{policy}.nii.gz"
        assert main(["compound", str(seq_dir), str(out), "--poses", str(seq_dir / "groundtruth.tum"), "--mode",
                     "mean", "--spacing-mm", "1.0", "--sector", policy]) == 0
        covered[policy] = float(capsys.readouterr().out.rsplit("frames, ", 1)[1].split("%")[0])
    assert covered["none"] > covered["auto"]


def test_run_of_another_sequence_is_refused(seq_and_run, tmp_path, capsys):
    """A run whose frames are not the sequence's (fewer frames, or other frame indices, as its
    completion record says) is refused with one line and exit status 2, and no evaluation.json is
    written."""
    from echofusion.io.run_folder import RunFolder, seal

    seq_dir, run_dir = seq_and_run
    indices = list(range(6))
    seal(RunFolder(run_dir), indices[:4])                             # a 4-frame run against the 6-frame sequence
    with pytest.raises(InputError, match="made from 4 frames"):
        evaluate_run(read_sequence(seq_dir), run_dir)
    assert main(["evaluate", str(seq_dir), str(run_dir)]) == 2
    err = capsys.readouterr().err
    assert "not from this sequence" in err and len(err.strip().splitlines()) == 1
    assert not (run_dir / "evaluation.json").exists()
    seal(RunFolder(run_dir), [i + 10 for i in indices])              # same count, other indices
    with pytest.raises(InputError, match="indices 10..15"):
        evaluate_run(read_sequence(seq_dir), run_dir)
    seal(RunFolder(run_dir), indices)                                 # its own frames again: evaluated
    assert main(["evaluate", str(seq_dir), str(run_dir)]) == 0
