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
DISC_PX = 240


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


_DISC_CELLS: dict = {}


def _disc_cells(directions: np.ndarray, axis: np.ndarray, size_px: int) -> tuple[np.ndarray, np.ndarray]:
    """``(inside (size_px, size_px) bool, the cell of each pixel inside)`` of the equal-area disc
    around ``axis``; cached, since the axis stays fixed through a run."""
    from scipy.spatial import cKDTree

    key = (directions.shape, directions[:3].tobytes(), np.asarray(axis, float).tobytes(), size_px)
    if key not in _DISC_CELLS:
        u = np.linspace(-np.sqrt(2), np.sqrt(2), size_px)
        X, Y = np.meshgrid(u, -u)
        rho2 = X ** 2 + Y ** 2
        inside = rho2 <= 2.0
        # inverse projection: cos(angle from axis) = 1 - rho^2 / 2
        cos_t = 1.0 - rho2[inside] / 2.0
        scale = np.sqrt(np.clip(1.0 - cos_t ** 2, 0, None)) / np.maximum(np.sqrt(rho2[inside]), 1e-12)
        local = np.stack([X[inside] * scale, Y[inside] * scale, cos_t], axis=1)
        _, cell = cKDTree(directions).query(local @ _frame(np.asarray(axis, float)))
        if len(_DISC_CELLS) > 8:
            _DISC_CELLS.clear()
        _DISC_CELLS[key] = (inside, cell)
    return _DISC_CELLS[key]


def disc_image(coverage: Coverage, axis: np.ndarray, size_px: int = DISC_PX) -> np.ndarray:
    """(size_px, size_px) float image of the hemisphere around ``axis`` (unit 3-vector) in the
    Lambert azimuthal equal-area projection: 1 seen, 0 not seen, NaN outside the disc."""
    inside, cell = _disc_cells(coverage.directions, axis, size_px)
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


SEEN_BGR, UNSEEN_BGR, INK_BGR = (95, 162, 44), (200, 200, 200), (40, 40, 40)


def _text(img: np.ndarray, text: str, org: tuple[int, int], scale: float = 0.5) -> None:
    import cv2

    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, scale, INK_BGR, 1, cv2.LINE_AA)


def _history_panel(history: list[tuple[int, float]], width: int, height: int) -> np.ndarray:
    """The coverage (%) against the frame number, as a small plot (BGR uint8)."""
    import cv2

    panel = np.full((height, width, 3), 255, np.uint8)
    left, right, top, bottom = 44, width - 12, 12, height - 30
    cv2.rectangle(panel, (left, top), (right, bottom), INK_BGR, 1)
    for pct in (0, 50, 100):
        y = int(bottom - (bottom - top) * pct / 100)
        cv2.line(panel, (left, y), (right, y), (225, 225, 225), 1)
        _text(panel, f"{pct}%", (4, y + 4), 0.4)
    _text(panel, "frames", ((left + right) // 2 - 22, height - 8), 0.45)
    if history:
        frames = np.array([f for f, _ in history], float)
        last = max(frames.max(), 1.0)
        _text(panel, f"{int(last)}", (right - 18, bottom + 16), 0.4)
        pts = np.stack([left + (right - left) * frames / last,
                        bottom - (bottom - top) * np.array([c for _, c in history])], axis=1)
        cv2.polylines(panel, [np.round(pts).astype(np.int32)], False, SEEN_BGR, 2, cv2.LINE_AA)
    return panel


def coverage_picture(coverage: Coverage, axis: np.ndarray, history: list[tuple[int, float]],
                     title: str = "", disc_px: int = DISC_PX) -> np.ndarray:
    """The coverage picture (module docstring) as a (H, W, 3) BGR uint8 image: the near and the far
    side of the reference sphere (equal-area discs), and the coverage against the frames."""
    head, pad = 34, 8
    discs = []
    for side, name in ((np.asarray(axis, float), "near side (first seen)"), (-np.asarray(axis, float), "far side")):
        seen = disc_image(coverage, side, disc_px)
        panel = np.full((disc_px + 22, disc_px, 3), 255, np.uint8)
        body = panel[22:]
        body[seen == 1] = SEEN_BGR
        body[seen == 0] = UNSEEN_BGR
        _text(panel, name, (4, 15), 0.45)
        discs.append(panel)
    plot = _history_panel(history, int(1.4 * disc_px), disc_px + 22)
    row = np.concatenate([discs[0], np.full((disc_px + 22, pad, 3), 255, np.uint8), discs[1],
                          np.full((disc_px + 22, pad, 3), 255, np.uint8), plot], axis=1)
    image = np.full((head + row.shape[0] + pad, row.shape[1] + 2 * pad, 3), 255, np.uint8)
    image[head:head + row.shape[0], pad:pad + row.shape[1]] = row
    radius = f", sphere R = {coverage.radius_mm:.0f} mm" if coverage.radius_mm else ""
    _text(image, f"coverage {100 * coverage.fraction:.0f} %{radius}" + (f"  ({title})" if title else ""),
          (pad, 22), 0.6)
    return image


def write_coverage_png(path: str | Path, coverage: Coverage, axis: np.ndarray, history: list[tuple[int, float]],
                       title: str = "") -> None:
    """The coverage picture (:func:`coverage_picture`) into ``path`` (PNG), atomically; OpenCV
    draws it in milliseconds, so refreshing it does not slow the run."""
    import cv2

    from echofusion.errors import OutputError

    image = coverage_picture(coverage, axis, history, title)
    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), image):
            raise OutputError(f"cannot write {path}")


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
