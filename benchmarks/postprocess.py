"""Post-processing modes on the same network output: Dice against the truth and the cost per frame.

The shipped network of ``--target`` runs once per frame with no post-processing (``postprocess
none``), and each mode of ``segment/postprocess.py`` is then applied to that very probability
(``restrict_probability``, as ``UNetSegmenter.segment`` does), so the modes differ in nothing else.
Frames: every ``--every``-th frame showing the target of the held-out test sets that
``benchmarks/generalisation.py`` simulates (fetal head: seeds from 9400, both styles; phantom: seeds
from 9500, the beam style; made here when missing).

    .venv/bin/python benchmarks/postprocess.py                    # 10 sequences per style, every 4th frame
    .venv/bin/python benchmarks/postprocess.py --sequences 2 --every 10   # quick
    .venv/bin/python benchmarks/postprocess.py --target phantom   # 3 phantom sequences

Prints one table (rows: style and mode; columns: mean and lowest Dice, frames under Dice 0.9, ms per
frame of the post-processing alone) and writes ``benchmarks/results/postprocess.json``
(``postprocess_phantom.json`` for the phantom).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from generalisation import VISIBLE_VOXELS, test_set  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "generalisation"), help="where the test sets live")
    ap.add_argument("--target", default="fetal-head", choices=["fetal-head", "phantom"])
    ap.add_argument("--sequences", type=int, default=None, help="per style (default: 10, the phantom 3)")
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--first-seed", type=int, default=None, help="default: 9400, the phantom 9500")
    ap.add_argument("--absent-frames", type=int, default=2)
    ap.add_argument("--styles", nargs="+", default=None, help="default: beam and psf, the phantom beam")
    ap.add_argument("--every", type=int, default=4, help="score every N-th frame")
    ap.add_argument("--weights", default=None, help="default: the shipped weights of --target")
    ap.add_argument("--out", default=None, help="default: benchmarks/results/postprocess.json "
                                                "(postprocess_phantom.json for the phantom)")
    args = ap.parse_args()
    phantom = args.target == "phantom"
    for key, fetal_head, for_phantom in (("sequences", 10, 3), ("first_seed", 9400, 9500),
                                         ("styles", ["beam", "psf"], ["beam"])):
        if getattr(args, key) is None:
            setattr(args, key, for_phantom if phantom else fetal_head)
    if args.out is None:
        args.out = str(ROOT / "benchmarks" / "results" / ("postprocess_phantom.json" if phantom else "postprocess.json"))

    from echofusion.evaluate.segmentation import dice
    from echofusion.io.atomic import write_text
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.postprocess import MODES, default_for, restrict_probability

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    segmenter = load_segmenter(args.weights, target=args.target, postprocess="none")
    rows = []
    for style in args.styles:
        paths = test_set(Path(args.data), style, "randomised", args.sequences, args.frames, args.first_seed,
                         args.absent_frames, preset=args.target)
        dices = {m: [] for m in MODES}
        seconds = {m: 0.0 for m in MODES}
        t0, n = time.perf_counter(), 0
        for path in paths:
            seq = read_sequence(path)
            for i in range(0, len(seq), args.every):
                truth = seq.label(i).array > 0
                if truth.sum() < VISIBLE_VOXELS:
                    continue
                volume = seq.volume(i)
                raw = segmenter.segment(volume, frame_index=i).probability
                for mode in MODES:
                    t = time.perf_counter()
                    _, mask = restrict_probability(raw, segmenter.threshold, mode, volume.spacing_zyx_mm)
                    seconds[mode] += time.perf_counter() - t
                    dices[mode].append(dice(mask > 0, truth))
                n += 1
            print(f"postprocess: {style} {path.name}: {n} frames, {n / (time.perf_counter() - t0):.2f} frames/s",
                  file=sys.stderr, flush=True)
        for mode in MODES:
            d = np.asarray(dices[mode])
            rows.append({"style": style, "mode": mode, "frames": int(d.size), "dice_mean": float(d.mean()),
                         "dice_min": float(d.min()), "frames_under_0.9": int(np.sum(d < 0.9)),
                         "ms": 1000.0 * seconds[mode] / max(d.size, 1)})
    print("| style | mode | frames | Dice mean | Dice lowest | frames under 0.9 | ms / frame |\n|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['style']} | {r['mode']}{' (default)' if r['mode'] == default_for(args.target) else ''} | "
              f"{r['frames']} | {r['dice_mean']:.4f} | {r['dice_min']:.3f} | {r['frames_under_0.9']} | {r['ms']:.0f} |")
    doc = {"benchmark": "postprocess", "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
           "git_commit": commit, "args": vars(args), "rows": rows}
    write_text(args.out, json.dumps(doc, indent=1))          # a temporary name, then renamed


if __name__ == "__main__":
    main()
