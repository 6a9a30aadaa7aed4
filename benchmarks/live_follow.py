"""Live mode benchmark: ``echofusion run --follow`` on a folder a writer fills as a scanner would.

A simulated fetal-head sequence is exported frame by frame (write, then rename) into a folder at
``--rate-hz`` while ``echofusion run --follow`` runs in its own process; at the end: the wall time
and rate of the live run, what a refresh of the live view costs, the ATE of the live trajectory,
how far its poses are from those of ``echofusion run`` on the same sequence, and the live coverage
beside its ground-truth counterpart (the share of the true head surface within 2 mm of the fused
surface, :func:`echofusion.evaluate.surface.seen_fraction`). Prints a table, writes
``benchmarks/results/live_follow.json`` and copies the final coverage picture to
``docs/figures/live-coverage.png``.

    .venv/bin/python benchmarks/live_follow.py                         # 30 frames, 128^3 at 1 mm, oracle labels
    .venv/bin/python benchmarks/live_follow.py --frames 10 --size 64   # quick
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def export(seq, folder: Path, rate_hz: float, started: list) -> None:
    """Write the sequence's volumes into ``folder`` as ``NNNN.nii.gz`` (a temporary name, then
    renamed), one every 1 / ``rate_hz`` seconds."""
    from echofusion.io.volume import write_volume

    for i in range(len(seq)):
        t0 = time.perf_counter()
        part = folder / f".{i:04d}.nii.gz.part.nii.gz"
        write_volume(seq.volume(i), part)
        os.rename(part, folder / f"{i:04d}.nii.gz")
        if not started:
            started.append(time.perf_counter())
        time.sleep(max(0.0, 1.0 / rate_hz - (time.perf_counter() - t0)))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--size", type=int, default=128)
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--rate-hz", type=float, default=2.0, help="frames the writer exports per second")
    p.add_argument("--image-size", type=int, default=480)
    p.add_argument("--view-every", type=int, default=5)
    p.add_argument("--work", default=None, help="working folder (default: a temporary one)")
    args = p.parse_args(argv)

    from echofusion.cli.main import main as cli
    from echofusion.evaluate.run import evaluate_run
    from echofusion.evaluate.surface import seen_fraction
    from echofusion.io.mesh import read_mesh
    from echofusion.io.run_folder import read_run
    from echofusion.io.sequence import read_sequence
    from echofusion.io.trajectory import read_tum
    from echofusion.io.volume import write_volume
    from echofusion.simulate import SimulationConfig, simulate_sequence

    work = Path(args.work or tempfile.mkdtemp(prefix="echofusion-live-"))
    work.mkdir(parents=True, exist_ok=True)
    seq_dir = work / f"seq_{args.seed}_{args.frames}_{args.size}"
    if not (seq_dir / "sequence.json").is_file():
        simulate_sequence(SimulationConfig(preset="fetal-head", frames=args.frames, seed=args.seed, size=args.size,
                                           spacing_mm=128.0 / args.size), seq_dir, overwrite=True, progress=False)
    seq = read_sequence(seq_dir)
    config = work / "config.toml"
    config.write_text(f"image_size_px = {args.image_size}\nreport = false\n")
    interval = seq.frames[1].time_s - seq.frames[0].time_s

    batch = work / "batch"
    t = time.perf_counter()
    cli(["run", str(seq_dir), str(batch), "--segmenter", "oracle", "--config", str(config), "--quiet", "--overwrite"])
    batch_s = time.perf_counter() - t

    export_dir, labels, out = work / "export", work / "labels", work / "live"
    for folder in (export_dir, labels, out, out.with_name("live.live")):
        shutil.rmtree(folder, ignore_errors=True)
    export_dir.mkdir()
    labels.mkdir()
    for i in range(len(seq)):
        write_volume(seq.label(i), labels / f"{i:04d}.nii.gz")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-m", "echofusion", "run", "--follow", str(export_dir), str(out),
                             "--segmenter", "oracle", "--labels", str(labels), "--sector", str(seq_dir / "sequence.json"),
                             "--config", str(config), "--frame-interval-s", str(interval), "--max-frames",
                             str(len(seq)), "--settle-s", "0.2", "--view-every", str(args.view_every)],
                            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    started: list = []
    writer = threading.Thread(target=export, args=(seq, export_dir, args.rate_hz, started))
    writer.start()
    stdout, stderr = proc.communicate()
    done = time.perf_counter()
    writer.join()
    if proc.returncode != 0:
        print(stderr, file=sys.stderr)
        return 1
    read_run(out)
    view = out.with_name("live.live")
    status = json.loads((view / "status.json").read_text())
    ev = evaluate_run(seq, out)
    t_live, T_live = read_tum(out / "trajectory.tum")
    t_batch, T_batch = read_tum(batch / "trajectory.tum")
    # the live poses against `run`'s: the same code; float noise (threads) can grow where tracking is unstable
    max_diff_mm = float(np.abs(T_live[:, :3, 3] - T_batch[:, :3, 3]).max()) if T_live.shape == T_batch.shape else None
    ref_v, ref_t = read_mesh(seq.file(seq.meta["target_surface"]))
    mesh_v, mesh_t = read_mesh(out / "mesh.ply")
    truth = seen_fraction(ref_v, ref_t, mesh_v, mesh_t, np.array(ev["T_target_from_model"]), tolerance_mm=2.0)
    row = {
        "frames": len(seq), "size": args.size, "spacing_mm": 128.0 / args.size, "image_size_px": args.image_size,
        "writer_rate_hz": args.rate_hz, "segmenter": "oracle",
        "live_wall_s": done - started[0], "live_frames_per_s": len(seq) / (done - started[0]),
        "batch_run_s": batch_s, "view_refresh_s": status["view_refresh_s"],
        "ate_mm": ev["ate_rmse_mm"], "ate_deg": ev["ate_rmse_deg"], "max_pose_difference_to_run_mm": max_diff_mm,
        "batch_ate_mm": evaluate_run(seq, batch)["ate_rmse_mm"],
        "coverage_live": status["coverage"]["fraction"], "coverage_truth_2mm": truth,
        "sphere_radius_mm": status["coverage"]["radius_mm"],
        "status_lines": sum(line.startswith("live: frame ") for line in stderr.splitlines()),
    }
    (ROOT / "benchmarks" / "results").mkdir(exist_ok=True)
    (ROOT / "benchmarks" / "results" / "live_follow.json").write_text(json.dumps(row, indent=1) + "\n")
    figures = ROOT / "docs" / "figures"
    figures.mkdir(exist_ok=True)
    shutil.copyfile(view / "coverage.png", figures / "live-coverage.png")
    print("| frames | volume | writer | live wall time (first file to complete run) | rate | view refresh | "
          "ATE (mm / deg) | largest difference to `run`'s poses | coverage: live / true surface within 2 mm |")
    print("|---|---|---|---|---|---|---|---|---|")
    print(f"| {row['frames']} | {args.size}^3 at {row['spacing_mm']:.2f} mm | {args.rate_hz:g} Hz | "
          f"{row['live_wall_s']:.1f} s | {row['live_frames_per_s']:.2f} frames/s | {1000 * row['view_refresh_s']:.0f} ms | "
          f"{row['ate_mm']:.2f} / {row['ate_deg']:.2f} | "
          f"{'-' if max_diff_mm is None else f'{max_diff_mm:.2g} mm'} | "
          f"{row['coverage_live']:.2f} / {truth:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
