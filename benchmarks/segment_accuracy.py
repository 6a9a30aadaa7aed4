"""Accuracy of the shipped tissue discriminator (the paper's Table 1 and what the tracker needs).

    .venv/bin/python benchmarks/segment_accuracy.py [--test DIR] [--train-data DIR] [--phantom-data DIR]

For each target (fetal-head, phantom) with shipped weights: Dice mean (std) on the training and
validation sequences the weights' JSON lists (when their data folder is given or found under
runs/data/), and on a held-out TEST set of simulated sequences from seeds never used in training
(``--test``; default runs/data/<target>_test, simulated on the fly from seeds 9000.. if missing).
The fetal-head test set is the union of the folders given (default: runs/data/fetal-head_test and
runs/data2/fh_test, two simulator versions); each folder is also reported alone.
On the test set also: mean distance (mm) of the probe-facing surface of the prediction to the true
target surface, and the predicted foreground on frames without the target (fraction of the volume).
Prints the table and writes benchmarks/results/segment_accuracy.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from echofusion.segment.accuracy import evaluate_sequence, summarise  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "segment_accuracy.json"
PAPER = {"train": (178, 0.9408, 0.0389, 24, 0.9735, 0.0125), "val": (8, 0.9217, 0.0212, 4, 0.9267, 0.0074),
         "test": (26, 0.8942, 0.0671, None, None, None)}
GOALS = {"test_dice": 0.93, "surface_mm": 1.0, "absent_foreground": 0.01}


def simulate_test_set(target: str, out: Path, sequences: int, frames: int, size: int) -> Path:
    from echofusion.simulate import SimulationConfig, simulate_sequence

    for k in range(sequences):
        seed = 9000 + k if target == "fetal-head" else 9500 + k
        cfg = SimulationConfig(preset=target, frames=frames, seed=seed, size=size, absent_frames=max(1, frames // 6),
                               probe="curvilinear" if k % 2 else "pyramid")
        simulate_sequence(cfg, out / f"test_{seed}", progress=False)
    return out


def evaluate_entries(segmenter, paths, max_frames=None) -> list:
    from echofusion.io.sequence import read_sequence

    rows = []
    for p in paths:
        t = time.perf_counter()
        rows += evaluate_sequence(segmenter, read_sequence(p), name=Path(p).name, max_frames=max_frames)
        print(f"segment_accuracy: {Path(p).name} done ({time.perf_counter() - t:.0f} s)", file=sys.stderr, flush=True)
    return rows


def _summary(rows: list) -> dict:
    """``summarise`` plus the median Dice and the number of frames below Dice 0.5 (slivers)."""
    out = summarise(rows)
    dices = np.array([r.dice for r in rows if r.dice is not None])
    out["dice_median"] = float(np.median(dices)) if len(dices) else None
    out["frames_below_0.5"] = int(np.sum(dices < 0.5))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--test", nargs="+", default=None, help="held-out test folder(s) for the fetal head "
                    "(default runs/data/fetal-head_test, plus runs/data2/fh_test when present)")
    ap.add_argument("--phantom-test", default=None, help="held-out test folder for the phantom")
    ap.add_argument("--fetal-weights", default=None, help="fetal-head weights to measure (default: the shipped ones)")
    ap.add_argument("--phantom-weights", default=None, help="phantom weights to measure (default: the shipped ones)")
    ap.add_argument("--train-data", default=str(ROOT / "runs" / "data" / "fetal-head"))
    ap.add_argument("--phantom-data", default=str(ROOT / "runs" / "data" / "phantom"))
    ap.add_argument("--max-frames", type=int, default=None, help="frames per sequence (default: all)")
    ap.add_argument("--no-train-val", action="store_true", help="test sets only")
    ap.add_argument("--generate", type=int, nargs=3, default=[4, 6, 128], metavar=("SEQ", "FRAMES", "SIZE"),
                    help="size of a test set simulated when none is found")
    args = ap.parse_args(argv)
    from echofusion.segment.data import find_sequences
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.weights import read_info, shipped_weights

    results = {}
    tmp = Path(tempfile.mkdtemp(prefix="echofusion-acc-"))
    fetal_tests = args.test or [str(d) for d in (ROOT / "runs" / "data" / "fetal-head_test", ROOT / "runs" / "data2" / "fh_test")
                                if d.is_dir()] or [None]
    for target, data_dir, test_arg, given in (("fetal-head", args.train_data, fetal_tests, args.fetal_weights),
                                              ("phantom", args.phantom_data, [args.phantom_test], args.phantom_weights)):
        try:
            weights = Path(given).resolve() if given else shipped_weights(target)
        except Exception as exc:  # noqa: BLE001 - a target without shipped weights is reported, not fatal
            print(f"segment_accuracy: {target}: {exc}", file=sys.stderr)
            continue
        seg = load_segmenter(weights)
        info = read_info(weights)
        res = {"weights": str(weights.relative_to(ROOT)) if weights.is_relative_to(ROOT) else str(weights),
               "backend": seg.backend}
        data = Path(data_dir)
        if not args.no_train_val and data.is_dir():
            by_name = {e.name: e.path for e in find_sequences(data)}
            for split, key in (("train", "train_sequences"), ("val", "val_sequences")):
                names = [n for n in info.training.get(key, []) if n in by_name]
                if names:
                    res[split] = _summary(evaluate_entries(seg, [by_name[n] for n in names], args.max_frames))
        rows, folders = [], []
        for one in test_arg:
            test_dir = Path(one) if one else ROOT / "runs" / "data" / f"{target}_test"
            if not test_dir.is_dir():
                n_seq, n_frames, size = args.generate
                print(f"segment_accuracy: {test_dir} missing: simulating {n_seq} {target} test sequences",
                      file=sys.stderr)
                test_dir = simulate_test_set(target, tmp / target, n_seq, n_frames, size)
            test_entries = find_sequences(test_dir)
            used = set(info.training.get("seeds", []))
            test_seeds = {e.seed for e in test_entries if e.seed is not None}
            if used & test_seeds:
                print(f"segment_accuracy: WARNING: test seeds {sorted(used & test_seeds)} were used in training",
                      file=sys.stderr)
            part = evaluate_entries(seg, [e.path for e in test_entries], args.max_frames)
            res[f"test:{test_dir.name}"] = summarise(part)
            rows += part
            folders.append(str(test_dir))
        res["test"] = _summary(rows)
        res["test"]["folders"] = folders
        res["test_frames"] = [dataclasses.asdict(r) for r in rows]
        results[target] = res

    def cell(target, split):
        s = results.get(target, {}).get(split)
        if not s or s.get("dice_mean") is None:
            return f"{'-':>6} {'-':>17}"
        return f"{s['visible_frames']:>6} {s['dice_mean']:.4f} ({s['dice_std']:.4f})"

    print(f"{'set':<11} {'images':>6} {'fetal-head':>17} {'images':>6} {'phantom':>17}   paper real / phantom")
    for split in ("train", "val", "test"):
        p = PAPER[split]
        paper = f"{p[1]:.4f} ({p[2]:.4f})" + (f" / {p[4]:.4f} ({p[5]:.4f})" if p[4] else " / -")
        print(f"{split:<11} {cell('fetal-head', split)} {cell('phantom', split)}   {paper}")
    for target, res in results.items():
        t = res["test"]
        sm = "n/a" if t["surface_mm_mean"] is None else f"{t['surface_mm_mean']:.3f}"
        fg = "n/a" if t["absent_foreground_mean"] is None else f"{t['absent_foreground_mean']:.4%}"
        print(f"{target} test: probe-facing surface to truth {sm} mm (goal <= 1), foreground on "
              f"{t['absent_frames']} frames without the target {fg} (goal <= 1%)")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps({"results": results, "paper": PAPER, "goals": GOALS}, indent=1, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
