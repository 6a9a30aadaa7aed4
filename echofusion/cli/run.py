"""``echofusion run SEQ OUT``: the whole pipeline on a sequence (segment, depth, track, fuse, compound, report)."""

from __future__ import annotations

HELP = "track and reconstruct the target in a sequence (trajectory, mesh, compounded volume, report)"
DESCRIPTION = (HELP + ". Writes into OUT: trajectory.tum, fragments.json, fragments/, mesh.ply, "
               "compounded.nii.gz, metrics.json, report.html.")


def add_arguments(p) -> None:
    p.add_argument("sequence", help="a sequence folder, a folder of volumes, a 4D NIfTI/NRRD or a .seq.nrrd")
    p.add_argument("out", help="output folder (created; files in it are replaced)")
    add_pipeline_arguments(p)


def add_pipeline_arguments(p) -> None:
    """The options of the pipeline itself (shared by ``run`` and ``cohort``)."""
    p.add_argument("--segmenter", choices=("unet", "oracle"), default="unet",
                   help="unet: the tissue discriminator (default); oracle: the sequence's own labels")
    p.add_argument("--weights", default=None, help="network weights (.safetensors); default: the shipped ones")
    p.add_argument("--target", default=None,
                   help="which shipped weights: fetal-head or phantom (default: the sequence's target, else fetal-head)")
    p.add_argument("--config", default=None, help="TOML/JSON file overlaid on the pipeline settings")
    p.add_argument("--on-loss", choices=("relocalise", "reset"), default=None,
                   help="after a tracking loss: keep the model and relocalise (default) or start a new fragment")
    p.add_argument("--image-size", type=int, default=None, help="depth image width and height in pixels (default 480)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")


def config_from_args(args):
    """The :class:`~echofusion.pipeline.PipelineConfig` that the options of
    :func:`add_pipeline_arguments` (and ``--quiet``) ask for."""
    import dataclasses

    from echofusion.config import load_config
    from echofusion.errors import InputError
    from echofusion.pipeline import PipelineConfig

    config = load_config(PipelineConfig(), args.config)
    if args.on_loss:
        config = dataclasses.replace(config, tracking=dataclasses.replace(config.tracking, on_loss=args.on_loss))
    if args.image_size is not None:
        if args.image_size < 16:
            raise InputError("--image-size must be at least 16 pixels")
        config = dataclasses.replace(config, image_size_px=args.image_size)
    if args.quiet:
        config = dataclasses.replace(config, progress=False)
    return config


def run(args) -> int:
    from pathlib import Path

    from echofusion.errors import InputError
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import make_segmenter, run_pipeline

    config = config_from_args(args)
    sequence = read_sequence(args.sequence)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a folder")
    metrics = run_pipeline(sequence, out, config, make_segmenter(args.segmenter, sequence, args.weights, args.target))
    spf = metrics["seconds_per_frame"]
    print(f"{metrics['frames']} frames, {metrics['tracked_frames']} localised, {metrics['tracking_losses']} losses, "
          f"longest run {metrics['longest_tracked_run']}, {metrics['relocalisations']} relocalisations; "
          f"{1000 * spf['total']:.0f} ms/frame; outputs in {out}")
    return 0
