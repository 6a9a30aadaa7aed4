"""Depth rendering speed and accuracy: a head-sized ellipsoid in a 128^3 volume seen by a 480 x 480 camera.

Ours: :class:`echofusion.probe.depth.DepthRenderer` (marching cubes on the foreground's bounding box,
back faces culled, Open3D ``RaycastingScene`` with the cached ray bundle, rays only over the mesh's
projected box): the default (1-voxel Gaussian smoothing of the mask, marching-cube step 2) and steps
1 and 2 with and without smoothing. Baseline in the same run:
the straightforward version (marching cubes over the whole volume, the ray bundle rebuilt and every
ray cast each frame). Accuracy: median |depth - analytic ray-ellipsoid depth| over pixels that see
the ellipsoid, in voxels; coverage = pixels with a depth / pixels whose ray meets the ellipsoid.
Also the simulator's fetal-head label (seed 0) against the depth of its true target surface at the
frame's known pose, over the pixels whose true surface point lies well inside the sector and box. Wall-clock and CPU time (all threads of the
process) per image: on a shared machine the wall clock grows with the other jobs' load.

    .venv/bin/python benchmarks/depth.py [--size 128] [--width 480] [--repeats 15]

Prints a table and writes it to benchmarks/results/depth.json.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "depth"))   # depth_helpers: the simulator's true surface depth

from run_all import machine  # noqa: E402  (CPU, cores, library versions)
from echofusion.probe.depth import DepthConfig, DepthImage, DepthRenderer, surface_mesh  # noqa: E402
from echofusion.geometry import se3  # noqa: E402
from echofusion.probe.camera import camera_from_sector  # noqa: E402
from echofusion.geometry.sector import SectorGeometry  # noqa: E402
from echofusion.io.volume import Volume  # noqa: E402


def scene(size: int):
    """A (size^3, 1 mm) grid in the simulator's layout with a rotated ellipsoid (radii 0.3, 0.26, 0.22 of
    the volume) as a binary mask, and its analytic description."""
    volume = Volume(np.zeros((size,) * 3, np.uint8), origin_xyz_mm=(-(size - 1) / 2, 0.0, -(size - 1) / 2))
    centre = np.array([0.03, 0.55, -0.02]) * size
    radii = np.array([0.30, 0.26, 0.22]) * size
    R = se3.from_rotvec_deg([15.0, -25.0, 10.0])[:3, :3]
    z, y, x = np.mgrid[0:size, 0:size, 0:size]
    points = volume.physical_points(np.stack([x, y, z], -1).reshape(-1, 3))
    local = (points - centre) @ R
    mask = (np.sum((local / radii) ** 2, axis=1) <= 1.0).reshape((size,) * 3).astype(np.uint8)
    return volume, mask, (centre, radii, R)


def analytic_depth(camera, centre, radii, R) -> np.ndarray:
    rays = camera.pixel_rays().reshape(-1, 3)
    S = np.diag(1.0 / radii) @ R.T
    o = S @ (camera.position_mm - centre)
    d = rays @ (S @ camera.T_volume_from_camera[:3, :3]).T
    a, b, c = np.sum(d * d, 1), 2 * d @ o, o @ o - 1.0
    disc = b * b - 4 * a * c
    return ((-b - np.sqrt(np.where(disc >= 0, disc, np.nan))) / (2 * a)).reshape(camera.height_px, camera.width_px)


def baseline_render(camera, mask, volume) -> DepthImage:
    """Uncropped marching cubes, the ray bundle rebuilt and all rays cast every frame."""
    import open3d as o3d
    from skimage.measure import marching_cubes

    verts, faces, _, _ = marching_cubes(np.pad(mask.astype(np.float32), 1), 0.5)
    vertices = se3.apply(camera.T_camera_from_volume @ volume.T_volume_from_index(), verts[:, ::-1] - 1.0)
    rays_dir = camera.pixel_rays().reshape(-1, 3)
    rays = o3d.core.Tensor(np.concatenate([np.zeros_like(rays_dir), rays_dir], 1).astype(np.float32))
    sc = o3d.t.geometry.RaycastingScene()
    sc.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(faces.astype(np.uint32)))
    t = sc.cast_rays(rays)["t_hit"].numpy().reshape(camera.height_px, camera.width_px)
    valid = np.isfinite(t)
    return DepthImage(np.where(valid, t, 0).astype(np.float32), valid, not valid.any())


def time_it(fn, repeats: int):
    """(result, wall-clock ms per call, CPU ms per call of this process: all its threads together)."""
    fn()  # warm up
    times, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return out, np.array(times) * 1000.0, np.array(cpu) * 1000.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--width", type=int, default=480)
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--no-sim", action="store_true", help="skip the simulator's fetal-head label (timing only)")
    args = parser.parse_args()

    volume, mask, (centre, radii, R) = scene(args.size)
    sector = SectorGeometry(apex_mm=(0.0, -0.16 * args.size, 0.0), azimuth_fov_deg=72.0, elevation_fov_deg=62.0)
    camera = camera_from_sector(sector, args.width)
    truth = analytic_depth(camera, centre, radii, R)
    hit = np.isfinite(truth)
    methods = {
        "baseline: whole volume, all rays": lambda: baseline_render(camera, mask, volume),
        "ours (default: step 2, smoothed 1 vox)": DepthConfig(),
        "ours (step 1, not smoothed)": DepthConfig(step_size=1, smooth_sigma_vox=0.0),
        "ours (step 2, not smoothed)": DepthConfig(step_size=2, smooth_sigma_vox=0.0),
        "ours (step 1, smoothed 1 vox)": DepthConfig(step_size=1, smooth_sigma_vox=1.0),
    }
    for name, config in list(methods.items())[1:]:
        methods[name] = (lambda r: lambda: r.render(mask, volume))(DepthRenderer(camera, config))
    vertices, triangles = surface_mesh(mask)
    rows = []
    for name, fn in methods.items():
        image, ms, cpu = time_it(fn, args.repeats)
        both = hit & image.valid
        rows.append({"method": name, "ms_median": float(np.median(ms)), "ms_p90": float(np.percentile(ms, 90)),
                     "cpu_ms_median": float(np.median(cpu)),
                     "median_error_vox": float(np.median(np.abs(image.depth_mm[both] - truth[both]))),
                     "p95_error_vox": float(np.percentile(np.abs(image.depth_mm[both] - truth[both]), 95)),
                     "coverage": float(both.sum() / hit.sum()),
                     "false_pixels": int(np.count_nonzero(image.valid & ~hit))})
    if not args.no_sim:
        from depth_helpers import true_surface_depth

        from echofusion.simulate import SimulationConfig, iter_frames

        sim_cfg = SimulationConfig(frames=1, seed=0, size=args.size)
        frame = next(iter(iter_frames(sim_cfg)))
        sim_camera = camera_from_sector(frame.sector, args.width)
        sim_truth, sim_inside = true_surface_depth(sim_cfg, frame, sim_camera)
        for name, config in (("ours (default), simulator head label", DepthConfig()),
                             ("ours (step 1, not smoothed), head label", DepthConfig(step_size=1, smooth_sigma_vox=0.0))):
            renderer = DepthRenderer(sim_camera, config)
            image, ms, cpu = time_it(lambda: renderer.render(frame.label.array, frame.label), args.repeats)
            both = image.valid & sim_inside
            error = np.abs(image.depth_mm[both] - sim_truth.depth_mm[both]) / sim_cfg.spacing_mm
            rows.append({"method": name, "ms_median": float(np.median(ms)), "ms_p90": float(np.percentile(ms, 90)),
                         "cpu_ms_median": float(np.median(cpu)),
                         "median_error_vox": float(np.median(error)), "p95_error_vox": float(np.percentile(error, 95)),
                         "coverage": float(both.sum() / sim_inside.sum()), "valid_pixels": image.valid_pixels})
    base = rows[0]["ms_median"]
    for row in rows:
        row["speedup_vs_baseline"] = base / row["ms_median"]
    print(f"depth image of a {args.size}^3 mask (ellipsoid, {len(triangles)} triangles at step 1 unsmoothed), "
          f"{args.width}x{args.width} px, {args.repeats} repeats")
    print(f"{'method':<36} {'median ms':>9} {'p90 ms':>7} {'CPU ms':>7} {'speedup':>7} {'err med':>8} {'err p95':>8} "
          f"{'cover':>6}")
    for r in rows:
        print(f"{r['method']:<36} {r['ms_median']:9.1f} {r['ms_p90']:7.1f} {r['cpu_ms_median']:7.1f} "
              f"{r['speedup_vs_baseline']:7.2f} "
              f"{r['median_error_vox']:8.3f} {r['p95_error_vox']:8.3f} {r['coverage']:6.3f}")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"load average {load:.1f} on {os.cpu_count()} cores")
    result = {"benchmark": "depth", "command": "python benchmarks/depth.py " + " ".join(sys.argv[1:]),
              "machine": machine(), "load_average_at_end": load,
              "size": args.size, "width_px": args.width, "triangles_step1": int(len(triangles)),
              "goal_ms": 60.0, "goal_median_error_vox": 0.5, "rows": rows}
    out = ROOT / "benchmarks" / "results" / "depth.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
