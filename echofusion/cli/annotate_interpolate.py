"""``echofusion annotate-interpolate``: weak annotation, a few delineated slices -> a 3D mask."""

from __future__ import annotations

HELP = "interpolate a few annotated slices into a 3D label (shape-based, through signed distances)"
DESCRIPTION = (
    "The paper's weak-annotation protocol: a sonographer outlines the target on 6-7 slices, which are "
    "interpolated in 3D into a shape (as MITK's 3D interpolation). INPUT is a sparse label volume (non-zero "
    "voxels only on the annotated slices along --axis), or with --reference several 2D slice files named "
    "by their slice index (e.g. 12.png, slice_040.nii.gz). OUT is the interpolated label (uint8, same grid).")


def add_arguments(p) -> None:
    p.add_argument("inputs", nargs="+", help="a sparse label volume, or 2D slice files (with --reference)")
    p.add_argument("out", help="output label volume")
    p.add_argument("--axis", type=int, default=0, choices=[0, 1, 2], help="array axis (Z=0, Y=1, X=2) of the slices")
    p.add_argument("--reference", default=None, help="the volume whose grid the slices belong to (for slice files)")
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")


def run(args) -> int:
    from pathlib import Path

    from echofusion.io.output import claim_output

    out = Path(args.out)
    with claim_output(out, args.overwrite, folder=False, inputs=[*args.inputs, args.reference]):
        return _interpolate(args, out)


def _interpolate(args, out) -> int:
    import re
    import sys
    from pathlib import Path

    import numpy as np

    from echofusion.errors import InputError
    from echofusion.io.volume import read_sitk_image, read_volume, write_volume
    from echofusion.segment.interpolate import interpolate_slices, slices_from_sparse_label

    if args.reference is None:
        if len(args.inputs) != 1:
            raise InputError("several inputs are slice files: give the volume they belong to with --reference")
        grid = read_volume(args.inputs[0])
        slices = slices_from_sparse_label(grid.array, args.axis)
        if not slices:
            raise InputError(f"{args.inputs[0]} has no annotated voxel")
    else:
        import SimpleITK as sitk

        grid = read_volume(args.reference)
        slices = {}
        for name in args.inputs:
            numbers = re.findall(r"\d+", Path(name).name.split(".")[0])
            if not numbers:
                raise InputError(f"{name}: the slice index must be in the file name (e.g. slice_012.png)")
            arr = np.squeeze(sitk.GetArrayFromImage(read_sitk_image(name)))
            if arr.ndim == 3 and arr.shape[-1] in (3, 4):
                arr = arr[..., :3].max(axis=-1)
            slices[int(numbers[-1])] = arr > 0
    mask = interpolate_slices(slices, grid.shape, axis=args.axis,
                              spacing_mm=grid.spacing_zyx_mm)
    write_volume(grid.with_array(mask.astype(np.uint8)), out)
    print(f"annotate-interpolate: {len(slices)} slices -> {int(mask.sum())} voxels "
          f"({mask.mean():.1%} of the volume)", file=sys.stderr)
    return 0
