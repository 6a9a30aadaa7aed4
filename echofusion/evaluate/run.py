"""Evaluate a run folder (written by ``echofusion run``) against its sequence's ground truth."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.evaluate.robustness import robustness
from echofusion.evaluate.segmentation import dice
from echofusion.evaluate.surface import coverage, surface_error
from echofusion.evaluate.trajectory import ate, rpe
from echofusion.io.atomic import write_text
from echofusion.io.run_folder import RunFolder, read_run
from echofusion.io.sequence import Sequence
from echofusion.io.trajectory import read_tum
from echofusion.io.volume import read_volume

def read_fragments(path: Path) -> dict:
    try:
        doc = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(f"{path} is not valid JSON: {exc}") from None
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected a JSON object")
    return doc


def visible_indices(sequence: Sequence) -> list[int]:
    """Frames in which the target is visible: ``target_visible`` of sequence.json, else the frames
    with a ground-truth pose, else every frame."""
    if any("target_visible" in f.extra for f in sequence.frames):
        return [f.index for f in sequence.frames if f.extra.get("target_visible", False)]
    if sequence.groundtruth:
        return sorted(sequence.groundtruth)
    return [f.index for f in sequence.frames]


def _finite(x):
    """NaN/inf -> None, recursively, so that the result is valid JSON."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite(v) for v in x]
    return x


def _dice_of_run(sequence: Sequence, run: RunFolder) -> dict:
    if not sequence.has_labels():
        return {"dice_mean": None, "dice_per_frame": None}
    scores = {}
    for i, frame in enumerate(sequence.frames):
        path = run.segmentation(frame.index)
        if path.is_file():
            scores[frame.index] = dice(read_volume(path).array, sequence.label(i).array)
    if not scores:
        return {"dice_mean": None, "dice_per_frame": None}
    return {"dice_mean": float(np.mean(list(scores.values()))), "dice_per_frame": {str(k): v for k, v in scores.items()}}


def _ate_per_fragment(sequence: Sequence, run: RunFolder, fragments: dict) -> list[dict]:
    """ATE of every fragment's own trajectory, each with its own alignment (reset policy: one model
    frame per fragment)."""
    times_ref, T_ref = sequence.groundtruth_trajectory()
    rows = []
    for frag in fragments.get("fragments") or []:
        rel = frag.get("trajectory")
        if not rel:
            continue
        path = run.file(rel)
        if not path.is_file():
            raise InputError(f"fragments.json names {rel}, which the run folder {run.path} lacks")
        times, poses = read_tum(path)
        row = {"id": frag.get("id"), "poses": int(len(times)), "matched": 0, "rmse_mm": None, "rmse_deg": None}
        if len(times):
            try:
                a = ate(T_ref, poses, times_ref, times)
                row.update({"matched": a["matched"], "rmse_mm": a["rmse_mm"], "rmse_deg": a["rmse_deg"]})
            except InputError:  # a fragment made only of frames without ground truth
                pass
        rows.append(row)
    return rows


def _read_surface(path: Path):
    from echofusion.io.mesh import read_mesh

    return read_mesh(path)


def evaluate_run(sequence: Sequence, run_dir: str | Path | RunFolder) -> dict:
    """Every figure of a complete run (:func:`echofusion.io.run_folder.read_run`: an unfinished or
    truncated run is refused) against the sequence's ground truth (writes nothing).

    Keys: the robustness quantities (:func:`echofusion.evaluate.robustness.robustness`),
    ``ate_rmse_mm``, ``ate_rmse_deg`` and ``ate_per_frame``, ``ate_origin_rmse_mm`` and
    ``ate_origin_rmse_deg`` (aligned at the first matched frame instead of by least squares: an
    offset taken half way is not shared out), ``rpe_trans_mm``, ``rpe_rot_deg``
    and ``rpe_per_frame`` (main fragment's ``trajectory.tum`` vs ``groundtruth.tum``),
    ``T_target_from_model`` (the Umeyama alignment), ``ate_per_fragment`` (each fragment's
    trajectory against the ground truth with its own alignment), ``surface_error_mm`` (median),
    ``surface_error_p95_mm``, ``compounding_coverage``, ``dice_mean``. Figures the sequence has no
    ground truth for are None. Raises :class:`InputError` when the run was not made from
    ``sequence`` (the frame indices in its completion record).
    """
    run = read_run(run_dir)
    record = run.record
    frame_indices = [f.index for f in sequence.frames]
    if list(record.frame_indices) != frame_indices:
        raise InputError(f"the run {run.path} was made from {record.frames} frames "
                         f"({_span(record.frame_indices)}), not from this sequence's {len(frame_indices)} "
                         f"({_span(frame_indices)})")
    fragments = read_fragments(run.fragments)
    out: dict = {"run": str(run.path), "policy": fragments.get("policy")}
    out.update(robustness(fragments, visible_indices(sequence)))

    times_est, T_est = read_tum(run.trajectory)
    T_target_from_model = None
    out.update({"ate_rmse_mm": None, "ate_rmse_deg": None, "ate_per_frame": None, "ate_origin_rmse_mm": None,
                "ate_origin_rmse_deg": None, "rpe_trans_mm": None,
                "rpe_rot_deg": None, "rpe_per_frame": None, "T_target_from_model": None})
    if sequence.groundtruth and len(times_est):
        times_ref, T_ref = sequence.groundtruth_trajectory()
        a = ate(T_ref, T_est, times_ref, times_est)
        origin = ate(T_ref, T_est, times_ref, times_est, align_origin=True)
        r = rpe(T_ref, T_est, times_ref, times_est)
        T_target_from_model = np.array(a["T_ref_from_est"])
        out.update({"ate_rmse_mm": a["rmse_mm"], "ate_rmse_deg": a["rmse_deg"], "ate_matched_frames": a["matched"],
                    "ate_per_frame": {"times_s": a["times_s"], "trans_mm": a["trans_mm"], "rot_deg": a["rot_deg"]},
                    "ate_origin_rmse_mm": origin["rmse_mm"], "ate_origin_rmse_deg": origin["rmse_deg"],
                    "rpe_trans_mm": r["rmse_mm"], "rpe_rot_deg": r["rmse_deg"],
                    "rpe_per_frame": {"times_s": r["times_s"], "trans_mm": r["trans_mm"], "rot_deg": r["rot_deg"]},
                    "T_target_from_model": T_target_from_model.tolist()})

    out["ate_per_fragment"] = _ate_per_fragment(sequence, run, fragments) if sequence.groundtruth else None

    out.update({"surface_error_mm": None, "surface_error_p95_mm": None, "surface_error_mean_mm": None,
                "compounding_coverage": None})
    surface_key = sequence.meta.get("target_surface")
    if surface_key and T_target_from_model is not None:
        ref_v, ref_t = _read_surface(sequence.file(surface_key))
        try:
            mesh_v, mesh_t = _read_surface(run.mesh)
        except InputError as exc:  # an empty mesh (nothing fused): no surface error, say why
            out["surface_error_note"] = str(exc)
        else:
            if (len(mesh_v), len(mesh_t)) != (record.mesh_vertices, record.mesh_triangles):
                raise InputError(f"{run.mesh} holds {len(mesh_v)} vertices and {len(mesh_t)} triangles, the run "
                                 f"recorded {record.mesh_vertices} and {record.mesh_triangles}: not the run's mesh")
            s = surface_error(mesh_v, ref_v, ref_t, T_target_from_model)
            out.update({"surface_error_mm": s["median_mm"], "surface_error_p95_mm": s["p95_mm"],
                        "surface_error_mean_mm": s["mean_mm"], "mesh_vertices": s["vertices"]})
        try:
            if not run.compounded.is_file():
                raise InputError("the run has no compounded volume (compounding was off)")
            covered = read_volume(run.covered) if run.covered.is_file() else None
            out["compounding_coverage"] = coverage(read_volume(run.compounded), ref_v, ref_t,
                                                   T_target_from_model, covered=covered)
        except InputError as exc:  # e.g. an open true surface: keep the other figures, say why
            out["compounding_coverage"] = None
            out["coverage_note"] = str(exc)
    out.update(_dice_of_run(sequence, run))
    return _finite(out)


def _span(indices) -> str:
    return f"indices {indices[0]}..{indices[-1]}" if len(indices) else "none"


def write_evaluation(sequence: Sequence, run_dir: str | Path) -> dict:
    """:func:`evaluate_run` of a complete run, written to its ``evaluation.json`` (atomically);
    returns it."""
    run = read_run(run_dir)             # refuses an unfinished or truncated run
    result = evaluate_run(sequence, run)
    write_text(run.evaluation, json.dumps(result, indent=1) + "\n")
    return result
