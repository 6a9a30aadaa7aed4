"""The live view of a run in progress: a folder beside OUT (``OUT.live/`` by default) rewritten as
frames come in, every file replaced atomically (a viewer never reads half a file):

* ``coverage.png``: which part of the reference sphere (:mod:`echofusion.live.coverage`) has been
  seen: two discs, the near side (centred on the direction first seen) and the far side, each
  in the Lambert azimuthal equal-area projection (equal areas on the sphere stay equal on the
  disc); seen cells green, unseen grey; and the coverage against the frame number;
* ``index.html``: a page that reloads itself every two seconds, showing the picture and the status;
* ``status.json``: frames, localised frames, the last frame's status, the rate, the coverage;
* ``trajectory.tum``: ``T_model_from_volume`` of the frames localised so far (TUM, mm);
* ``mesh.ply``: the fused mesh so far (model frame, mm, LPS).

The run folder OUT itself is written only when the run ends (it is complete or absent).
"""

from __future__ import annotations

import datetime
import html
import json
from pathlib import Path

import numpy as np

from echofusion.io.atomic import atomic_path, write_text
from echofusion.live.coverage import Coverage

REFRESH_S = 2
DISC_PX = 160


def live_dir_for(out: str | Path) -> Path:
    """The default live-view folder of the run folder ``out``: ``OUT.live`` beside it."""
    out = Path(out)
    return out.with_name(out.name + ".live")


def _frame(axis: np.ndarray) -> np.ndarray:
    """Rows: two unit vectors orthogonal to ``axis`` and ``axis`` (a right-handed frame)."""
    axis = axis / np.linalg.norm(axis)
    helper = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = np.cross(helper, axis)
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(axis, e1), axis])


def disc_image(coverage: Coverage, axis: np.ndarray, size_px: int = DISC_PX) -> np.ndarray:
    """(size_px, size_px) float image of the hemisphere around ``axis`` (unit 3-vector) in the
    Lambert azimuthal equal-area projection: 1 seen, 0 not seen, NaN outside the disc."""
    from scipy.spatial import cKDTree

    u = np.linspace(-np.sqrt(2), np.sqrt(2), size_px)
    X, Y = np.meshgrid(u, -u)
    rho2 = X ** 2 + Y ** 2
    inside = rho2 <= 2.0
    # inverse projection: cos(angle from axis) = 1 - rho^2 / 2
    cos_t = 1.0 - rho2[inside] / 2.0
    scale = np.sqrt(np.clip(1.0 - cos_t ** 2, 0, None)) / np.maximum(np.sqrt(rho2[inside]), 1e-12)
    local = np.stack([X[inside] * scale, Y[inside] * scale, cos_t], axis=1)
    directions = local @ _frame(np.asarray(axis, float))
    _, cell = cKDTree(coverage.directions).query(directions)
    image = np.full((size_px, size_px), np.nan)
    image[inside] = coverage.seen[cell].astype(float)
    return image


def near_axis(coverage: Coverage) -> np.ndarray:
    """The mean direction of the seen cells (the side first seen, when called on the first coverage)."""
    if not coverage.seen.any():
        return np.array([0.0, -1.0, 0.0])
    mean = coverage.directions[coverage.seen].sum(axis=0)
    n = np.linalg.norm(mean)
    return mean / n if n > 1e-9 else coverage.directions[coverage.seen][0]


def write_coverage_png(path: str | Path, coverage: Coverage, axis: np.ndarray, history: list[tuple[int, float]],
                       title: str = "") -> None:
    """The coverage picture (module docstring) into ``path``, atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    cmap = ListedColormap(["#c8c8c8", "#2ca25f"]).with_extremes(bad="white")
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.6), gridspec_kw={"width_ratios": [1, 1, 1.3]})
    for ax, side, name in ((axes[0], axis, "near side (first seen)"), (axes[1], -np.asarray(axis), "far side")):
        ax.imshow(disc_image(coverage, side), cmap=cmap, vmin=0, vmax=1, interpolation="nearest")
        ax.set_title(name, fontsize=10)
        ax.set_axis_off()
    ax = axes[2]
    if history:
        frames, fractions = zip(*history)
        ax.plot(frames, 100 * np.asarray(fractions), "-o", color="#2ca25f", markersize=3)
    ax.set_ylim(0, 100)
    ax.set_xlabel("frames")
    ax.set_ylabel("surface seen (%)")
    ax.grid(alpha=0.3)
    radius = f", sphere R = {coverage.radius_mm:.0f} mm" if coverage.radius_mm else ""
    fig.suptitle(f"coverage {100 * coverage.fraction:.0f} %{radius}" + (f" — {title}" if title else ""), fontsize=11)
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=90)
    finally:
        plt.close(fig)


def write_status(folder: Path, status: dict) -> None:
    """``status.json`` and the self-refreshing ``index.html`` of the live view."""
    status = dict(status, updated_utc=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"))
    write_text(folder / "status.json", json.dumps(status, indent=1) + "\n")
    rows = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>"
                   for k, v in status.items() if not isinstance(v, (dict, list)))
    stamp = int(status.get("frames", 0))
    write_text(folder / "index.html", (
        "<!doctype html><html><head><meta charset='utf-8'>"
        f"<meta http-equiv='refresh' content='{REFRESH_S}'><title>EchoFusion live</title></head>"
        "<body style='font-family:sans-serif'><h2>EchoFusion live</h2>"
        f"<img src='coverage.png?{stamp}' alt='coverage' style='max-width:100%'>"
        f"<table>{rows}</table></body></html>\n"))
