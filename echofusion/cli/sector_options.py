"""The options that give the sector explicitly, shared by ``run``, ``compound`` and
``probe-geometry``: ``--sector auto|detect|FILE.json`` and ``--beam-axis AXIS``."""

from __future__ import annotations

BEAM_AXIS_HELP = ("the beam direction for the sector detection, volume frame: auto (found from the data, "
                  "default), +x, -x, +y, -y, +z, -z or a direction X,Y,Z (e.g. --beam-axis -z, "
                  "--beam-axis 0.1,0,-0.99)")


def add_sector_arguments(p, extra_policies: tuple[str, ...] = (), extra_help: str = "") -> None:
    """Add ``--sector`` and ``--beam-axis`` to an argparse parser."""
    policies = ("auto", "detect", *extra_policies)
    p.add_argument("--sector", default=None, metavar="|".join(policies) + "|FILE.json",
                   help="the US sector: auto = sequence.json's probe entry when present, else detected; detect = "
                        "always detected; FILE.json = the JSON of 'echofusion probe-geometry --json' (or a "
                        "probe entry)" + extra_help + " (default auto)")
    p.add_argument("--beam-axis", default=None, metavar="AXIS", help=BEAM_AXIS_HELP)


FRAME_INTERVAL_HELP = ("seconds between frames, replacing the file's own times (for a 4D NIfTI whose time unit "
                       "is unset, or a DICOM series without times)")


def beam_axis_of(args):
    """``--beam-axis`` parsed: ``"auto"``, a named axis or a unit 3-vector (an InputError naming the
    option otherwise)."""
    from echofusion.errors import InputError
    from echofusion.geometry.sector import parse_beam_direction

    try:
        return parse_beam_direction("auto" if args.beam_axis is None else args.beam_axis)
    except InputError as exc:
        raise InputError(f"--beam-axis: {exc}") from None


def sector_policy_of(args, extra_policies: tuple[str, ...] = ()) -> str:
    """``--sector`` checked: one of the policies or an existing file (an InputError naming the option)."""
    from pathlib import Path

    from echofusion.errors import InputError

    if args.sector is None:
        return "auto"
    if args.sector in ("auto", "detect", *extra_policies) or Path(args.sector).is_file():
        return args.sector
    choices = ", ".join(("auto", "detect", *extra_policies))
    raise InputError(f"--sector must be {choices} or a sector JSON file ('probe-geometry --json'); "
                     f"no such file: {args.sector}")
