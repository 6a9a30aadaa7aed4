"""``echofusion run SEQ OUT``: the whole pipeline on a sequence (segment, depth, track, fuse, compound, report)."""

from __future__ import annotations

HELP = "track and reconstruct the target in a sequence (trajectory, mesh, compounded volume, report)"
DESCRIPTION = (HELP + ". Writes into OUT: trajectory.tum, fragments.json, fragments/, mesh.ply, "
               "compounded.nii.gz, metrics.json, report.html.")


def add_arguments(p) -> None:
    p.add_argument("sequence", help="a sequence folder, a folder of volumes, a 4D NIfTI/NRRD or a .seq.nrrd")
    p.add_argument("out", help="output folder (created; files in it are replaced)")
    p.add_argument("--segmenter", choices=("unet", "oracle"), default="unet",
                   help="unet: the tissue discriminator (default); oracle: the sequence's own labels")
    p.add_argument("--weights", default=None, help="network weights (.safetensors); default: the shipped ones")
    p.add_argument("--config", default=None, help="TOML/JSON file overlaid on the pipeline settings")
    p.add_argument("--on-loss", choices=("relocalise", "reset"), default=None,
                   help="after a tracking loss: keep the model and relocalise (default) or start a new fragment")
    p.add_argument("--image-size", type=int, default=None, help="depth image width and height in pixels (default 480)")
    p.add_argument("--trajectory-units", choices=("mm", "m"), default=None,
                   help="units of trajectory.tum: mm (default) or m, the TUM convention evo assumes "
                        "(a comment line marks metres; EchoFusion reads both)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")


def run(args) -> int:
    import dataclasses
    from pathlib import Path

    from echofusion.config import load_config
    from echofusion.errors import InputError
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import PipelineConfig, make_segmenter, run_pipeline

    config = load_config(PipelineConfig(), args.config)
    if args.on_loss:
        config = dataclasses.replace(config, tracking=dataclasses.replace(config.tracking, on_loss=args.on_loss))
    if args.image_size is not None:
        if args.image_size < 16:
            raise InputError("--image-size must be at least 16 pixels")
        config = dataclasses.replace(config, image_size_px=args.image_size)
    if args.trajectory_units:
        config = dataclasses.replace(config, trajectory_units=args.trajectory_units)
    if args.quiet:
        config = dataclasses.replace(config, progress=False)
    sequence = read_sequence(args.sequence)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a folder")
    metrics = run_pipeline(sequence, out, config, make_segmenter(args.segmenter, sequence, args.weights))
    spf = metrics["seconds_per_frame"]
    print(f"{metrics['frames']} frames, {metrics['tracked_frames']} localised, {metrics['tracking_losses']} losses, "
          f"longest run {metrics['longest_tracked_run']}, {metrics['relocalisations']} relocalisations; "
          f"{1000 * spf['total']:.0f} ms/frame; outputs in {out}")
    return 0
