"""Entry point of the ``echofusion`` command: parses arguments, dispatches to a command module and
turns every :class:`~echofusion.errors.EchoFusionError` into one line on stderr and exit status 2
(an :class:`OSError`, :class:`MemoryError` or :class:`RecursionError` that escaped too: a last line of
defence; the modules raise their own errors with the file named)."""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import re
import sys
import warnings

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
    "quantize": "quantize",
    "run": "run",
    "compound": "compound",
    "evaluate": "evaluate",
    "export": "export",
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
    args = parser.parse_args(_join_signed_values(sys.argv[1:] if argv is None else list(argv)))
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        with warnings.catch_warnings():
            # a warning (e.g. a file's unset time unit) is one line on stderr, like an error
            warnings.showwarning = lambda message, *_, **__: print(
                f"echofusion {args.command}: warning: {message}", file=sys.stderr)
            return int(args._run(args) or 0)
    except EchoFusionError as exc:
        print(f"echofusion {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:   # an OS error no module turned into an EchoFusionError: still one line
        where = f": {exc.filename}" if exc.filename else ""
        print(f"echofusion {args.command}: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2
    except MemoryError:
        print(f"echofusion {args.command}: error: out of memory (try smaller settings or inputs)", file=sys.stderr)
        return 2
    except RecursionError:
        print(f"echofusion {args.command}: error: an input is nested too deeply to read", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"echofusion {args.command}: interrupted", file=sys.stderr)
        return 130


# Options whose values may start with '-' (a beam axis "-z", a direction "-0.1,0,1"): argparse takes
# such a value for an option unless it is attached with '='.
_SIGNED_VALUE_OPTIONS = ("--beam-axis",)
_SIGNED_VALUE = re.compile(r"^-([xyz]|[\d.eE+-]+,[\d.eE+-]+,[\d.eE+-]+)$")


def _join_signed_values(argv: list[str]) -> list[str]:
    """``--beam-axis -z`` -> ``--beam-axis=-z`` (what argparse needs), other arguments unchanged."""
    out, i = [], 0
    while i < len(argv):
        if argv[i] in _SIGNED_VALUE_OPTIONS and i + 1 < len(argv) and _SIGNED_VALUE.match(argv[i + 1]):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


if __name__ == "__main__":
    raise SystemExit(main())
