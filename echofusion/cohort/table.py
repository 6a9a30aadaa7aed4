"""The cohort's figures: ``cohort.csv`` (one row per sequence) and the paper's Table 2 (mean (std),
median and range over the sequences) for our runs next to the paper's own."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from echofusion.cohort.task import COLUMNS
from echofusion.io.atomic import write_text

# Khanal et al., Table 2: 37 fetuses (real screening data, reset on loss). Mean, std, median, min, max.
PAPER_TABLE2 = {
    "frames": (98.11, 54.65, 91, 21, 277),
    "tracking_losses": (5.16, 3.67, 5, 0, 15),
    "longest_tracked_run": (40.86, 30.85, 31, 4, 152),
}
PAPER_SEQUENCES = 37
TABLE2_ROWS = (("frames", "total frames"), ("tracking_losses", "no. of tracking losses"),
               ("longest_tracked_run", "longest sequence without tracking loss"))
# further rows of ours (the paper gives no such figures per fetus)
MORE_ROWS = (("losses_per_100_frames", "tracking losses per 100 frames"), ("relocalisations", "relocalisations"),
             ("ate_rmse_mm", "ATE RMSE (mm)"), ("ate_rmse_deg", "ATE RMSE (deg)"),
             ("rpe_trans_mm", "RPE translation (mm)"), ("rpe_rot_deg", "RPE rotation (deg)"),
             ("surface_error_mm", "surface error, median (mm)"), ("dice_mean", "Dice, mean"),
             ("seconds_per_frame", "seconds per frame"))


def describe(values) -> dict:
    """``n``, ``mean``, ``std`` (sample standard deviation, ddof=1; None for fewer than two values),
    ``median``, ``min``, ``max`` of the finite values (all None when there are none)."""
    v = np.array([float(x) for x in values if x is not None and math.isfinite(float(x))])
    if not len(v):
        return {"n": 0, "mean": None, "std": None, "median": None, "min": None, "max": None}
    return {"n": int(len(v)), "mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else None,
            "median": float(np.median(v)), "min": float(v.min()), "max": float(v.max())}


def table2(rows: list[dict]) -> dict:
    """Table 2 and the further rows over the complete runs: key -> :func:`describe`."""
    complete = [r for r in rows if r["status"] == "complete"]
    return {key: describe(r.get(key) for r in complete) for key, _ in TABLE2_ROWS + MORE_ROWS}


def _num(x, digits=2) -> str:
    if x is None:
        return "n/a"
    return f"{x:.0f}" if float(x).is_integer() else f"{x:.{digits}f}"


def format_cells(stats: dict, digits: int = 2) -> tuple[str, str, str]:
    """(``mean(std)``, ``median``, ``[min, max]``) as the paper writes them."""
    if not stats.get("n"):
        return "n/a", "n/a", "n/a"
    mean = f"{stats['mean']:.{digits}f}" + (f"({stats['std']:.{digits}f})" if stats["std"] is not None else "")
    return mean, _num(stats["median"], digits), f"[{_num(stats['min'], digits)}, {_num(stats['max'], digits)}]"


def paper_cells(key: str) -> tuple[str, str, str]:
    mean, std, median, low, high = PAPER_TABLE2[key]
    return f"{mean:.2f}({std:.2f})", f"{median}", f"[{low}, {high}]"


def format_table2(summary: dict, complete: int) -> str:
    """Table 2 as plain text: ours and the paper's, one line per quantity."""
    lines = [f"{'':<40}{'ours (' + str(complete) + ' sequences)':^42}{'paper (37 fetuses)':^36}",
             f"{'':<40}{'mean (std)':>18}{'median':>9}{'range':>15}{'mean (std)':>16}{'median':>7}{'range':>13}"]
    for key, label in TABLE2_ROWS + MORE_ROWS:
        ours = format_cells(summary[key], 3 if key in ("dice_mean", "seconds_per_frame") else 2)
        paper = paper_cells(key) if key in PAPER_TABLE2 else ("", "", "")
        lines.append(f"{label:<40}{ours[0]:>18}{ours[1]:>9}{ours[2]:>15}{paper[0]:>16}{paper[1]:>7}{paper[2]:>13}")
    return "\n".join(lines)


def _csv_value(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}" if math.isfinite(value) else ""
    return str(value)


def write_csv(rows: list[dict], path: str | Path) -> None:
    """``cohort.csv``: the :data:`~echofusion.cohort.task.COLUMNS` of every row (empty cells for
    figures that do not exist), written atomically."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in rows:
        writer.writerow([_csv_value(row.get(key)) for key in COLUMNS])
    write_text(path, buffer.getvalue())
