"""Accuracy of the sector detection over sectors of known geometry: apex error (lateral and along the
beam, mm), field-of-view and face-angle errors (deg), beam-direction error (deg) and the overlap of
the detected fan with the data's non-zero region.

Settings (synthetic speckle, some cases with a dark fluid ball cutting a face; the non-zero region
is ``SectorGeometry.contains`` at the voxel centres, cut by the volume box):

- pyramid, curvilinear: the simulator's realistic sectors (``draw_sector``), 1 mm, beam +y;
- other-axes: beams along the other five volume axes;
- tilted: both fans tilted 1-5 deg from the beam;  asymmetric: faces 5-12 deg apart in their angle
  from the beam (tilt 2.5-6 deg), on one fan or both;
- oblique: beams 5-30 deg off each of the six volume axes, any roll;
- voxels: spacing 0.3-6 mm (anisotropic by up to 15 %), sector scaled to the field;
- directions: flipped and permuted direction matrices and arbitrary rotations;
- iE33-like: the issue's Philips iE33 export (56x52x56 at 3.78/3.72/3.29 mm and 38x35x38 at
  5.57/5.53/4.84 mm, direction diag(-1, -1, 1), beam +z, azimuth faces at 37.0 and 39.2 deg,
  elevation faces at +-34.16 deg, far surface 175 mm on the axis and 184 mm at the corners);
- simulator frames: whole frames of the simulator (pyramid and curvilinear).

Methods in the same run: ours (each face fitted in 3D, ``method="faces"``), the previous refined
central-slice Hough fit, and the paper's plain Hough step (the baseline).

    .venv/bin/python benchmarks/probe_geometry.py [--cases 6] [--sim-frames 1] [--methods faces,hough-refined,hough]
    .venv/bin/python benchmarks/probe_geometry.py --figure docs/figures/probe-geometry-ie33.png

Prints a table and writes it to benchmarks/results/probe_geometry.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "geometry"))

from sector_helpers import (fan_grid, fill_sector, ie33_case, rotation, signed_axis_rotation,  # noqa: E402
                            turned)  # (the tests' synthetic sector volumes)

from run_all import machine  # noqa: E402  (CPU, cores, library versions)
from echofusion.errors import SectorNotFoundError  # noqa: E402
from echofusion.geometry.sector import SectorGeometry  # noqa: E402
from echofusion.probe.sector_detect import SectorDetectConfig, detect_sector, fan_overlap  # noqa: E402
from echofusion.io.volume import Volume  # noqa: E402

APEX_TOL_MM, ANGLE_TOL_DEG, MIN_OVERLAP = 1.0, 1.0, 0.95
METHODS = {"faces": ("faces (ours)", SectorDetectConfig()),
           "hough-refined": ("Hough refined (prev.)", SectorDetectConfig(method="hough")),
           "hough": ("Hough only (paper)", SectorDetectConfig(method="hough", refine=False))}
SETTINGS = ("pyramid", "curvilinear", "other-axes", "tilted", "asymmetric", "oblique", "voxels", "directions",
            "iE33-like")


def draw_sim(probe: str, rng) -> SectorGeometry:
    from echofusion.simulate.config import SimulationConfig, draw_sector

    return draw_sector(SimulationConfig(size=128, probe=probe), rng)


def make_case(setting: str, i: int, rng) -> tuple[SectorGeometry, Volume, str]:
    """(truth, volume, description) of case ``i`` of a setting."""
    blob = float(rng.uniform(4, 8)) if i % 2 else 0.0
    probe = "curvilinear" if setting == "curvilinear" or (setting != "pyramid" and i % 3 == 2) else "pyramid"
    base = draw_sim(probe, rng)
    base = dataclasses.replace(base, apex_mm=(rng.uniform(-5, 5), base.apex_mm[1], rng.uniform(-5, 5)),
                               radius_max_mm=float(rng.uniform(100, 140)))
    spacing, direction, depth, cut = (1.0, 1.0, 1.0), np.eye(3), None, 0.04
    note = probe
    if setting == "other-axes":
        name = ["+x", "-x", "+z", "-z", "-y"][i % 5]
        base = turned(base, signed_axis_rotation(name))
        base = dataclasses.replace(base, beam_direction=None, azimuth_direction=None, beam_axis=name)
        note += f" beam {name}"
    elif setting == "tilted":
        ta, te = rng.choice([-1, 1], 2) * rng.uniform(1, 5, 2)
        base = dataclasses.replace(base, azimuth_tilt_deg=float(ta), elevation_tilt_deg=float(te))
        note += f" tilt {ta:+.1f}/{te:+.1f} deg"
    elif setting == "asymmetric":
        ta = float(rng.choice([-1, 1]) * rng.uniform(2.5, 6))
        te = float(rng.choice([-1, 1]) * rng.uniform(2.5, 6)) if i % 2 else 0.0
        base = dataclasses.replace(base, azimuth_tilt_deg=ta, elevation_tilt_deg=te)
        note += f" faces {abs(2 * ta):.1f}/{abs(2 * te):.1f} deg apart"
    elif setting == "oblique":
        name = ["+x", "-x", "+y", "-y", "+z", "-z"][i % 6]
        off = float(rng.uniform(5, 30))
        axis = np.cross(rng.normal(size=3), [0.0, 1.0, 0.0])
        # any roll up to 35 deg: the azimuth fan stays the one whose u lies nearest the named axis's u
        R = signed_axis_rotation(name) @ rotation(axis, math.radians(off)) @ rotation([0, 1, 0], rng.uniform(-0.6, 0.6))
        base = turned(base, R)
        note += f" {off:.0f} deg off {name}"
    elif setting == "voxels":
        s = float(np.exp(rng.uniform(np.log(0.3), np.log(6.0)))) if i > 1 else (0.3, 6.0)[i]
        spacing = tuple(s * rng.uniform(0.87, 1.15, 3))
        scale = float(np.clip(s / 1.2, 0.3, 3.0))  # the field grows with the voxel: 40-120 voxels across
        # (a curvilinear fan keeps 90 mm of depth beyond its near radius: its faces must be long
        # against the distance to its apexes for any method to see them)
        depth = max(base.radius_max_mm * scale, base.radius_min_mm * scale + (90.0 if probe == "curvilinear" else 0))
        base = dataclasses.replace(base, apex_mm=tuple(scale * np.asarray(base.apex_mm)),
                                   radius_min_mm=base.radius_min_mm * scale, radius_max_mm=depth,
                                   azimuth_offset_mm=base.azimuth_offset_mm * scale,
                                   elevation_offset_mm=base.elevation_offset_mm * scale)
        blob *= scale
        depth = None
        note += f" voxels {s:.2f} mm"
    elif setting == "directions":
        if i % 3 == 2:
            from scipy.spatial.transform import Rotation

            direction = Rotation.random(random_state=int(rng.integers(1 << 31))).as_matrix()
            depth, cut = None, 0.0  # a rotated box cut at its sides could cut a whole face off
            note += " rotated direction"
        else:
            perm = rng.permutation(3)
            direction = np.eye(3)[:, perm] * rng.choice([-1.0, 1.0], 3)
            note += f" direction {np.round(direction).astype(int).tolist()}"
    elif setting == "iE33-like":
        return ie33_case(i, rng)
    volume = fill_sector(fan_grid(base, spacing, direction, depth, cut), base, rng, blob_mm=blob)
    return base, volume, note


def errors(found: SectorGeometry, truth: SectorGeometry, overlap: float) -> dict:
    b = truth.axes()[0]
    d = np.subtract(found.apex_mm, truth.apex_mm)
    along = float(d @ b)
    faces_found, faces_true = np.array(found.face_angles_deg()), np.array(truth.face_angles_deg())
    beam = math.degrees(math.acos(np.clip(found.axes()[0] @ b, -1, 1)))
    return {"apex_lateral_mm": float(np.linalg.norm(d - along * b)), "apex_along_mm": abs(along),
            "azimuth_deg": abs(found.azimuth_fov_deg - truth.azimuth_fov_deg),
            "elevation_deg": abs(found.elevation_fov_deg - truth.elevation_fov_deg),
            "face_deg": float(np.abs(faces_found - faces_true).max()), "beam_deg": beam,
            "offset_mm": max(abs(found.azimuth_offset_mm - truth.azimuth_offset_mm),
                             abs(found.elevation_offset_mm - truth.elevation_offset_mm)),
            "overlap": overlap}


def passes(e: dict | None) -> bool:
    return (e is not None and e["apex_lateral_mm"] <= APEX_TOL_MM and e["apex_along_mm"] <= APEX_TOL_MM
            and e["offset_mm"] <= APEX_TOL_MM and e["azimuth_deg"] <= ANGLE_TOL_DEG
            and e["elevation_deg"] <= ANGLE_TOL_DEG and e["face_deg"] <= ANGLE_TOL_DEG and e["overlap"] >= MIN_OVERLAP)


def measure(volume, truth, config) -> tuple[dict | None, float]:
    t0 = time.perf_counter()
    try:
        found = detect_sector(volume, "auto", config)
    except SectorNotFoundError:
        return None, time.perf_counter() - t0
    seconds = time.perf_counter() - t0
    return errors(found, truth, fan_overlap(volume, found)), seconds


KEYS = ("apex_lateral_mm", "apex_along_mm", "offset_mm", "azimuth_deg", "elevation_deg", "face_deg", "beam_deg")


def summarise(setting: str, method: str, rows: list, seconds: list[float]) -> dict:
    ok = [r for r in rows if r is not None]
    out = {"setting": setting, "method": method, "cases": len(rows), "found": len(ok),
           "within_tolerance": int(sum(bool(passes(r)) for r in rows)),
           "overlap_min": float(min(r["overlap"] for r in ok)) if ok else float("nan"),
           "seconds_median": float(np.median(seconds)) if seconds else float("nan")}
    for key in KEYS:
        out[f"{key}_max"] = float(max(r[key] for r in ok)) if ok else float("nan")
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=6, help="sectors per setting (6)")
    parser.add_argument("--sim-frames", type=int, default=1, help="whole simulator frames per probe (1; 0: none)")
    parser.add_argument("--settings", default=",".join(SETTINGS), help="comma-separated settings (all)")
    parser.add_argument("--methods", default=",".join(METHODS), help="comma-separated methods (all)")
    parser.add_argument("--figure", metavar="PNG", help="only draw the iE33-like azimuth plane with the fits")
    args = parser.parse_args()
    if args.figure:
        figure(Path(args.figure))
        return 0
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    table, cases_out = [], []
    rng = np.random.default_rng(2026)
    print(_header(), flush=True)
    for setting in [s.strip() for s in args.settings.split(",") if s.strip()]:
        cases = [make_case(setting, i, rng) for i in range(args.cases)]
        for key in methods:
            label, config = METHODS[key]
            rows, secs = zip(*(measure(v, t, config) for t, v, _ in cases))
            table.append(summarise(setting, label, list(rows), list(secs)))
            print(_row(table[-1]), flush=True)
            cases_out += [{"setting": setting, "method": label, "case": note, "errors": r}
                          for (_, _, note), r in zip(cases, rows)]
    if args.sim_frames > 0:
        from echofusion.simulate import SimulationConfig, iter_frames

        for probe in ("pyramid", "curvilinear"):
            cases = []
            for seed in range(args.sim_frames):
                frame = next(iter(iter_frames(SimulationConfig(frames=1, seed=100 + seed, size=128, probe=probe))))
                cases.append((frame.sector, frame.volume))
            for key in methods:
                label, config = METHODS[key]
                rows, secs = zip(*(measure(v, t, config) for t, v in cases))
                table.append(summarise(f"{probe} (simulator)", label, list(rows), list(secs)))
                print(_row(table[-1]), flush=True)
    ours = [r for r in table if r["method"] == METHODS["faces"][0]]
    if ours:
        total, passed = sum(r["cases"] for r in ours), sum(r["within_tolerance"] for r in ours)
        print(f"ours: {passed} of {total} cases within {APEX_TOL_MM:g} mm / {ANGLE_TOL_DEG:g} deg and overlap >= "
              f"{MIN_OVERLAP:g}; worst apex {max(max(r['apex_lateral_mm_max'], r['apex_along_mm_max']) for r in ours):.2f}"
              f" mm, worst angle {max(r['face_deg_max'] for r in ours):.2f} deg, lowest overlap "
              f"{min(r['overlap_min'] for r in ours):.3f}")
    result = {"benchmark": "probe_geometry", "command": "python benchmarks/probe_geometry.py " + " ".join(sys.argv[1:]),
              "machine": machine(), "tolerances": {"apex_mm": APEX_TOL_MM, "angle_deg": ANGLE_TOL_DEG,
                                                   "overlap": MIN_OVERLAP},
              "rows": table, "cases": cases_out}
    out = ROOT / "benchmarks" / "results" / "probe_geometry.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"wrote {out}")
    return 0


def figure(path: Path) -> None:
    """The azimuth plane of the coarse iE33-like case (38x35x38 at 5.57/5.53/4.84 mm): the data, the
    true faces, ours and the symmetric fit of the previous refined Hough method."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import ndimage

    truth, volume, _ = ie33_case(1, np.random.default_rng(7))
    fits = {"ours (faces)": detect_sector(volume, "+z"),
            "Hough refined, symmetric": detect_sector(volume, "+z", METHODS["hough-refined"][1])}
    b, u, _ = truth.axes()
    apex = np.asarray(truth.apex_mm)
    lat, depth = np.meshgrid(np.arange(-120, 120, 0.5), np.arange(-10, 190, 0.5))
    pts = apex + lat[..., None] * u + depth[..., None] * b
    T = np.linalg.inv(volume.T_volume_from_index())
    idx = (pts.reshape(-1, 3) @ T[:3, :3].T + T[:3, 3])[:, ::-1].T
    image = ndimage.map_coordinates((volume.array > 0).astype(np.float32), idx, order=0, cval=0).reshape(lat.shape)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    for ax, zoom in zip(axes, (False, True)):
        ax.imshow(image, extent=(lat.min(), lat.max(), depth.max(), depth.min()), cmap="gray", vmin=0, vmax=2)
        for (name, s), colour in zip([("truth", truth), *fits.items()], ("lime", "tab:red", "tab:orange")):
            a_apex = np.asarray(s.apex_mm) - s.azimuth_offset_mm * s.axes()[0]
            for angle in s.face_angles_deg()[:2]:
                r = np.array([0.0, 200.0])
                p = a_apex + r[:, None] * (np.sin(np.radians(angle)) * s.axes()[1] + np.cos(np.radians(angle)) * s.axes()[0])
                ax.plot((p - apex) @ u, (p - apex) @ b, color=colour, lw=1.2, label=name if angle < 0 else None)
            c = np.asarray(s.apex_mm) - apex
            ax.plot(c @ u, c @ b, "o", color=colour, ms=4)
        ax.set_xlabel("lateral u (mm)")
        ax.set_ylabel("along the beam b (mm)")
        if zoom:
            ax.set_xlim(-15, 15)
            ax.set_ylim(15, -8)
            ax.set_title("near the apex")
        else:
            ax.set_title("iE33-like, 5.6 mm voxels: azimuth plane")
            ax.legend(loc="lower left", fontsize=8)
    errs = {k: np.linalg.norm(np.subtract(v.apex_mm, truth.apex_mm)) for k, v in fits.items()}
    fig.suptitle("apex error: " + ", ".join(f"{k} {e:.2f} mm" for k, e in errs.items()), fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def _header() -> str:
    return (f"{'setting':<22} {'method':<22} found  ok  apex lat/along  offs   az/el fov  face   beam  overlap  s")


def _row(r: dict) -> str:
    return (f"{r['setting']:<22} {r['method']:<22} {r['found']:>2}/{r['cases']:<2} {r['within_tolerance']:>2}  "
            f"{r['apex_lateral_mm_max']:5.2f}/{r['apex_along_mm_max']:5.2f}  {r['offset_mm_max']:5.2f}  "
            f"{r['azimuth_deg_max']:4.2f}/{r['elevation_deg_max']:4.2f}  {r['face_deg_max']:5.2f} "
            f"{r['beam_deg_max']:5.2f}  {r['overlap_min']:.3f}  {r['seconds_median']:.2f}")


if __name__ == "__main__":
    raise SystemExit(main())
