"""``echofusion demo [OUT]``: the main job on the embedded default.

Simulates a short freehand fetal-head sequence with ground truth, runs the whole pipeline on it
(shipped U-Net weights -> probe geometry -> depth images -> tracking and fusion -> mesh and
compounded volume), evaluates the result against the ground truth and prints a summary.
"""

from __future__ import annotations

HELP = "simulate a fetal-head sequence, run the whole pipeline on it and evaluate it"


def add_arguments(p) -> None:
    p.add_argument("out", nargs="?", default="echofusion-demo", help="output folder (default ./echofusion-demo)")
    p.add_argument("--frames", type=int, default=30, help="frames to simulate (default 30)")
    p.add_argument("--seed", type=int, default=7, help="simulation seed (default 7)")
    p.add_argument("--size", type=int, default=128, help="volume size in voxels per axis (default 128)")
    p.add_argument("--segmenter", choices=("unet", "oracle"), default="unet",
                   help="unet: the shipped network (default); oracle: the simulator's labels")
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")


def run(args) -> int:
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.output import staged_folder
    from echofusion.simulate import SimulationConfig

    out = Path(args.out)
    if args.frames < 2:
        raise InputError("--frames must be at least 2")
    simulation = SimulationConfig(preset="fetal-head", frames=args.frames, seed=args.seed, size=args.size).validate()
    # built beside OUT and put in place when complete: a failing demo never deletes an earlier one
    with staged_folder(out, args.overwrite) as staging:
        _demo(args, simulation, staging, out)
    return 0


def _demo(args, simulation, folder, out) -> None:
    """The demo, written into ``folder`` (OUT's staging folder); ``out`` is where it will be."""
    import json
    import sys
    import time

    started = time.perf_counter()

    from echofusion.simulate import simulate_sequence

    print(f"[1/3] simulating {args.frames} fetal-head frames ({args.size}^3, seed {args.seed})", file=sys.stderr)
    seq_dir = simulate_sequence(simulation, folder / "sequence", progress=True)

    from echofusion.evaluate import evaluate_run
    from echofusion.io.atomic import write_text
    from echofusion.io.run_folder import read_run
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import PipelineConfig, make_segmenter, run_pipeline

    sequence = read_sequence(seq_dir)
    segmenter = make_segmenter(args.segmenter, sequence)
    print(f"[2/3] running the pipeline ({args.segmenter} segmentation)", file=sys.stderr)
    metrics = run_pipeline(sequence, folder / "run", PipelineConfig(), segmenter)
    print("[3/3] evaluating against the ground truth", file=sys.stderr)
    run = read_run(folder / "run")
    evaluation = evaluate_run(sequence, run)
    write_text(run.evaluation, json.dumps(evaluation, indent=1))

    def fmt(key, unit="", digits=2):
        value = evaluation.get(key)
        return "n/a" if value is None else f"{value:.{digits}f}{unit}"

    spf = metrics.get("seconds_per_frame", {})
    print(f"\nEchoFusion demo: {out}")
    print(f"  frames                 {metrics['frames']} ({metrics['tracked_frames']} localised, "
          f"{metrics['tracking_losses']} tracking losses, longest run {metrics['longest_tracked_run']})")
    print(f"  trajectory error (ATE) {fmt('ate_rmse_mm', ' mm')} / {fmt('ate_rmse_deg', ' deg')}")
    print(f"  surface error (median) {fmt('surface_error_mm', ' mm')}")
    if evaluation.get("dice_mean") is not None:
        print(f"  segmentation Dice      {fmt('dice_mean', '', 3)}")
    if spf:
        print(f"  time per frame         {1000 * spf.get('total', 0):.0f} ms "
              f"(" + ", ".join(f"{k} {1000 * v:.0f}" for k, v in spf.items() if k != "total") + " ms)")
    print(f"  outputs                {out / 'run'}/ (report.html, mesh.ply, compounded.nii.gz, trajectory.tum)")
    print(f"  total time             {time.perf_counter() - started:.0f} s")
