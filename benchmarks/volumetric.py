"""Cost of the volumetric label alignment: ms per ``align_jointly`` call and per ``SDFModel.integrate``.

    .venv/bin/python benchmarks/volumetric.py [--repeats 7] [--iterations 20]

Synthetic labels on a 100^3 volume of 1 mm voxels: a head-sized ellipsoid with a bump (the outline,
observed and fused on a 2 mm grid: a 76^3 model) and a thin slab with an ellipsoid inside it (the
internal structures, on a 1 mm grid: a 151^3 model), each fused once at the identity; the second
view is the same head moved by 5 deg / 2.7 mm. ``align_jointly`` of the two pairs as the tracker
calls it (1500 points each, the structures weighted 4), convergence off so that every call runs
``--iterations`` Gauss-Newton steps; ``integrate`` of the moved view into each model. Wall-clock
per call, minimum and median over the repeats (a shared machine's load shows in the median).
Writes benchmarks/results/volumetric.json (with the machine: CPU, cores, library versions).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from echofusion.geometry import se3  # noqa: E402
from echofusion.slam.config import STRUCTURE_WEIGHT, VolumetricConfig, structure_defaults  # noqa: E402
from echofusion.slam.label_observation import observe_label, sector_edge_distance_mm  # noqa: E402
from echofusion.slam.volumetric import SDFModel, align_jointly  # noqa: E402
from run_all import machine  # noqa: E402  (CPU, cores, library versions)

RESULTS = Path(__file__).resolve().parent / "results" / "volumetric.json"
SIZE = 100                                     # voxels of 1 mm per side
CENTRE = np.full(3, SIZE / 2)                  # mm


def labels(T_head_from_volume: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Z, Y, X) bool outline and structures of the synthetic head placed by ``T_head_from_volume``."""
    k, j, i = np.meshgrid(*(np.arange(SIZE),) * 3, indexing="ij")
    p = se3.apply(T_head_from_volume, np.stack([i, j, k], -1).reshape(-1, 3).astype(float)) - CENTRE
    head = np.sum((p / [30.0, 36.0, 27.0]) ** 2, axis=1)
    bump = np.sum(((p - [0.0, 30.0, -10.0]) / [9.0, 9.0, 7.0]) ** 2, axis=1)
    ventricle = np.sum(((p - [0.0, -5.0, 3.0]) / [4.0, 15.0, 10.0]) ** 2, axis=1)
    falx = (np.abs(p[:, 0]) < 1.0) & (head <= 0.6)
    shape = (SIZE,) * 3
    return ((head <= 1.0) | (bump <= 1.0)).reshape(shape), ((ventricle <= 1.0) | falx).reshape(shape)


def time_ms(call, repeats: int) -> tuple[float, float]:
    """(minimum, median) wall-clock ms of ``call()`` over ``repeats`` runs."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        call()
        times.append(1e3 * (time.perf_counter() - t0))
    return float(np.min(times)), float(np.median(times))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--iterations", type=int, default=20)
    args = p.parse_args(argv)
    no_stop = {"iterations": args.iterations, "converged_deg": 0.0, "converged_mm": 0.0}
    configs = (dataclasses.replace(structure_defaults(), joint_weight=STRUCTURE_WEIGHT, **no_stop),
               VolumetricConfig(max_points=1500, **no_stop))
    edge = sector_edge_distance_mm(np.ones((SIZE,) * 3, bool), (1.0,) * 3)
    T_moved = se3.make_pose(None, CENTRE) @ se3.from_rotvec_deg((3.0, -2.0, 4.0), (2.0, -1.5, 1.0)) @ se3.make_pose(None, -CENTRE)
    views = [[observe_label(mask, edge, np.eye(4), (1.0,) * 3, cfg) for mask, cfg in zip(labels(T)[::-1], configs)]
             for T in (np.eye(4), T_moved)]
    models = [SDFModel.around(obs, obs.sdf_mm.shape, np.eye(4), cfg) for obs, cfg in zip(views[0], configs)]
    for model, obs in zip(models, views[0]):
        model.integrate(obs, np.eye(4))
    pairs = list(zip(models, views[1]))
    align = time_ms(lambda: align_jointly(pairs, np.eye(4)), args.repeats)
    integrate = [time_ms(lambda m=m, o=o: m.integrate(o, T_moved), args.repeats) for m, o in pairs]
    rows = {"align_jointly": align, "integrate 1 mm structures": integrate[0], "integrate 2 mm outline": integrate[1]}
    print(f"models {models[0].shape[0]}^3 (1 mm) and {models[1].shape[0]}^3 (2 mm), 1500 points each, {args.iterations} iterations")
    print(f"{'call':28s} {'min ms':>8s} {'median ms':>10s}")
    for name, (lo, mid) in rows.items():
        print(f"{name:28s} {lo:8.1f} {mid:10.1f}")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps({"machine": machine(), "models": [m.shape for m in models], "iterations": args.iterations,
                                   "ms": {k: {"min": v[0], "median": v[1]} for k, v in rows.items()}}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
