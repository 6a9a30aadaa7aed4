"""What the image shows at the true head surface, side by side: the edge's contrast and where the bright skull echo lies.

    .venv/bin/python benchmarks/side_profiles.py [--data runs/tuning] [--style beam] [--sequences 12] [--every 10]

On each frame (every ``--every``-th of the tuning sequences) the true label gives a signed distance
to the head's surface (``segment.interpolate.signed_distance``: mm, negative inside; voxel centres,
so a voxel next to the surface sits at +-half a voxel) and each in-sector voxel within 10 mm of the surface is put on the side of the head
that ``segment.accuracy.side_masks`` gives it (probe-facing, flanks, far side). Per side it prints
the mean normalised intensity (the shipped network's input) and the shipped network's mean
probability against that distance, and per frame:
- ``peak``: where the mean intensity is highest (the skull's bright echo), mm from the true surface;
- ``cnr``: the edge's contrast to noise, (mean inside - mean outside) over their pooled standard
  deviation, in the 2 mm on each side of the true surface.
Writes ``benchmarks/results/side_profiles_<style>.json``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy import ndimage

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from generalisation import test_set  # noqa: E402

from echofusion.geometry import se3  # noqa: E402
from echofusion.io.atomic import write_text  # noqa: E402
from echofusion.io.sequence import read_sequence  # noqa: E402
from echofusion.segment.accuracy import SIDES, side_masks  # noqa: E402
from echofusion.segment.inference import load_segmenter  # noqa: E402
from echofusion.segment.intensity import sector_mask  # noqa: E402
from echofusion.segment.interpolate import signed_distance  # noqa: E402

BAND_MM = 10.0          # voxels this far from the surface, either way, are profiled
EDGE_MM = 2.0           # the edge's contrast compares the voxels this far inside and outside
BIN_MM = 1.0


def frame_profiles(volume, truth: np.ndarray, probability: np.ndarray, normalise, apex_mm, bins: np.ndarray) -> dict:
    """{side: {"img", "prob", "n": per-bin sums over the side's voxels, "cnr": the edge's contrast}}."""
    sd = signed_distance(truth, volume.spacing_zyx_mm)
    sel = ndimage.binary_erosion(sector_mask(volume.array), iterations=3) & (np.abs(sd) < BAND_MM)
    index = np.argwhere(sel)
    T = volume.T_volume_from_index()
    points = se3.apply(T, index[:, ::-1].astype(float))
    centre = se3.apply(T, np.argwhere(truth).mean(axis=0)[None, ::-1])[0]
    image, prob, d = normalise(volume.array)[sel], probability[sel], sd[sel]
    b = np.digitize(d, bins) - 1
    out = {}
    for side, on_side in side_masks(points, centre, apex_mm).items():
        m = on_side & (b >= 0) & (b < len(bins) - 1)
        n = np.bincount(b[m], minlength=len(bins) - 1)
        inner, outer = image[on_side & (d < 0) & (d > -EDGE_MM)], image[on_side & (d > 0) & (d < EDGE_MM)]
        pooled = np.sqrt(0.5 * (inner.var() + outer.var())) if len(inner) > 20 and len(outer) > 20 else np.nan
        out[side] = {"img": np.bincount(b[m], image[m], len(bins) - 1), "prob": np.bincount(b[m], prob[m], len(bins) - 1),
                     "n": n, "cnr": float((inner.mean() - outer.mean()) / pooled) if np.isfinite(pooled) else np.nan}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "runs" / "tuning"))
    ap.add_argument("--style", default="beam", choices=("beam", "psf"))
    ap.add_argument("--sequences", type=int, default=12)
    ap.add_argument("--first-seed", type=int, default=9600)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--out", default=None, help="default benchmarks/results/side_profiles_<style>.json")
    args = ap.parse_args()

    segmenter = load_segmenter(None, target="fetal-head")
    bins = np.arange(-BAND_MM, BAND_MM + 1e-9, BIN_MM)
    centres = bins[:-1] + 0.5 * BIN_MM
    total = {s: {k: np.zeros(len(centres)) for k in ("img", "prob", "n")} for s in SIDES}
    per_frame = {s: {"peak_mm": [], "cnr": []} for s in SIDES}
    frames = 0
    for path in test_set(Path(args.data), args.style, "randomised", args.sequences, args.frames, args.first_seed, 2):
        seq = read_sequence(path)
        for i in range(0, len(seq), args.every):
            volume, truth = seq.volume(i), seq.label(i).array > 0
            if truth.sum() < 2000:
                continue
            profiles = frame_profiles(volume, truth, segmenter.probability(volume), segmenter.info.normalisation.apply,
                                      seq.probe.apex_mm, bins)
            frames += 1
            for side, p in profiles.items():
                for k in ("img", "prob", "n"):
                    total[side][k] += p[k]
                ok = p["n"] > 20
                if ok.any():
                    mean = np.where(ok, p["img"] / np.maximum(p["n"], 1), -np.inf)
                    per_frame[side]["peak_mm"].append(float(centres[int(np.argmax(mean))]))
                per_frame[side]["cnr"].append(p["cnr"])
        print(f"side_profiles: {path.name} done ({frames} frames)", file=sys.stderr, flush=True)

    mean = {s: {k: (total[s][k] / np.maximum(total[s]["n"], 1)).round(4).tolist() for k in ("img", "prob")} for s in SIDES}
    summary = {s: {"peak_mm_mean": float(np.mean(per_frame[s]["peak_mm"])), "peak_mm_sd": float(np.std(per_frame[s]["peak_mm"])),
                   "cnr_median": float(np.nanmedian(per_frame[s]["cnr"])),
                   "cnr_p10": float(np.nanpercentile(per_frame[s]["cnr"], 10))} for s in SIDES}
    out = Path(args.out) if args.out else ROOT / "benchmarks" / "results" / f"side_profiles_{args.style}.json"
    write_text(out, json.dumps({"benchmark": "side_profiles", "args": vars(args), "frames": frames,
                                "distance_mm": centres.tolist(), "mean": mean, "summary": summary,
                                "per_frame": per_frame}, indent=1))
    print("| distance to the true surface mm | " + " | ".join(f"{s}: intensity, p(head)" for s in SIDES) + " |")
    print("|---|" + "---|" * len(SIDES))
    for j, c in enumerate(centres):
        print(f"| {c:+.1f} | " + " | ".join(f"{mean[s]['img'][j]:.2f}, {mean[s]['prob'][j]:.2f}" for s in SIDES) + " |")
    print()
    print("| side | bright echo (peak) mm from the surface, mean (sd) | edge contrast to noise, median (p10) |")
    print("|---|---|---|")
    for s in SIDES:
        v = summary[s]
        print(f"| {s} | {v['peak_mm_mean']:+.2f} ({v['peak_mm_sd']:.2f}) | {v['cnr_median']:.2f} ({v['cnr_p10']:.2f}) |")


if __name__ == "__main__":
    main()
