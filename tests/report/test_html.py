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
    page = path.read_text(encoding="utf-8")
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
    page = write_run_report(d).read_text(encoding="utf-8")
    assert "no compounded.nii.gz" in page
    alts = re.findall(r"<img alt='([^']*)' src='data:image/png", page)
    assert alts == ["frame status", "trajectory", "surface render of mesh.ply"]   # nothing drawn from absent files


def test_report_refuses_an_incomplete_run(run_dir):
    d, _ = run_dir
    (d / "mesh.ply").unlink()
    with pytest.raises(InputError, match="not a complete run: mesh.ply"):
        write_run_report(d)


def test_report_on_missing_folder(tmp_path):
    with pytest.raises(InputError):
        write_run_report(tmp_path / "nothing")


def test_report_answers_a_persons_questions(run_dir):
    """Title block, percentages, the reason of each loss/relocalisation next to the status strip,
    per-frame accuracy, and the mesh section over the compounded slices."""
    d, seq = run_dir
    fragments = json.loads((d / "fragments.json").read_text(encoding="utf-8"))
    fragments["frames"][3]["reason"] = "ICP residual 4.2 mm > 2.0 mm"
    fragments["frames"][4]["reason"] = "found again by the label search"
    (d / "fragments.json").write_text(json.dumps(fragments))
    metrics = json.loads((d / "metrics.json").read_text(encoding="utf-8"))
    metrics.update({"input": "/data/seq7", "command_line": "echofusion run /data/seq7 run --segmenter unet",
                    "segmenter": {"kind": "unet", "target": "fetal-head", "training_data": "fh_all2", "step": 2600,
                                  "git_commit": "3417857045edcec", "backend": "torch", "flips": 2}})
    (d / "metrics.json").write_text(json.dumps(metrics))
    evaluation = json.loads((d / "evaluation.json").read_text(encoding="utf-8"))
    evaluation.update({"fraction_localised_in_main_model": 0.875, "compounding_coverage": 0.5,
                       "rpe_per_frame": {"times_s": [0.1, 0.2], "trans_mm": [0.3, 0.4], "rot_deg": [0.5, 0.6]},
                       "dice_per_frame": {"0": 0.9, "1": 0.8}})
    (d / "evaluation.json").write_text(json.dumps(evaluation))
    seal(RunFolder(d), range(8))                  # the run's record vouches for the edited files
    seq.meta["simulation"] = {"seed": 42}
    page = write_run_report(d, seq).read_text(encoding="utf-8")
    for text in ("/data/seq7", "echofusion run /data/seq7 run --segmenter unet", "fh_all2", "step 2600",
                 "simulation seed", ">42<", "EchoFusion version", "report written", "2 test-time flips"):
        assert text in page, text
    assert "main model (%)" in page and ">87.5<" in page and ">50<" in page  # fractions as percentages
    assert "ICP residual 4.2 mm &gt; 2.0 mm" in page and "found again by the label search" in page
    assert "1 lost, 1 relocalised, 0 reset" in page
    assert "per-frame RPE, rotation and Dice" in page
    assert "id='report-status'" in page or 'id="report-status"' in page


def test_error_and_accuracy_figures_label_every_axis_with_its_unit():
    from echofusion.report.figures import error_figure
    from echofusion.report.panels import truth_over_time_figure

    fig = error_figure({"times_s": [0, 1], "trans_mm": [1, 2], "rot_deg": [3, 4]}, "ATE")
    assert [ax.get_ylabel() for ax in fig.axes] == ["translation (mm)", "rotation (deg)"]
    assert fig.axes[-1].get_xlabel() == "time (s)"
    fig = truth_over_time_figure({"rpe_per_frame": {"times_s": [0.1], "trans_mm": [1], "rot_deg": [2]},
                                  "dice_per_frame": {"3": 0.5}}, {3: 0.3})
    assert [ax.get_ylabel() for ax in fig.axes] == ["RPE translation (mm)", "RPE rotation (deg)", "Dice"]
    assert list(fig.axes[2].lines[0].get_xdata()) == [0.3]  # Dice placed at its frame's time


def test_model_slices_draw_the_mesh_section_on_mm_axes():
    import open3d as o3d

    from echofusion.report.panels import model_slices_figure, plane_section

    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=8.0, resolution=30)
    v, t = np.asarray(sphere.vertices), np.asarray(sphere.triangles)
    segments = plane_section(v, t, axis=2, value_mm=0.0)
    radii = np.linalg.norm(segments[:, :, :2], axis=-1)
    np.testing.assert_allclose(radii, 8.0, atol=0.2)  # the equator
    np.testing.assert_allclose(segments[:, :, 2], 0.0, atol=1e-9)
    volume = Volume(np.ones((20, 20, 20), np.float32), spacing_zyx_mm=(1.0, 1.0, 1.0), origin_xyz_mm=(-10, -10, -10))
    fig = model_slices_figure(volume, v, t)
    axes = [ax for ax in fig.axes if ax.get_xlabel().endswith("(mm)")]
    assert [(ax.get_xlabel(), ax.get_ylabel()) for ax in axes] == [("x (mm)", "y (mm)"), ("x (mm)", "z (mm)"),
                                                                   ("y (mm)", "z (mm)")]
    assert all(len(ax.collections) == 1 for ax in axes)  # the mesh section
    letters = {tx.get_text() for ax in axes for tx in ax.texts}
    assert letters == set("RLAPIS")
    assert any(ax.get_ylabel() == "compounded intensity" for ax in fig.axes)  # the colour bar
    np.testing.assert_allclose(axes[0].get_xlim(), (-10.5, 9.5))
