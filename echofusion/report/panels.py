"""Figures of the report that answer "where is it, how good is it, frame by frame": the compounded
volume's central slices in mm with orientation letters, a colour bar and the mesh's section drawn
over them; per-frame RPE, rotation and Dice against time; depth images and labels of a few frames.
Matplotlib ``Figure`` objects (no pyplot), mm, seconds, degrees.
"""

from __future__ import annotations

import numpy as np

# LPS: the letter at the positive end of each physical axis, and at the negative end.
POSITIVE = {"x": "L", "y": "P", "z": "S"}
NEGATIVE = {"x": "R", "y": "A", "z": "I"}
# (name, array axis kept constant, horizontal physical axis, vertical physical axis)
PLANES = (("xy", 0, "x", "y"), ("xz", 1, "x", "z"), ("yz", 2, "y", "z"))
XYZ = {"x": 0, "y": 1, "z": 2}


def plane_section(vertices_mm: np.ndarray, triangles: np.ndarray, axis: int, value_mm: float) -> np.ndarray:
    """Segments (M, 2, 3) where the mesh crosses the plane ``p[axis] = value_mm``."""
    v = np.asarray(vertices_mm, float)
    t = np.asarray(triangles, int).reshape(-1, 3)
    if len(t) == 0:
        return np.zeros((0, 2, 3))
    d = v[t][:, :, axis] - value_mm  # (T, 3) signed distances of the corners
    crossing = (d.min(axis=1) < 0) & (d.max(axis=1) > 0)
    segments = []
    for tri, dist in zip(v[t][crossing], d[crossing]):
        points = []
        for a, b in ((0, 1), (1, 2), (2, 0)):
            if (dist[a] < 0) != (dist[b] < 0):
                s = dist[a] / (dist[a] - dist[b])
                points.append(tri[a] + s * (tri[b] - tri[a]))
        if len(points) == 2:
            segments.append(points)
    return np.array(segments).reshape(-1, 2, 3)


def model_slices_figure(volume, vertices_mm: np.ndarray | None = None, triangles: np.ndarray | None = None,
                        title: str = "Compounded volume (model frame)"):
    """The central xy, xz and yz slices of ``volume`` (a :class:`~echofusion.io.volume.Volume` whose
    direction is the identity, as the compounder writes) on mm axes with LPS orientation letters, a
    shared colour bar, and the section of the mesh (same frame, mm) drawn over each slice."""
    from matplotlib.collections import LineCollection
    from matplotlib.figure import Figure

    array = np.asarray(volume.array, np.float32)
    origin = np.asarray(volume.origin_xyz_mm, float)
    spacing = np.asarray(volume.spacing_xyz_mm, float)
    size = np.array(array.shape[::-1])  # (x, y, z)
    low, high = origin - spacing / 2, origin + (size - 0.5) * spacing  # voxel edges, mm
    centre_index = size // 2
    top = float(max(np.percentile(array, 99.5), 1e-6))
    fig = Figure(figsize=(13, 4.4))
    image = None
    for k, (name, kept, h, v) in enumerate(PLANES):
        ax = fig.add_subplot(1, 3, k + 1)
        kept_xyz = 2 - kept  # array axis 0 is z
        index = [slice(None)] * 3
        index[kept] = centre_index[kept_xyz]
        panel = array[tuple(index)]
        # array panels are (rows, columns) = (slower axis, faster axis): xy -> (y, x), xz -> (z, x), yz -> (z, y)
        extent = (low[XYZ[h]], high[XYZ[h]], low[XYZ[v]], high[XYZ[v]])
        image = ax.imshow(panel, cmap="gray", vmin=0, vmax=top, origin="lower", extent=extent, interpolation="nearest")
        value = origin[kept_xyz] + centre_index[kept_xyz] * spacing[kept_xyz]
        if vertices_mm is not None and triangles is not None and len(triangles):
            segments = plane_section(vertices_mm, triangles, kept_xyz, value)
            if len(segments):
                ax.add_collection(LineCollection(segments[:, :, [XYZ[h], XYZ[v]]], colors="#ff5a36", linewidths=1.0,
                                                 label="mesh section"))
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_xlabel(f"{h} (mm)")
        ax.set_ylabel(f"{v} (mm)")
        ax.set_title(f"{name}-plane, {'xyz'[kept_xyz]} = {value:.1f} mm", fontsize=9)
        for text, (px, py), align in ((NEGATIVE[h], (0.02, 0.5), "left"), (POSITIVE[h], (0.98, 0.5), "right"),
                                      (NEGATIVE[v], (0.5, 0.02), "center"), (POSITIVE[v], (0.5, 0.98), "center")):
            ax.text(px, py, text, transform=ax.transAxes, ha=align, va="center", color="#ffd43b", fontsize=11,
                    fontweight="bold")
    fig.subplots_adjust(wspace=0.32)
    colourbar = fig.colorbar(image, ax=fig.axes, fraction=0.02, pad=0.02)
    colourbar.set_label("compounded intensity")
    fig.suptitle(f"{title}; orange: the mesh's section; letters: LPS (L = +x, P = +y, S = +z)", fontsize=10)
    return fig


def truth_over_time_figure(evaluation: dict, index_to_time: dict[int, float]):
    """Per-frame errors against the ground truth over time: RPE translation (mm), RPE rotation
    (deg) and Dice of the segmentation, each on its own labelled axis. None where nothing is known."""
    from matplotlib.figure import Figure

    rows = []
    rpe = evaluation.get("rpe_per_frame")
    if rpe and rpe.get("times_s"):
        rows.append((rpe["times_s"], rpe["trans_mm"], "RPE translation (mm)", "tab:red"))
        rows.append((rpe["times_s"], rpe["rot_deg"], "RPE rotation (deg)", "tab:blue"))
    dice = evaluation.get("dice_per_frame")
    if dice:
        pairs = sorted((index_to_time.get(int(k), float(k)), float(v)) for k, v in dice.items())
        rows.append(([p[0] for p in pairs], [p[1] for p in pairs], "Dice", "tab:green"))
    if not rows:
        return None
    fig = Figure(figsize=(9, 1.9 * len(rows) + 0.4))
    for k, (t, values, label, colour) in enumerate(rows):
        ax = fig.add_subplot(len(rows), 1, k + 1)
        ax.plot(t, values, color=colour, marker=".", lw=1.0)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if label == "Dice":
            ax.set_ylim(0, 1.02)
        if k < len(rows) - 1:
            ax.tick_params(labelbottom=False)
    ax.set_xlabel("time (s)")
    fig.suptitle("Per-frame accuracy against the ground truth", fontsize=10)
    return fig


def depth_frames_figure(items: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]):
    """One row per frame: (title, volume xy slice, label xy slice, depth image in mm) -> the slice
    with the label contour, and the depth image with a colour bar (0 = no surface, drawn white)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9, 3.4 * len(items)))
    for row, (title, slice_, label, depth) in enumerate(items):
        ax = fig.add_subplot(len(items), 2, 2 * row + 1)
        ax.imshow(slice_, cmap="gray", interpolation="nearest")
        if np.any(label > 0) and not np.all(label > 0):
            ax.contour((label > 0).astype(float), levels=[0.5], colors=["#ff5a36"], linewidths=0.9)
        ax.set_title(f"{title}: central xy slice, label contour", fontsize=9)
        ax.set_xlabel("x (voxels)")
        ax.set_ylabel("y (voxels)")
        ax = fig.add_subplot(len(items), 2, 2 * row + 2)
        shown = np.where(depth > 0, depth, np.nan)
        image = ax.imshow(shown, cmap="viridis", interpolation="nearest")
        ax.set_title(f"{title}: depth image of the label", fontsize=9)
        ax.set_xlabel("u (pixels)")
        ax.set_ylabel("v (pixels)")
        fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04).set_label("z-depth (mm)")
    fig.tight_layout()
    return fig
