"""``echofusion segment IN OUT``: segment a volume or every volume of a sequence with the U-Net."""

from __future__ import annotations

HELP = "segment the target (fetal head) in a volume or a sequence with the residual 3D U-Net"
DESCRIPTION = (
    "Whole-volume inference of the tissue discriminator. IN is a volume file, a sequence folder, a folder of "
    "volumes or a 4D file. For a volume, OUT is the label file to write (or a folder, then the label takes the "
    "input's name); for a sequence, OUT is a folder receiving one label per volume (uint8, 1 = target, same "
    "grid), named as the input volumes. --probability also writes the foreground probability (float32).")

_SUFFIXES = (".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd")


def add_arguments(p) -> None:
    p.add_argument("input", help="a volume file, a sequence folder, a folder of volumes or a 4D file")
    p.add_argument("out", help="output label file (for one volume; .seg.nrrd: a 3D Slicer segmentation) or folder")
    p.add_argument("--weights", default=None, help="a .safetensors file (JSON beside it) or a training OUT folder; "
                                                   "default: the shipped weights for --target")
    p.add_argument("--target", default="fetal-head", help="shipped weights to use: fetal-head or phantom")
    p.add_argument("--backend", choices=["auto", "torch", "openvino"], default="auto",
                   help="inference engine (auto: OpenVINO when installed, else torch)")
    p.add_argument("--threshold", type=float, default=0.5, help="probability threshold of the mask (0.5)")
    p.add_argument("--all-components", action="store_true",
                   help="keep every connected component of the mask (default: the largest only)")
    p.add_argument("--probability", action="store_true", help="also write the foreground probability")
    p.add_argument("--overwrite", action="store_true", help="replace existing output files")


def _is_volume_file(path) -> bool:
    name = path.name.lower()
    return path.is_file() and name.endswith(_SUFFIXES) and not name.endswith(".seq.nrrd")


def run(args) -> int:
    import sys
    import time
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.volume import read_volume, write_volume
    from echofusion.segment.inference import load_segmenter

    src, out = Path(args.input), Path(args.out)
    if not src.exists():
        raise InputError(f"no such input: {src}")
    if not 0.0 < args.threshold < 1.0:
        raise InputError(f"--threshold must be in (0, 1), got {args.threshold}")
    jobs = []   # (label path, load volume)
    if _is_volume_file(src) and _is_single_volume(src):
        target = out if out.name.lower().endswith(_SUFFIXES) else out / src.name
        jobs.append((target, lambda: read_volume(src)))
    else:
        from echofusion.io.sequence import read_sequence

        seq = read_sequence(src)
        if out.name.lower().endswith(_SUFFIXES):
            raise InputError(f"{src} is a sequence: OUT must be a folder, not {out.name}")
        for i, frame in enumerate(seq.frames):
            name = Path(frame.volume).name if frame.volume else f"frame_{i:04d}.nii.gz"
            jobs.append((out / name, (lambda i=i: seq.volume(i))))
    names = [p for p, _ in jobs]
    if len(set(names)) != len(names):
        raise InputError(f"the volumes of {src} do not have distinct names")
    outputs = names + ([p.parent / "probability" / p.name for p in names] if args.probability else [])
    if not args.overwrite:
        existing = [p for p in outputs if p.exists()]
        if existing:
            raise InputError(f"{existing[0]} exists already (pass --overwrite to replace it)")
    segmenter = load_segmenter(args.weights, backend=args.backend, target=args.target, threshold=args.threshold,
                               largest_component=not args.all_components)
    # a sequence is written into a staging folder first and moved into OUT at the end, so that an
    # interrupted run never leaves a partial set of labels that looks complete
    staging = _staging_folder(out) if len(jobs) > 1 else None
    try:
        t0 = time.perf_counter()
        for n, (path, load) in enumerate(jobs, 1):
            volume = load()
            result = segmenter.segment(volume)
            where = path if staging is None else staging / path.relative_to(out)
            if where.name.lower().endswith(".seg.nrrd"):  # a Slicer segmentation (slicerio), one segment
                from echofusion.io.slicer import write_seg_nrrd

                write_seg_nrrd(where, volume.with_array(result.mask), name=args.target)
            else:
                write_volume(volume.with_array(result.mask), where)
            if args.probability:
                write_volume(volume.with_array(result.probability), where.parent / "probability" / where.name)
            rate = n / (time.perf_counter() - t0)
            print(f"segment: {n}/{len(jobs)} volumes, {rate:.2f} volumes/s, foreground "
                  f"{result.foreground_fraction:.1%} ({segmenter.backend})", file=sys.stderr, flush=True)
        if staging is not None:
            for path in outputs:
                path.parent.mkdir(parents=True, exist_ok=True)
                (staging / path.relative_to(out)).replace(path)
    finally:
        if staging is not None:
            import shutil

            shutil.rmtree(staging, ignore_errors=True)
    return 0


def _staging_folder(out):
    """A fresh hidden folder beside OUT (same file system, so moving the labels in is a rename)."""
    import tempfile
    from pathlib import Path

    out.parent.mkdir(parents=True, exist_ok=True)
    return Path(tempfile.mkdtemp(prefix=f".{out.name}.partial-", dir=out.parent))


def _is_single_volume(path) -> bool:
    """A 3D file (a 4D NIfTI/NRRD is a sequence)."""
    import SimpleITK as sitk

    reader = sitk.ImageFileReader()
    reader.SetFileName(str(path))
    try:
        reader.ReadImageInformation()
    except RuntimeError:
        return True   # let read_volume report the problem
    return reader.GetDimension() == 3
