"""End to end on a simulated fetal-head sequence: a run folder made from the ground truth with a
known model-frame offset, compounded with `echofusion compound`, evaluated with `echofusion evaluate`."""

import json

import numpy as np
import pytest

from echofusion.cli.main import main
from echofusion.geometry import se3
from echofusion.io.mesh import read_mesh, write_mesh
from echofusion.io.run_folder import RunFolder, seal
from echofusion.io.sequence import read_sequence
from echofusion.io.trajectory import write_tum

T_MODEL_FROM_TARGET = se3.from_rotvec_deg([-30, 15, 80], [-20.0, 40.0, 7.0])


@pytest.fixture(scope="module")
def simulated(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    root = tmp_path_factory.mktemp("sim")
    cfg = SimulationConfig(preset="fetal-head", frames=6, seed=3, size=64, spacing_mm=2.0, absent_frames=1)
    return simulate_sequence(cfg, root / "seq", progress=False)


def test_groundtruth_run_evaluates_to_known_answers(simulated, tmp_path):
    import open3d as o3d

    seq = read_sequence(simulated)
    run = tmp_path / "run"
    run.mkdir()
    visible = sorted(seq.groundtruth)
    assert 0 < len(visible) < len(seq)  # one frame shows no target
    times = [seq.frames[i].time_s for i in visible]
    write_tum(run / "trajectory.tum", times, [T_MODEL_FROM_TARGET @ seq.groundtruth[i] for i in visible])
    (run / "fragments.json").write_text(json.dumps({
        "policy": "relocalise", "main_fragment": 0,
        "frames": [{"index": f.index, "time_s": f.time_s, "status": "tracked" if f.index in visible else "lost",
                    "fragment": 0 if f.index in visible else None} for f in seq.frames],
        "fragments": [{"id": 0, "trajectory": "trajectory.tum"}]}))
    # the true surface pushed 0.5 mm outwards along its normals, in the model frame
    v, t = read_mesh(seq.file(seq.meta["target_surface"]))
    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(v), o3d.utility.Vector3iVector(t.astype(np.int32)))
    m.compute_vertex_normals()
    write_mesh(run / "mesh.ply", se3.apply(T_MODEL_FROM_TARGET, v + 0.5 * np.asarray(m.vertex_normals)), t)
    assert main(["compound", str(simulated), str(run), "--poses", str(run / "trajectory.tum"),
                 "--spacing-mm", "1.5", "--margin-mm", "4"]) == 0
    (run / "metrics.json").write_text("{}")
    seal(RunFolder(run), [f.index for f in seq.frames])
    assert main(["evaluate", str(simulated), str(run)]) == 0
    r = json.loads((run / "evaluation.json").read_text())
    assert r["ate_rmse_mm"] < 1e-3 and r["ate_rmse_deg"] < 1e-3 and r["rpe_trans_mm"] < 1e-3
    assert r["surface_error_mm"] == pytest.approx(0.5, abs=0.05)
    absent = [f.index for f in seq.frames if f.index not in visible]
    # the frame without the target is lost: a loss when it follows a tracked frame
    assert r["tracking_losses"] == (0 if absent == [0] else 1) and r["frames"] == len(seq)
    assert r["fraction_localised_in_main_model"] == pytest.approx(1.0)
    # the compounded volume, made with the same poses, holds the target it was built around
    assert r["compounding_coverage"] > 0.6
