"""``echofusion info PATH``: what a volume or sequence holds (frames, grid, labels, ground truth)."""

from __future__ import annotations

HELP = "print what a volume or sequence holds"


def add_arguments(p) -> None:
    p.add_argument("path", help="a volume file, a sequence folder, a 4D NIfTI/NRRD or a .seq.nrrd")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--frame-interval-s", type=float, default=None, metavar="S",
                   help="seconds between frames, replacing the file's own times")


def run(args) -> int:
    import json

    from echofusion.io.sequence import read_sequence

    seq = read_sequence(args.path, args.frame_interval_s)
    first = seq.volume(0)
    summary = {
        "frames": len(seq),
        "target": seq.target,
        "shape_zyx": list(first.shape),
        "spacing_zyx_mm": list(first.spacing_zyx_mm),
        "origin_xyz_mm": list(first.origin_xyz_mm),
        "dtype": str(first.array.dtype),
        "labels": bool(seq.frames and seq.has_labels()),
        "groundtruth_poses": len(seq.groundtruth),
        "duration_s": float(seq.times_s[-1] - seq.times_s[0]) if len(seq) > 1 else 0.0,
        "probe": seq.probe.to_json() if seq.probe else None,
    }
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        for key, value in summary.items():
            print(f"{key:>18}: {value}")
    return 0
