"""Cohort benchmark: 10 simulated fetal-head sequences (seeds 20000-20009, never used in training)
through ``run`` + ``evaluate`` on a 2-worker local Dask cluster, against the same sequences run
one after the other in one process; and the cohort's Table 2 next to the paper's.

    .venv/bin/python benchmarks/cohort.py                          # 10 x 20 frames at 96^3, oracle
    .venv/bin/python benchmarks/cohort.py --sequences 4 --frames 8 --size 64     # quick
    .venv/bin/python benchmarks/cohort.py --segmenter unet         # the shipped network's labels

Sequential: ``run_sequence`` (the cohort's own task: run + evaluate) for each sequence in turn, in
this process, with every core available to torch/OpenVINO/Open3D. Cohort: ``run_cohort`` with
``--workers`` processes of ``cores // workers`` threads each (cluster start-up included). Prints
the two wall times and Table 2; writes ``benchmarks/results/cohort.json``.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _simulate(seeds, frames: int, size: int, folder: Path) -> Path:
    from echofusion.simulate import SimulationConfig, simulate_sequence

    seqs = folder / f"seqs_{frames}_{size}"
    for seed in seeds:
        out = seqs / f"seq_{seed}"
        if not out.exists():
            simulate_sequence(SimulationConfig(preset="fetal-head", frames=frames, seed=seed, size=size,
                                               spacing_mm=128.0 / size), out, progress=False)
    return seqs


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sequences", type=int, default=10)
    p.add_argument("--first-seed", type=int, default=20000)
    p.add_argument("--frames", type=int, default=20)
    p.add_argument("--size", type=int, default=96, help="volume size (voxels a side; 128 mm field)")
    p.add_argument("--image-size", type=int, default=480)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--segmenter", choices=("oracle", "unet"), default="oracle")
    p.add_argument("--work", default=None, help="folder for sequences and runs (default: a temporary one)")
    p.add_argument("--output", default=None, help="result file (default benchmarks/results/cohort.json)")
    args = p.parse_args(argv)

    from benchmarks.run_all import machine
    from echofusion.cohort import TaskOptions, find_cohort_sequences, run_cohort
    from echofusion.cohort.cluster import available_cores
    from echofusion.cohort.table import format_table2
    from echofusion.cohort.task import run_sequence
    from echofusion.pipeline import PipelineConfig

    if args.first_seed < 20000:
        print("note: seeds below 20000 may have been used in training", file=sys.stderr)
    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="echofusion-cohort-bench-"))
    work.mkdir(parents=True, exist_ok=True)
    seeds = list(range(args.first_seed, args.first_seed + args.sequences))
    t = time.perf_counter()
    seqs = _simulate(seeds, args.frames, args.size, work)
    simulate_s = time.perf_counter() - t
    config = PipelineConfig(image_size_px=args.image_size, progress=False)
    cores = available_cores()

    stamp = time.strftime("%Y%m%d-%H%M%S")
    sequential_out = work / f"sequential-{stamp}"
    t = time.perf_counter()
    sequential_rows = [run_sequence(e.name, str(e.path), str(sequential_out / "runs" / e.name),
                                    TaskOptions(segmenter=args.segmenter, config=config, threads=cores))
                       for e in find_cohort_sequences(seqs)]
    sequential_s = time.perf_counter() - t
    print(f"sequential: {len(sequential_rows)} sequences in {sequential_s:.1f} s", file=sys.stderr, flush=True)

    cohort_out = work / f"cohort-{stamp}"
    t = time.perf_counter()
    result = run_cohort(seqs, cohort_out, TaskOptions(segmenter=args.segmenter, config=config),
                        workers=args.workers, report_every_s=60.0)
    cohort_s = time.perf_counter() - t

    print(f"\nCohort benchmark: {args.sequences} sequences (seeds {seeds[0]}-{seeds[-1]}) x {args.frames} frames, "
          f"{args.size}^3 volumes, {args.image_size} px depth images, {args.segmenter} segmentation, {cores} cores")
    print(f"{'mode':<34}{'wall time (s)':>16}{'s per sequence':>16}")
    print(f"{'one after the other (1 process)':<34}{sequential_s:>16.1f}{sequential_s / len(seeds):>16.1f}")
    print(f"{f'Dask local cluster, {args.workers} workers':<34}{cohort_s:>16.1f}{cohort_s / len(seeds):>16.1f}")
    print(f"speed-up {sequential_s / cohort_s:.2f}x; {result.complete} complete, {result.failed} failed\n")
    print(format_table2(result.summary, result.complete))
    doc = {"command": " ".join(["python", "benchmarks/cohort.py"] + (argv if argv is not None else sys.argv[1:])),
           "machine": {**machine(), "platform": platform.platform()}, "settings": vars(args), "seeds": seeds,
           "simulate_s": simulate_s, "sequential_s": sequential_s, "cohort_s": cohort_s,
           "speedup": sequential_s / cohort_s, "complete": result.complete, "failed": result.failed,
           "table2": result.summary, "rows": result.rows, "sequential_rows": sequential_rows}
    out = Path(args.output) if args.output else ROOT / "benchmarks" / "results" / "cohort.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=1, default=float))
    print(f"wrote {out}")
    return 0 if result.complete else 1


if __name__ == "__main__":
    raise SystemExit(main())
