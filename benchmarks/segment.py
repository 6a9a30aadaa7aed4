"""Inference speed of the tissue discriminator: torch vs OpenVINO (f32), and OpenVINO f32 vs INT8.

    .venv/bin/python benchmarks/segment.py [--sizes 64 128] [--repeats 5] [--weights W] [--heldout SEQ]

Whole-volume inference of the shipped fetal-head weights (or W) on volumes of N^3 voxels at 1 mm
(the simulator's grid, what the pipeline passes): resampling to the network's training spacing,
normalisation, padding, forward, softmax, resampling back, threshold — all of ``segment()``. Prints a
table and writes it to benchmarks/results/segment.json. Goal: <= 150 ms per 128^3 on the fast path.

Then OpenVINO at f32 and INT8 (the quantized IR beside the weights, ``echofusion quantize``) on the
frames of a held-out simulated sequence (SEQ; default runs/generalisation/beam_randomised_9400_40,
simulated into a temporary folder from seed 9400 when absent): ms per volume (median over the
frames and repeats) and the Dice of the INT8 masks against the f32 masks (the head; and the
internal structures, for a network that has them), every 5th frame showing the head.

Then the INT8 model's graph: the transposed convolutions kept (as OpenVINO runs them: f32) against
the shipped form, rewritten as convolutions and voxel shuffles, both quantized in the run: forward ms
and the ratio.

An AVX2-only machine can be approximated on a newer one by capping the instruction sets that
oneDNN and OpenVINO's kernels dispatch to, set before the process starts (recorded in the JSON's
``meta.max_cpu_isa``)::

    ONEDNN_MAX_CPU_ISA=AVX2 OV_CPU_MAX_ISA=AVX2 .venv/bin/python benchmarks/segment.py --out benchmarks/results/segment_avx2cap.json

Last, the test-time flips (``--flips`` of ``run`` and ``segment``, 0-3: 1, 2, 4 or 8 forward
passes) with the default precision on the same frames: ms per ``segment()`` and the Dice of the
head and of the structures against the sequence's true labels.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from echofusion.evaluate.segmentation import dice  # noqa: E402
from echofusion.io.atomic import write_text  # noqa: E402
from echofusion.io.volume import Volume  # noqa: E402
from echofusion.segment.inference import TTA_LEVELS, load_segmenter, prepare_input  # noqa: E402

ISA_CAPS = ("ONEDNN_MAX_CPU_ISA", "OV_CPU_MAX_ISA")     # environment variables that cap the kernels' ISA
RESULTS = Path(__file__).resolve().parent / "results" / "segment.json"


def time_segmenter(seg, volume, repeats: int) -> dict:
    return time_call(seg.segment, volume, repeats)


def time_call(call, argument, repeats: int) -> dict:
    """Median and minimum ms of ``call(argument)`` over ``repeats`` calls after one warm-up call
    (OpenVINO compiles for the shape there)."""
    call(argument)
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        call(argument)
        times.append(1000.0 * (time.perf_counter() - t))
    return {"median_ms": float(np.median(times)), "min_ms": float(np.min(times))}


def heldout_frames(path: Path | None, every: int = 5, truth: bool = False) -> list:
    """Every ``every``-th frame showing the head of the held-out sequence ``path`` (simulated from
    seed 9400, beam style, randomised appearance, when absent); with ``truth``, (volume, label,
    structure label or None) triples of (Z, Y, X) arrays but the volume."""
    import tempfile

    from echofusion.io.sequence import read_sequence
    from echofusion.simulate import SimulationConfig, simulate_sequence

    if path is None or not (path / "sequence.json").is_file():
        path = Path(tempfile.mkdtemp(prefix="segment-bench-")) / "beam_randomised_9400_40"
        simulate_sequence(SimulationConfig(frames=40, seed=9400, style="beam", appearance="randomised"), path,
                          progress=False)
    seq = read_sequence(path)
    chosen = [i for i, f in enumerate(seq.frames) if i % every == 0 and f.extra.get("target_visible", True)]
    if not truth:
        return [seq.volume(i) for i in chosen]
    structures = [seq.extra_volume(i, "structure_label") for i in chosen]
    return [(seq.volume(i), seq.label(i).array > 0, None if s is None else s.array > 0)
            for i, s in zip(chosen, structures)]


def precision_rows(weights, frames: list, repeats: int) -> list[dict]:
    """OpenVINO f32 and INT8 on ``frames``: median ms of the network's forward pass (the runner on
    the prepared input) and of the whole ``segment()``, and the Dice of the INT8 masks to f32's."""
    segmenters = {p: load_segmenter(weights, backend="openvino", precision=p) for p in ("f32", "int8")}
    timing = {p: {"forward": [], "segment": []} for p in segmenters}
    head, structures = [], []
    for volume in frames:
        results = {}
        for name, seg in segmenters.items():
            x = prepare_input(volume, seg.info)[0]
            timing[name]["forward"].append(time_call(seg.runner, x, repeats)["median_ms"])
            timing[name]["segment"].append(time_segmenter(seg, volume, repeats)["median_ms"])
            results[name] = seg.segment(volume)
        head.append(dice(results["f32"].mask, results["int8"].mask))
        if results["f32"].structures is not None:
            structures.append(dice(results["f32"].structures, results["int8"].structures))
    rows = []
    for name in segmenters:
        row = {"precision": name, "backend": segmenters[name].backend, "frames": len(frames),
               **{f"{k}_ms": round(float(np.median(v)), 1) for k, v in timing[name].items()}}
        if name == "int8":
            row["dice_head_vs_f32"] = [round(float(np.min(head)), 4), round(float(np.mean(head)), 4)]
            if structures:
                row["dice_structures_vs_f32"] = [round(float(np.min(structures)), 4),
                                                 round(float(np.mean(structures)), 4)]
        rows.append(row)
    return rows


def graph_rows(weights, frames: list, repeats: int) -> list[dict]:
    """The INT8 model with the transposed convolutions kept (OpenVINO runs them in f32) against the
    shipped form, rewritten as convolutions and voxel shuffles (``segment/voxel_shuffle.py``): both
    quantized here from the same weights, calibrated on the same first 4 of ``frames``, then timed
    frame by frame one after the other (median ms of the forward pass) and their raw masks
    (probability >= 0.5) compared with f32's."""
    from echofusion.segment.inference import OpenVINORunner
    from echofusion.segment.quantize import quantized_model
    from echofusion.segment.weights import load_network, weights_file

    f32 = load_segmenter(weights, backend="openvino", precision="f32")
    net, info = load_network(weights_file(weights, f32.info.target))
    inputs = [prepare_input(volume, info)[0] for volume in frames]
    runners = {name: OpenVINORunner(model=quantized_model(net, info, inputs[:4], voxel_shuffle=shuffle), name=name)
               for name, shuffle in (("transposed convolutions", False), ("voxel shuffle", True))}
    timing = {name: [] for name in runners}
    agree = {name: [] for name in runners}
    for x in inputs:
        reference = f32.runner(x)[0] >= 0.5
        for name, runner in runners.items():
            timing[name].append(time_call(runner, x, repeats)["median_ms"])
            agree[name].append(dice(runner(x)[0] >= 0.5, reference))
    base = float(np.median(timing["transposed convolutions"]))
    return [{"int8_graph": name, "frames": len(inputs), "forward_ms": round(float(np.median(timing[name])), 1),
             "speedup": round(base / float(np.median(timing[name])), 2),
             "dice_head_vs_f32": [round(float(np.min(agree[name])), 4), round(float(np.mean(agree[name])), 4)]}
            for name in runners]


def flip_rows(weights, frames: list, repeats: int) -> list[dict]:
    """Each test-time flip level on ``frames`` ((volume, label, structures) triples): median ms of
    ``segment()`` and the mean Dice of the head and the structures against the truth."""
    rows = []
    for level in TTA_LEVELS:
        seg = load_segmenter(weights, flips=level)
        ms, head, structures = [], [], []
        for volume, label, truth in frames:
            ms.append(time_segmenter(seg, volume, repeats)["median_ms"])
            result = seg.segment(volume)
            head.append(dice(result.mask > 0, label))
            if truth is not None and result.structures is not None:
                structures.append(dice(result.structures > 0, truth))
        rows.append({"flips": level, "forward_passes": 2 ** level, "backend": seg.backend, "frames": len(frames),
                     "segment_ms": round(float(np.median(ms)), 1), "dice_head": round(float(np.mean(head)), 4),
                     "dice_structures": round(float(np.mean(structures)), 4) if structures else None})
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[64, 128])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--weights", default=None)
    p.add_argument("--heldout", type=Path, default=Path(__file__).resolve().parents[1] / "runs" / "generalisation"
                   / "beam_randomised_9400_40", help="held-out sequence of the f32/INT8 comparison")
    p.add_argument("--out", type=Path, default=RESULTS, help="the JSON written (default benchmarks/results/segment.json)")
    args = p.parse_args(argv)
    import torch

    rng = np.random.default_rng(0)
    backends = {name: load_segmenter(args.weights, backend=name) for name in ("torch", "openvino")}
    rows = []
    for n in args.sizes:
        spacing = backends["torch"].info.spacing_mm
        vol = Volume(rng.integers(0, 255, (n, n, n), dtype=np.uint8), spacing_zyx_mm=(1.0, 1.0, 1.0))
        net_n = int(np.ceil(round(n / spacing) / 8) * 8)
        row = {"size": f"{n}^3", "network_input": f"{net_n}^3 at {spacing:g} mm"}
        for name, seg in backends.items():
            r = time_segmenter(seg, vol, args.repeats)
            row[f"{name}_ms"] = round(r["median_ms"], 1)
            row[f"{name}_min_ms"] = round(r["min_ms"], 1)
        row["speedup"] = round(row["torch_ms"] / row["openvino_ms"], 2)
        rows.append(row)
    meta = {"torch_threads": torch.get_num_threads(), "cpu_count": os.cpu_count(), "repeats": args.repeats,
            "load_average": os.getloadavg()[0], "goal_ms_128": 150.0, "openvino_precision": "f32",
            "max_cpu_isa": {k: os.environ.get(k) for k in ISA_CAPS}}
    print(f"{'size (1 mm)':>11} {'network input':>18} {'torch ms':>10} {'OpenVINO ms':>12} {'speed-up':>9}")
    for r in rows:
        print(f"{r['size']:>11} {r['network_input']:>18} {r['torch_ms']:>10.1f} {r['openvino_ms']:>12.1f} "
              f"{r['speedup']:>9.2f}")
    print(f"(median of {args.repeats}; {meta['torch_threads']} torch threads, load average {meta['load_average']:.1f})")
    frames = heldout_frames(args.heldout)
    precision = precision_rows(args.weights, frames, args.repeats)
    meta["load_average_after"] = os.getloadavg()[0]
    print(f"\n{'OpenVINO':>9} {'forward ms':>11} {'segment() ms':>13} {'Dice head vs f32 (min, mean)':>30} "
          f"{'structures (min, mean)':>24}")
    for r in precision:
        print(f"{r['precision']:>9} {r['forward_ms']:>11.1f} {r['segment_ms']:>13.1f} "
              f"{str(r.get('dice_head_vs_f32', '-')):>30} "
              f"{str(r.get('dice_structures_vs_f32', '-')):>24}")
    print(f"({len(frames)} held-out frames {frames[0].shape}; load average {meta['load_average_after']:.1f})")
    graphs = graph_rows(args.weights, frames, args.repeats)
    meta["load_average_after_graphs"] = os.getloadavg()[0]
    print(f"\n{'INT8 graph':>24} {'forward ms':>11} {'speed-up':>9} {'raw head masks vs f32 (min, mean)':>35}")
    for r in graphs:
        print(f"{r['int8_graph']:>24} {r['forward_ms']:>11.1f} {r['speedup']:>9.2f} {str(r['dice_head_vs_f32']):>35}")
    print(f"(both quantized here on the first 4 frames; load average {meta['load_average_after_graphs']:.1f})")
    flips = flip_rows(args.weights, heldout_frames(args.heldout, truth=True), args.repeats)
    meta["load_average_after_flips"] = os.getloadavg()[0]
    print(f"\n{'flips':>5} {'passes':>7} {'backend':>14} {'segment() ms':>13} {'Dice head':>10} {'Dice structures':>16}")
    for r in flips:
        print(f"{r['flips']:>5} {r['forward_passes']:>7} {r['backend']:>14} {r['segment_ms']:>13.1f} "
              f"{r['dice_head']:>10.4f} {str(r['dice_structures'] if r['dice_structures'] is not None else '-'):>16}")
    print(f"(the same frames against their true labels; load average {meta['load_average_after_flips']:.1f})")
    write_text(args.out, json.dumps({"rows": rows, "precision_rows": precision, "graph_rows": graphs,
                                     "flip_rows": flips, "meta": meta}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
