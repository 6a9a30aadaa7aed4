"""``echofusion convert IN OUT``: convert a sequence between a folder, a 4D NIfTI/NRRD and a 3D
Slicer ``.seq.nrrd`` (by OUT's name: a name ending in .nii.gz/.nrrd/.mha is a one-file sequence)."""

from __future__ import annotations

HELP = "convert a sequence between a folder, 4D NIfTI/NRRD and 3D Slicer .seq.nrrd"


def add_arguments(p) -> None:
    p.add_argument("input", help="sequence folder, 4D file or .seq.nrrd")
    p.add_argument("output", help="folder, or a file ending in .seq.nrrd, .nrrd, .nii.gz, .nii or .mha")
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")


def run(args) -> int:
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.formats4d import write_4d
    from echofusion.io.output import claim_output
    from echofusion.io.sequence import read_sequence, write_sequence

    seq = read_sequence(args.input)
    out = Path(args.output)
    if out.name.lower().endswith((".mhd", ".nhdr")):
        raise InputError("detached-header formats (.mhd, .nhdr) are not written; use .mha or .nrrd")
    one_file = out.name.lower().endswith((".nrrd", ".nii", ".nii.gz", ".mha"))
    with claim_output(out, args.overwrite, folder=not one_file, inputs=[args.input]):
        if one_file:
            write_4d([seq.volume(i) for i in range(len(seq))], seq.times_s, out)
        else:
            write_sequence(seq, out, overwrite=True)   # the old OUT goes once the new one is complete
    print(f"wrote {len(seq)} frames to {out}")
    return 0
