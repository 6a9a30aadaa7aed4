"""``echofusion simulate-dataset OUT``: many simulated sequences from a range of seeds."""

from __future__ import annotations

HELP = "simulate many sequences (a training or evaluation set) from a range of seeds"


def add_arguments(p) -> None:
    from echofusion.cli.simulate import add_simulation_arguments

    p.add_argument("out", help="output folder: OUT/seq_SSSS/ per seed and OUT/dataset.json")
    p.add_argument("--sequences", type=int, required=True, help="number of sequences")
    p.add_argument("--first-seed", type=int, default=0, help="seed of the first sequence (default 0)")
    add_simulation_arguments(p)


def run(args) -> int:
    from pathlib import Path

    from echofusion.cli.simulate import config_from_args
    from echofusion.errors import InputError
    from echofusion.io.output import staged_folder

    out = Path(args.out)
    if not 1 <= args.sequences <= 100_000:
        raise InputError(f"--sequences must be in [1, 100000], got {args.sequences}")
    seeds = list(range(args.first_seed, args.first_seed + args.sequences))
    configs = [config_from_args(args, s) for s in seeds]     # validate everything before writing
    # built beside OUT and put in place when complete: a failing rerun never deletes the old dataset
    with staged_folder(out, args.overwrite) as staging:
        _simulate_all(args, seeds, configs, staging)
    print(f"wrote {len(seeds)} sequences to {out}")
    return 0


def _simulate_all(args, seeds, configs, out) -> None:
    import json
    import sys
    import time

    from echofusion.io.atomic import write_text
    from echofusion.simulate import simulate_sequence

    entries = []
    started = time.perf_counter()
    for n, (seed, cfg) in enumerate(zip(seeds, configs)):
        name = f"seq_{seed:04d}"
        simulate_sequence(cfg, out / name, progress=False)
        entries.append({"path": name, "seed": seed})
        rate = (n + 1) / (time.perf_counter() - started)
        print(f"\rsimulate-dataset: sequence {n + 1}/{len(seeds)} ({rate * 60:.1f} sequences/min)", end="",
              file=sys.stderr, flush=True)
    print(file=sys.stderr)
    doc = {"format": "echofusion-dataset", "version": 1, "preset": args.preset, "frames": args.frames,
           "size": args.size, "spacing_mm": args.spacing_mm, "probe": args.probe, "style": args.style,
           "appearance": args.appearance, "sequences": entries}
    write_text(out / "dataset.json", json.dumps(doc, indent=1))
