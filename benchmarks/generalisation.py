"""Generalisation benchmark: the shipped tissue discriminator on worlds it was not trained on.

Test sets are simulated on held-out seeds (never used in training) in each image-formation style:
``beam`` (the style the network was trained on, with the randomised appearance family) and ``psf``
(the second, separately written image-formation model: cross-style). For each set:

* segmentation: Dice against the full labels (frames showing the head); symmetric sub-voxel
  distances (median and 90th percentile, mm) between the network's 0.5 iso-surface and the true
  head surface (the simulator's ``target_surface.ply`` at the ground-truth pose) on the
  probe-facing side, the flanks and the far side (``segment.accuracy.surface_distances_by_side``;
  the sector's cut excluded); the predicted foreground on frames without the head (fraction of the
  volume); the Dice of the internal structures (falx, choroid plexus, ventricles, eyes) for a
  network with a structure class, against the simulator's ``structure_labels/`` (added to test
  sets written before the simulator had them);
* the five intensity encodings (uint8, 12-bit uint16, int16 with an offset and a constant outside,
  float32 in [0, 1] and in [0, 255]) of the in-style frames: Dice against the truth and the lowest
  Dice against the uint8 labels;
* blanked: up to ``--blanked-frames`` in-style frames with everything farther than 0, 3 and 8 mm
  from the true head set to 0 (some public fetal-head volumes come blanked by hand so), Dice;
* end to end: ``echofusion run`` (the pipeline) with the network, and with the oracle labels beside
  it: ATE (mm / deg, Umeyama-aligned as evo, and aligned at the first frame as evo's
  ``--align_origin``, in which a constant offset taken half way cannot hide), losses per 100
  frames where the head is in view (a loss at a frame without the head, the probe turned away, is
  not counted), the visible frames localised in the main model (a loss counts once however many
  frames stay lost after it; this shows them), longest run.
* the phantom (``--phantom-sequences``, held-out seeds from 9500, the beam style): the same
  figures with the shipped phantom network, and its oracle row.

    .venv/bin/python benchmarks/generalisation.py                         # 10 x 40 frames per style
    .venv/bin/python benchmarks/generalisation.py --sequences 2 --frames 12 --no-oracle   # quick
    .venv/bin/python benchmarks/generalisation.py --sequences 0 --out benchmarks/results/generalisation_phantom.json
                                                                          # the phantom rows alone

Prints one table and writes ``benchmarks/results/generalisation.json``.
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from echofusion.pipeline.stages import TRACKER_STAGES  # noqa: E402

GOALS = {"dice_in_style": 0.95, "dice_cross_style": 0.93, "boundary_p90_mm": 1.0, "absent_foreground": 0.01,
         "encoding_dice": 0.99, "ate_in_style": (1.0, 1.0), "ate_cross_style": (2.0, 2.0), "losses_per_100": 1.0}
VISIBLE_VOXELS = 2000       # a frame shows the head when its true label holds at least this many voxels


def test_set(folder: Path, style: str, appearance: str, sequences: int, frames: int, first_seed: int,
             absent: int, preset: str = "fetal-head") -> list[Path]:
    """The held-out sequences of one style and simulator preset (simulated once, then reused)."""
    from echofusion.simulate import SimulationConfig, simulate_sequence

    paths = []
    for k in range(sequences):
        seed = first_seed + k
        name = f"{style}_{appearance}_{seed}_{frames}"
        out = folder / (name if preset == "fetal-head" else f"{preset}_{name}")
        cfg = SimulationConfig(preset=preset, frames=frames, seed=seed, style=style, appearance=appearance,
                               absent_frames=absent, probe="curvilinear" if k % 3 == 2 else "pyramid")
        if not (out / "sequence.json").is_file():
            simulate_sequence(cfg, out, overwrite=True, progress=False)
        add_structure_labels(out, cfg)
        paths.append(out)
    return paths


def add_structure_labels(folder: Path, cfg) -> None:
    """Give a test sequence written before the simulator had structure labels its
    ``structure_labels/`` (the same labels, computed without forming the images again)."""
    from echofusion.io.atomic import write_text
    from echofusion.io.volume import write_volume
    from echofusion.simulate.simulator import build_scene, structure_labels_of_scene

    doc = json.loads((folder / "sequence.json").read_text())
    if all("structure_label" in f for f in doc["frames"]):
        return
    (folder / "structure_labels").mkdir(exist_ok=True)
    for i, label in structure_labels_of_scene(build_scene(cfg)):
        write_volume(label, folder / "structure_labels" / f"{i:04d}.nii.gz")
    for f in doc["frames"]:
        f["structure_label"] = f"structure_labels/{f['index']:04d}.nii.gz"
    write_text(folder / "sequence.json", json.dumps(doc, indent=1))


def compact(result) -> tuple:
    """A ``SegmentationResult`` as the label caches keep it (:class:`CachedSegmenter`,
    ``tuning.cached_labels``): (float16 probability, uint8 mask, uint8 structures or None, float16
    structure probability or None)."""
    q = result.structure_probability
    return (result.probability.astype(np.float16), result.mask, result.structures,
            None if q is None else q.astype(np.float16))


class CachedSegmenter:
    """A segmenter's results per frame index, computed once and reused by the pipeline, each as
    :func:`compact` keeps it."""

    def __init__(self, results: dict):
        self.results = results

    def segment(self, volume, frame_index=None):
        from echofusion.segment.base import SegmentationResult

        probability, mask, structures, structure_probability = self.results[frame_index]
        return SegmentationResult(probability=probability.astype(np.float32), mask=mask, structures=structures,
                                  structure_probability=None if structure_probability is None
                                  else structure_probability.astype(np.float32))


def segmentation_figures(segmenter, sequences) -> tuple[dict, dict]:
    """Dice, surface distances per side and foreground on frames without the head, over every frame
    of ``sequences``; returns (figures, {sequence path: {frame: :func:`compact` result}}) for
    :class:`CachedSegmenter`."""
    from echofusion.evaluate.segmentation import dice
    from echofusion.geometry import se3
    from echofusion.io.mesh import read_mesh
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.accuracy import SIDES, surface_distances_by_side
    from echofusion.segment.intensity import sector_mask

    dices, empty, sides, structure_dices = [], [], {s: [] for s in SIDES}, []
    cache, seconds, n = {}, 0.0, 0
    for path in sequences:
        seq = read_sequence(path)
        surface_v, surface_t = read_mesh(seq.file(seq.meta["target_surface"]))
        cache[path] = {}
        for i in range(len(seq)):
            volume, truth = seq.volume(i), seq.label(i).array > 0
            t = time.perf_counter()
            result = segmenter.segment(volume, frame_index=i)
            seconds += time.perf_counter() - t
            n += 1
            cache[path][i] = compact(result)
            pred = result.mask > 0
            inner = seq.extra_volume(i, "structure_label")
            if result.structures is not None and inner is not None and inner.array.any():
                structure_dices.append(dice(result.structures > 0, inner.array > 0))
            T_target_from_volume = seq.groundtruth_pose(i)
            if truth.sum() < VISIBLE_VOXELS or T_target_from_volume is None:
                if not truth.any():
                    empty.append(float(pred.mean()))
                continue
            dices.append(dice(pred, truth))
            true_v = se3.apply(se3.invert(T_target_from_volume), surface_v)
            d = surface_distances_by_side(result.probability, volume, true_v, surface_t, seq.probe.apex_mm,
                                          inside=sector_mask(volume.array))
            for s in SIDES:
                sides[s].append(d[s])
    out = {"frames": n, "visible_frames": len(dices), "absent_frames": len(empty),
           "dice_mean": float(np.mean(dices)) if dices else None,
           "dice_min": float(np.min(dices)) if dices else None,
           "absent_foreground_mean": float(np.mean(empty)) if empty else None,
           "absent_foreground_max": float(np.max(empty)) if empty else None,
           "structure_dice_mean": float(np.mean(structure_dices)) if structure_dices else None,
           "segment_ms": 1000.0 * seconds / max(n, 1)}
    for s in SIDES:
        d = np.concatenate(sides[s]) if sides[s] else np.zeros(0)
        out[f"{s}_median_mm"] = float(np.median(d)) if d.size else None
        out[f"{s}_p90_mm"] = float(np.percentile(d, 90)) if d.size else None
    return out, cache


def frames_showing_head(sequences, max_frames: int, min_voxels: int = 20000) -> list:
    """Up to ``max_frames`` (volume, true mask) pairs of frames whose label holds at least
    ``min_voxels``, spread over the sequences: at most ceil(max_frames / sequences) from each, evenly
    spaced among its frames that qualify."""
    from echofusion.io.sequence import read_sequence

    if max_frames <= 0 or not sequences:
        return []
    quota = -(-max_frames // len(sequences))
    out = []
    for path in sequences:
        seq = read_sequence(path)
        masks = {i: seq.label(i).array > 0 for i in range(len(seq))}
        visible = [i for i, m in masks.items() if m.sum() >= min_voxels]
        picks = [visible[int(k)] for k in np.linspace(0, len(visible) - 1, min(quota, len(visible)))] if visible else []
        for i in picks[:max_frames - len(out)]:
            out.append((seq.volume(i), masks[i]))
        if len(out) >= max_frames:
            break
    return out


def encoding_figures(segmenter, sequences, max_frames: int) -> dict:
    """The five encodings of up to ``max_frames`` frames showing the head (:func:`frames_showing_head`)."""
    from echofusion.evaluate.segmentation import dice
    from echofusion.io.volume import Volume
    from echofusion.segment.intensity import encodings

    per = {}
    between = []
    frames = frames_showing_head(sequences, max_frames)
    for vol, truth in frames:
        masks = {name: segmenter.segment(Volume(enc, vol.spacing_zyx_mm, vol.origin_xyz_mm, vol.direction)).mask
                 for name, enc in encodings(vol.array).items()}
        for name, m in masks.items():
            per.setdefault(name, []).append(dice(m, truth))
            between.append(dice(m, masks["uint8"]))
    return {"frames": len(frames), "dice_vs_truth": {k: float(np.mean(v)) for k, v in per.items()},
            "min_dice_between_encodings": float(np.min(between)) if between else None}


BLANK_MARGINS_MM = (0.0, 3.0, 8.0)


def blanked_figures(segmenter, sequences, max_frames: int, margins_mm=BLANK_MARGINS_MM) -> dict:
    """Up to ``max_frames`` frames showing the head (:func:`frames_showing_head`) with everything
    farther than each margin (mm) from the true head set to 0, as some public fetal-head volumes come
    (their authors blanked all but the head by hand): the sector's fan is gone, the head's own
    outline may be the data's edge.
    Returns {"frames", "dice_vs_truth": {margin: mean}, "min_dice": {margin: lowest}}."""
    from scipy import ndimage

    from echofusion.evaluate.segmentation import dice

    per = {f"{m:g} mm": [] for m in margins_mm}
    frames = frames_showing_head(sequences, max_frames)
    for vol, truth in frames:
        outside_mm = ndimage.distance_transform_edt(~truth, sampling=vol.spacing_zyx_mm)
        for m in margins_mm:
            blanked = np.where(outside_mm <= m, vol.array, 0).astype(vol.array.dtype)
            per[f"{m:g} mm"].append(dice(segmenter.segment(vol.with_array(blanked)).mask, truth))
    return {"frames": len(frames), "dice_vs_truth": {k: float(np.mean(v)) for k, v in per.items() if v},
            "min_dice": {k: float(np.min(v)) for k, v in per.items() if v}}


# the pipeline's stages that tracking and fusion take (``metrics.json`` seconds_per_frame): the label
# observation and the tracker's own (raycast, ICP, label alignment and fusion, TSDF, relocalisation)
TRACKING_STAGES = ("label",) + TRACKER_STAGES


def end_to_end(sequences, make_segmenter, folder: Path, name: str = "network", config=None) -> dict:
    """The pipeline on every sequence (``config``: a ``PipelineConfig``, default the defaults without
    progress, report and segmentation files); ATE, losses per 100 visible frames, longest run, ms per
    frame of tracking and fusion (:data:`TRACKING_STAGES`; means)."""
    from echofusion.evaluate.run import evaluate_run, visible_indices
    from echofusion.io.sequence import read_sequence
    from echofusion.pipeline import PipelineConfig, run_pipeline

    rows = []
    for path in sequences:
        seq = read_sequence(path)
        out = folder / f"run_{name}_{Path(path).name}"      # the network's and the oracle's runs apart
        cfg = config or PipelineConfig(progress=False, report=False, write_segmentations=False)
        t = time.perf_counter()
        metrics = run_pipeline(seq, out, cfg, make_segmenter(path, seq))
        ev = evaluate_run(seq, out)
        per_frame = metrics["seconds_per_frame"]
        visible = max(len(visible_indices(seq)), 1)
        rows.append({"sequence": Path(path).name, "ate_mm": ev["ate_rmse_mm"], "ate_deg": ev["ate_rmse_deg"],
                     "ate_origin_mm": ev["ate_origin_rmse_mm"], "ate_origin_deg": ev["ate_origin_rmse_deg"],
                     "losses": ev["tracking_losses_in_view"],
                     "losses_per_100": ev["losses_in_view_per_100_visible_frames"],
                     "longest_run": ev["longest_tracked_run"], "visible_frames": visible,
                     "localised_in_view": ev["fraction_localised_in_main_model"],
                     "surface_mm": ev.get("surface_error_mm"), "seconds": time.perf_counter() - t,
                     "tracking_ms": 1000.0 * sum(per_frame.get(s, 0.0) for s in TRACKING_STAGES)})
        print(f"generalisation: {name} {Path(path).name}: ATE {ev['ate_rmse_mm']:.2f} mm / {ev['ate_rmse_deg']:.2f} deg",
              file=sys.stderr, flush=True)
    def mean(key):
        v = [r[key] for r in rows if r[key] is not None]
        return float(np.mean(v)) if v else None
    return {"ate_mm": mean("ate_mm"), "ate_deg": mean("ate_deg"), "ate_origin_mm": mean("ate_origin_mm"),
            "ate_origin_deg": mean("ate_origin_deg"), "ate_deg_worst":
            max((r["ate_deg"] for r in rows if r["ate_deg"] is not None), default=None),
            "losses_per_100": mean("losses_per_100"), "longest_run": mean("longest_run"),
            "localised_in_view": mean("localised_in_view"),
            "visible_frames": mean("visible_frames"), "surface_mm": mean("surface_mm"),
            "tracking_ms": mean("tracking_ms"), "per_sequence": rows}


def set_rows(segmenter, sequences, row: dict, oracle_row: str, folder: Path, args, name: str = "") -> list[dict]:
    """``row`` (its name and kind) with the segmentation figures of ``segmenter`` on ``sequences``
    and, unless ``--no-end-to-end``, the pipeline with its labels; then the oracle's row named
    ``oracle_row`` (unless ``--no-oracle``). ``name`` keeps the run folders apart."""
    from echofusion.segment.oracle import OracleSegmenter

    label = row.get("target", row["style"])
    row["segmentation"], results = segmentation_figures(segmenter, sequences)
    print(f"generalisation: {label}: Dice {row['segmentation']['dice_mean']:.3f}", file=sys.stderr, flush=True)
    rows = [row]
    if args.no_end_to_end:
        return rows
    row["end_to_end"] = end_to_end(sequences, lambda p, s, r=results: CachedSegmenter(r[p]), folder, name or "network")
    print(f"generalisation: {label}: ATE {row['end_to_end']['ate_mm']:.2f} mm / "
          f"{row['end_to_end']['ate_deg']:.2f} deg", file=sys.stderr, flush=True)
    results = None                             # the cached labels of a set hold a few GB
    if not args.no_oracle:
        rows.append({"row": oracle_row, "style": row["style"], "kind": "oracle",
                     **({"target": row["target"]} if "target" in row else {}),
                     "end_to_end": end_to_end(sequences, lambda p, s: OracleSegmenter(s), folder,
                                              f"{name}_oracle" if name else "oracle")})
    return rows


def _fmt(x, spec=".2f"):
    return "-" if x is None else format(x, spec)


def print_table(rows: list[dict]) -> None:
    head = ("| row | Dice | structures Dice | probe-facing med / p90 mm | flanks med / p90 mm | far side med / p90 mm | "
            "fg without head | ATE mm / deg | ATE at first frame mm / deg | losses / 100 | visible frames localised | longest run |")
    print(head)
    print("|---" * (head.count("|") - 1) + "|")
    for r in rows:
        s, e = r.get("segmentation") or {}, r.get("end_to_end") or {}
        sides = " | ".join(f"{_fmt(s.get(f'{k}_median_mm'))} / {_fmt(s.get(f'{k}_p90_mm'))}"
                           for k in ("probe_facing", "flanks", "far_side")) if s else "- | - | -"
        fg = "-" if s.get("absent_foreground_mean") is None else f"{100 * s['absent_foreground_mean']:.2f}%"
        run = f"{_fmt(e.get('ate_mm'))} / {_fmt(e.get('ate_deg'))}" if e else "-"
        origin = f"{_fmt(e.get('ate_origin_mm'))} / {_fmt(e.get('ate_origin_deg'))}" if e else "-"
        localised = "-" if e.get("localised_in_view") is None else f"{100 * e['localised_in_view']:.1f}%"
        print(f"| {r['row']} | {_fmt(s.get('dice_mean'), '.3f')} | {_fmt(s.get('structure_dice_mean'), '.3f')} | "
              f"{sides} | {fg} | {run} | {origin} | "
              f"{_fmt(e.get('losses_per_100'), '.1f')} | {localised} | {_fmt(e.get('longest_run'), '.1f')} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "generalisation"), help="where the test sets live")
    ap.add_argument("--sequences", type=int, default=10)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--first-seed", type=int, default=9400, help="held-out seeds start here (training uses seeds below 3000, tuning 9600-9699)")
    ap.add_argument("--absent-frames", type=int, default=2)
    ap.add_argument("--styles", nargs="+", default=["beam", "psf"])
    ap.add_argument("--train-style", default="beam", help="the style the weights were trained on (row names)")
    ap.add_argument("--weights", default=None, help="default: the shipped fetal-head weights")
    ap.add_argument("--phantom-weights", default=None, help="default: the shipped phantom weights")
    ap.add_argument("--postprocess", default=None,
                    help="mask post-processing (none, largest, clean, parts, ball; default: each target's own)")
    ap.add_argument("--compare-postprocess", nargs="*", default=["none", "largest", "clean"],
                    help="other post-processing modes scored on the in-style set (segmentation only)")
    ap.add_argument("--flips", type=int, default=None, help="test-time flips of both networks (default: the shipped setting)")
    ap.add_argument("--encoding-frames", type=int, default=8)
    ap.add_argument("--blanked-frames", type=int, default=8,
                    help="in-style frames segmented with all but the head (and a margin) blanked (0: none)")
    ap.add_argument("--phantom-sequences", type=int, default=3,
                    help="held-out sequences of the phantom preset, tracked with the shipped phantom network (0: none)")
    ap.add_argument("--phantom-first-seed", type=int, default=9500)
    ap.add_argument("--no-end-to-end", action="store_true")
    ap.add_argument("--no-oracle", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "generalisation.json"))
    args = ap.parse_args()

    import open3d as o3d

    from echofusion.io.atomic import write_text
    from echofusion.segment.inference import load_segmenter

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

    # the code that runs is the code at the start (a commit made during the run is not in it)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    data = Path(args.data)
    data.mkdir(parents=True, exist_ok=True)
    segmenter = load_segmenter(args.weights, target="fetal-head", postprocess=args.postprocess, flips=args.flips)
    t0 = time.perf_counter()
    rows = []
    sets = {}
    enc = blank = None

    def save(complete: bool) -> None:
        """The document so far (``complete`` false until the end), written under a temporary name
        and renamed: a run cut off leaves the rows it finished."""
        doc = {"benchmark": "generalisation", "complete": complete,
               "machine": f"{platform.processor() or platform.machine()}, {__import__('os').cpu_count()} cores",
               "git_commit": commit, "args": vars(args), "weights": segmenter.info.training.get("data"),
               "flips": segmenter.flips, "postprocess": segmenter.postprocess, "goals": GOALS, "rows": rows, "encodings": enc,
               "blanked": blank,
               "seconds": time.perf_counter() - t0}
        write_text(args.out, json.dumps(doc, indent=1))

    for style in (args.styles if args.sequences > 0 else []):     # --sequences 0: the phantom alone
        t = time.perf_counter()
        sets[style] = test_set(data, style, "randomised", args.sequences, args.frames, args.first_seed,
                               args.absent_frames)
        print(f"generalisation: {style} test set ready ({time.perf_counter() - t:.0f} s)", file=sys.stderr, flush=True)
    phantom_set = []
    if args.phantom_sequences:
        t = time.perf_counter()
        phantom_set = test_set(data, args.train_style, "randomised", args.phantom_sequences, args.frames,
                               args.phantom_first_seed, args.absent_frames, preset="phantom")
        print(f"generalisation: phantom test set ready ({time.perf_counter() - t:.0f} s)", file=sys.stderr, flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for style, seqs in sets.items():
            kind = "in-style" if style == args.train_style else "cross-style"
            rows += set_rows(segmenter, seqs, {"row": f"{args.train_style} -> {style} ({kind})", "style": style,
                                               "kind": kind}, f"oracle labels, {style}", Path(tmp), args)
            save(False)
        if phantom_set:                        # the other target we ship weights for, with its own network
            phantom = load_segmenter(args.phantom_weights, target="phantom", postprocess=args.postprocess, flips=args.flips)
            rows += set_rows(phantom, phantom_set, {"row": f"phantom: {args.train_style} -> {args.train_style} (in-style)",
                                                    "style": args.train_style, "kind": "phantom", "target": "phantom"},
                             "oracle labels, phantom", Path(tmp), args, "phantom")
            save(False)
        in_style = sets.get(args.train_style) or next(iter(sets.values()), None)
        for mode in args.compare_postprocess if in_style else []:
            if mode == segmenter.postprocess:
                continue
            other = load_segmenter(args.weights, target="fetal-head", postprocess=mode, flips=args.flips)
            rows.append({"row": f"postprocess {mode}, {args.train_style}", "style": args.train_style,
                         "kind": "postprocess", "segmentation": segmentation_figures(other, in_style)[0]})
        enc = encoding_figures(segmenter, in_style, args.encoding_frames) if in_style else None
        blank = blanked_figures(segmenter, in_style, args.blanked_frames) if in_style and args.blanked_frames else None
    print_table(rows)
    save(True)
    if enc is not None:
        print(f"\nencodings ({enc['frames']} frames): Dice vs truth " +
              ", ".join(f"{k} {v:.3f}" for k, v in enc["dice_vs_truth"].items()) +
              f"; lowest Dice between encodings {_fmt(enc['min_dice_between_encodings'], '.4f')}")
    if blank is not None:
        print(f"blanked outside the head ({blank['frames']} frames), by margin: Dice vs truth mean (lowest) " +
              ", ".join(f"{k} {v:.3f} ({blank['min_dice'][k]:.3f})" for k, v in blank["dice_vs_truth"].items()))


if __name__ == "__main__":
    main()
