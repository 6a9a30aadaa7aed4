"""The run folder as a type: names, the completion record, staging and replacement."""

import json

import numpy as np
import pytest

from echofusion.errors import InputError, OutputError
from echofusion.io.atomic import write_text
from echofusion.io.mesh import write_mesh
from echofusion.io.run_folder import RECORD, RunFolder, read_run, seal, write_run
from echofusion.io.trajectory import write_tum


def fill(run: RunFolder, tag: str) -> None:
    write_tum(run.trajectory, [0.0], [np.eye(4)])
    write_text(run.fragments, json.dumps({"tag": tag}))
    write_mesh(run.mesh, np.eye(3), np.array([[0, 1, 2]]))
    write_text(run.metrics, "{}")


def test_write_seal_read(tmp_path):
    out = tmp_path / "run"
    with write_run(out) as run:
        assert run.path != out and run.name == "run" and not out.exists()   # built beside OUT
        fill(run, "first")
        record = seal(run, [3, 4, 5])
    assert record.frames == 3 and (record.mesh_vertices, record.mesh_triangles) == (3, 1)
    done = read_run(out)
    assert done.record == record and done.fragment_trajectory_name(2) == "fragments/fragment_2.tum"
    assert set(done.record.files) == {"trajectory.tum", "fragments.json", "mesh.ply", "metrics.json"}
    assert json.loads((out / RECORD).read_text())["frame_indices"] == [3, 4, 5]


def test_unsealed_or_failing_runs_never_replace_a_complete_one(tmp_path):
    out = tmp_path / "run"
    with write_run(out) as run:
        fill(run, "first")
        seal(run, [0])
    with pytest.raises(OutputError, match="exists already"):
        with write_run(out):
            pass
    with pytest.raises(OutputError, match="without its completion record"):
        with write_run(out, overwrite=True) as run:
            fill(run, "second")            # never sealed
    with pytest.raises(RuntimeError):
        with write_run(out, overwrite=True) as run:
            fill(run, "third")
            raise RuntimeError("a failure before the seal")
    assert json.loads((out / "fragments.json").read_text())["tag"] == "first"
    with write_run(out, overwrite=True) as run:
        fill(run, "fourth")
        seal(run, [0])
    assert json.loads((read_run(out).fragments).read_text())["tag"] == "fourth"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]     # no staging or lock left


def test_read_run_refuses_what_the_record_does_not_vouch_for(tmp_path):
    out = tmp_path / "run"
    with write_run(out) as run:
        fill(run, "x")
        seal(run, [0])
    (out / "fragments.json").write_text('{"tag": "changed!"}')
    with pytest.raises(InputError, match="fragments.json has"):
        read_run(out)
    (out / "fragments.json").write_text('{"tag": "x"}')
    assert read_run(out)
    doc = json.loads((out / RECORD).read_text())
    doc["files"]["../../etc/passwd"] = 1
    (out / RECORD).write_text(json.dumps(doc))
    with pytest.raises(InputError, match="outside the run folder"):
        read_run(out)
    (out / RECORD).write_text("[]")
    with pytest.raises(InputError, match="completion record"):
        read_run(out)
    with pytest.raises(OutputError, match="without trajectory.tum, fragments.json, mesh.ply"):
        seal(RunFolder(tmp_path / "empty"), [0])
