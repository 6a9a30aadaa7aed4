"""Evaluate a run folder (written by ``echofusion run``) against its sequence's ground truth."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from echofusion.conventions import COVERED_FILE, SEGMENTATION_FOLDER
from echofusion.errors import InputError
from echofusion.evaluate.robustness import robustness
from echofusion.evaluate.segmentation import dice
from echofusion.evaluate.surface import coverage, surface_error
from echofusion.evaluate.trajectory import ate, rpe
from echofusion.io.atomic import write_text
from echofusion.io.sequence import Sequence
from echofusion.io.trajectory import read_tum
from echofusion.io.volume import read_volume

RUN_FILES = ("trajectory.tum", "fragments.json", "mesh.ply", "compounded.nii.gz")


def require_run_files(run_dir: Path) -> None:
    """Raise :class:`InputError` naming the first file of a run that is missing."""
    if not run_dir.is_dir():
        raise InputError(f"no such run folder: {run_dir}")
    for name in RUN_FILES:
        if not (run_dir / name).is_file():
            raise InputError(f"run folder {run_dir} has no {name} (written by 'echofusion run')")


def read_fragments(path: Path) -> dict:
    try:
        doc = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise InputError(f"{path} is not valid JSON: {exc}") from None
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected a JSON object")
    return doc


def check_run_matches(sequence: Sequence, fragments: dict, run_dir: Path) -> None:
    """Raise :class:`InputError` unless the run (its ``fragments.json``) was made from ``sequence``:
    the same number of frames with the same frame indices, in order."""
    frames = fragments.get("frames")
    if not isinstance(frames, list):
        raise InputError(f"{run_dir / 'fragments.json'} has no 'frames' list")
    run_indices = [f.get("index") if isinstance(f, dict) else None for f in frames]
    seq_indices = [f.index for f in sequence.frames]
    if len(run_indices) != len(seq_indices):
        raise InputError(f"the run {run_dir} has {len(run_indices)} frames, the sequence has {len(seq_indices)}: "
                         "it was not made from this sequence")
    if run_indices != seq_indices:
        k = next(k for k, (a, b) in enumerate(zip(run_indices, seq_indices)) if a != b)
        raise InputError(f"the run {run_dir} does not belong to this sequence: its frame {k} has index "
                         f"{run_indices[k]}, the sequence's has {seq_indices[k]}")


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


def _dice_of_run(sequence: Sequence, run_dir: Path) -> dict:
    folder = run_dir / SEGMENTATION_FOLDER
    if not folder.is_dir() or not sequence.has_labels():
        return {"dice_mean": None, "dice_per_frame": None}
    scores = {}
    for i, frame in enumerate(sequence.frames):
        hits = sorted(folder.glob(f"{frame.index:04d}.*"))
        if hits:
            scores[frame.index] = dice(read_volume(hits[0]).array, sequence.label(i).array)
    if not scores:
        return {"dice_mean": None, "dice_per_frame": None}
    return {"dice_mean": float(np.mean(list(scores.values()))), "dice_per_frame": {str(k): v for k, v in scores.items()}}


def _ate_per_fragment(sequence: Sequence, run_dir: Path, fragments: dict) -> list[dict]:
    """ATE of every fragment's own trajectory, each with its own alignment (reset policy: one model
    frame per fragment)."""
    times_ref, T_ref = sequence.groundtruth_trajectory()
    rows = []
    for frag in fragments.get("fragments") or []:
        rel = frag.get("trajectory")
        if not rel:
            continue
        path = run_dir / rel
        if not path.is_file():
            raise InputError(f"fragments.json names {rel}, which the run folder {run_dir} lacks")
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


def evaluate_run(sequence: Sequence, run_dir: str | Path) -> dict:
    """Every figure of a run against the sequence's ground truth (writes nothing).

    Keys: the robustness quantities (:func:`echofusion.evaluate.robustness.robustness`),
    ``ate_rmse_mm``, ``ate_rmse_deg`` and ``ate_per_frame``, ``rpe_trans_mm``, ``rpe_rot_deg``
    and ``rpe_per_frame`` (main fragment's ``trajectory.tum`` vs ``groundtruth.tum``),
    ``T_target_from_model`` (the Umeyama alignment), ``ate_per_fragment`` (each fragment's
    trajectory against the ground truth with its own alignment), ``surface_error_mm`` (median),
    ``surface_error_p95_mm``, ``compounding_coverage``, ``dice_mean``. Figures the sequence has no
    ground truth for are None. Raises :class:`InputError` when the run was not made from
    ``sequence`` (:func:`check_run_matches`).
    """
    run_dir = Path(run_dir)
    require_run_files(run_dir)
    fragments = read_fragments(run_dir / "fragments.json")
    check_run_matches(sequence, fragments, run_dir)
    out: dict = {"run": str(run_dir), "policy": fragments.get("policy")}
    out.update(robustness(fragments, visible_indices(sequence)))

    times_est, T_est = read_tum(run_dir / "trajectory.tum")
    T_target_from_model = None
    out.update({"ate_rmse_mm": None, "ate_rmse_deg": None, "ate_per_frame": None, "rpe_trans_mm": None,
                "rpe_rot_deg": None, "rpe_per_frame": None, "T_target_from_model": None})
    if sequence.groundtruth and len(times_est):
        times_ref, T_ref = sequence.groundtruth_trajectory()
        a = ate(T_ref, T_est, times_ref, times_est)
        r = rpe(T_ref, T_est, times_ref, times_est)
        T_target_from_model = np.array(a["T_ref_from_est"])
        out.update({"ate_rmse_mm": a["rmse_mm"], "ate_rmse_deg": a["rmse_deg"], "ate_matched_frames": a["matched"],
                    "ate_per_frame": {"times_s": a["times_s"], "trans_mm": a["trans_mm"], "rot_deg": a["rot_deg"]},
                    "rpe_trans_mm": r["rmse_mm"], "rpe_rot_deg": r["rmse_deg"],
                    "rpe_per_frame": {"times_s": r["times_s"], "trans_mm": r["trans_mm"], "rot_deg": r["rot_deg"]},
                    "T_target_from_model": T_target_from_model.tolist()})

    out["ate_per_fragment"] = _ate_per_fragment(sequence, run_dir, fragments) if sequence.groundtruth else None

    out.update({"surface_error_mm": None, "surface_error_p95_mm": None, "surface_error_mean_mm": None,
                "compounding_coverage": None})
    surface_key = sequence.meta.get("target_surface")
    if surface_key and T_target_from_model is not None:
        ref_v, ref_t = _read_surface(sequence.file(surface_key))
        try:
            mesh_v, _ = _read_surface(run_dir / "mesh.ply")
        except InputError as exc:  # an empty mesh (nothing fused): no surface error, say why
            out["surface_error_note"] = str(exc)
        else:
            s = surface_error(mesh_v, ref_v, ref_t, T_target_from_model)
            out.update({"surface_error_mm": s["median_mm"], "surface_error_p95_mm": s["p95_mm"],
                        "surface_error_mean_mm": s["mean_mm"], "mesh_vertices": s["vertices"]})
        try:
            covered_path = run_dir / COVERED_FILE     # runs before it existed: no mask
            covered = read_volume(covered_path) if covered_path.is_file() else None
            out["compounding_coverage"] = coverage(read_volume(run_dir / "compounded.nii.gz"), ref_v, ref_t,
                                                   T_target_from_model, covered=covered)
        except InputError as exc:  # e.g. an open true surface: keep the other figures, say why
            out["compounding_coverage"] = None
            out["coverage_note"] = str(exc)
    out.update(_dice_of_run(sequence, run_dir))
    return _finite(out)


def write_evaluation(sequence: Sequence, run_dir: str | Path) -> dict:
    """:func:`evaluate_run`, written to ``run_dir/evaluation.json`` (atomically); returns it."""
    run_dir = Path(run_dir)
    result = evaluate_run(sequence, run_dir)
    write_text(run_dir / "evaluation.json", json.dumps(result, indent=1) + "\n")
    return result
