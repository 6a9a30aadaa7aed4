"""Report figures draw the data they are given."""

import numpy as np

from echofusion.geometry import se3
from echofusion.report.figures import decimate, figure_png, status_figure, surface_figure, trajectory_figure
from echofusion.report.html import table


def poses(n=10):
    return np.stack([se3.from_rotvec_deg([0, 0, 5.0 * k], [k, 2 * k, -k]) for k in range(n)])


def test_trajectory_figure_draws_aligned_estimate_beside_ground_truth():
    t = np.arange(10) * 0.1
    gt = poses()
    T_model_from_target = se3.from_rotvec_deg([0, 90, 0], [10, 0, 0])
    est = T_model_from_target[None] @ gt
    fig = trajectory_figure(t, est, t, gt, se3.invert(T_model_from_target))
    ax3 = fig.axes[0]
    gt_line, est_line = ax3.lines[0], ax3.lines[1]
    # in the target frame the aligned estimate lies on the ground truth
    np.testing.assert_allclose(np.array(est_line.get_data_3d()).T, np.array(gt_line.get_data_3d()).T, atol=1e-9)
    assert len(fig.axes) == 4  # 3D + x, y, z against time
    np.testing.assert_allclose(fig.axes[2].lines[1].get_ydata(), gt[:, 1, 3], atol=1e-9)
    assert figure_png(fig)[:8] == b"\x89PNG\r\n\x1a\n"


def test_trajectory_figure_without_alignment_puts_ground_truth_in_the_model_frame():
    """No alignment: the ground truth (target frame) is anchored at the first estimated frame, so an
    exact estimate in another frame lies on it (the two frames are not mixed)."""
    t = np.arange(10) * 0.1
    gt = poses()
    T_model_from_target = se3.from_rotvec_deg([0, 90, 0], [10, 0, 0])
    est = T_model_from_target[None] @ gt
    fig = trajectory_figure(t, est, t, gt)
    gt_line, est_line = fig.axes[0].lines[0], fig.axes[0].lines[1]
    np.testing.assert_allclose(np.array(gt_line.get_data_3d()).T, np.array(est_line.get_data_3d()).T, atol=1e-9)
    assert "model frame" in fig.axes[0].get_title()


def test_trajectory_figure_without_ground_truth():
    fig = trajectory_figure(np.arange(3.0), poses(3))
    assert len(fig.axes[0].lines) == 1 and "model frame" in fig.axes[0].get_title()


def test_surface_figure_decimates_large_meshes():
    import open3d as o3d

    m = o3d.geometry.TriangleMesh.create_sphere(radius=20.0, resolution=80)
    v, t = np.asarray(m.vertices), np.asarray(m.triangles)
    assert len(t) > 10000
    v2, t2 = decimate(v, t, 2000)
    assert len(t2) <= 2000 and np.allclose(np.linalg.norm(v2, axis=1), 20.0, atol=1.0)
    fig = surface_figure(v, t, max_triangles=2000)
    assert len(fig.axes) == 2 and len(figure_png(fig)) > 1000
    assert len(surface_figure(np.zeros((0, 3)), np.zeros((0, 3), int)).axes) == 1


def test_table_formats_and_escapes():
    html = table([("a<b", 1.23456789), ("missing", None), ("nan", float("nan")), ("n", 3)])
    assert "a&lt;b" in html and "1.235" in html and html.count("n/a") == 2 and ">3<" in html


def test_status_figure_colours_each_frame():
    from matplotlib.colors import to_hex

    from echofusion.report.figures import STATUS_COLOURS

    statuses = ["initial", "tracked", "lost", "reset", "tracked"]
    doc = {"frames": [{"index": k, "status": s, "fragment": None if s == "lost" else int(k >= 3)}
                      for k, s in enumerate(statuses)]}
    ax = status_figure(doc).axes[0]
    spans = ax.patches
    assert len(spans) == 5
    assert [to_hex(p.get_facecolor()) for p in spans] == [STATUS_COLOURS[s] for s in statuses]
    assert [t.get_text() for t in ax.texts] == ["0", "1"]  # fragment 0 starts at frame 0, fragment 1 at frame 3
