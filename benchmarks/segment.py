"""Inference speed of the tissue discriminator: torch vs OpenVINO (f32), ms per volume.

    .venv/bin/python benchmarks/segment.py [--sizes 64 128] [--repeats 5] [--weights W]

Whole-volume inference of the shipped fetal-head weights (or W) on volumes of N^3 voxels at 1 mm
(the simulator's grid, what the pipeline passes): resampling to the network's training spacing,
normalisation, padding, forward, softmax, resampling back, threshold — all of ``segment()``. Prints a
table and writes it to benchmarks/results/segment.json. Goal: <= 150 ms per 128^3 on the fast path.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from echofusion.io.volume import Volume  # noqa: E402
from echofusion.segment.inference import load_segmenter  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "segment.json"


def time_segmenter(seg, volume, repeats: int) -> dict:
    seg.segment(volume)                      # warm-up (OpenVINO compiles for this shape here)
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        seg.segment(volume)
        times.append(1000.0 * (time.perf_counter() - t))
    return {"median_ms": float(np.median(times)), "min_ms": float(np.min(times))}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[64, 128])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--weights", default=None)
    args = p.parse_args(argv)
    import torch

    rng = np.random.default_rng(0)
    backends = {name: load_segmenter(args.weights, backend=name) for name in ("torch", "openvino")}
    rows = []
    for n in args.sizes:
        spacing = backends["torch"].info.spacing_mm
        vol = Volume(rng.integers(0, 255, (n, n, n), dtype=np.uint8), spacing_zyx_mm=(1.0, 1.0, 1.0))
        net_n = int(np.ceil(round(n / spacing) / 8) * 8)
        row = {"size": f"{n}^3", "network_input": f"{net_n}^3 at {spacing:g} mm"}
        for name, seg in backends.items():
            r = time_segmenter(seg, vol, args.repeats)
            row[f"{name}_ms"] = round(r["median_ms"], 1)
            row[f"{name}_min_ms"] = round(r["min_ms"], 1)
        row["speedup"] = round(row["torch_ms"] / row["openvino_ms"], 2)
        rows.append(row)
    meta = {"torch_threads": torch.get_num_threads(), "cpu_count": os.cpu_count(), "repeats": args.repeats,
            "load_average": os.getloadavg()[0], "goal_ms_128": 150.0, "openvino_precision": "f32"}
    print(f"{'size (1 mm)':>11} {'network input':>18} {'torch ms':>10} {'OpenVINO ms':>12} {'speed-up':>9}")
    for r in rows:
        print(f"{r['size']:>11} {r['network_input']:>18} {r['torch_ms']:>10.1f} {r['openvino_ms']:>12.1f} "
              f"{r['speedup']:>9.2f}")
    print(f"(median of {args.repeats}; {meta['torch_threads']} torch threads, load average {meta['load_average']:.1f})")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps({"rows": rows, "meta": meta}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
