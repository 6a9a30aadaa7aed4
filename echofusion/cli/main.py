"""Entry point of the ``echofusion`` command: parses arguments, dispatches to a command module and
turns every :class:`~echofusion.errors.EchoFusionError` into one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import sys

# command name -> module under echofusion.cli (order = order in --help)
COMMANDS = {
    "demo": "demo",
    "simulate": "simulate",
    "simulate-dataset": "simulate_dataset",
    "info": "info",
    "convert": "convert",
    "probe-geometry": "probe_geometry",
    "segment": "segment",
    "annotate-interpolate": "annotate_interpolate",
    "train": "train",
    "run": "run",
    "compound": "compound",
    "evaluate": "evaluate",
    "cohort": "cohort",
}


def build_parser() -> argparse.ArgumentParser:
    from echofusion import __version__

    parser = argparse.ArgumentParser(prog="echofusion", description=(
        "Tracking and reconstruction of the fetal head in 4D freehand ultrasound without external trackers."))
    parser.add_argument("--version", action="version", version=f"echofusion {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module_name in COMMANDS.items():
        full = f"echofusion.cli.{module_name}"
        if importlib.util.find_spec(full) is None:
            continue
        module = importlib.import_module(full)
        p = sub.add_parser(name, help=module.HELP, description=getattr(module, "DESCRIPTION", module.HELP))
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    from echofusion.errors import EchoFusionError

    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except EchoFusionError as exc:
        print(f"echofusion {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"echofusion {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
