"""The live modes of ``echofusion run``: ``--follow DIR OUT`` and ``--igtl HOST:PORT OUT``
(:mod:`echofusion.live`): their options and what ``run`` calls for them."""

from __future__ import annotations


def add_live_arguments(p) -> None:
    """The options of the live modes (``run`` gives the positional SEQ as DIR or HOST:PORT)."""
    g = p.add_argument_group("live mode (SEQ is then the folder to follow, or HOST:PORT)")
    mode = g.add_mutually_exclusive_group()
    mode.add_argument("--follow", action="store_true",
                      help="process the volumes a scanner exports into the folder SEQ as they appear (each complete "
                           "file once, in name order), until a stop file, --max-frames, --idle-timeout-s or Ctrl-C")
    mode.add_argument("--igtl", action="store_true",
                      help="receive 3D IMAGE messages from the OpenIGTLink server SEQ = HOST:PORT (PLUS, 3D Slicer) "
                           "and send back each frame's pose (TRANSFORM HeadToVolume) and status (STRING)")
    g.add_argument("--stop-file", default=None, metavar="FILE",
                   help="stop when this file appears (default with --follow: DIR/STOP)")
    g.add_argument("--max-frames", type=int, default=None, metavar="N", help="stop after N frames")
    g.add_argument("--idle-timeout-s", type=float, default=None, metavar="S",
                   help="stop when no new frame came for S seconds (default: wait until stopped)")
    g.add_argument("--settle-s", type=float, default=0.5, metavar="S",
                   help="--follow: a file is complete once its size and time are unchanged for S seconds (default 0.5)")
    g.add_argument("--order", choices=("name", "time"), default="name",
                   help="--follow: read the files in the order of their names (default) or modification times")
    g.add_argument("--labels", default=None, metavar="DIR",
                   help="--follow with --segmenter oracle: the folder of the labels, one file per volume, same name")
    g.add_argument("--live-dir", default=None, metavar="DIR",
                   help="the live view (coverage.png, index.html, status.json, trajectory.tum, mesh.ply), "
                        "rewritten as frames come in (default: OUT.live beside OUT)")
    g.add_argument("--view-every", type=int, default=5, metavar="N",
                   help="refresh the live view and the coverage every N frames (default 5)")
    g.add_argument("--igtl-image-name", default=None, metavar="NAME",
                   help="--igtl: take only the IMAGE messages of this device (default: any)")


def is_live(args) -> bool:
    return bool(getattr(args, "follow", False) or getattr(args, "igtl", False))


def _segmenter(args):
    """``(segmenter, on_read)``: the network, or the labels of ``--labels`` (which learn each
    volume's file name through ``on_read``)."""
    from echofusion.errors import InputError

    if args.segmenter == "oracle":
        if not args.follow or args.labels is None:
            raise InputError("--segmenter oracle in live mode needs --follow and --labels DIR (the labels by file name)")
        from echofusion.live.folder import LabelFolder

        labels = LabelFolder(args.labels)
        return labels, labels.expect
    if args.labels is not None:
        raise InputError("--labels is for --segmenter oracle")
    from echofusion.pipeline import make_segmenter

    return make_segmenter("unet", None, args.weights, args.target, precision=args.precision,
                          flips=args.flips), None


def run_live_command(args) -> int:
    """``echofusion run --follow DIR OUT`` / ``--igtl HOST:PORT OUT``."""
    import dataclasses
    from pathlib import Path

    from echofusion import Pipeline
    from echofusion.cli.run import config_from_args, exit_status
    from echofusion.live.session import LiveRun, run_live
    from echofusion.live.stop import StopConditions, StopWatch

    config = config_from_args(args)
    stop_file = args.stop_file
    if args.follow:
        from echofusion.live.folder import FolderSource
        from echofusion.live.watch import FolderWatcher

        watcher = FolderWatcher(args.sequence, settle_s=args.settle_s, order=args.order)
        stop_file = stop_file or Path(args.sequence) / "STOP"
        inputs = [Path(args.sequence)] + ([Path(args.labels)] if args.labels else [])
    else:
        from echofusion.live.igtl_link import parse_address

        host, port = parse_address(args.sequence)
        inputs = []
    watch = StopWatch(StopConditions(stop_file=stop_file, max_frames=args.max_frames,
                                     idle_timeout_s=args.idle_timeout_s))
    if stop_file is not None and Path(stop_file).exists():
        from echofusion.errors import InputError

        raise InputError(f"the stop file {stop_file} exists already (from an earlier run?): remove it first")
    segmenter, on_read = _segmenter(args)
    # the live status line replaces the pipeline's own progress
    run = LiveRun(Pipeline(dataclasses.replace(config, progress=False), segmenter), args.out, overwrite=args.overwrite, live_dir=args.live_dir,
                  view_every=args.view_every, progress=config.progress, inputs=inputs)
    if args.follow:
        source = FolderSource(watcher, args.frame_interval_s or 1.0, on_read=on_read)
        where = f"following {args.sequence}"
    else:
        from echofusion.live.igtl_link import IgtlSource

        source = IgtlSource(host, port, image_name=args.igtl_image_name)
        where = f"receiving from OpenIGTLink {host}:{port}"
    if config.progress:
        import sys

        print(f"live: {where}; live view in {run.live_dir}; stop with Ctrl-C"
              + (f" or by creating {stop_file}" if stop_file else ""), file=sys.stderr, flush=True)
    metrics, why = run_live(source, run, watch)
    print(f"{metrics['frames']} frames, {metrics['tracked_frames']} localised, {metrics['tracking_losses']} losses "
          f"(stopped: {why}); coverage {_percent(run.coverage_fraction)}; outputs in {args.out}")
    return exit_status(metrics, args.command)


def _percent(fraction) -> str:
    return "-" if fraction is None else f"{100 * fraction:.0f} %"
