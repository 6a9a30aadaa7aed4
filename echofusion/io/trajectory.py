"""TUM trajectories: one line per pose, ``time_s tx ty tz qx qy qz qw`` (mm), ``T_dst_from_src``.

``groundtruth.tum`` holds ``T_target_from_volume``; the tracker's ``trajectory.tum`` holds
``T_model_from_volume``. evo reads both (``evo_ape tum groundtruth.tum trajectory.tum --align``).

The TUM convention is metres, EchoFusion's is millimetres. A file written with ``units="m"`` holds
metres and says so in a first comment line (``# ... translation unit: m``; evo skips comments), so
that ``evo_ape`` prints honest units; :func:`read_tum` reads that line and returns mm either way.
A file without it is in mm.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.atomic import atomic_path

TRAJECTORY_UNITS = {"mm": 1.0, "m": 1000.0}  # unit -> mm per unit
_UNIT_LINE = re.compile(r"^#.*\btranslation unit:\s*(mm|m)\b")


def check_units(units: str) -> float:
    """mm per ``units`` (``"mm"`` or ``"m"``); an InputError for anything else."""
    if units not in TRAJECTORY_UNITS:
        raise InputError(f"trajectory units must be one of {', '.join(TRAJECTORY_UNITS)}, not {units!r}")
    return TRAJECTORY_UNITS[units]


def read_tum(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a TUM file: ``(times_s (N,), poses (N, 4, 4))`` with translations in mm. Lines starting
    with '#' are comments; one saying ``translation unit: m`` marks a file in metres."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such trajectory file: {path}")
    times, poses = [], []
    mm_per_unit = 1.0
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        line = line.strip()
        unit = _UNIT_LINE.match(line)
        if unit:
            mm_per_unit = TRAJECTORY_UNITS[unit.group(1)]
        if not line or line.startswith("#"):
            continue
        parts = line.split()
        try:
            values = [float(p) for p in parts]
        except ValueError:
            raise InputError(f"{path}:{number}: not a TUM line (time tx ty tz qx qy qz qw)") from None
        if len(values) != 8 or not np.all(np.isfinite(values)):
            raise InputError(f"{path}:{number}: expected 8 finite numbers, got {len(values)}")
        q = np.array(values[4:8])
        if np.linalg.norm(q) < 1e-9:
            raise InputError(f"{path}:{number}: zero quaternion")
        times.append(values[0])
        poses.append(se3.from_tum(np.array(values[1:4]) * mm_per_unit, q))
    return np.array(times, dtype=np.float64), np.array(poses, dtype=np.float64).reshape(-1, 4, 4)


def format_tum(times_s, poses, units: str = "mm") -> str:
    """TUM text of ``times_s`` (N,) and ``poses`` (N, 4, 4) in mm, written in ``units`` (mm or m;
    metres add the comment line that :func:`read_tum` reads)."""
    mm_per_unit = check_units(units)
    lines = [] if units == "mm" else [f"# time_s tx ty tz qx qy qz qw; translation unit: {units}"]
    for t, T in zip(times_s, poses):
        if not se3.is_pose(T, atol=1e-5):
            raise InputError("trajectory pose is not a rigid transform")
        trans, q = se3.to_tum(T)
        trans = np.asarray(trans) / mm_per_unit
        lines.append(f"{t:.6f} " + " ".join(f"{v:.9g}" for v in (*trans, *q)))
    return "\n".join(lines) + ("\n" if lines else "")


def write_tum(path: str | Path, times_s, poses, units: str = "mm") -> None:
    """Write a TUM file atomically; ``poses`` in mm, the file in ``units`` (``"mm"`` or ``"m"``)."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(format_tum(times_s, poses, units))
