"""Seconds per simulated 128^3 volume (the issue's goal: at most 1 s on this 2-core machine).

    .venv/bin/python benchmarks/simulate.py [--frames N] [--sizes 128 64]

For each size: a fetal-head sequence (seed 0, 1 mm spacing at 128^3, 2 mm at 64^3) simulated in
memory with ``iter_frames``; reported are the one-time scene set-up (anatomy rasterisation, beam
grid, scan-conversion matrix), the steady per-frame time (median over the frames after the first)
and the total per volume over the whole sequence, plus the time to write a sequence to disk. The
baseline, timed in the same run on the same frames, scan-converts with
``scipy.ndimage.map_coordinates`` (order 1) instead of the precomputed sparse interpolation matrix.
A second table gives image statistics of simulated fetal-head frames (64^3, 2 mm, seeds 0-3, 4
frames each): per tissue class the mean grey value and the mean envelope in dB relative to fetal
soft tissue. Writes benchmarks/results/simulate.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from echofusion.simulate import SimulationConfig, simulate_sequence  # noqa: E402
from echofusion.simulate import imaging  # noqa: E402
from echofusion.simulate.simulator import build_scene, frames_of_scene  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "simulate.json"


def time_frames(cfg: SimulationConfig) -> dict:
    """Wall-clock and CPU (this process) seconds: set-up, steady per frame, total per volume."""
    out = {"frames": cfg.frames}
    t0, c0 = time.perf_counter(), time.process_time()
    scene = build_scene(cfg)
    wall, cpu = [time.perf_counter()], [time.process_time()]
    for _ in frames_of_scene(scene):
        wall.append(time.perf_counter())
        cpu.append(time.process_time())
    for key, stamps, start in (("", wall, t0), ("cpu_", cpu, c0)):
        steps = np.diff(stamps)
        # the first frame carries the set-up (rasterisation, beam grid, scan-conversion matrix)
        steady = float(np.median(steps[1:])) if len(steps) > 1 else float(steps[0])
        out[key + "setup_s"] = float(steps[0] - steady + (stamps[0] - start))
        out[key + "per_frame_s"] = steady
        out[key + "per_volume_total_s"] = (stamps[-1] - start) / cfg.frames
    return out


def baseline_scan_convert(beam_array, beams, order=1):
    from scipy import ndimage

    out = np.zeros(beams.shape_zyx, np.float32)
    out[beams.inside] = ndimage.map_coordinates(beam_array, beams.coords, order=order, mode="nearest",
                                                prefilter=False)
    return out


def image_statistics(seeds=range(4), frames: int = 4) -> list[dict]:
    """Mean grey value and envelope level (dB re. fetal soft tissue) per tissue class."""
    from echofusion.simulate import iter_frames
    from echofusion.simulate.tissues import ID

    grey = {name: [] for name in ID}
    env = {name: [] for name in ID}
    for seed in seeds:
        cfg = SimulationConfig(frames=frames, seed=seed, size=64, spacing_mm=2.0, keep_envelope=True,
                               keep_tissue=True)
        for f in iter_frames(cfg):
            inside = f.volume.array > 0
            for name, k in ID.items():
                m = inside & (f.tissue == k)
                if m.sum() >= 50:
                    grey[name].append(f.volume.array[m].astype(float))
                    env[name].append(f.envelope[m].astype(float))
    ref = np.mean(np.concatenate(env["fetal_soft"]))
    rows = []
    for name in ID:
        if grey[name]:
            g, e = np.concatenate(grey[name]), np.concatenate(env[name])
            rows.append({"tissue": name, "voxels": int(g.size), "mean_grey": float(g.mean()),
                         "envelope_db_re_fetal_soft": float(20 * np.log10(e.mean() / ref))})
    return rows


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 64])
    args = ap.parse_args()
    rows = []
    load = os.getloadavg()
    for size in args.sizes:
        spacing = 128.0 / size
        cfg = SimulationConfig(preset="fetal-head", frames=args.frames, seed=0, size=size, spacing_mm=spacing)
        ours = time_frames(cfg)
        original = imaging.scan_convert
        from echofusion.simulate import simulator
        simulator.scan_convert = baseline_scan_convert
        try:
            base = time_frames(cfg)
        finally:
            simulator.scan_convert = original
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            simulate_sequence(cfg, Path(tmp) / "seq", progress=False)
            written = (time.perf_counter() - t0) / cfg.frames
        rows.append({"size": size, "spacing_mm": spacing, **ours, "write_per_volume_s": written,
                     "baseline_cpu_per_frame_s": base["cpu_per_frame_s"],
                     "cpu_speedup_vs_baseline": base["cpu_per_frame_s"] / ours["cpu_per_frame_s"]})
    print(f"load average at start: {load[0]:.1f} (2 cores): wall-clock figures include waiting for other jobs; "
          "CPU figures are this process's own time")
    header = (f"{'size':>5} {'frames':>6} {'setup s':>8} {'s/frame':>8} {'s/vol total':>11} {'cpu setup':>9} "
              f"{'cpu s/frame':>11} {'cpu s/vol':>9} {'s/vol written':>13} {'baseline cpu s/frame':>20} "
              f"{'speed-up':>8}")
    print(header)
    for r in rows:
        print(f"{r['size']:>5} {r['frames']:>6} {r['setup_s']:>8.2f} {r['per_frame_s']:>8.3f} "
              f"{r['per_volume_total_s']:>11.3f} {r['cpu_setup_s']:>9.2f} {r['cpu_per_frame_s']:>11.3f} "
              f"{r['cpu_per_volume_total_s']:>9.3f} {r['write_per_volume_s']:>13.3f} "
              f"{r['baseline_cpu_per_frame_s']:>20.3f} {r['cpu_speedup_vs_baseline']:>8.2f}")
    stats = image_statistics()
    print(f"\n{'tissue':>12} {'voxels':>8} {'mean grey':>9} {'envelope dB':>11}")
    for r in stats:
        print(f"{r['tissue']:>12} {r['voxels']:>8} {r['mean_grey']:>9.1f} {r['envelope_db_re_fetal_soft']:>11.1f}")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    doc = {"benchmark": "simulate", "goal": "<= 1 s per 128^3 volume", "machine": platform.processor() or
           platform.machine(), "cpus": os.cpu_count(), "load_average_at_start": list(load), "rows": rows,
           "image_statistics": stats}
    RESULTS.write_text(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
