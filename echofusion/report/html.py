"""One self-contained ``report.html`` for a run folder: a title block (input, date, version,
command line, weights, seed), metrics tables, the reason for every loss, relocalisation and reset
beside the frame-status strip, embedded PNG figures (trajectory, per-frame errors, Dice, depth
images and labels of a few frames, the compounded volume's slices in mm with the mesh's section)
and interactive views (the mesh in 3D, a slider through the frames) drawn by plotly.js embedded
from the plotly package, so the page works offline from the one file."""

from __future__ import annotations

import base64
import html
import json
import math
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.io.atomic import atomic_path
from echofusion.io.run_folder import RunFolder, read_run
from echofusion.io.sequence import Sequence

STYLE = """body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:3px 9px;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
img{max-width:100%;border:1px solid #eee}.note{color:#777}
#report-status{font-size:.75em;color:#777;white-space:pre-wrap}"""

METRIC_ROWS = (("frames", "frames"), ("tracked_frames", "tracked frames"), ("tracking_losses", "tracking losses"),
               ("longest_tracked_run", "longest tracked run (frames)"), ("relocalisations", "relocalisations"),
               ("peak_memory_mb", "peak memory (MB)"))
EVALUATION_ROWS = (("ate_rmse_mm", "ATE RMSE (mm)"), ("ate_rmse_deg", "ATE RMSE (deg)"),
                   ("ate_origin_rmse_mm", "ATE RMSE aligned at the first frame (mm)"),
                   ("ate_origin_rmse_deg", "ATE RMSE aligned at the first frame (deg)"),
                   ("rpe_trans_mm", "RPE translation RMSE (mm)"), ("rpe_rot_deg", "RPE rotation RMSE (deg)"),
                   ("tracking_losses", "tracking losses"), ("losses_per_100_frames", "losses per 100 frames"),
                   ("longest_tracked_run", "longest tracked run (frames)"),
                   ("fraction_localised_in_main_model", "target-visible frames in the main model (%)"),
                   ("surface_error_mm", "surface error, median (mm)"),
                   ("surface_error_p95_mm", "surface error, 95th percentile (mm)"),
                   ("compounding_coverage", "compounding coverage of the target (%)"), ("dice_mean", "Dice, mean"))
PERCENT_KEYS = ("fraction_localised_in_main_model", "compounding_coverage")
REASON_STATUSES = ("lost", "relocalised", "reset")
DEPTH_FRAMES = 3


def _fmt(value) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    if isinstance(value, float):
        return f"{value:.4g}"
    return html.escape(str(value))


def table(rows: list[tuple[str, object]], header: tuple[str, str] = ("quantity", "value")) -> str:
    """An HTML table of (label, value) rows; numbers right-aligned, None as n/a."""
    body = "".join(f"<tr><td>{html.escape(k)}</td><td class='num'>{_fmt(v)}</td></tr>" for k, v in rows)
    return f"<table><tr><th>{html.escape(header[0])}</th><th>{html.escape(header[1])}</th></tr>{body}</table>"


def _img(png: bytes, alt: str) -> str:
    return f"<img alt='{html.escape(alt)}' src='data:image/png;base64,{base64.b64encode(png).decode()}'>"


def _read_json(path: Path) -> dict | None:
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except ValueError:
        raise InputError(f"{path} is not valid JSON") from None


def _percent(key: str, value):
    return 100.0 * value if key in PERCENT_KEYS and isinstance(value, (int, float)) else value


def _title_block(run_dir: Path, sequence: Sequence | None, metrics: dict | None) -> str:
    """Input, date, version, command line, segmentation weights and the simulation seed."""
    import datetime

    from echofusion import __version__

    metrics = metrics or {}
    seg = metrics.get("segmenter") or {}
    if seg.get("kind") == "unet":
        weights = (f"U-Net for {seg.get('target')}, trained on {seg.get('training_data')} "
                   f"(step {seg.get('step')}, commit {str(seg.get('git_commit'))[:10]}), backend {seg.get('backend')}"
                   + (f", {seg['flips']} test-time flips" if seg.get("flips") else ""))
    else:
        weights = seg.get("kind", "n/a")
    simulation = (sequence.meta.get("simulation") if sequence is not None else None) or {}
    rows = [("input", metrics.get("input") or (str(sequence.root) if sequence is not None else "n/a")),
            ("run folder", str(run_dir.resolve())),
            ("report written", datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")),
            ("EchoFusion version", __version__), ("command line", metrics.get("command_line", "n/a")),
            ("segmentation", weights)]
    if "seed" in simulation:
        rows.append(("simulation seed", simulation["seed"]))
    body = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(str(v))}</td></tr>" for k, v in rows)
    return f"<table class='title'>{body}</table>"


def _reasons(fragments: dict) -> str:
    """A table of every lost, relocalised and reset frame with the tracker's reason."""
    rows = [f for f in fragments.get("frames") or [] if f.get("status") in REASON_STATUSES]
    if not rows:
        return "<p>No frame was lost, relocalised or reset.</p>"
    body = "".join(f"<tr><td class='num'>{int(f['index'])}</td><td class='num'>{float(f['time_s']):.3f}</td>"
                   f"<td>{html.escape(f['status'])}</td><td>{html.escape(f.get('reason') or 'n/a')}</td></tr>"
                   for f in rows)
    counts = ", ".join(f"{sum(f['status'] == s for f in rows)} {s}" for s in REASON_STATUSES)
    return (f"<p>{counts}. A relocalisation is a frame found again after the tracker lost it; "
            "a loss that ends in a relocalisation is counted once, as a relocalisation.</p>"
            f"<table><tr><th>frame</th><th>time (s)</th><th>status</th><th>reason</th></tr>{body}</table>")


def _section_metrics(metrics: dict | None) -> str:
    if not metrics:
        return "<p class='note'>no metrics.json in the run folder</p>"
    out = table([(label, metrics.get(key)) for key, label in METRIC_ROWS if key in metrics])
    spf = metrics.get("seconds_per_frame") or {}
    if spf:
        out += "<h3>Time per frame</h3>" + table([(k, 1000.0 * v if isinstance(v, (int, float)) else v)
                                                  for k, v in spf.items()], ("stage", "ms per frame"))
    return out


def _figure_slices(run_dir: Path, mesh: tuple[np.ndarray, np.ndarray] | None) -> str:
    from echofusion.io.volume import read_volume
    from echofusion.report.figures import figure_png
    from echofusion.report.panels import model_slices_figure

    path = run_dir / "compounded.nii.gz"
    if not path.is_file():
        return "<p class='note'>no compounded.nii.gz</p>"
    vol = read_volume(path)
    fig = model_slices_figure(vol, *(mesh if mesh is not None else (None, None)))
    return _img(figure_png(fig), "orthogonal slices of the compounded volume")


def _read_run_mesh(run_dir: Path) -> tuple[np.ndarray, np.ndarray] | None:
    from echofusion.io.mesh import read_mesh

    try:
        return read_mesh(run_dir / "mesh.ply") if (run_dir / "mesh.ply").is_file() else None
    except InputError:
        return None


def _frame_label(run_dir: Path, sequence: Sequence, i: int):
    """The label the run used for frame i: the network's (segmentations/), else the sequence's."""
    from echofusion.io.volume import read_volume

    path = RunFolder(run_dir).segmentation(sequence.frames[i].index)
    return read_volume(path) if path.is_file() else sequence.label(i)


def _frames_sections(run_dir: Path, sequence: Sequence | None, metrics: dict | None) -> tuple[str, list]:
    """The depth images and labels of a few frames (PNG) and the frame slider's frames."""
    from echofusion.report.figures import figure_png
    from echofusion.report.panels import depth_frames_figure

    if sequence is None or len(sequence) == 0:
        return "<p class='note'>no sequence given: no frames shown</p>", []
    try:
        sequence.volume(0)
    except InputError:
        return "<p class='note'>the sequence's volumes are not on disk: no frames shown</p>", []
    slider = []
    for i in range(len(sequence)):
        volume, label = sequence.volume(i), _frame_label(run_dir, sequence, i)
        z = volume.shape[0] // 2
        slider.append((str(sequence.frames[i].index), volume.array[z], None if label is None else label.array[z]))
    camera = (metrics or {}).get("camera")
    if not camera:
        return "<p class='note'>no camera in metrics.json: no depth images</p>", slider
    from echofusion.probe.depth import DepthRenderer
    from echofusion.probe.camera import VirtualCamera

    renderer = DepthRenderer(VirtualCamera.from_json(camera))
    items = []
    for i in sorted(set(np.linspace(0, len(sequence) - 1, min(DEPTH_FRAMES, len(sequence))).round().astype(int))):
        volume, label = sequence.volume(i), _frame_label(run_dir, sequence, i)
        if label is None:
            continue
        depth = renderer.render(label.array, volume).depth_mm
        z = volume.shape[0] // 2
        items.append((f"frame {sequence.frames[i].index}", volume.array[z], label.array[z], depth))
    if not items:
        return "<p class='note'>no labels: no depth images</p>", slider
    return _img(figure_png(depth_frames_figure(items)), "depth images and labels of a few frames"), slider


def _figure_trajectory(run_dir: Path, sequence: Sequence | None, evaluation: dict | None) -> str:
    from echofusion.io.trajectory import read_tum
    from echofusion.report.figures import error_figure, figure_png, trajectory_figure

    path = run_dir / "trajectory.tum"
    if not path.is_file():
        return "<p class='note'>no trajectory.tum</p>"
    times, poses = read_tum(path)
    gt_t = gt_T = align = None
    if sequence is not None and sequence.groundtruth:
        gt_t, gt_T = sequence.groundtruth_trajectory()
        if evaluation and evaluation.get("T_target_from_model"):
            align = np.array(evaluation["T_target_from_model"])
    out = _img(figure_png(trajectory_figure(times, poses, gt_t, gt_T, align)), "trajectory")
    if evaluation and evaluation.get("ate_per_frame"):
        out += _img(figure_png(error_figure(evaluation["ate_per_frame"], "Absolute error per frame (after alignment)")),
                    "ATE per frame")
    return out


def _figure_surface(run_dir: Path) -> str:
    from echofusion.io.mesh import read_mesh
    from echofusion.report.figures import figure_png, surface_figure

    path = run_dir / "mesh.ply"
    if not path.is_file():
        return "<p class='note'>no mesh.ply</p>"
    try:
        v, t = read_mesh(path)
    except InputError as exc:
        return f"<p class='note'>{html.escape(str(exc))}</p>"
    return _img(figure_png(surface_figure(v, t)), "surface render of mesh.ply")


def _evaluation(run_dir: Path, sequence: Sequence | None) -> dict | None:
    evaluation = _read_json(run_dir / "evaluation.json")
    if evaluation is None and sequence is not None and sequence.groundtruth:
        from echofusion.evaluate import evaluate_run

        try:
            evaluation = evaluate_run(sequence, run_dir)
        except InputError:
            evaluation = None
    return evaluation


def write_run_report(run_dir: str | Path | RunFolder, sequence: Sequence | None = None) -> Path:
    """Write ``run_dir/report.html`` of a complete run (:func:`echofusion.io.run_folder.read_run`;
    an unfinished run is refused) atomically: metrics tables, the evaluation against the
    sequence's ground truth (``evaluation.json``, or computed when ``sequence`` has ground truth),
    orthogonal slices of ``compounded.nii.gz``, the trajectory and a render of ``mesh.ply``, all
    embedded as base64 PNGs. Returns the path."""
    run = read_run(run_dir)
    run_dir = run.path
    metrics = _read_json(run.metrics)
    fragments = _read_json(run.fragments)
    evaluation = _evaluation(run_dir, sequence)
    from echofusion.report import interactive
    from echofusion.report.figures import figure_png
    from echofusion.report.panels import truth_over_time_figure

    parts = [f"<h1>EchoFusion run: {html.escape(run_dir.name)}</h1>", _title_block(run_dir, sequence, metrics)]
    if fragments:
        parts.append(f"<p>policy on tracking loss: <b>{html.escape(str(fragments.get('policy')))}</b>, "
                     f"{len(fragments.get('fragments') or [])} fragment(s)</p>")
    parts += ["<h2>Run</h2>", _section_metrics(metrics)]
    if fragments and fragments.get("frames"):
        from echofusion.report.figures import figure_png, status_figure

        parts += ["<h3>Frame status</h3>", _img(figure_png(status_figure(fragments)), "frame status"),
                  "<h3>Why frames were lost, relocalised or reset</h3>", _reasons(fragments)]
    parts.append("<h2>Evaluation against the ground truth</h2>")
    if evaluation:
        parts.append(table([(label, _percent(key, evaluation.get(key))) for key, label in EVALUATION_ROWS]))
        per_fragment = evaluation.get("ate_per_fragment") or []
        if len(per_fragment) > 1:
            parts.append("<h3>ATE per fragment (each with its own alignment)</h3>" + table(
                [(f"fragment {f.get('id')} ({f.get('matched')} frames)", f.get("rmse_mm")) for f in per_fragment],
                ("fragment", "ATE RMSE (mm)")))
    else:
        parts.append("<p class='note'>no ground truth (run 'echofusion evaluate SEQ OUT')</p>")
    parts += ["<h2>Trajectory</h2>", _figure_trajectory(run_dir, sequence, evaluation)]
    if evaluation:
        index_to_time = {int(f["index"]): float(f["time_s"]) for f in (fragments or {}).get("frames") or []}
        fig = truth_over_time_figure(evaluation, index_to_time)
        if fig is not None:
            parts.append(_img(figure_png(fig), "per-frame RPE, rotation and Dice"))
    mesh = _read_run_mesh(run_dir)
    depth_html, slider_frames = _frames_sections(run_dir, sequence, metrics)
    figure_ids = []
    parts += ["<h2>Fused surface</h2>", _figure_surface(run_dir)]
    if mesh is not None and len(mesh[1]):
        parts.append(interactive.mesh_view(*mesh, div_id="mesh-view"))
        figure_ids.append("mesh-view")
    parts += ["<h2>Compounded volume</h2>", _figure_slices(run_dir, mesh),
              "<h2>Frames: depth images and labels</h2>", depth_html]
    if slider_frames:
        parts.append(interactive.frame_slider(slider_frames, div_id="frame-slider"))
        figure_ids.append("frame-slider")
    parts.append(interactive.status_script(figure_ids, "frame-slider" if slider_frames else None))
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>EchoFusion report</title>"
            f"<style>{STYLE}</style>{interactive.plotly_script() if figure_ids else ''}</head>"
            f"<body>{''.join(parts)}</body></html>\n")
    out = run_dir / "report.html"
    with atomic_path(out) as tmp:  # UTF-8 whatever the locale: plotly.js is not ASCII
        Path(tmp).write_text(page, encoding="utf-8")
    return out
