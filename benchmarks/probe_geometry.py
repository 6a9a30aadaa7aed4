"""Accuracy of the sector detection over random sectors: apex error (mm) and field-of-view errors (deg).

Settings: realistic sectors of the simulator (``echofusion.simulate.config.draw_sector``, pyramid and
curvilinear, 128^3 at 1 mm) voxelised exactly as the simulator does (its non-zero region is
``SectorGeometry.contains`` at the voxel centres) with speckle and a dark fluid ball cutting an edge;
off-centre apexes and other beam axes; and a few whole frames of the simulator itself. Baseline in
the same run: the paper's plain Hough lines, without the least-squares refinement.

    .venv/bin/python benchmarks/probe_geometry.py [--cases 12] [--sim-frames 2] [--size 128]

Prints a table and writes it to benchmarks/results/probe_geometry.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "geometry"))

from sector_helpers import fill_sector, sector_grid  # noqa: E402  (the tests' synthetic sector volumes)

from run_all import machine  # noqa: E402  (CPU, cores, library versions)
from echofusion.errors import SectorNotFoundError  # noqa: E402
from echofusion.geometry.sector import SectorGeometry  # noqa: E402
from echofusion.geometry.sector_detect import SectorDetectConfig, detect_sector  # noqa: E402

APEX_TOL_MM, FOV_TOL_DEG = 1.0, 1.0


def draw(setting: str, size: int, rng: np.random.Generator) -> SectorGeometry:
    from echofusion.simulate.config import SimulationConfig, draw_sector

    probe = "curvilinear" if setting.startswith("curvilinear") else "pyramid"
    sector = draw_sector(SimulationConfig(size=size, probe=probe), rng)
    if setting in ("off-centre", "other-axes"):
        sector = dataclasses.replace(sector, apex_mm=(rng.uniform(-6, 6), sector.apex_mm[1], rng.uniform(-6, 6)),
                                     azimuth_fov_deg=rng.uniform(45, 85), elevation_fov_deg=rng.uniform(40, 80))
    if setting == "other-axes":
        axis = ["+x", "-x", "+z", "-z", "-y"][rng.integers(5)]
        b = np.array({"+x": (1, 0, 0), "-x": (-1, 0, 0), "+z": (0, 0, 1), "-z": (0, 0, -1), "-y": (0, -1, 0)}[axis])
        k = int(np.argmax(np.abs(b)))
        # the same sector turned so that it enters the box through its face at 0 along the beam
        lateral = [a for a in range(3) if a != k]
        apex = np.zeros(3)
        apex[lateral[0]], apex[lateral[1]] = sector.apex_mm[0], sector.apex_mm[2]
        apex[k] = sector.apex_mm[1] * b[k]
        sector = dataclasses.replace(sector, beam_axis=axis, apex_mm=tuple(apex))
    return sector


def errors(found: SectorGeometry, truth: SectorGeometry) -> dict:
    return {"apex_mm": float(np.linalg.norm(np.subtract(found.apex_mm, truth.apex_mm))),
            "azimuth_deg": abs(found.azimuth_fov_deg - truth.azimuth_fov_deg),
            "elevation_deg": abs(found.elevation_fov_deg - truth.elevation_fov_deg),
            "axis_ok": found.beam_axis == truth.beam_axis}


def summarise(name: str, method: str, rows: list[dict], seconds: list[float]) -> dict:
    ok = [r for r in rows if r is not None]
    def stat(key, fn):
        return float(fn([r[key] for r in ok])) if ok else float("nan")
    within = sum(1 for r in ok if r["apex_mm"] <= APEX_TOL_MM and r["azimuth_deg"] <= FOV_TOL_DEG
                 and r["elevation_deg"] <= FOV_TOL_DEG and r["axis_ok"])
    return {"setting": name, "method": method, "cases": len(rows), "found": len(ok), "within_tolerance": within,
            "apex_err_median_mm": stat("apex_mm", np.median), "apex_err_max_mm": stat("apex_mm", np.max),
            "az_err_median_deg": stat("azimuth_deg", np.median), "az_err_max_deg": stat("azimuth_deg", np.max),
            "el_err_median_deg": stat("elevation_deg", np.median), "el_err_max_deg": stat("elevation_deg", np.max),
            "seconds_median": float(np.median(seconds)) if seconds else float("nan")}


def measure(volume, truth, config, beam_axis="auto"):
    t0 = time.perf_counter()
    try:
        found = detect_sector(volume, beam_axis, config)
    except SectorNotFoundError:
        return None, time.perf_counter() - t0
    return errors(found, truth), time.perf_counter() - t0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=12, help="random sectors per setting (12)")
    parser.add_argument("--size", type=int, default=128, help="volume size in voxels (128)")
    parser.add_argument("--sim-frames", type=int, default=2, help="whole simulator frames per probe (2; 0: none)")
    args = parser.parse_args()

    methods = {"refined (ours)": SectorDetectConfig(), "Hough only (paper)": SectorDetectConfig(refine=False)}
    table = []
    rng = np.random.default_rng(2026)
    for setting in ("pyramid", "curvilinear", "off-centre", "other-axes"):
        cases = []
        for i in range(args.cases):
            truth = draw(setting, args.size, rng)
            volume = fill_sector(sector_grid(args.size, 1.0, truth.beam_axis), truth, rng,
                                 blob_mm=float(rng.uniform(3, 9)) if i % 2 else 0.0)
            cases.append((truth, volume))
        for method, config in methods.items():
            rows, secs = zip(*(measure(v, t, config) for t, v in cases))
            table.append(summarise(f"{setting} (synthetic speckle)", method, list(rows), list(secs)))
            print(_row(table[-1]), flush=True)
    if args.sim_frames > 0:
        from echofusion.simulate import SimulationConfig, iter_frames

        for probe in ("pyramid", "curvilinear"):
            cases = []
            for seed in range(args.sim_frames):
                frame = next(iter(iter_frames(SimulationConfig(frames=1, seed=100 + seed, size=args.size, probe=probe))))
                cases.append((frame.sector, frame.volume))
            for method, config in methods.items():
                rows, secs = zip(*(measure(v, t, config) for t, v in cases))
                table.append(summarise(f"{probe} (simulator frames)", method, list(rows), list(secs)))
                print(_row(table[-1]), flush=True)
    result = {"benchmark": "probe_geometry", "command": "python benchmarks/probe_geometry.py " + " ".join(sys.argv[1:]),
              "machine": machine(), "size": args.size, "spacing_mm": 1.0,
              "tolerances": {"apex_mm": APEX_TOL_MM, "fov_deg": FOV_TOL_DEG}, "rows": table}
    out = ROOT / "benchmarks" / "results" / "probe_geometry.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"wrote {out}")
    return 0


def _row(r: dict) -> str:
    return (f"{r['setting']:<32} {r['method']:<19} found {r['found']:>2}/{r['cases']:<2} ok {r['within_tolerance']:>2} "
            f"apex med/max {r['apex_err_median_mm']:.2f}/{r['apex_err_max_mm']:.2f} mm  "
            f"az {r['az_err_median_deg']:.2f}/{r['az_err_max_deg']:.2f}  el {r['el_err_median_deg']:.2f}/"
            f"{r['el_err_max_deg']:.2f} deg  {r['seconds_median']:.2f} s")


if __name__ == "__main__":
    raise SystemExit(main())
