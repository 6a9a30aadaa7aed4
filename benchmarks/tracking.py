"""Tracking benchmark: ours (relocalise and reset policies; the paper's depth-only KinectFusion)
vs chained SimpleITK registration.

Simulated fetal-head sequences (oracle segmentation, fetal motion, probe sweep >= 90 degrees),
several seeds. Prints a table and writes ``benchmarks/results/tracking.json``.

    .venv/bin/python benchmarks/tracking.py                       # 3 seeds, 60 frames, 128^3, 480 px
    .venv/bin/python benchmarks/tracking.py --seeds 0 --frames 20 --size 96 --no-baseline   # quick
    .venv/bin/python benchmarks/tracking.py --memory-frames 300   # also the 300-frame peak memory

Figures: ATE (mm, deg; Umeyama-aligned, as evo), losses per 100 frames, % of target-visible frames
localised in the main model, longest run, surface median error (mm), ms per frame of tracking and
integration (label observation, raycast, ICP, label alignment, TSDF and label-model fusion; the
rare relocalisations apart) at the depth image size, and peak memory (MB).

Rows: ``relocalise`` and ``reset`` (the default tracker: depth ICP refined by the volumetric label
alignment), ``depth_only`` (relocalise policy, volumetric alignment off: the paper's method) and
``sitk`` (the baseline).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

PAPER = {"losses_per_98_frames": 5.16, "longest_run": 40.86}


def _simulate(seed: int, frames: int, size: int, folder: Path) -> Path:
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = folder / f"seq_{seed}_{frames}_{size}"
    if not out.exists():
        simulate_sequence(SimulationConfig(preset="fetal-head", frames=frames, seed=seed, size=size,
                                           spacing_mm=128.0 / size), out, progress=False)
    return out


def _ours(seq_path: Path, policy: str, image_px: int, folder: Path, volumetric: bool = True, name: str = "") -> dict:
    from echofusion.evaluate.run import evaluate_run
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import PipelineConfig, run_pipeline
    from echofusion.segment.oracle import OracleSegmenter
    from echofusion.slam.config import TrackingConfig

    sequence = read_sequence(seq_path)
    tracking = TrackingConfig(on_loss=policy)
    tracking.volumetric.enabled = volumetric
    config = PipelineConfig(tracking=tracking, image_size_px=image_px, report=False, progress=False)
    out = folder / f"run_{seq_path.name}_{name or policy}"
    metrics = run_pipeline(sequence, out, config, OracleSegmenter(sequence), overwrite=True)
    ev = evaluate_run(sequence, out)
    spf = metrics["seconds_per_frame"]
    return {
        "ate_mm": ev["ate_rmse_mm"], "ate_deg": ev["ate_rmse_deg"],
        "rpe_mm": ev["rpe_trans_mm"], "rpe_deg": ev["rpe_rot_deg"],
        "losses_per_100": ev["losses_per_100_frames"], "losses": ev["tracking_losses"],
        "visible_in_main_pct": 100.0 * ev["fraction_localised_in_main_model"],
        "longest_run": ev["longest_tracked_run"], "relocalisations": ev["relocalisations"],
        "fragments": ev["fragments"], "surface_median_mm": ev["surface_error_mm"],
        "ms_track_integrate": 1000.0 * sum(spf[k] for k in ("label", "track", "integrate", "raycast", "volumetric")),
        "ms_relocalise": 1000.0 * spf["relocalise"], "ms_total": 1000.0 * spf["total"],
        "peak_memory_mb": metrics["peak_memory_mb"], "frames": metrics["frames"],
    }


def _baseline(seq_path: Path) -> dict:
    from echofusion.baselines.sitk_registration import register_chain
    from echofusion.evaluate.trajectory import ate, rpe
    from echofusion.io.sequence import read_sequence

    sequence = read_sequence(seq_path)
    times, poses, seconds = register_chain(sequence)
    idx = sorted(sequence.groundtruth)
    T_ref = np.array([sequence.groundtruth[i] for i in idx])
    times_ref = sequence.times_s[idx]
    a = ate(T_ref, poses, times_ref, times)
    r = rpe(T_ref, poses, times_ref, times)
    return {"ate_mm": a["rmse_mm"], "ate_deg": a["rmse_deg"], "rpe_mm": r["rmse_mm"], "rpe_deg": r["rmse_deg"],
            "ms_per_frame": 1000.0 * seconds}


def _memory(frames: int, size: int, image_px: int, folder: Path) -> float:
    """Peak RSS (MB) of a separate process running the pipeline on a ``frames``-frame sequence."""
    seq = _simulate(100, frames, size, folder)
    code = ("import sys, resource; sys.path.insert(0, %r)\n"
            "from echofusion.io.sequence import read_sequence\n"
            "from echofusion.pipeline import PipelineConfig, run_pipeline\n"
            "from echofusion.segment.oracle import OracleSegmenter\n"
            "s = read_sequence(%r)\n"
            "run_pipeline(s, %r, PipelineConfig(image_size_px=%d, report=False, progress=False), OracleSegmenter(s), overwrite=True)\n"
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)\n"
            % (str(ROOT), str(seq), str(folder / "memory_run"), image_px))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def _mean(rows: list[dict], key: str) -> float:
    values = [r[key] for r in rows if r.get(key) is not None]
    return float(np.mean(values)) if values else float("nan")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--frames", type=int, default=60)
    p.add_argument("--size", type=int, default=128, help="simulated volume size (voxels a side; 128 mm field)")
    p.add_argument("--image-size", type=int, default=480)
    p.add_argument("--no-baseline", action="store_true")
    p.add_argument("--output", default=None, help="result file (default benchmarks/results/tracking.json)")
    p.add_argument("--memory-frames", type=int, default=0, help="also measure peak memory on this many frames")
    p.add_argument("--work", default=None, help="folder for sequences and runs (default: a temporary one)")
    args = p.parse_args(argv)

    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="echofusion-bench-"))
    work.mkdir(parents=True, exist_ok=True)
    rows = {"relocalise": [], "reset": [], "depth_only": [], "sitk": []}
    start = time.perf_counter()
    for seed in args.seeds:
        seq = _simulate(seed, args.frames, args.size, work)
        for name, policy, volumetric in (("relocalise", "relocalise", True), ("reset", "reset", True),
                                         ("depth_only", "relocalise", False)):
            r = _ours(seq, policy, args.image_size, work, volumetric, name)
            r["seed"] = seed
            rows[name].append(r)
            print(f"seed {seed} {name}: {json.dumps({k: round(v, 3) if isinstance(v, float) else v for k, v in r.items()})}",
                  file=sys.stderr, flush=True)
        if not args.no_baseline:
            b = _baseline(seq)
            b["seed"] = seed
            rows["sitk"].append(b)
            print(f"seed {seed} sitk: {b}", file=sys.stderr, flush=True)
    memory = _memory(args.memory_frames, min(args.size, 96), args.image_size, work) if args.memory_frames else None

    keys = ["ate_mm", "ate_deg", "rpe_mm", "rpe_deg", "losses_per_100", "visible_in_main_pct", "longest_run",
            "surface_median_mm", "ms_track_integrate", "ms_total", "peak_memory_mb"]
    summary = {name: {k: _mean(rs, k) for k in keys + ["ms_per_frame"] if any(k in r for r in rs)}
               for name, rs in rows.items() if rs}
    print(f"\nTracking benchmark: {len(args.seeds)} seeds x {args.frames} frames, {args.size}^3 volumes, "
          f"{args.image_size}x{args.image_size} depth, oracle segmentation ({time.perf_counter() - start:.0f} s)")
    header = f"{'method':<12}" + "".join(f"{k:>20}" for k in keys + ["ms_per_frame"])
    print(header)
    for name, s in summary.items():
        print(f"{name:<12}" + "".join(f"{s.get(k, float('nan')):>20.3f}" for k in keys + ["ms_per_frame"]))
    print(f"paper (reset, real data): {PAPER['losses_per_98_frames']} losses per 98 frames "
          f"({100 * PAPER['losses_per_98_frames'] / 98:.2f} per 100), longest run {PAPER['longest_run']}")
    if memory is not None:
        print(f"peak memory, {args.memory_frames}-frame sequence: {memory:.0f} MB")
    result = {"command": " ".join([Path(sys.executable).name, "benchmarks/tracking.py"] + (argv or sys.argv[1:])),
              "machine": {"platform": platform.platform(), "processor": platform.processor(),
                          "cpus": __import__("os").cpu_count()},
              "settings": vars(args), "summary": summary, "per_seed": rows, "paper": PAPER,
              "peak_memory_mb_long_sequence": memory}
    out = Path(args.output) if args.output else ROOT / "benchmarks" / "results" / "tracking.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1, default=float))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
