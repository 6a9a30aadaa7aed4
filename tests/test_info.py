"""``echofusion info``: (x, y, z) grids with direction, the probe as a table, meshes, run folders."""

import json

import numpy as np
import open3d as o3d
from scipy.spatial.transform import Rotation

from echofusion.cli.main import main
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.mesh import write_mesh
from echofusion.io.sequence import SequenceWriter
from echofusion.io.volume import Volume


def _info(capsys, *argv):
    assert main(["info", *argv]) == 0
    return capsys.readouterr().out


def _squash(text):
    """One space between words, lines kept (the text's column width depends on its longest name)."""
    return "\n".join(" ".join(line.split()) for line in text.splitlines())


def test_sequence_grid_is_xyz_with_direction_and_probe_table(tmp_path, capsys):
    R = Rotation.from_euler("z", 30, degrees=True).as_matrix()
    vol = Volume(np.zeros((4, 5, 6), np.uint8), spacing_zyx_mm=(3.0, 2.0, 1.0), origin_xyz_mm=(10, 20, 30), direction=R)
    probe = SectorGeometry(apex_mm=(0.0, -25.0, 0.0), azimuth_fov_deg=75.0, elevation_fov_deg=65.0)
    with SequenceWriter(tmp_path / "s", target="fetal-head", probe=probe) as w:
        w.add_frame(vol, 0.0, label=vol)
        w.add_frame(vol, 0.5)
    doc = json.loads(_info(capsys, str(tmp_path / "s"), "--json"))
    assert doc["size_xyz"] == [6, 5, 4] and doc["spacing_xyz_mm"] == [1.0, 2.0, 3.0]
    assert doc["origin_xyz_mm"] == [10.0, 20.0, 30.0]
    np.testing.assert_allclose(doc["direction"], R, atol=1e-6)
    assert doc["frame_volumes"] == {"label": 1} and doc["probe"]["azimuth_fov_deg"] == 75.0
    text = _info(capsys, str(tmp_path / "s"))
    assert "  azimuth fov" in text and "  apex" in text
    text = _squash(text)
    assert "size (x, y, z) 6 x 5 x 4 voxels" in text
    assert "spacing (x, y, z) (1, 2, 3) mm" in text and "origin (x, y, z) (10, 20, 30) mm" in text
    assert "columns: x, y, z index axes" in text and "0.866025" in text
    assert "label" in text and "1 of 2 frames" in text
    assert "azimuth fov 75 deg" in text and "apex (0, -25, 0) mm" in text
    assert "{" not in text  # no Python dicts


def test_mesh_counts_bounds_and_watertightness(tmp_path, capsys):
    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=10.0, resolution=10)
    v, t = np.asarray(sphere.vertices), np.asarray(sphere.triangles)
    write_mesh(tmp_path / "closed.ply", v, t)
    write_mesh(tmp_path / "open.ply", v, t[:-4])
    closed = json.loads(_info(capsys, str(tmp_path / "closed.ply"), "--json"))
    assert closed["vertices"] == len(v) and closed["triangles"] == len(t) and closed["watertight"] is True
    np.testing.assert_allclose(closed["bounds_min_xyz_mm"], [-10, -10, -10], atol=0.01)
    np.testing.assert_allclose(closed["bounds_max_xyz_mm"], [10, 10, 10], atol=0.01)
    assert json.loads(_info(capsys, str(tmp_path / "open.ply"), "--json"))["watertight"] is False
    text = _info(capsys, str(tmp_path / "open.ply"))
    assert "watertight no" in _squash(text) and "bounds min (x, y, z)" in text


def test_run_folder_lists_present_and_missing_outputs(tmp_path, capsys):
    run = tmp_path / "run"
    run.mkdir()
    (run / "trajectory.tum").write_text("")
    (run / "metrics.json").write_text(json.dumps({"frames": 8, "tracked_frames": 7, "seconds_per_frame": {}}))
    doc = json.loads(_info(capsys, str(run), "--json"))
    assert doc["kind"] == "run" and doc["outputs"]["trajectory.tum"] and not doc["outputs"]["mesh.ply"]
    assert doc["complete"] is not True and "not a complete run" in doc["complete"]          # no run.json
    assert doc["metrics.json"] == {"frames": 8, "tracked_frames": 7}
    text = _info(capsys, str(run))
    assert "mesh.ply missing" in _squash(text) and "metrics.json: tracked_frames 7" in _squash(text)
