"""write_run_report: one self-contained HTML file with the run's figures and tables."""

import base64
import json
import re

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.mesh import write_mesh
from echofusion.io.run_folder import RunFolder, seal
from echofusion.io.sequence import Frame, Sequence
from echofusion.io.trajectory import write_tum
from echofusion.io.volume import Volume, write_volume
from echofusion.report.html import write_run_report


@pytest.fixture
def run_dir(tmp_path):
    import open3d as o3d

    d = tmp_path / "run"
    d.mkdir()
    gt = [se3.from_rotvec_deg([0, 0, 6.0 * k], [0, -60, 0]) for k in range(8)]
    T_model_from_target = se3.make_pose(translation_mm=(5.0, 0, 0))
    write_tum(d / "trajectory.tum", 0.1 * np.arange(8), [T_model_from_target @ T for T in gt])
    statuses = ["initial", "tracked", "tracked", "lost", "relocalised", "tracked", "tracked", "tracked"]
    (d / "fragments.json").write_text(json.dumps({
        "policy": "relocalise", "main_fragment": 0, "fragments": [{"id": 0}],
        "frames": [{"index": k, "time_s": 0.1 * k, "status": s, "fragment": None if s == "lost" else 0}
                   for k, s in enumerate(statuses)]}))
    (d / "metrics.json").write_text(json.dumps({"frames": 8, "tracked_frames": 8, "tracking_losses": 0,
                                                "longest_tracked_run": 8, "relocalisations": 0,
                                                "seconds_per_frame": {"track": 0.013, "total": 0.05}}))
    (d / "evaluation.json").write_text(json.dumps({"ate_rmse_mm": 0.4321, "surface_error_mm": None,
                                                   "T_target_from_model": se3.invert(T_model_from_target).tolist(),
                                                   "ate_per_frame": {"times_s": [0.0, 0.1], "trans_mm": [0.1, 0.2],
                                                                     "rot_deg": [0.01, 0.02]}}))
    m = o3d.geometry.TriangleMesh.create_sphere(radius=30.0, resolution=20)
    write_mesh(d / "mesh.ply", np.asarray(m.vertices), np.asarray(m.triangles))
    write_volume(Volume(np.random.default_rng(0).random((20, 24, 28)).astype(np.float32)), d / "compounded.nii.gz")
    seq = Sequence(frames=[Frame(index=k, time_s=0.1 * k) for k in range(8)], groundtruth=dict(enumerate(gt)))
    seal(RunFolder(d), range(8))
    return d, seq


def test_report_embeds_every_figure_and_table(run_dir):
    d, seq = run_dir
    path = write_run_report(d, seq)
    assert path == d / "report.html"
    page = path.read_text()
    images = re.findall(r"src='data:image/png;base64,([A-Za-z0-9+/=]+)'", page)
    assert len(images) == 5  # status strip, trajectory, per-frame error, surface, slices
    for b64 in images:
        assert base64.b64decode(b64)[:8] == b"\x89PNG\r\n\x1a\n"
    assert "0.4321" in page and "ms per frame" in page and ">13<" in page  # 0.013 s -> 13 ms
    assert "relocalise" in page
    assert "src='http" not in page and "<link" not in page  # self-contained


def test_report_without_optional_files(run_dir):
    d, _ = run_dir
    for name in ("compounded.nii.gz", "evaluation.json"):
        (d / name).unlink()
    seal(RunFolder(d), range(8))
    page = write_run_report(d).read_text()
    assert "no compounded.nii.gz" in page
    assert page.count("data:image/png") == 3  # the status strip, the trajectory and the surface


def test_report_refuses_an_incomplete_run(run_dir):
    d, _ = run_dir
    (d / "mesh.ply").unlink()
    with pytest.raises(InputError, match="not a complete run: mesh.ply"):
        write_run_report(d)


def test_report_on_missing_folder(tmp_path):
    with pytest.raises(InputError):
        write_run_report(tmp_path / "nothing")
