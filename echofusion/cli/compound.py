"""``echofusion compound SEQ OUT --poses TRAJECTORY.tum``: compound a sequence with given poses."""

from __future__ import annotations

HELP = "compound the volumes of a sequence (or a PLUS .igs.mha) into one volume with given poses"
DESCRIPTION = (
    "Resample every volume into one grid in the model frame with its pose T_model_from_volume (a TUM "
    "file: a tracked probe, the tracker's trajectory.tum, or the ground truth) and combine them. "
    "Frames without a pose in the file are skipped. A PLUS tracked sequence (.igs.mha) brings its "
    "own poses; give its configuration XML (Image-to-Probe calibration) with --plus-config.")

VOLUME_SUFFIXES = (".nii", ".nii.gz", ".nrrd", ".mha", ".mhd")
PLUS_SPACING_MM = 0.75     # a PLUS configuration without OutputSpacing (its 2D frames' pixels are far finer)


def add_arguments(p) -> None:
    from echofusion.cli.sector_options import FRAME_INTERVAL_HELP, add_sector_arguments

    p.add_argument("sequence", metavar="SEQ", help="a sequence folder/file, or a PLUS .igs.mha")
    p.add_argument("out", metavar="OUT", help="output volume (.nii.gz, .nrrd, .mha) or a folder "
                   "(then OUT/compounded.nii.gz)")
    p.add_argument("--poses", metavar="TUM", help="T_model_from_volume per frame (TUM, mm); "
                   "required for a sequence, not allowed for a PLUS file")
    p.add_argument("--plus-config", metavar="XML", help="PLUS configuration with the Image-to-Probe calibration "
                   "(or, for frames with ImageToReference as echofusion export writes, its VolumeReconstructor.xml)")
    p.add_argument("--mode", choices=("weighted", "mean", "max", "latest"), default=None,
                   help="compounding mode (default: weighted; mean for a PLUS file)")
    p.add_argument("--spacing-mm", type=float, default=None, help="output spacing (default: the volumes' finest "
                   "voxel spacing; a PLUS file: the configuration's OutputSpacing, else 0.75)")
    p.add_argument("--margin-mm", type=float, default=None, help="margin around the target/footprints (default 10)")
    p.add_argument("--interpolation", choices=("linear", "nearest"), default="linear")
    p.add_argument("--grid", metavar="VOLUME", help="use this volume's grid (origin, spacing, size) as the output grid")
    p.add_argument("--max-diff-s", type=float, default=0.01, help="timestamp tolerance matching poses to frames")
    # --sector auto|detect|none|FILE.json and --beam-axis: the US sector that masks and weights each volume
    add_sector_arguments(p, extra_policies=("none",), extra_help="; none = whole volumes. With auto, "
                         "whole volumes when no sector is found")
    p.add_argument("--frame-interval-s", type=float, default=None, metavar="S", help=FRAME_INTERVAL_HELP)
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists (never an input)")


def _out_path(out):
    from pathlib import Path

    out = Path(out)
    if out.name.lower().endswith(VOLUME_SUFFIXES):
        return out
    return out / "compounded.nii.gz"


def _choose_sector(frames, sequence, policy: str, beam_axis="auto") -> None:
    """Set every frame's sector by ``--sector`` (sequence.json's probe, detected, a file, or none)."""
    import sys

    from echofusion.errors import SectorNotFoundError
    from echofusion.probe.sector_detect import choose_sector

    sector = None
    if policy != "none":
        try:
            # one sector per sequence: detected on a few frames spread over it (as `run` does)
            sector = choose_sector(policy, sequence.probe, lambda k: frames[k].volume(), len(frames), beam_axis)
        except SectorNotFoundError as exc:
            if policy != "auto":
                raise
            print(f"compound: no sector found ({exc}); compounding whole volumes", file=sys.stderr)
    for f in frames:
        f.sector = sector


def run(args) -> int:
    from echofusion.cli.sector_options import beam_axis_of, sector_policy_of
    from echofusion.compound import CompoundConfig
    from echofusion.compound.sources import compound_frames, plus_frames, sequence_frames, target_points_model
    from echofusion.config import check
    from echofusion.errors import InputError
    from echofusion.io.output import claim_output
    from echofusion.io.plus import is_plus_sequence
    from echofusion.io.volume import read_volume, write_volume

    is_plus = is_plus_sequence(args.sequence)
    defaults = CompoundConfig()
    if is_plus:
        if args.poses:
            raise InputError("a PLUS sequence carries its own poses: leave out --poses")
        if not args.plus_config:
            raise InputError("a PLUS sequence needs --plus-config XML (the Image-to-Probe calibration)")
        frames, plus_spacing = plus_frames(args.sequence, args.plus_config, args.spacing_mm)
        spacing = args.spacing_mm if args.spacing_mm is not None else (plus_spacing or PLUS_SPACING_MM)
        mode = args.mode or "mean"
        target_pts = None
        volume_files = []
    else:
        if not args.poses:
            raise InputError("--poses TRAJECTORY.tum is required for a sequence")
        frames, sequence = sequence_frames(args.sequence, args.poses, args.max_diff_s, args.frame_interval_s)
        _choose_sector(frames, sequence, sector_policy_of(args, ("none",)), beam_axis_of(args))
        spacing = args.spacing_mm if args.spacing_mm is not None else defaults.spacing_mm
        mode = args.mode or defaults.mode
        target_pts = target_points_model(sequence, frames)
        volume_files = [sequence.file(f.volume) for f in sequence.frames if f.volume]
    config = CompoundConfig(mode=mode, spacing_mm=spacing, interpolation=args.interpolation,
                            margin_mm=defaults.margin_mm if args.margin_mm is None else args.margin_mm)
    check(config, "compound options")      # --spacing-mm 0, --margin-mm nan, ...
    grid = read_volume(args.grid) if args.grid else None
    out = _out_path(args.out)
    inputs = [args.sequence, args.poses, args.grid, args.plus_config] + volume_files
    with claim_output(out, args.overwrite, folder=False, inputs=inputs):
        comp = compound_frames(frames, config, grid, target_pts, progress=True)
        write_volume(comp.result(), out)
    grid = comp.grid
    covered = float(comp.covered().mean())
    print(f"{out}: {grid.shape[::-1]} voxels (x, y, z) at {grid.spacing_zyx_mm[0]:g} mm, mode {config.mode}, "
          f"{len(frames)} frames, {100 * covered:.1f}% of the grid covered")
    return 0
