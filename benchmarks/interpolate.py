"""Weak annotation: Dice of the shape-based interpolation of 3, 5 and 7 slices against the full label.

    .venv/bin/python benchmarks/interpolate.py [--seeds 5] [--frames 3] [--size 96]

Simulated fetal heads (``echofusion.simulate``, seeds 1000.., gestational ages drawn from the seed):
the full label of each frame showing the head, N evenly spaced slices through the head's extent
kept, interpolated back in 3D (``interpolate_slices``) and compared with the full label. Slices are
taken along each array axis (Z, Y, X); the table gives mean (std) over frames. For reference, the
Dice of the simulator's own weak labels (the training labels) against the full labels. Writes
benchmarks/results/interpolate.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from echofusion.segment.interpolate import weak_label_from_full  # noqa: E402
from echofusion.segment.accuracy import dice  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "interpolate.json"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--frames", type=int, default=3)
    p.add_argument("--size", type=int, default=96)
    args = p.parse_args(argv)
    from echofusion.simulate import SimulationConfig, iter_frames

    labels, sim_weak = [], []
    t0 = time.perf_counter()
    for seed in range(1000, 1000 + args.seeds):
        cfg = SimulationConfig(preset="fetal-head", frames=args.frames, seed=seed, size=args.size)
        for frame in iter_frames(cfg):
            lab = np.asarray(frame.label.array) > 0
            if lab.sum() > 100:
                labels.append(lab)
                sim_weak.append(dice(np.asarray(frame.weak_label.array) > 0, lab))
        print(f"interpolate: seed {seed} simulated ({len(labels)} labelled frames, "
              f"{time.perf_counter() - t0:.0f} s)", file=sys.stderr, flush=True)
    rows = []
    for n in (3, 5, 7):
        row = {"slices": n}
        for axis, name in enumerate("zyx"):
            d = [dice(weak_label_from_full(lab, n, axis), lab) for lab in labels]
            row[f"dice_{name}_mean"] = float(np.mean(d))
            row[f"dice_{name}_std"] = float(np.std(d))
        rows.append(row)
    print(f"{'slices':>6} " + " ".join(f"{'Dice along ' + a:>18}" for a in "ZYX"))
    for r in rows:
        cells = " ".join(f"{r[f'dice_{a}_mean']:>10.4f} ({r[f'dice_{a}_std']:.4f})" for a in "zyx")
        print(f"{r['slices']:>6} {cells}")
    print(f"simulator's weak labels (6-7 slices, near side traced, far side guessed, cut to the sector): "
          f"Dice {np.mean(sim_weak):.4f} ({np.std(sim_weak):.4f})")
    print(f"({len(labels)} frames from {args.seeds} simulated fetal heads, {args.size}^3 voxels)")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps({"rows": rows, "simulator_weak_label_dice_mean": float(np.mean(sim_weak)),
                                   "simulator_weak_label_dice_std": float(np.std(sim_weak)), "frames": len(labels), "seeds": args.seeds,
                                   "size": args.size}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
