"""One self-contained ``report.html`` for a run folder: metrics tables and embedded PNG figures
(orthogonal slices of the compounded volume, trajectory, surface render of the mesh)."""

from __future__ import annotations

import base64
import html
import json
import math
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.io.atomic import write_text
from echofusion.io.run_folder import RunFolder, read_run
from echofusion.io.sequence import Sequence

STYLE = """body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:3px 9px;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
img{max-width:100%;border:1px solid #eee}.note{color:#777}"""

METRIC_ROWS = (("frames", "frames"), ("tracked_frames", "tracked frames"), ("tracking_losses", "tracking losses"),
               ("longest_tracked_run", "longest tracked run (frames)"), ("relocalisations", "relocalisations"),
               ("peak_memory_mb", "peak memory (MB)"))
EVALUATION_ROWS = (("ate_rmse_mm", "ATE RMSE (mm)"), ("ate_rmse_deg", "ATE RMSE (deg)"),
                   ("rpe_trans_mm", "RPE translation RMSE (mm)"), ("rpe_rot_deg", "RPE rotation RMSE (deg)"),
                   ("tracking_losses", "tracking losses"), ("losses_per_100_frames", "losses per 100 frames"),
                   ("longest_tracked_run", "longest tracked run (frames)"),
                   ("fraction_localised_in_main_model", "target-visible frames in the main model"),
                   ("surface_error_mm", "surface error, median (mm)"),
                   ("surface_error_p95_mm", "surface error, 95th percentile (mm)"),
                   ("compounding_coverage", "compounding coverage of the target"), ("dice_mean", "Dice, mean"))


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


def _section_metrics(metrics: dict | None) -> str:
    if not metrics:
        return "<p class='note'>no metrics.json in the run folder</p>"
    out = table([(label, metrics.get(key)) for key, label in METRIC_ROWS if key in metrics])
    spf = metrics.get("seconds_per_frame") or {}
    if spf:
        out += "<h3>Time per frame</h3>" + table([(k, 1000.0 * v if isinstance(v, (int, float)) else v)
                                                  for k, v in spf.items()], ("stage", "ms per frame"))
    return out


def _figure_slices(run: RunFolder) -> str:
    from echofusion.io.volume import read_volume
    from echofusion.report.figures import figure_png
    from echofusion.report.slices import orthogonal_slices_figure

    path = run.compounded
    if not path.is_file():
        return "<p class='note'>no compounded.nii.gz</p>"
    vol = read_volume(path)
    fig = orthogonal_slices_figure([np.asarray(vol.array, np.float32)], ["compounded volume (model frame)"])
    return _img(figure_png(fig), "orthogonal slices of the compounded volume")


def _figure_trajectory(run: RunFolder, sequence: Sequence | None, evaluation: dict | None) -> str:
    from echofusion.io.trajectory import read_tum
    from echofusion.report.figures import error_figure, figure_png, trajectory_figure

    path = run.trajectory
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


def _figure_surface(run: RunFolder) -> str:
    from echofusion.io.mesh import read_mesh
    from echofusion.report.figures import figure_png, surface_figure

    path = run.mesh
    if not path.is_file():
        return "<p class='note'>no mesh.ply</p>"
    try:
        v, t = read_mesh(path)
    except InputError as exc:
        return f"<p class='note'>{html.escape(str(exc))}</p>"
    return _img(figure_png(surface_figure(v, t)), "surface render of mesh.ply")


def _evaluation(run: RunFolder, sequence: Sequence | None) -> dict | None:
    evaluation = _read_json(run.evaluation)
    if evaluation is None and sequence is not None and sequence.groundtruth:
        from echofusion.evaluate import evaluate_run

        try:
            evaluation = evaluate_run(sequence, run)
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
    metrics = _read_json(run.metrics)
    fragments = _read_json(run.fragments)
    evaluation = _evaluation(run, sequence)
    parts = [f"<h1>EchoFusion run: {html.escape(run.name)}</h1>"]
    if fragments:
        parts.append(f"<p>policy on tracking loss: <b>{html.escape(str(fragments.get('policy')))}</b>, "
                     f"{len(fragments.get('fragments') or [])} fragment(s)</p>")
    parts += ["<h2>Run</h2>", _section_metrics(metrics)]
    if fragments and fragments.get("frames"):
        from echofusion.report.figures import figure_png, status_figure

        parts += ["<h3>Frame status</h3>", _img(figure_png(status_figure(fragments)), "frame status")]
    parts.append("<h2>Evaluation against the ground truth</h2>")
    if evaluation:
        parts.append(table([(label, evaluation.get(key)) for key, label in EVALUATION_ROWS]))
        per_fragment = evaluation.get("ate_per_fragment") or []
        if len(per_fragment) > 1:
            parts.append("<h3>ATE per fragment (each with its own alignment)</h3>" + table(
                [(f"fragment {f.get('id')} ({f.get('matched')} frames)", f.get("rmse_mm")) for f in per_fragment],
                ("fragment", "ATE RMSE (mm)")))
    else:
        parts.append("<p class='note'>no ground truth (run 'echofusion evaluate SEQ OUT')</p>")
    parts += ["<h2>Trajectory</h2>", _figure_trajectory(run, sequence, evaluation),
              "<h2>Fused surface</h2>", _figure_surface(run),
              "<h2>Compounded volume</h2>", _figure_slices(run)]
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>EchoFusion report</title>"
            f"<style>{STYLE}</style></head><body>{''.join(parts)}</body></html>\n")
    out = run.report
    write_text(out, page)
    return out
