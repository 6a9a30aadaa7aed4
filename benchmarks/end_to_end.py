"""End to end: the whole pipeline with the shipped network on a 40-frame 128^3 simulated sequence,
against the SimpleITK consecutive-registration baseline on the same frames, in the same run.

    .venv/bin/python benchmarks/end_to_end.py                   # seed 9400 (held out), 40 frames, 128^3
    .venv/bin/python benchmarks/end_to_end.py --frames 10 --no-sequential   # quick

The sequence: ``echofusion simulate --seed 9400 --frames 40 --size 128 --appearance randomised``
(a seed the network was not trained on, randomised gain, speckle, shadows...). Rows:

* ``ours`` -- ``run_pipeline`` with the shipped network (OpenVINO) and the default settings,
  the next frame segmented in a background thread (``lookahead = 1``); the run folder complete
  (trajectory, mesh, compounded volume, segmentations, metrics, record), the HTML report apart
  (its time is its own column).
* ``ours, sequential`` -- the same with ``lookahead = 0`` (every stage in one thread). The labels
  are the same; the poses need not be (Open3D's parallel sums differ from run to run, and a
  chaotic track amplifies it): the largest difference is printed.
* ``sitk`` -- :func:`echofusion.baselines.sitk_registration.register_chain` (Euler3D, Mattes MI,
  3 levels), whose time is that of the registrations alone (reading the volumes apart).

Per-stage ms are the seconds each stage took per frame (threads overlap: they add up to more than the
wall time); ``wall ms/frame`` is the whole run's wall time over the frames. ATE: RMSE after the
Umeyama alignment (as evo), against ``groundtruth.tum``. Prints a table, writes
``benchmarks/results/end_to_end.json`` with the machine and its load.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

GOAL_MS = 200.0
GOAL_RATIO = 10.0
STAGES = ("segment", "depth", "label", "track", "raycast", "integrate", "volumetric", "relocalise", "refine",
          "geometry", "compound", "output")


def _machine() -> dict:
    others = subprocess.run(["pgrep", "-af", "echofusion train"], capture_output=True, text=True).stdout.strip()
    return {"platform": platform.platform(), "processor": _cpu_name(), "cpus": os.cpu_count(),
            "load_average": list(os.getloadavg()), "training_running": bool(others),
            "other_processes": others.splitlines()[:4]}


def _cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def _simulate(seed: int, frames: int, size: int, folder: Path) -> Path:
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = folder / f"seq_{seed}_{frames}_{size}"
    if not (out / "sequence.json").is_file():
        simulate_sequence(SimulationConfig(preset="fetal-head", frames=frames, seed=seed, size=size,
                                           spacing_mm=128.0 / size, appearance="randomised"), out, progress=False)
    return out


def _ours(sequence, segmenter, out: Path, lookahead: int) -> dict:
    from echofusion.evaluate.run import evaluate_run
    from echofusion.io.trajectory import read_tum
    from echofusion.pipeline import PipelineConfig, run_pipeline

    config = PipelineConfig(report=False, progress=False, lookahead=lookahead)
    start = time.perf_counter()
    metrics = run_pipeline(sequence, out, config, segmenter, overwrite=True)
    wall = time.perf_counter() - start
    start = time.perf_counter()
    from echofusion.report.html import write_run_report

    write_run_report(out, sequence)
    report = time.perf_counter() - start
    ev = evaluate_run(sequence, out)
    spf = metrics["seconds_per_frame"]
    n = metrics["frames"]
    return {"frames": n, "localised": metrics["tracked_frames"], "losses": metrics["tracking_losses"],
            "ate_mm": ev["ate_rmse_mm"], "ate_deg": ev["ate_rmse_deg"], "dice": ev.get("dice_mean"),
            "surface_median_mm": ev["surface_error_mm"], "wall_ms_per_frame": 1000.0 * wall / n,
            "report_ms_per_frame": 1000.0 * report / n,
            "stage_ms": {k: 1000.0 * spf.get(k, 0.0) for k in STAGES}, "poses": read_tum(out / "trajectory.tum")[1]}


def _baseline(sequence) -> dict:
    from echofusion.baselines.sitk_registration import register_chain
    from echofusion.evaluate.trajectory import ate

    start = time.perf_counter()
    times, poses, seconds = register_chain(sequence)
    wall = time.perf_counter() - start
    idx = sorted(sequence.groundtruth)
    a = ate(np.array([sequence.groundtruth[i] for i in idx]), poses, sequence.times_s[idx], times)
    return {"frames": len(sequence), "ate_mm": a["rmse_mm"], "ate_deg": a["rmse_deg"],
            "registration_ms_per_frame": 1000.0 * seconds, "wall_ms_per_frame": 1000.0 * wall / len(sequence)}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seed", type=int, default=9400)
    p.add_argument("--frames", type=int, default=40)
    p.add_argument("--size", type=int, default=128)
    p.add_argument("--no-sequential", action="store_true", help="skip the one-thread run")
    p.add_argument("--no-baseline", action="store_true")
    p.add_argument("--work", default=None, help="folder for the sequence and runs (default: a temporary one)")
    p.add_argument("--output", default=None, help="result file (default benchmarks/results/end_to_end.json)")
    args = p.parse_args(argv)

    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import make_segmenter

    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="echofusion-e2e-"))
    work.mkdir(parents=True, exist_ok=True)
    machine_before = _machine()
    sequence = read_sequence(_simulate(args.seed, args.frames, args.size, work))
    segmenter = make_segmenter("unet", sequence)
    segmenter.segment(sequence.volume(0))            # compile the network for this shape, as a live tool would
    rows = {"ours": _ours(sequence, segmenter, work / "run", lookahead=1)}
    print(f"ours: {rows['ours']['wall_ms_per_frame']:.0f} ms/frame", file=sys.stderr, flush=True)
    if not args.no_sequential:
        rows["ours, sequential"] = _ours(sequence, segmenter, work / "run_sequential", lookahead=0)
        print(f"sequential: {rows['ours, sequential']['wall_ms_per_frame']:.0f} ms/frame", file=sys.stderr)
        a, b = rows["ours"]["poses"], rows["ours, sequential"]["poses"]
        same = float(np.abs(a[:, :3, 3] - b[:, :3, 3]).max()) if a.shape == b.shape else float("inf")
    else:
        same = None
    if not args.no_baseline:
        rows["sitk"] = _baseline(sequence)
    machine_after = _machine()

    ours = rows["ours"]
    ratio = rows["sitk"]["registration_ms_per_frame"] / ours["wall_ms_per_frame"] if "sitk" in rows else None
    print(f"\nEnd to end: seed {args.seed}, {args.frames} frames of {args.size}^3, shipped network "
          f"({getattr(segmenter, 'backend', '?')}); {machine_before['processor']}, {machine_before['cpus']} cores, "
          f"load {machine_before['load_average'][0]:.1f} -> {machine_after['load_average'][0]:.1f}"
          + (", a training ran beside it" if machine_before["training_running"] or machine_after["training_running"]
             else ""))
    print(f"{'method':<18}{'wall ms/frame':>14}{'ATE mm':>9}{'ATE deg':>9}{'localised':>10}" +
          "".join(f"{s[:8]:>9}" for s in STAGES))
    for name, r in rows.items():
        wall = r["wall_ms_per_frame"] if name != "sitk" else r["registration_ms_per_frame"]
        line = f"{name:<18}{wall:>14.0f}{r['ate_mm']:>9.2f}{r['ate_deg']:>9.2f}{r.get('localised', r['frames']):>10}"
        if "stage_ms" in r:
            line += "".join(f"{r['stage_ms'][s]:>9.1f}" for s in STAGES)
        print(line)
    print(f"goal: <= {GOAL_MS:.0f} ms/frame: {'met' if ours['wall_ms_per_frame'] <= GOAL_MS else 'NOT met'}"
          + (f"; {ratio:.1f}x faster than the SimpleITK baseline (goal >= {GOAL_RATIO:.0f}x)" if ratio else "")
          + (f"; threaded vs sequential poses: {same:.3g} mm apart at most" if same is not None else "")
          + f"; report {ours['report_ms_per_frame']:.0f} ms/frame more")
    for r in rows.values():
        r.pop("poses", None)
    result = {"command": " ".join(["python", "benchmarks/end_to_end.py"] + list(argv if argv is not None else sys.argv[1:])),
              "machine": machine_before, "machine_after": machine_after, "settings": vars(args),
              "backend": getattr(segmenter, "backend", None), "rows": rows, "ratio_vs_sitk": ratio,
              "threaded_vs_sequential_max_mm": same, "goal_ms": GOAL_MS, "goal_ratio": GOAL_RATIO}
    out = Path(args.output) if args.output else ROOT / "benchmarks" / "results" / "end_to_end.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1, default=float))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
