"""``echofusion cohort SEQS OUT``: run + evaluate every sequence of a cohort on Dask."""

from __future__ import annotations

HELP = "run and evaluate many sequences on Dask (local cluster or a scheduler): cohort.csv, cohort.html"
DESCRIPTION = (
    "Runs 'echofusion run' and 'echofusion evaluate' for every sequence of SEQS (a folder of sequences in "
    "any form 'run' reads, or a dataset.json from 'simulate-dataset'), one Dask task each, on a local "
    "cluster sized to this machine or on an existing scheduler (--scheduler, e.g. one dask-jobqueue "
    "started on SLURM). Writes OUT/runs/<name>/ (as 'run' and 'evaluate' write them), OUT/cohort.csv "
    "(one row per sequence, an error column) and OUT/cohort.html (the paper's Table 2 for these runs "
    "next to the paper's). A rerun skips the complete runs. Exit status: 0 when at least one sequence "
    "has a complete run (failed ones are rows with their error), 1 when every sequence failed, 2 on bad "
    "input (nothing ran).")


def add_arguments(p) -> None:
    from echofusion.cli.run import add_pipeline_arguments

    p.add_argument("seqs", metavar="SEQS", help="a folder of sequences, or a dataset.json (or its folder)")
    p.add_argument("out", metavar="OUT", help="output folder: runs/<name>/, cohort.csv, cohort.html")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="an existing Dask scheduler (tcp://host:8786 or a scheduler file .json); default: a local cluster")
    p.add_argument("--workers", type=int, default=None,
                   help="local cluster: worker processes (default: min(sequences, cores)); each task gets "
                        "cores // workers threads")
    add_pipeline_arguments(p)


def run(args) -> int:
    import dataclasses
    import sys

    from echofusion.cli.run import config_from_args
    from echofusion.cohort import TaskOptions, run_cohort
    from echofusion.cohort.table import format_table2

    config = dataclasses.replace(config_from_args(args), progress=False)   # one progress: the cohort's
    options = TaskOptions(segmenter=args.segmenter, weights=args.weights, target=args.target,
                          precision=args.precision, flips=args.flips, config=config)
    result = run_cohort(args.seqs, args.out, options, scheduler=args.scheduler, workers=args.workers,
                        progress=not args.quiet)
    print(format_table2(result.summary, result.complete))
    for row in result.rows:
        if row["status"] == "failed":
            print(f"failed: {row['name']}: {row['error']}", file=sys.stderr)
    print(f"{result.complete} of {len(result.rows)} sequences complete ({result.ran} run now, "
          f"{len(result.rows) - result.ran} from an earlier cohort), {result.failed} failed, "
          f"{result.seconds:.0f} s; {args.out}/cohort.csv, {args.out}/cohort.html")
    return 0 if result.complete else 1
