"""``echofusion info PATH``: what a volume, sequence, mesh or run folder holds.

Every physical quantity is given in (x, y, z) order (the volume frame, ITK's LPS): the grid's size
in voxels along x, y, z, its spacing and origin in mm and its direction (columns = the x, y, z index
axes). Sizes and spacings in the JSON carry ``_xyz`` in their names.
"""

from __future__ import annotations

HELP = "print what a volume, sequence, mesh (.ply/.stl/.obj) or run folder holds"

MESH_SUFFIXES = (".ply", ".stl", ".obj", ".off")
RUN_MARKERS = ("fragments.json", "metrics.json", "trajectory.tum")


def add_arguments(p) -> None:
    p.add_argument("path", help="a volume file, a sequence folder, a 4D NIfTI/NRRD, a .seq.nrrd, a mesh or a run folder")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--frame-interval-s", type=float, default=None, metavar="S",
                   help="seconds between frames, replacing the file's own times")


def describe_grid(volume) -> dict:
    """Grid of a :class:`~echofusion.io.volume.Volume` in (x, y, z) order."""
    return {"size_xyz": list(reversed(volume.shape)), "spacing_xyz_mm": list(volume.spacing_xyz_mm),
            "origin_xyz_mm": list(volume.origin_xyz_mm), "direction": volume.direction.round(6).tolist(),
            "dtype": str(volume.array.dtype)}


def describe_sequence(seq) -> dict:
    """Frames, times, grid, per-frame volumes, ground truth and probe geometry of a sequence."""
    times = seq.times_s
    per_frame = {}
    for key in seq.frame_volume_keys():
        get = seq.label if key == "label" else (lambda i, k=key: seq.extra_volume(i, k))
        per_frame[key] = sum(get(i) is not None for i in range(len(seq)))
    return {"kind": "sequence", "frames": len(seq), "target": seq.target,
            "time_s": [float(times[0]), float(times[-1])] if len(seq) else None,
            "duration_s": float(times[-1] - times[0]) if len(seq) > 1 else 0.0,
            **describe_grid(seq.volume(0)), "frame_volumes": per_frame,
            "groundtruth_poses": len(seq.groundtruth),
            "probe": seq.probe.to_json() if seq.probe else None,
            "files": {k: v for k, v in seq.meta.items() if isinstance(v, str) and seq.root is not None
                      and (seq.root / v).is_file()}}


def describe_mesh(path) -> dict:
    """Vertices, triangles, bounds (mm) and whether the mesh is watertight (Open3D)."""
    from echofusion.io.mesh import is_watertight, read_mesh

    vertices, triangles = read_mesh(path)
    empty = len(vertices) == 0
    return {"kind": "mesh", "vertices": len(vertices), "triangles": len(triangles),
            "bounds_min_xyz_mm": None if empty else vertices.min(axis=0).round(3).tolist(),
            "bounds_max_xyz_mm": None if empty else vertices.max(axis=0).round(3).tolist(),
            "watertight": is_watertight(vertices, triangles)}


def describe_run(folder) -> dict:
    """Which outputs of ``echofusion run`` a folder holds, whether it is complete (its completion
    record vouches for every file) and the headline metrics."""
    import json

    from echofusion.errors import InputError
    from echofusion.io import run_folder as rf

    names = rf.REQUIRED + (rf.COMPOUNDED, rf.COVERED) + rf.DERIVED + (rf.RECORD,)
    present = {name: (folder / name).is_file() for name in names}
    try:
        rf.read_run(folder)
        complete = True
    except InputError as exc:
        complete = str(exc)
    summary = {"kind": "run", "complete": complete, "outputs": present,
               "fragments": sorted(p.name for p in (folder / "fragments").glob("*.tum")),
               "segmentations": len(list((folder / "segmentations").glob("*.nii.gz")))}
    for name in ("metrics.json", "evaluation.json"):
        if present.get(name):
            try:
                doc = json.loads((folder / name).read_text())
            except ValueError:
                summary[name] = "unreadable"
                continue
            summary[name] = {k: v for k, v in doc.items() if isinstance(v, (int, float, str)) or v is None}
    return summary


def describe(path, frame_interval_s: float | None = None) -> dict:
    from pathlib import Path

    from echofusion.io.sequence import read_sequence

    path = Path(path)
    if path.is_file() and path.name.lower().endswith(MESH_SUFFIXES):
        return describe_mesh(path)
    if path.is_dir() and not (path / "sequence.json").exists() and any((path / m).is_file() for m in RUN_MARKERS):
        return describe_run(path)
    return describe_sequence(read_sequence(path, frame_interval_s))


def _xyz(values, unit="") -> str:
    return "(" + ", ".join(f"{v:g}" for v in values) + ")" + (f" {unit}" if unit else "")


def format_text(summary: dict) -> str:
    """The summary as aligned lines: one quantity per line, tables for the probe and outputs."""
    rows: list[tuple[str, str]] = []
    kind = summary["kind"]
    if kind == "mesh":
        rows += [("vertices", str(summary["vertices"])), ("triangles", str(summary["triangles"]))]
        if summary["vertices"]:
            rows += [("bounds min (x, y, z)", _xyz(summary["bounds_min_xyz_mm"], "mm")),
                     ("bounds max (x, y, z)", _xyz(summary["bounds_max_xyz_mm"], "mm"))]
        rows.append(("watertight", "yes" if summary["watertight"] else "no"))
    elif kind == "run":
        done = summary["complete"]
        rows.append(("complete", "yes (run.json vouches for every file)" if done is True else f"no: {done}"))
        for name, there in summary["outputs"].items():
            rows.append((name, "present" if there else "missing"))
        rows += [("fragments/", ", ".join(summary["fragments"]) or "none"),
                 ("segmentations/", f"{summary['segmentations']} frames")]
        for name in ("metrics.json", "evaluation.json"):
            if isinstance(summary.get(name), dict):
                rows += [(f"{name}: {k}", f"{v:.4g}" if isinstance(v, float) else str(v))
                         for k, v in summary[name].items()]
    else:
        t = summary["time_s"]
        rows += [("frames", str(summary["frames"])), ("time", f"{t[0]:g} s to {t[1]:g} s"),
                 ("target", summary["target"]),
                 ("size (x, y, z)", " x ".join(str(s) for s in summary["size_xyz"]) + " voxels"),
                 ("spacing (x, y, z)", _xyz(summary["spacing_xyz_mm"], "mm")),
                 ("origin (x, y, z)", _xyz(summary["origin_xyz_mm"], "mm"))]
        for i, row in enumerate(summary["direction"]):
            rows.append(("direction" if i == 0 else "", "[" + " ".join(f"{v:9.6f}" for v in row) + "]"
                         + ("   (columns: x, y, z index axes)" if i == 0 else "")))
        rows.append(("dtype", summary["dtype"]))
        for key, count in summary["frame_volumes"].items():
            rows.append((key, f"{count} of {summary['frames']} frames"))
        rows.append(("ground-truth poses", str(summary["groundtruth_poses"])))
        for key, name in summary["files"].items():
            rows.append((key, name))
        probe = summary["probe"]
        if probe:
            rows.append(("probe geometry", ""))
            units = {"_mm": "mm", "_deg": "deg"}
            for key, value in probe.items():
                unit = next((u for s, u in units.items() if key.endswith(s)), "")
                name = key[: -len(unit) - 1] if unit else key
                text = _xyz(value, unit) if isinstance(value, (list, tuple)) else f"{value:g} {unit}".strip() \
                    if isinstance(value, (int, float)) else str(value)
                rows.append(("  " + name.replace("_", " "), text))
        else:
            rows.append(("probe geometry", "none (detected from the volumes at run time)"))
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}".rstrip() for k, v in rows)


def run(args) -> int:
    import json

    summary = describe(args.path, args.frame_interval_s)
    print(json.dumps(summary, indent=1) if args.json else format_text(summary))
    return 0
