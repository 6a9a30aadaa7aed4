"""``cohort.html``: one self-contained page with the paper's Table 2 for the cohort's runs next to
the paper's own, the distributions as plots (embedded PNGs) and one line per sequence with a link
to its run's ``report.html``."""

from __future__ import annotations

import html
import time
from pathlib import Path

import numpy as np

from echofusion.cohort.table import MORE_ROWS, PAPER_SEQUENCES, PAPER_TABLE2, TABLE2_ROWS, format_cells, paper_cells
from echofusion.io.atomic import write_text
from echofusion.report.html import STYLE, _fmt, _img

PLOTTED = (("frames", "total frames"), ("tracking_losses", "tracking losses"),
           ("longest_tracked_run", "longest run without loss"), ("losses_per_100_frames", "losses per 100 frames"),
           ("ate_rmse_mm", "ATE (mm)"), ("ate_rmse_deg", "ATE (deg)"), ("surface_error_mm", "surface error (mm)"),
           ("seconds_per_frame", "seconds per frame"))
LISTED = ("frames", "tracked_frames", "tracking_losses", "longest_tracked_run", "relocalisations", "ate_rmse_mm",
          "ate_rmse_deg", "rpe_trans_mm", "rpe_rot_deg", "dice_mean", "surface_error_mm", "seconds_per_frame")


def distributions_figure(rows: list[dict]):
    """One panel per quantity of :data:`PLOTTED`: a box plot with every complete run as a dot, and
    the paper's mean (line) and mean +- std (band) where Table 2 gives them."""
    from matplotlib.figure import Figure

    complete = [r for r in rows if r["status"] == "complete"]
    fig = Figure(figsize=(13, 5.6))
    axes = fig.subplots(2, 4).ravel()
    rng = np.random.default_rng(0)
    for ax, (key, label) in zip(axes, PLOTTED):
        values = np.array([float(r[key]) for r in complete if r.get(key) is not None])
        values = values[np.isfinite(values)]
        if key in PAPER_TABLE2:
            mean, std = PAPER_TABLE2[key][:2]
            ax.axhspan(max(0.0, mean - std), mean + std, color="tab:orange", alpha=0.15, label="paper mean ± std")
            ax.axhline(mean, color="tab:orange", lw=1.5, label="paper mean")
        if len(values):
            ax.boxplot(values, widths=0.5, showfliers=False)
            ax.plot(1 + 0.08 * rng.standard_normal(len(values)), values, "o", ms=4, alpha=0.7, color="tab:blue")
        else:
            ax.text(0.5, 0.5, "no values", ha="center", va="center", transform=ax.transAxes, color="#777")
        ax.set_title(label, fontsize=10)
        ax.set_xticks([])
    axes[0].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return fig


def _table2_html(summary: dict, complete: int) -> str:
    head = (f"<tr><th></th><th colspan='3'>ours ({complete} sequences)</th>"
            f"<th colspan='3'>paper ({PAPER_SEQUENCES} fetuses)</th></tr>"
            "<tr><th></th>" + "<th>mean (std)</th><th>median</th><th>range</th>" * 2 + "</tr>")
    body = []
    for key, label in TABLE2_ROWS + MORE_ROWS:
        ours = format_cells(summary[key], 3 if key in ("dice_mean", "seconds_per_frame") else 2)
        paper = paper_cells(key) if key in PAPER_TABLE2 else ("", "", "")
        cells = "".join(f"<td class='num'>{html.escape(c)}</td>" for c in ours + paper)
        body.append(f"<tr><td>{html.escape(label)}</td>{cells}</tr>")
    return f"<table>{head}{''.join(body)}</table>"


def _runs_html(rows: list[dict]) -> str:
    head = "<tr><th>sequence</th><th>status</th>" + "".join(f"<th>{html.escape(k)}</th>" for k in LISTED) + \
        "<th>error</th></tr>"
    body = []
    for r in rows:
        name = html.escape(r["name"])
        link = f"<a href='{html.escape(r['report'])}'>{name}</a>" if r.get("report") else name
        status = r["status"] + (" (earlier cohort)" if r.get("reused") else "")
        cells = "".join(f"<td class='num'>{_fmt(r.get(k))}</td>" for k in LISTED)
        body.append(f"<tr><td>{link}</td><td>{html.escape(status)}</td>{cells}"
                    f"<td>{html.escape(r.get('error') or '')}</td></tr>")
    return f"<table>{head}{''.join(body)}</table>"


def write_cohort_report(out: str | Path, rows: list[dict], summary: dict, settings: dict) -> Path:
    """Write ``out/cohort.html`` (atomically) and return its path. ``settings``: shown as given
    (segmenter, workers, scheduler, ...)."""
    from echofusion.report.figures import figure_png

    out = Path(out)
    complete = sum(r["status"] == "complete" for r in rows)
    failed = len(rows) - complete
    setting_text = ", ".join(f"{html.escape(str(k))} {html.escape(str(v))}" for k, v in settings.items())
    parts = [f"<h1>EchoFusion cohort: {len(rows)} sequences</h1>",
             f"<p>{complete} complete, {failed} failed; {setting_text}; written {time.strftime('%Y-%m-%d %H:%M')}."
             "</p>",
             "<h2>Robustness (the paper's Table 2)</h2>",
             "<p class='note'>Over the complete runs; std is the sample standard deviation. The paper's figures "
             "are Khanal et al.'s 37 real fetal sequences, tracked with a reset on each loss; the further rows "
             "have no counterpart there.</p>",
             _table2_html(summary, complete),
             "<h2>Distributions</h2>", _img(figure_png(distributions_figure(rows)), "distributions"),
             "<h2>Sequences</h2>", _runs_html(rows)]
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>EchoFusion cohort</title>"
            f"<style>{STYLE}</style></head><body>{''.join(parts)}</body></html>\n")
    path = out / "cohort.html"
    write_text(path, page)
    return path
