"""Tuning benchmark: the tracker with a network's labels on tuning seeds, one configuration against another.

The network's labels of every frame are computed once per (weights, post-processing) and cached on
disk, so each configuration costs only the tracking; configurations are overlays of the pipeline's
config (``--set volumetric.confidence=true``, values as JSON, or a TOML/JSON file per ``--config``).
Tracking is not bit-reproducible (Open3D's parallel sums) and chaotic on sequences with poor
labels, so ``--repeats`` runs each configuration several times and the table gives the mean and
the spread. The seeds default to the tuning set 9600-9619 (the first six alone never took the
relocalisation paths that later sequences failed on), apart from the held-out seeds of
``benchmarks/generalisation.py`` (9400-9409), which stay untouched for the final figures.

    .venv/bin/python benchmarks/tuning.py                                  # the defaults, seeds 9600-9619
    .venv/bin/python benchmarks/tuning.py --style psf --first-seed 9610 --sequences 10
    .venv/bin/python benchmarks/tuning.py --set volumetric.confidence=true --repeats 2
    .venv/bin/python benchmarks/tuning.py --target phantom --first-seed 9650 --sequences 4
    .venv/bin/python benchmarks/tuning.py --weights runs/train/snapshots/step_003800.safetensors
    .venv/bin/python benchmarks/tuning.py --baseline-set tracking.structures.label_spacing_mm=2.0
    .venv/bin/python benchmarks/tuning.py --target phantom --first-seed 9650 --sequences 4 --true-part structures

``--true-part outline|structures`` replaces that part of the network's labels by the truth (the
simulator's labels, as the oracle segmenter gives them), to measure which part the errors come from.
``--label-figures N`` measures the labels themselves on every N-th frame (the outline's and the
structures' boundary distances to the truth, the structures' Dice, precision and recall), to set
beside the tracking.

``--baseline-set`` also runs a baseline configuration (the ``--config`` files with these values
instead of ``--set``'s), alternating with the configuration in every repeat, so that their times
(ms per frame of tracking and fusion) compare under the same load.

Prints one table (per sequence: ATE mm / deg of each repeat and configuration; the means and the
tracking time) and writes ``benchmarks/results/tuning.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from generalisation import CachedSegmenter, compact, end_to_end, test_set  # noqa: E402


def parse_overlay(items: list[str]) -> dict:
    """``["a.b=1", "c=true"]`` -> ``{"a": {"b": 1}, "c": True}`` (values as JSON, else strings)."""
    out: dict = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise SystemExit(f"tuning: --set wants KEY=VALUE, got {item!r}")
        try:
            parsed = json.loads(value)
        except ValueError:
            parsed = value
        node = out
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = parsed
    return out


def cached_labels(segmenter, path: Path, cache: Path) -> dict:
    """{frame: ``generalisation.compact`` result (probability float16, mask, structures, structure
    probability float16)} of ``segmenter`` on the sequence ``path``, read from ``cache`` (an .npz written once, then renamed)
    or computed and written (structures and their probability None without them; the probability
    None in caches written before it was kept)."""
    from echofusion.io.sequence import read_sequence

    if cache.is_file():
        z = np.load(cache, allow_pickle=False)
        return {i: (z[f"p{i}"], z[f"m{i}"], z[f"s{i}"] if f"s{i}" in z else None,
                    z[f"q{i}"] if f"q{i}" in z else None) for i in range(int(z["n"]))}
    seq = read_sequence(path)
    results, arrays = {}, {"n": np.array(len(seq))}
    for i in range(len(seq)):
        results[i] = probability, mask, structures, q = compact(segmenter.segment(seq.volume(i), frame_index=i))
        arrays[f"p{i}"], arrays[f"m{i}"] = probability, mask
        if structures is not None:
            arrays[f"s{i}"], arrays[f"q{i}"] = structures, q
    cache.parent.mkdir(parents=True, exist_ok=True)
    partial = cache.with_name(cache.name + ".partial.npz")
    np.savez_compressed(partial, **arrays)
    partial.rename(cache)
    return results


def with_true_part(labels: dict, path: Path, part: str) -> dict:
    """``labels`` ({frame: (probability, mask, structures, structure probability)}) with ``part``
    (``outline``: probability and mask; ``structures``, and their probability: the truth as 0 / 1)
    replaced by the truth of the sequence at ``path`` (the oracle's labels)."""
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.oracle import OracleSegmenter

    seq = read_sequence(path)
    oracle = OracleSegmenter(seq)
    if part == "structures" and not oracle.gives_structures:
        raise SystemExit(f"tuning: {path} has no structure labels for --true-part structures")
    out = {}
    for i, (probability, mask, structures, structure_probability) in labels.items():
        truth = oracle.segment(seq.volume(i), frame_index=i)
        if part == "outline":
            out[i] = (truth.probability.astype(np.float16), truth.mask, structures, structure_probability)
        else:
            q = None if truth.structures is None else truth.structures.astype(np.float16)
            out[i] = (probability, mask, truth.structures, q)
    return out


def _surface(mask: np.ndarray) -> np.ndarray:
    return mask & ~ndimage.binary_erosion(mask)


def _boundary_distances_vox(prediction: np.ndarray, truth: np.ndarray) -> np.ndarray | None:
    """Symmetric distances (voxels) between the surface voxels of two masks: each predicted one
    to the nearest true one and back; None when either mask is empty."""
    if not prediction.any() or not truth.any():
        return None
    to_truth = ndimage.distance_transform_edt(~_surface(truth))
    to_prediction = ndimage.distance_transform_edt(~_surface(prediction))
    return np.concatenate([to_truth[_surface(prediction)], to_prediction[_surface(truth)]])


def label_figures(labels: dict, path: Path, every: int) -> dict:
    """How far the cached labels of the sequence at ``path`` lie from its truth (the oracle's), on
    every ``every``-th frame: the outline's and the structures' symmetric surface-voxel distances
    (voxels of the sequence's grid: mm at 1 mm) and the structures' Dice, precision and recall."""
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.oracle import OracleSegmenter

    seq = read_sequence(path)
    oracle = OracleSegmenter(seq)
    outline, structures, counts = [], [], np.zeros(3)
    for i in sorted(labels)[::every]:
        _, mask, predicted, _ = labels[i]
        truth = oracle.segment(seq.volume(i), frame_index=i)
        d = _boundary_distances_vox(mask > 0, truth.mask > 0)
        if d is not None:
            outline.append(d)
        if predicted is None or truth.structures is None:
            continue
        p, t = predicted > 0, truth.structures > 0
        counts += [(p & t).sum(), (p & ~t).sum(), (~p & t).sum()]
        d = _boundary_distances_vox(p, t)
        if d is not None:
            structures.append(d)
    out = {"frames_every": every}
    for name, parts in (("outline", outline), ("structures", structures)):
        if parts:
            d = np.concatenate(parts)
            out[f"{name}_boundary_mean_vox"], out[f"{name}_boundary_p90_vox"] = float(d.mean()), float(np.percentile(d, 90))
    if counts.any():
        tp, fp, fn = counts
        out.update(structures_dice=float(2 * tp / (2 * tp + fp + fn)), structures_precision=float(tp / max(tp + fp, 1)),
                   structures_recall=float(tp / max(tp + fn, 1)))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "tuning"), help="where the tuning sets live")
    ap.add_argument("--target", default="fetal-head", choices=["fetal-head", "phantom"])
    ap.add_argument("--sequences", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=9600)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--absent-frames", type=int, default=2)
    ap.add_argument("--style", default="beam")
    ap.add_argument("--weights", default=None, help="default: the shipped weights for --target")
    ap.add_argument("--postprocess", default=None, help="mask post-processing (default: the segmenter's)")
    ap.add_argument("--flips", type=int, default=None, help="test-time flips of the segmenter (0-3; default: its default)")
    ap.add_argument("--config", action="append", default=[], help="TOML/JSON overlay of the pipeline config")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="one config value (JSON)")
    ap.add_argument("--baseline-set", action="append", default=None, metavar="KEY=VALUE",
                    help="also run a baseline: the --config files with these values (JSON) instead of --set's")
    ap.add_argument("--repeats", type=int, default=1, help="runs of each sequence (tracking is not bit-reproducible)")
    ap.add_argument("--true-part", choices=["outline", "structures"], default=None,
                    help="replace this part of the network's labels by the truth (the oracle's)")
    ap.add_argument("--label-figures", type=int, default=0, metavar="EVERY",
                    help="also measure the labels against the truth on every EVERY-th frame (boundary distances, "
                         "the structures' Dice, precision and recall); 0: not")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "tuning.json"))
    args = ap.parse_args()

    import open3d as o3d

    from echofusion.config import load_config, overlay
    from echofusion.pipeline import PipelineConfig
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.quantize import int8_paths
    from echofusion.segment.weights import file_sha256, weights_file

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    config = PipelineConfig(progress=False, report=False, write_segmentations=False)
    for path in args.config:
        config = load_config(config, path)
    values = parse_overlay(args.set)
    configs = {"configuration": overlay(config, values, where="--set")}
    baseline_values = None
    if args.baseline_set is not None:
        baseline_values = parse_overlay(args.baseline_set)
        configs["baseline"] = overlay(config, baseline_values, where="--baseline-set")
    segmenter = load_segmenter(args.weights, target=args.target, flips=args.flips, postprocess=args.postprocess)
    weights = weights_file(args.weights, args.target)
    key = file_sha256(weights)[:12] + f"_{segmenter.postprocess}_{segmenter.backend}"
    key += f"_flips{segmenter.flips}" if segmenter.flips else ""
    if segmenter.backend == "openvino-int8":            # the INT8 model is remade without the weights changing
        key += "_ir" + file_sha256(int8_paths(weights)[1])[:8]
    data = Path(args.data)
    sequences = test_set(data, args.style, "randomised", args.sequences, args.frames, args.first_seed,
                         args.absent_frames, preset=args.target)
    t0 = time.perf_counter()
    labels = {p: cached_labels(segmenter, p, data / "labels" / key / f"{p.name}.npz") for p in sequences}
    if args.true_part:
        labels = {p: with_true_part(labels[p], p, args.true_part) for p in sequences}
    print(f"tuning: labels of {len(sequences)} sequences ready ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    figures = {}
    if args.label_figures:
        figures = {p.name: label_figures(labels[p], p, args.label_figures) for p in sequences}
        for name, row in figures.items():
            print(f"tuning: labels of {name}: " + ", ".join(f"{k} {v:.3g}" for k, v in row.items()), file=sys.stderr)
        keys = sorted({k for row in figures.values() for k in row} - {"frames_every"})
        figures["mean over sequences"] = {k: float(np.mean([r[k] for r in figures.values() if k in r])) for k in keys}
        print("tuning: labels, mean over sequences: " + ", ".join(
            f"{k} {v:.3g}" for k, v in figures["mean over sequences"].items()), file=sys.stderr)
    runs = {name: [] for name in configs}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeats):
            for name, cfg in configs.items():
                runs[name].append(end_to_end(sequences, lambda p, s: CachedSegmenter(labels[p]), Path(tmp),
                                             f"{name}{k}", config=cfg))
                print(f"tuning: repeat {k + 1}/{args.repeats}, {name}: ATE {runs[name][-1]['ate_mm']:.2f} mm / "
                      f"{runs[name][-1]['ate_deg']:.2f} deg", file=sys.stderr, flush=True)
    columns = [(name, k) for name in configs for k in range(args.repeats)]
    print("| sequence | " + " | ".join(f"{name} {k + 1} mm / deg" for name, k in columns) + " |")
    print("|---" * (len(columns) + 1) + "|")
    for i, path in enumerate(sequences):
        cells = [f"{runs[n][k]['per_sequence'][i]['ate_mm']:.2f} / {runs[n][k]['per_sequence'][i]['ate_deg']:.2f}"
                 for n, k in columns]
        print(f"| {path.name} | " + " | ".join(cells) + " |")
    print("| mean | " + " | ".join(f"{runs[n][k]['ate_mm']:.2f} / {runs[n][k]['ate_deg']:.2f}" for n, k in columns) + " |")
    print("| ms per frame, tracking and fusion | " + " | ".join(f"{runs[n][k]['tracking_ms']:.0f}" for n, k in columns) + " |")
    for name in configs:
        means = np.array([[r["ate_mm"], r["ate_deg"], r["tracking_ms"]] for r in runs[name]])
        print(f"\n{name}: mean over repeats {means[:, 0].mean():.2f} mm / {means[:, 1].mean():.2f} deg, "
              f"spread {np.ptp(means[:, 0]):.2f} mm / {np.ptp(means[:, 1]):.2f} deg, "
              f"tracking and fusion {means[:, 2].mean():.0f} ms per frame")
    doc = {"benchmark": "tuning", "args": vars(args), "weights": str(weights), "labels_key": key,
           "overlay": values, "true_part": args.true_part, "label_figures": figures, "runs": runs["configuration"], "baseline_overlay": baseline_values,
           "baseline_runs": runs.get("baseline"), "machine": f"{platform.processor() or platform.machine()}, "
           f"{os.cpu_count()} cores", "seconds": time.perf_counter() - t0}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
