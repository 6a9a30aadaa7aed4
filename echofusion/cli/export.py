"""``echofusion export RUN SEQ OUT``: a run's poses, frames, mesh and compounded volume as the files
3D Slicer, ITK and PLUS read (see :mod:`echofusion.io.interop` and docs/interop.md)."""

from __future__ import annotations

HELP = "write a run's results for 3D Slicer (transforms, sequences), ITK (.tfm) and PLUS (.igs.mha + config)"


def add_arguments(p) -> None:
    p.add_argument("run", help="a run folder (echofusion run OUT): trajectory.tum, mesh.ply, compounded.nii.gz")
    p.add_argument("sequence", help="the sequence that was run")
    p.add_argument("out", help="output folder (slicer/ and plus/ are written into it)")
    p.add_argument("--plus-slice-step", type=int, default=1,
                   help="write every k-th z-slice of each volume into the PLUS file (default 1: all)")
    p.add_argument("--plus-spacing-mm", type=float, default=None,
                   help="output spacing of PLUS's reconstruction (default: the frames' finest spacing)")


def run(args) -> int:
    import json
    from pathlib import Path

    import numpy as np

    from echofusion.errors import InputError
    from echofusion.io.interop import write_interop_files
    from echofusion.io.run_folder import read_run
    from echofusion.io.sequence import read_sequence
    from echofusion.io.trajectory import read_tum
    from echofusion.io.volume import read_volume

    run, out = read_run(args.run), Path(args.out)      # a complete run only
    run_dir = run.path
    sequence = read_sequence(args.sequence)
    times, poses = read_tum(run.trajectory)
    by_time = {round(float(t), 6): i for i, t in enumerate(sequence.times_s)}
    T_model_from_volume = {}
    for t, T in zip(times, poses):
        if round(float(t), 6) not in by_time:
            raise InputError(f"{run_dir / 'trajectory.tum'}: time {t} matches no frame of {args.sequence}")
        T_model_from_volume[by_time[round(float(t), 6)]] = T
    T_target_from_model = None
    if run.evaluation.is_file():
        try:
            matrix = json.loads(run.evaluation.read_text()).get("T_target_from_model")
        except ValueError:
            raise InputError(f"{run.evaluation} is not valid JSON") from None
        T_target_from_model = np.array(matrix, float) if matrix is not None else None
    labels = [run.segmentation(f.index) for f in sequence.frames]
    segmentations = [read_volume(p) for p in labels] if all(p.is_file() for p in labels) else None
    names = write_interop_files(out, sequence, T_model_from_volume, run.mesh, run.compounded,
                                T_target_from_model, plus_slice_step=args.plus_slice_step,
                                plus_spacing_mm=args.plus_spacing_mm, segmentations=segmentations)
    print(f"wrote {len(names)} files into {out}: slicer/ (load_in_slicer.py, VolumeToModel.seq.mha, transforms/), "
          f"plus/ (frames.igs.mha, VolumeReconstructor.xml)")
    return 0
