"""Could an ellipsoid fitted to the visible sides of the head stand in for its far side?

    .venv/bin/python benchmarks/ellipsoid_far_side.py [--first-seed 9600] [--sequences 12] [--frame 10]

On the simulator's true head surfaces (``target_surface.ply`` moved into frame ``--frame`` of each
tuning sequence by its ground-truth pose), a general quadric (9 coefficients, least squares) is
fitted (a) to the whole surface and (b) to its probe-facing side and flanks only, split as
``segment.accuracy.side_masks`` splits them. Distances to the quadric are first-order (the
algebraic residual over its gradient's norm), mm. Prints per sequence the p90 of (a) over the whole
surface and of (b) over the far side, and writes benchmarks/results/ellipsoid_far_side.json.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from generalisation import test_set  # noqa: E402

from echofusion.geometry import se3  # noqa: E402
from echofusion.io.atomic import write_text  # noqa: E402
from echofusion.io.mesh import read_mesh  # noqa: E402
from echofusion.io.sequence import read_sequence  # noqa: E402
from echofusion.segment.accuracy import side_masks  # noqa: E402


def _design(points):
    x, y, z = np.asarray(points, float).T
    return np.stack([x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, 2 * x, 2 * y, 2 * z], axis=1)


def fit_quadric(points_mm: np.ndarray) -> np.ndarray:
    """(9,) coefficients c of c . [x², y², z², 2xy, 2xz, 2yz, 2x, 2y, 2z] = 1 (least squares)."""
    return np.linalg.lstsq(_design(points_mm), np.ones(len(points_mm)), rcond=None)[0]


def quadric_distance_mm(c: np.ndarray, points_mm: np.ndarray) -> np.ndarray:
    """(N,) first-order distance (mm) of the points to the quadric ``c``."""
    a, b, cc, d, e, f, g, h, i = c
    x, y, z = np.asarray(points_mm, float).T
    value = _design(points_mm) @ c - 1.0
    grad = np.stack([2 * (a * x + d * y + e * z + g), 2 * (b * y + d * x + f * z + h),
                     2 * (cc * z + e * x + f * y + i)], axis=1)
    return np.abs(value) / np.maximum(np.linalg.norm(grad, axis=1), 1e-12)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "tuning"))
    ap.add_argument("--sequences", type=int, default=12)
    ap.add_argument("--first-seed", type=int, default=9600)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--frame", type=int, default=10, help="the frame whose pose places the surface (the next posed one if absent)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "ellipsoid_far_side.json"))
    args = ap.parse_args()

    rows = []
    for path in test_set(Path(args.data), "beam", "randomised", args.sequences, args.frames, args.first_seed, 2):
        seq = read_sequence(path)
        posed = [i for i in range(args.frame, len(seq)) if seq.groundtruth_pose(i) is not None]
        if not posed:
            continue
        vertices, _ = read_mesh(seq.file(seq.meta["target_surface"]))
        points = se3.apply(se3.invert(seq.groundtruth_pose(posed[0])), vertices)
        sides = side_masks(points, points.mean(axis=0), seq.probe.apex_mm)
        whole = quadric_distance_mm(fit_quadric(points), points)
        near = sides["probe_facing"] | sides["flanks"]
        far = quadric_distance_mm(fit_quadric(points[near]), points[sides["far_side"]])
        rows.append({"sequence": path.name, "frame": posed[0], "whole_fit_p90_mm": float(np.percentile(whole, 90)),
                     "near_fit_far_side_p90_mm": float(np.percentile(far, 90))})
    write_text(Path(args.out), json.dumps({"benchmark": "ellipsoid_far_side", "args": vars(args), "rows": rows}, indent=1))
    print("| sequence | frame | p90 of the whole surface to its own quadric mm | p90 of the far side to the near sides' quadric mm |")
    print("|---|---|---|---|")
    for r in rows:
        print(f"| {r['sequence']} | {r['frame']} | {r['whole_fit_p90_mm']:.2f} | {r['near_fit_far_side_p90_mm']:.2f} |")


if __name__ == "__main__":
    main()
