"""``echofusion run SEQ OUT``: the whole pipeline on a sequence (segment, depth, track, fuse, compound, report)."""

from __future__ import annotations

NOT_LOCALISED_EXIT = 3   # a complete run in which the target was never localised
HELP = "track and reconstruct the target in a sequence (trajectory, mesh, compounded volume, report)"
DESCRIPTION = (HELP + ". Writes into OUT: trajectory.tum, fragments.json, fragments/, mesh.ply, "
               "compounded.nii.gz, metrics.json, report.html and, last, the completion record run.json. "
               "The run is built beside OUT and put in place only when complete; an existing OUT is "
               "replaced only with --overwrite. Exit status: 0 done, 2 bad input or settings, "
               f"{NOT_LOCALISED_EXIT} done but the target was localised in no frame (the run folder is "
               "still written).")


def add_arguments(p) -> None:
    from echofusion.cli.live_options import add_live_arguments

    p.add_argument("sequence", help="a sequence folder, a folder of volumes, a 4D NIfTI/NRRD or a .seq.nrrd "
                                    "(with --follow: the folder to follow; with --igtl: HOST:PORT)")
    p.add_argument("out", help="output run folder (built beside it, put in place when complete)")
    add_pipeline_arguments(p)
    p.add_argument("--overwrite", action="store_true",
                   help="replace OUT if it exists (the old run stays until the new one is complete)")
    add_live_arguments(p)


def add_pipeline_arguments(p) -> None:
    """The options of the pipeline itself (shared by ``run`` and ``cohort``)."""
    from echofusion.cli.sector_options import FRAME_INTERVAL_HELP, add_sector_arguments

    p.add_argument("--segmenter", choices=("unet", "oracle"), default="unet",
                   help="unet: the tissue discriminator (default); oracle: the sequence's own labels")
    p.add_argument("--weights", default=None, help="network weights (.safetensors); default: the shipped ones")
    p.add_argument("--target", default=None,
                   help="which shipped weights: fetal-head or phantom (default: the sequence's target, else fetal-head)")
    add_precision_argument(p)
    p.add_argument("--config", default=None, help="TOML/JSON file overlaid on the pipeline settings")
    p.add_argument("--on-loss", choices=("relocalise", "reset"), default=None,
                   help="after a tracking loss: keep the model and relocalise (default) or start a new fragment")
    p.add_argument("--image-size", type=int, default=None, help="depth image width and height in pixels (default 480)")
    p.add_argument("--trajectory-units", choices=("mm", "m"), default=None,
                   help="units of trajectory.tum: mm (default) or m, the TUM convention evo assumes "
                        "(a comment line marks metres; EchoFusion reads both)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    add_sector_arguments(p)
    p.add_argument("--frame-interval-s", type=float, default=None, metavar="S", help=FRAME_INTERVAL_HELP)


def add_precision_argument(p) -> None:
    """``--precision`` and ``--flips`` of the network (shared by ``run``, ``cohort`` and ``segment``)."""
    p.add_argument("--precision", choices=("auto", "f32", "int8"), default="auto",
                   help="the network's OpenVINO precision: int8 = the quantized model beside the weights "
                        "(echofusion quantize), f32, or auto (default): int8 when that model was made from these "
                        "weights, else f32; env ECHOFUSION_PRECISION replaces auto")
    p.add_argument("--flips", type=int, choices=(0, 1, 2, 3), default=None,
                   help="test-time flips: the network also sees the volume mirrored in X (1), X and Y (2) or "
                        "X, Y and Z (3), each mirrored back and averaged: 2, 4 or 8 forward passes "
                        "(default: the shipped setting, see docs/segmentation.md, which measures what they buy)")


def config_from_args(args):
    """The :class:`~echofusion.pipeline.PipelineConfig` that the options of
    :func:`add_pipeline_arguments` ask for, every setting checked (before any sequence is read)."""
    import dataclasses

    from echofusion.cli.sector_options import beam_axis_of, sector_policy_of
    from echofusion.config import check, load_config, overlay
    from echofusion.pipeline import PipelineConfig

    config = load_config(PipelineConfig(), args.config)
    if args.on_loss:
        config = dataclasses.replace(config, tracking=dataclasses.replace(config.tracking, on_loss=args.on_loss))
    if args.image_size is not None:
        config = overlay(config, {"image_size_px": args.image_size}, where="--image-size")
    if args.trajectory_units:
        config = dataclasses.replace(config, trajectory_units=args.trajectory_units)
    if args.quiet:
        config = dataclasses.replace(config, progress=False)
    if args.sector is not None:
        config = dataclasses.replace(config, sector=sector_policy_of(args))
    if args.beam_axis is not None:
        beam_axis_of(args)  # checked here, so that an error names the option
        config = dataclasses.replace(config, beam_axis=args.beam_axis)
    check(config, "pipeline config")
    return config


def run(args) -> int:
    from echofusion.cli.live_options import is_live, run_live_command

    if is_live(args):
        return run_live_command(args)
    from pathlib import Path

    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import make_segmenter, run_pipeline

    config = config_from_args(args)
    sequence = read_sequence(args.sequence, args.frame_interval_s)
    out = Path(args.out)
    metrics = run_pipeline(sequence, out, config, make_segmenter(args.segmenter, sequence, args.weights, args.target,
                                                                precision=args.precision, flips=args.flips),
                           overwrite=args.overwrite)
    spf = metrics["seconds_per_frame"]
    print(f"{metrics['frames']} frames, {metrics['tracked_frames']} localised, {metrics['tracking_losses']} losses, "
          f"longest run {metrics['longest_tracked_run']}, {metrics['relocalisations']} relocalisations; "
          f"{1000 * spf['total']:.0f} ms/frame; outputs in {out}")
    return exit_status(metrics, args.command)


def exit_status(metrics: dict, command: str = "run") -> int:
    """0, or :data:`NOT_LOCALISED_EXIT` with a plain line on stderr when no frame was localised."""
    import sys

    if metrics["tracked_frames"] > 0:
        return 0
    print(f"echofusion {command}: the target was not localised in any of the {metrics['frames']} frames "
          "(no trajectory, no mesh): check that the target is in view and that the segmenter finds it "
          "(echofusion segment), or the sector (echofusion probe-geometry)", file=sys.stderr)
    return NOT_LOCALISED_EXIT
