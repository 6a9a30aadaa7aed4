"""How much of the network's boundary error on each side of the target is a per-frame size offset.

    .venv/bin/python benchmarks/boundary_offset.py [--target fetal-head] [--first-seed 9600] [--every 10]

On labelled sequences (default: the tuning seeds 9600-9611, simulated under runs/tuning when
missing) the shipped network's 0.5 iso-surface is compared with the true target surface: each
vertex's signed distance to it (mm, negative inside; one way, prediction to truth, vertices
within 2 mm of the sector's edge left out), split into the probe-facing side, the flanks and the far
side as ``segment.accuracy.surface_distances_by_side`` splits them. Per side: the 90th percentile
of |distance|; the same after removing each frame's median signed distance on that side (its
offset: the surface as a whole too far in or out); and how that offset follows the size of the
true target (correlation and slope against its mean radius). Also the network's receptive field
(voxels along x that reach one central output voxel, measured by a backward pass). Prints the table
and writes benchmarks/results/boundary_offset.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from generalisation import VISIBLE_VOXELS, test_set  # noqa: E402

from echofusion.segment.accuracy import EDGE_MARGIN_MM, SIDES, away_from_sector_edge, side_masks  # noqa: E402
from echofusion.slam.label_observation import sector_edge_distance_mm  # noqa: E402


def trained_receptive_field_voxels(weights_path) -> int:
    """``network.receptive_field_voxels`` of the trained network at ``weights_path`` on a 256^3 input
    (rounded up to the network's size multiple)."""
    from echofusion.segment.network import receptive_field_voxels
    from echofusion.segment.weights import load_network

    net, info = load_network(weights_path)
    return receptive_field_voxels(net, -(-256 // info.network.size_multiple) * info.network.size_multiple)


def frame_offsets(probability, volume, true_vertices_mm, true_triangles, apex_mm, inside) -> tuple[dict, float]:
    """({side: (K,) signed distances mm of the predicted surface's vertices}, the true surface's mean radius mm)."""
    import open3d as o3d
    from skimage.measure import marching_cubes

    from echofusion.geometry import se3

    verts, _, _, _ = marching_cubes(np.asarray(probability, np.float32), level=0.5)
    points = se3.apply(volume.T_volume_from_index(), verts[:, ::-1].astype(np.float64))
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(true_vertices_mm.astype(np.float32)),
                        o3d.core.Tensor(np.asarray(true_triangles, np.uint32)))
    signed = scene.compute_signed_distance(o3d.core.Tensor(points.astype(np.float32))).numpy()
    kept = away_from_sector_edge(points, volume, sector_edge_distance_mm(inside, volume.spacing_zyx_mm), EDGE_MARGIN_MM)
    centre = true_vertices_mm.mean(axis=0)
    radius = float(np.linalg.norm(true_vertices_mm - centre, axis=1).mean())
    return {s: signed[sel & kept] for s, sel in side_masks(points, centre, apex_mm).items()}, radius


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "tuning"))
    ap.add_argument("--target", default="fetal-head", choices=["fetal-head", "phantom"])
    ap.add_argument("--weights", default=None, help="default: the shipped weights for --target")
    ap.add_argument("--sequences", type=int, default=12)
    ap.add_argument("--first-seed", type=int, default=None, help="default: 9600 (fetal head), 9650 (phantom)")
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--every", type=int, default=10, help="every this many frames")
    ap.add_argument("--style", default="beam")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "boundary_offset.json"))
    args = ap.parse_args()

    from echofusion.geometry import se3
    from echofusion.io.atomic import write_text
    from echofusion.io.mesh import read_mesh
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.weights import weights_file
    from echofusion.segment.intensity import sector_mask

    first = args.first_seed if args.first_seed is not None else (9600 if args.target == "fetal-head" else 9650)
    paths = test_set(Path(args.data), args.style, "randomised", args.sequences, args.frames, first, 2, preset=args.target)
    segmenter = load_segmenter(args.weights, target=args.target)
    t0 = time.perf_counter()
    signed = {s: [] for s in SIDES}
    radii = []
    for path in paths:
        seq = read_sequence(path)
        surface_v, surface_t = read_mesh(seq.file(seq.meta["target_surface"]))
        for i in range(0, len(seq), args.every):
            volume, truth = seq.volume(i), seq.label(i).array > 0
            T = seq.groundtruth_pose(i)
            if truth.sum() < VISIBLE_VOXELS or T is None:
                continue
            result = segmenter.segment(volume, frame_index=i)
            per_side, radius = frame_offsets(result.probability, volume, se3.apply(se3.invert(T), surface_v), surface_t,
                                             seq.probe.apex_mm, sector_mask(volume.array))
            radii.append(radius)
            for s in SIDES:
                signed[s].append(per_side[s])
        print(f"boundary_offset: {path.name} done", file=sys.stderr, flush=True)
    R = np.array(radii)
    rows = {}
    for s in SIDES:
        frames = [(d, r) for d, r in zip(signed[s], R) if len(d)]
        offsets = np.array([np.median(d) for d, _ in frames])
        radius = np.array([r for _, r in frames])
        rows[s] = {"frames": len(frames),
                   "p90_mm": float(np.percentile(np.abs(np.concatenate([d for d, _ in frames])), 90)),
                   "p90_less_frame_offset_mm": float(np.percentile(np.abs(np.concatenate(
                       [d - o for (d, _), o in zip(frames, offsets)])), 90)),
                   "offset_mean_mm": float(offsets.mean()), "offset_sd_mm": float(offsets.std()),
                   "offset_vs_radius_r": float(np.corrcoef(offsets, radius)[0, 1]),
                   "offset_mm_per_mm_radius": float(np.polyfit(radius, offsets, 1)[0])}
    rf = trained_receptive_field_voxels(weights_file(args.weights, args.target))
    doc = {"benchmark": "boundary_offset", "args": vars(args), "target": args.target,
           "weights": args.weights or "shipped", "radius_mm": [float(R.min()), float(R.max())],
           "receptive_field_voxels": rf, "sides": rows, "seconds": time.perf_counter() - t0}
    write_text(Path(args.out), json.dumps(doc, indent=1))
    print(f"| side | frames | p90 mm | p90 less the frame's offset mm | offset mean / sd mm | r(offset, radius) | mm offset per mm radius |")
    print("|---|---|---|---|---|---|---|")
    for s, r in rows.items():
        print(f"| {s} | {r['frames']} | {r['p90_mm']:.2f} | {r['p90_less_frame_offset_mm']:.2f} | "
              f"{r['offset_mean_mm']:+.2f} / {r['offset_sd_mm']:.2f} | {r['offset_vs_radius_r']:+.2f} | "
              f"{r['offset_mm_per_mm_radius']:+.3f} |")
    print(f"true mean radius {R.min():.0f}-{R.max():.0f} mm; receptive field {rf} voxels")


if __name__ == "__main__":
    main()
