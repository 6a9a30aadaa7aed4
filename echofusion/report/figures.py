"""Figures of a run: trajectory (3D and per axis, against the ground truth when known) and a
surface render of the mesh. Matplotlib ``Figure`` objects (no pyplot, so headless), mm."""

from __future__ import annotations

import io

import numpy as np

AXES = ("x", "y", "z")


def figure_png(fig, dpi: int = 100) -> bytes:
    """PNG bytes of a matplotlib figure."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def trajectory_figure(times_s: np.ndarray, T_model_from_volume: np.ndarray, gt_times_s: np.ndarray | None = None,
                      T_target_from_volume: np.ndarray | None = None, T_target_from_model: np.ndarray | None = None,
                      title: str = "Probe trajectory"):
    """3D path of the volume origins and x/y/z against time.

    T_model_from_volume: (N, 4, 4) estimated poses; with ``T_target_from_model`` (the alignment)
    they are drawn in the target frame beside the ground truth ``T_target_from_volume`` (M, 4, 4);
    without it the ground truth is drawn in the model frame, anchored at the first estimated frame.
    """
    from matplotlib.figure import Figure

    est = np.asarray(T_model_from_volume, float).reshape(-1, 4, 4)
    frame = "model"
    if T_target_from_model is not None:
        est = np.asarray(T_target_from_model, float)[None] @ est
        frame = "target"
    p_est = est[:, :3, 3]
    has_gt = T_target_from_volume is not None and len(T_target_from_volume) > 0
    gt = np.asarray(T_target_from_volume, float).reshape(-1, 4, 4) if has_gt else None
    if has_gt and T_target_from_model is None and len(est) and gt_times_s is not None:
        # no alignment: put the ground truth in the model frame, anchored at the first estimated frame
        j = int(np.argmin(np.abs(np.asarray(gt_times_s, float) - float(np.asarray(times_s)[0]))))
        gt = (est[0] @ np.linalg.inv(gt[j]))[None] @ gt
        frame = "model frame, ground truth anchored at the first frame"
    p_gt = gt[:, :3, 3] if has_gt else None
    fig = Figure(figsize=(11, 4.2))
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    if has_gt:
        ax3.plot(*p_gt.T, color="0.4", lw=1.5, label="ground truth")
    if len(p_est):
        ax3.plot(*p_est.T, color="tab:red", lw=1.2, marker=".", ms=3, label="EchoFusion")
    ax3.set_xlabel("x (mm)")
    ax3.set_ylabel("y (mm)")
    ax3.set_zlabel("z (mm)")
    ax3.set_title(f"{title} ({frame})" if " " in frame else f"{title} ({frame} frame)")
    ax3.legend(loc="upper left", fontsize=8)
    for k, name in enumerate(AXES):
        ax = fig.add_subplot(3, 2, 2 * (k + 1))
        if has_gt:
            ax.plot(gt_times_s, p_gt[:, k], color="0.4", lw=1.5)
        if len(p_est):
            ax.plot(times_s, p_est[:, k], color="tab:red", lw=1.0, marker=".", ms=3)
        ax.set_ylabel(f"{name} (mm)")
        if k < 2:
            ax.tick_params(labelbottom=False)
    ax.set_xlabel("time (s)")
    return fig


def decimate(vertices_mm: np.ndarray, triangles: np.ndarray, max_triangles: int) -> tuple[np.ndarray, np.ndarray]:
    """The mesh simplified (Open3D quadric decimation) to at most ``max_triangles`` triangles."""
    if len(triangles) <= max_triangles:
        return np.asarray(vertices_mm, float), np.asarray(triangles)
    import open3d as o3d

    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(np.asarray(vertices_mm, float)),
                                  o3d.utility.Vector3iVector(np.asarray(triangles, np.int32)))
    m = m.simplify_quadric_decimation(target_number_of_triangles=int(max_triangles))
    return np.asarray(m.vertices), np.asarray(m.triangles)


def surface_figure(vertices_mm: np.ndarray, triangles: np.ndarray, title: str = "Fused surface (model frame)",
                   max_triangles: int = 15000, views=((20, -60), (20, 30))):
    """Shaded render of a triangle mesh (mm) from two viewpoints (elevation, azimuth in degrees),
    drawn with matplotlib ``plot_trisurf`` after decimation to ``max_triangles``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.0 * len(views), 4.6))
    v = np.asarray(vertices_mm, float).reshape(-1, 3)
    t = np.asarray(triangles).reshape(-1, 3)
    if len(t) == 0:
        ax = fig.add_subplot(1, 1, 1)
        ax.text(0.5, 0.5, "empty mesh", ha="center", va="center")
        ax.set_axis_off()
        return fig
    v, t = decimate(v, t, max_triangles)
    span = (v.max(0) - v.min(0)).max() / 2
    centre = (v.max(0) + v.min(0)) / 2
    for k, (elev, azim) in enumerate(views):
        ax = fig.add_subplot(1, len(views), k + 1, projection="3d")
        ax.plot_trisurf(v[:, 0], v[:, 1], v[:, 2], triangles=t, color="#d9b38c", linewidth=0, shade=True)
        for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
            setter(c - span, c + span)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_zlabel("z (mm)")
    fig.suptitle(f"{title}: {len(vertices_mm)} vertices")
    return fig


def error_figure(per_frame: dict, title: str):
    """Per-frame errors against time: translation (``trans_mm``, mm) and rotation (``rot_deg``,
    deg), each on its own labelled axis."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 3.6))
    for k, (key, label, colour) in enumerate((("trans_mm", "translation (mm)", "tab:red"),
                                               ("rot_deg", "rotation (deg)", "tab:blue"))):
        ax = fig.add_subplot(2, 1, k + 1)
        ax.plot(per_frame["times_s"], per_frame[key], color=colour, marker=".")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.set_title(title)
            ax.tick_params(labelbottom=False)
    ax.set_xlabel("time (s)")
    return fig


STATUS_COLOURS = {"initial": "#2b8a3e", "tracked": "#69db7c", "relocalised": "#4dabf7", "reset": "#f59f00",
                  "lost": "#e03131"}


def status_figure(fragments: dict):
    """A strip of the frames' statuses (fragments.json) coloured by status, fragment ids above."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch
    from matplotlib.ticker import MaxNLocator

    frames = sorted(fragments.get("frames") or [], key=lambda f: int(f["index"]))
    fig = Figure(figsize=(10, 1.6))
    ax = fig.add_subplot(1, 1, 1)
    for f in frames:
        ax.axvspan(int(f["index"]) - 0.5, int(f["index"]) + 0.5, color=STATUS_COLOURS.get(f["status"], "0.6"))
    starts = [f for k, f in enumerate(frames) if f.get("fragment") is not None
              and (k == 0 or frames[k - 1].get("fragment") != f.get("fragment"))]
    for f in starts:
        ax.text(int(f["index"]), 1.05, str(f["fragment"]), ha="center", va="bottom", fontsize=7,
                transform=ax.get_xaxis_transform())
    ax.set_yticks([])
    ax.set_xlim(-0.5, max(len(frames), 1) - 0.5)
    ax.set_xlabel("frame")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.legend(handles=[Patch(color=c, label=s) for s, c in STATUS_COLOURS.items()], ncol=5, fontsize=7,
              loc="upper center", bbox_to_anchor=(0.5, -0.55), frameon=False)
    return fig
