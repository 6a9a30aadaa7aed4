"""``echofusion simulate OUT``: simulate a 4D freehand fetal-ultrasound sequence with ground truth."""

from __future__ import annotations

HELP = "simulate a 4D freehand fetal-ultrasound sequence with ground truth"
DESCRIPTION = ("Simulate a freehand 4D ultrasound sequence (fetal head or whole-body phantom) and write it in "
               "the echofusion-sequence format: volumes, target labels, weak labels, groundtruth.tum "
               "(T_target_from_volume), the probe sector and the true target surface.")


def add_simulation_arguments(p) -> None:
    """Options shared by ``simulate`` and ``simulate-dataset``."""
    p.add_argument("--preset", default="fetal-head", help="fetal-head (default) or phantom")
    p.add_argument("--frames", type=int, default=40, help="frames per sequence (default 40)")
    p.add_argument("--size", type=int, default=128, help="volume size in voxels per axis (default 128)")
    p.add_argument("--spacing-mm", type=float, default=1.0, help="isotropic voxel spacing in mm (default 1.0)")
    p.add_argument("--probe", default="pyramid", help="pyramid (matrix array, default) or curvilinear")
    p.add_argument("--absent-frames", type=int, default=0,
                   help="frames in which the probe is turned away from the target (default 0)")
    p.add_argument("--gestational-age", type=float, default=None,
                   help="gestational age in weeks (default: drawn from the seed in [23, 34])")
    p.add_argument("--no-breathing", action="store_true", help="no maternal breathing motion")
    p.add_argument("--style", default="beam", choices=("beam", "psf"),
                   help="image formation: beam (along the beams, default) or psf (Cartesian scatterers and a "
                        "depth-dependent point-spread function)")
    p.add_argument("--appearance", default="fixed", choices=("fixed", "randomised"),
                   help="fixed (default) or randomised: gain, dynamic range, speckle, shadows, echogenicity... "
                        "drawn per sequence from the seed (domain randomisation)")
    p.add_argument("--overwrite", action="store_true", help="replace OUT if it exists")


def add_arguments(p) -> None:
    p.add_argument("out", help="output sequence folder")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    add_simulation_arguments(p)
    p.add_argument("--trajectory-units", choices=("mm", "m"), default="mm",
                   help="units of groundtruth.tum: mm (default) or m, the TUM convention evo assumes")
    p.add_argument("--preview", action="store_true",
                   help="also write OUT/preview.png: central slices of a few frames with the label contour")


def config_from_args(args, seed: int):
    """A validated SimulationConfig from parsed arguments (raises InputError on bad values)."""
    from echofusion.simulate import SimulationConfig

    cfg = SimulationConfig(preset=args.preset, frames=args.frames, seed=seed, size=args.size,
                           spacing_mm=args.spacing_mm, probe=args.probe, absent_frames=args.absent_frames,
                           breathing=not args.no_breathing, gestational_age_weeks=args.gestational_age,
                           style=args.style, appearance=args.appearance)
    return cfg.validate()


def write_preview(sequence_dir, path, n_frames: int = 3) -> None:
    """``preview.png``: central orthogonal slices of ``n_frames`` frames spread over the sequence."""
    import numpy as np

    from echofusion.io.sequence import read_sequence
    from echofusion.report.slices import orthogonal_slices_figure, save_png

    seq = read_sequence(sequence_dir)
    picks = sorted(set(np.linspace(0, len(seq) - 1, min(n_frames, len(seq))).round().astype(int).tolist()))
    arrays, labels, titles = [], [], []
    for i in picks:
        arrays.append(seq.volume(i).array)
        label = seq.label(i)
        labels.append(label.array if label is not None else None)
        titles.append(f"frame {i}")
    save_png(orthogonal_slices_figure(arrays, titles, labels, vmax=255), path)


def run(args) -> int:
    import sys
    from pathlib import Path

    from echofusion.io.output import claim_output
    from echofusion.simulate import simulate_sequence

    out = Path(args.out)
    cfg = config_from_args(args, args.seed)
    with claim_output(out, args.overwrite, folder=True):
        # the old OUT goes once the new one is complete
        simulate_sequence(cfg, out, overwrite=True, progress=True, trajectory_units=args.trajectory_units)
        if args.preview:
            write_preview(out, out / "preview.png")
    print(f"wrote {out} ({cfg.frames} frames, {cfg.size}^3 at {cfg.spacing_mm} mm)", file=sys.stderr)
    return 0
