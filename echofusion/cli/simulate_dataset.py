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
    import json
    import shutil
    import sys
    import time
    from pathlib import Path

    from echofusion.cli.simulate import config_from_args
    from echofusion.errors import InputError
    from echofusion.io.atomic import write_text
    from echofusion.simulate import simulate_sequence

    out = Path(args.out)
    if args.sequences < 1:
        raise InputError(f"--sequences must be at least 1, got {args.sequences}")
    if out.exists() and not args.overwrite:
        raise InputError(f"{out} exists already (use --overwrite to replace it)")
    seeds = list(range(args.first_seed, args.first_seed + args.sequences))
    configs = [config_from_args(args, s) for s in seeds]     # validate everything before writing
    if out.exists():
        if not out.is_dir():
            raise InputError(f"{out} is a file, not an output folder")
        shutil.rmtree(out)
    out.mkdir(parents=True)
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
    print(f"wrote {len(entries)} sequences to {out}", file=sys.stderr)
    return 0
