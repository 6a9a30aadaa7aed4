"""``echofusion segment IN OUT``: segment a volume or every volume of a sequence with the U-Net."""

from __future__ import annotations

HELP = "segment the target (fetal head) in a volume or a sequence with the residual 3D U-Net"
DESCRIPTION = (
    "Whole-volume inference of the tissue discriminator. IN is a volume file, a sequence folder, a folder of "
    "volumes or a 4D file. For a volume, OUT is the label file to write (or a folder, then the label takes the "
    "input's name); for a sequence, OUT is a folder receiving one label per volume (uint8, 1 = target, same "
    "grid), named as the input volumes. --probability also writes the foreground probability (float32); "
    "a network with the internal-structure class also writes them into structures/ beside the label.")

_SUFFIXES = (".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd")


def add_arguments(p) -> None:
    p.add_argument("input", help="a volume file, a sequence folder, a folder of volumes or a 4D file")
    p.add_argument("out", help="output label file (for one volume; .seg.nrrd: a 3D Slicer segmentation) or folder")
    p.add_argument("--weights", default=None, help="a .safetensors file (JSON beside it) or a training OUT folder; "
                                                   "default: the shipped weights for --target")
    p.add_argument("--target", default=None,
                   help="shipped weights to use: fetal-head or phantom (default: a sequence's own target, else "
                        "fetal-head)")
    p.add_argument("--backend", choices=["auto", "torch", "openvino"], default="auto",
                   help="inference engine (auto: OpenVINO when installed, else torch)")
    from echofusion.cli.run import add_precision_argument

    add_precision_argument(p)
    p.add_argument("--threshold", type=float, default=0.5, help="probability threshold of the mask (0.5)")
    p.add_argument("--all-components", action="store_true",
                   help="keep every connected component of the mask (the same as --postprocess none)")
    p.add_argument("--postprocess", default=None, metavar="MODE",      # checked by load_segmenter
                   help="the target's own by default (ball for the fetal head, parts for the phantom); "
                        "ball: clean, then what meets the target through a neck narrower than half of it "
                        "opened away (a round target); clean: opening, largest component, holes filled; "
                        "parts: clean keeping every component at least a tenth of the largest; "
                        "largest: the largest connected component; none: the thresholded probability as it is")
    p.add_argument("--probability", action="store_true", help="also write the foreground probability")
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")


def _is_volume_file(path) -> bool:
    name = path.name.lower()
    return path.is_file() and name.endswith(_SUFFIXES) and not name.endswith(".seq.nrrd")


def run(args) -> int:
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.output import claim_output, staged_folder
    from echofusion.io.volume import read_volume
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.weights import choose_target

    src, out = Path(args.input), Path(args.out)
    if not src.exists():
        raise InputError(f"no such input: {src}")
    if not 0.0 < args.threshold < 1.0:
        raise InputError(f"--threshold must be in (0, 1), got {args.threshold}")
    jobs = []   # (label path, load volume)
    sequence_target = None
    if _is_volume_file(src) and _is_single_volume(src):
        target = out if out.name.lower().endswith(_SUFFIXES) else out / src.name
        jobs.append((target, lambda: read_volume(src)))
    else:
        from echofusion.io.sequence import read_sequence

        seq = read_sequence(src)
        sequence_target = seq.target
        if out.name.lower().endswith(_SUFFIXES):
            raise InputError(f"{src} is a sequence: OUT must be a folder, not {out.name}")
        for i, frame in enumerate(seq.frames):
            name = Path(frame.volume).name if frame.volume else f"frame_{i:04d}.nii.gz"
            jobs.append((out / name, (lambda i=i: seq.volume(i))))
    names = [p for p, _ in jobs]
    if len(set(names)) != len(names):
        raise InputError(f"the volumes of {src} do not have distinct names")
    weights_target = choose_target(args.target, sequence_target, args.weights)
    segmenter = load_segmenter(args.weights, backend=args.backend, target=weights_target, threshold=args.threshold,
                               precision=args.precision, flips=args.flips,
                               postprocess="none" if args.all_components else args.postprocess)
    if len(jobs) == 1 and jobs[0][0] == out:     # one label file: written under a temporary name, then renamed
        with claim_output(out, args.overwrite, folder=False, inputs=[src]):
            _segment(jobs, segmenter, lambda path: path, args.probability, weights_target)
        return 0
    # a folder OUT is built in a staging folder beside it and put in place at the end, so that an
    # interrupted run never leaves a partial set of labels that looks complete (nor deletes an old one)
    with staged_folder(out, args.overwrite, inputs=[src]) as staging:
        _segment(jobs, segmenter, lambda path: staging / path.relative_to(out), args.probability,
                 weights_target)
    return 0


def _segment(jobs, segmenter, where, probability: bool, target_name: str) -> None:
    """Segment every ``(label path, load volume)`` job, writing the label at ``where(label path)``
    (a ``.seg.nrrd`` path: a Slicer segmentation with one segment named ``target_name``)."""
    import sys
    import time

    from echofusion.io.volume import write_volume

    t0 = time.perf_counter()
    for n, (path, load) in enumerate(jobs, 1):
        volume = load()
        result = segmenter.segment(volume)
        target = where(path)
        if target.name.lower().endswith(".seg.nrrd"):
            from echofusion.io.slicer import write_seg_nrrd

            write_seg_nrrd(target, volume.with_array(result.mask), name=target_name)
        else:
            write_volume(volume.with_array(result.mask), target)
        if probability:
            write_volume(volume.with_array(result.probability), target.parent / "probability" / target.name)
        if result.structures is not None:      # a network with the internal-structure class
            inner = target.parent / "structures" / target.name
            if inner.name.lower().endswith(".seg.nrrd"):
                from echofusion.io.slicer import write_seg_nrrd

                write_seg_nrrd(inner, volume.with_array(result.structures), name="internal structures",
                               color=(0.3, 0.7, 0.9))
            else:
                write_volume(volume.with_array(result.structures), inner)
        rate = n / (time.perf_counter() - t0)
        print(f"segment: {n}/{len(jobs)} volumes, {rate:.2f} volumes/s, foreground "
              f"{result.foreground_fraction:.1%} ({segmenter.backend})", file=sys.stderr, flush=True)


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
