"""``echofusion convert IN OUT``: convert a sequence between a folder, a 4D NIfTI/NRRD/MHA and a 3D
Slicer ``.seq.nrrd`` (by OUT's name: a name ending in .seq.nrrd/.nrrd/.nii.gz/.nii/.mha is a one-file
sequence), losing nothing: what a 4D file cannot hold (labels, weak labels, ground truth, probe
geometry, target name, metadata, the true surface) is written beside it as ``STEM.*`` companions
named in ``STEM.sequence.json`` (see :mod:`echofusion.io.sequence_file`)."""

from __future__ import annotations

HELP = "convert a sequence between a folder, 4D NIfTI/NRRD/MHA and 3D Slicer .seq.nrrd (lossless)"


def add_arguments(p) -> None:
    p.add_argument("input", help="sequence folder, folder of volumes, 4D file or .seq.nrrd")
    p.add_argument("output", help="folder, or a file ending in .seq.nrrd, .nrrd, .nii.gz, .nii or .mha")
    p.add_argument("--overwrite", action="store_true", help="replace OUT (and its companions) if it exists")
    p.add_argument("--volumes-only", action="store_true",
                   help="a 4D OUT without companion files; a warning names what is left out")
    p.add_argument("--trajectory-units", choices=("mm", "m"), default="mm",
                   help="units of the written ground truth .tum (default mm; m for evo, which assumes metres)")


def run(args) -> int:
    import sys
    import warnings
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.output import claim_output
    from echofusion.io.sequence import read_sequence, write_sequence
    from echofusion.io.sequence_file import ONE_FILE_SUFFIXES, write_sequence_file

    seq = read_sequence(args.input)
    out = Path(args.output)
    if out.name.lower().endswith((".mhd", ".nhdr")):
        raise InputError("detached-header formats (.mhd, .nhdr) are not written; use .mha or .nrrd")
    one_file = out.name.lower().endswith(ONE_FILE_SUFFIXES)
    if not one_file and args.volumes_only:
        raise InputError("--volumes-only is for a 4D file OUT; a folder holds everything")
    with claim_output(out, args.overwrite, folder=not one_file, inputs=[args.input]):
        if one_file:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                names = write_sequence_file(seq, out, overwrite=args.overwrite, volumes_only=args.volumes_only,
                                            trajectory_units=args.trajectory_units)
            for w in caught:
                print(f"echofusion convert: warning: {w.message}", file=sys.stderr)
            extra = f" (and beside it: {', '.join(names[1:])})" if len(names) > 1 else ""
            print(f"wrote {len(seq)} frames to {out}{extra}")
        else:
            # the old OUT goes once the new one is complete
            write_sequence(seq, out, overwrite=True, trajectory_units=args.trajectory_units)
            print(f"wrote {len(seq)} frames to {out}")
    return 0
