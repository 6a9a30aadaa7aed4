"""TUM trajectories: one line per pose, ``time_s tx ty tz qx qy qz qw`` (mm), ``T_dst_from_src``.

``groundtruth.tum`` holds ``T_target_from_volume``; the tracker's ``trajectory.tum`` holds
``T_model_from_volume``. evo reads both (``evo_ape tum groundtruth.tum trajectory.tum --align``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.atomic import atomic_path


def read_tum(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a TUM file: ``(times_s (N,), poses (N, 4, 4))``. Lines starting with '#' are comments."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such trajectory file: {path}")
    times, poses = [], []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        line = line.strip()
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
        poses.append(se3.from_tum(values[1:4], q))
    return np.array(times, dtype=np.float64), np.array(poses, dtype=np.float64).reshape(-1, 4, 4)


def format_tum(times_s, poses) -> str:
    """TUM text of ``times_s`` (N,) and ``poses`` (N, 4, 4)."""
    lines = []
    for t, T in zip(times_s, poses):
        if not se3.is_pose(T, atol=1e-5):
            raise InputError("trajectory pose is not a rigid transform")
        trans, q = se3.to_tum(T)
        lines.append(f"{t:.6f} " + " ".join(f"{v:.9g}" for v in (*trans, *q)))
    return "\n".join(lines) + ("\n" if lines else "")


def write_tum(path: str | Path, times_s, poses) -> None:
    """Write a TUM file atomically."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(format_tum(times_s, poses))
