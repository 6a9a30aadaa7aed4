"""Compounding a real tracked freehand sweep vs the PLUS toolkit's own reconstruction.

    .venv/bin/python benchmarks/compound_plus.py

Input: shared/data/real/plus/SpinePhantomFreehand.igs.mha (21 tracked 2D frames, 820x616 pixels,
about 0.08 mm), its PLUS configuration (Image-to-Probe calibration, MEAN compounding, LINEAR
interpolation, 0.5 mm output spacing) and PLUS's reconstruction SpinePhantomFreehandReconstructed.mha
(147x106x104 voxels). EchoFusion compounds the frames with their own tracked poses (MEAN, linear)
into PLUS's output grid (its spacing, origin and extent) and reports the normalised
cross-correlation with PLUS's volume where both hold data, and the seconds it took. A control row
places every frame 1 mm off to show how sensitive the figure is. A second table times each mode
on a synthetic 128^3 pyramid-sector volume (1 mm) placed with a rotated pose into a 0.75 mm grid
around its footprint. With ``--sequence SEQ`` (e.g. one written by ``echofusion simulate``) a third
table compounds that sequence with its ground-truth poses (model frame = target frame) in each mode:
seconds per frame (reading included) and the coverage of the true target.
Writes benchmarks/results/compound_plus.json.

    .venv/bin/python benchmarks/compound_plus.py [--sequence SEQ]
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from echofusion.compound import CompoundConfig, Compounder  # noqa: E402
from echofusion.evaluate.similarity import ncc  # noqa: E402
from echofusion.geometry import se3  # noqa: E402
from echofusion.io.plus import read_plus_config, read_plus_sequence  # noqa: E402
from echofusion.io.volume import read_volume  # noqa: E402

HERE = Path(__file__).resolve().parent
DATA = Path(os.environ.get("ECHOFUSION_SHARED_DATA", HERE.parents[1] / "shared" / "data")) / "real" / "plus"
RESULTS = HERE / "results" / "compound_plus.json"


def run_case(name: str, reference, config, shrink: int, thickness_mm: float, offset_mm: float = 0.0) -> dict:
    t0 = time.perf_counter()
    seq = read_plus_sequence(DATA / "SpinePhantomFreehand.igs.mha", config.T_probe_from_image,
                             slab_thickness_mm=thickness_mm, shrink=shrink)
    t1 = time.perf_counter()
    comp = Compounder(reference, CompoundConfig(mode="mean", interpolation="linear"))
    shift = se3.make_pose(translation_mm=(offset_mm, 0.0, 0.0))
    for volume, T in zip(seq.volumes, seq.T_reference_from_volume):
        comp.add(volume, shift @ T)
    t2 = time.perf_counter()
    ours, covered = comp.result().array, comp.covered()
    theirs = reference.array
    both = covered & (theirs > 0)
    return {"case": name, "frames": len(seq.volumes), "shrink": shrink, "slab_mm": thickness_mm,
            "offset_mm": offset_mm, "ncc_overlap": ncc(ours, theirs, both),
            "overlap_voxels": int(both.sum()), "ours_covered_voxels": int(covered.sum()),
            "plus_nonzero_voxels": int((theirs > 0).sum()), "read_s": t1 - t0, "compound_s": t2 - t1,
            "compound_ms_per_frame": 1000.0 * (t2 - t1) / len(seq.volumes)}


def time_modes(repeats: int = 3) -> list[dict]:
    from echofusion.compound import grid_for_volumes
    from echofusion.geometry.sector import SectorGeometry
    from echofusion.io.volume import Volume

    n = 128
    rng = np.random.default_rng(0)
    volume = Volume(rng.integers(0, 255, (n, n, n), dtype=np.uint8), (1.0, 1.0, 1.0),
                    (-(n - 1) / 2, 0.0, -(n - 1) / 2))
    sector = SectorGeometry(apex_mm=(0.0, -20.0, 0.0), radius_min_mm=20.0, radius_max_mm=150.0)
    T = se3.from_rotvec_deg([10, 25, -5], [3.0, -4.0, 2.0])
    rows = []
    for mode in ("mean", "weighted", "max", "latest"):
        config = CompoundConfig(mode=mode, spacing_mm=0.75, margin_mm=0.0)
        grid = grid_for_volumes([volume], [T], config.spacing_mm, config.margin_mm, [sector])
        comp = Compounder(grid, config)
        times = []
        for _ in range(repeats + 1):  # the first volume also computes the grid's sector weights (cached)
            t0 = time.perf_counter()
            comp.add(volume, T, sector)
            times.append(time.perf_counter() - t0)
        rows.append({"mode": mode, "volume": [n, n, n], "grid_xyz": list(grid.shape[::-1]), "spacing_mm": 0.75,
                     "first_volume_ms": 1000.0 * times[0], "ms_per_volume": 1000.0 * float(np.median(times[1:]))})
    return rows


def sequence_rows(path: str) -> list[dict]:
    from echofusion.compound import compound_frames, trajectory_frames
    from echofusion.compound.sources import target_points_model
    from echofusion.evaluate.surface import coverage
    from echofusion.io.mesh import read_mesh
    from echofusion.io.sequence import read_sequence

    seq = read_sequence(path)
    order = sorted(seq.groundtruth)
    times = np.array([seq.frames[i].time_s for i in order])
    poses = np.stack([seq.groundtruth[i] for i in order])
    surface = read_mesh(seq.file(seq.meta["target_surface"])) if seq.meta.get("target_surface") else None
    rows = []
    for mode in ("weighted", "mean", "max", "latest"):
        config = CompoundConfig(mode=mode)
        t0 = time.perf_counter()
        frames = trajectory_frames(seq, times, poses)
        comp = compound_frames(frames, config, grid_points_model_mm=target_points_model(seq, frames))
        seconds = time.perf_counter() - t0
        result = comp.result()
        rows.append({"mode": mode, "sequence": str(path), "frames": len(frames), "grid_xyz": list(result.shape[::-1]),
                     "spacing_mm": config.spacing_mm, "s_per_frame": seconds / len(frames),
                     "target_coverage": coverage(result, *surface) if surface else None})
    return rows


def main() -> int:
    import argparse

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sequence", help="also compound this sequence with its ground-truth poses")
    args = p.parse_args()
    config = read_plus_config(DATA / "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml")
    reference = read_volume(DATA / "SpinePhantomFreehandReconstructed.mha")
    spacing = config.output_spacing_mm[0]
    pixel_mm = float(np.linalg.norm(config.T_probe_from_image[:3, :2], axis=0).mean())
    shrink = max(1, int(round(spacing / pixel_mm)))
    rows = [run_case("full-resolution frames", reference, config, 1, spacing),
            run_case(f"frames averaged {shrink}x{shrink} (~output spacing)", reference, config, shrink, spacing),
            run_case("control: frames 1 mm off", reference, config, shrink, spacing, offset_mm=1.0)]
    print(f"PLUS reference grid {reference.shape[::-1]} voxels (x, y, z), {spacing} mm; MEAN, linear")
    print(f"{'case':<42} {'frames':>6} {'NCC':>7} {'overlap vox':>11} {'compound s':>10} {'ms/frame':>9}")
    for r in rows:
        print(f"{r['case']:<42} {r['frames']:>6} {r['ncc_overlap']:>7.4f} {r['overlap_voxels']:>11} "
              f"{r['compound_s']:>10.2f} {r['compound_ms_per_frame']:>9.1f}")
    modes = time_modes()
    print(f"\none 128^3 volume (pyramid sector, rotated pose) into a {modes[0]['grid_xyz']} grid at 0.75 mm")
    print(f"{'mode':<10} {'first ms':>9} {'ms/volume':>9}")
    for r in modes:
        print(f"{r['mode']:<10} {r['first_volume_ms']:>9.0f} {r['ms_per_volume']:>9.0f}")
    doc = {"benchmark": "compound_plus", "reference_grid_xyz": list(reference.shape[::-1]),
           "spacing_mm": spacing, "rows": rows, "modes": modes}
    if args.sequence:
        seq_rows = sequence_rows(args.sequence)
        print(f"\n{args.sequence} with its ground-truth poses ({seq_rows[0]['frames']} frames, grid "
              f"{seq_rows[0]['grid_xyz']} at {seq_rows[0]['spacing_mm']} mm around the fused target + 10 mm)")
        print(f"{'mode':<10} {'s/frame':>8} {'target coverage':>16}")
        for r in seq_rows:
            cov = "n/a" if r["target_coverage"] is None else f"{r['target_coverage']:.3f}"
            print(f"{r['mode']:<10} {r['s_per_frame']:>8.2f} {cov:>16}")
        doc["sequence"] = seq_rows
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
