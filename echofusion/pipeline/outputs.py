"""The run folder of a pipeline (:mod:`echofusion.io.run_folder` owns its names and its record).

:func:`write_outputs` writes, into the staging folder of a run: ``trajectory.tum``
(``T_model_from_volume`` of the frames localised in fragment 0, the main model),
``fragments/fragment_K.tum`` (other fragments, reset policy), ``fragments.json``, ``mesh.ply`` (mm,
model frame), ``compounded.nii.gz`` with ``compounded_covered.nii.gz`` (uint8, 1 where a volume
reached), ``segmentations/NNNN.nii.gz`` (the network's label of each frame; not with the oracle)
and ``metrics.json``; then the completion record ``run.json`` (:func:`~echofusion.io.run_folder.seal`).
"""

from __future__ import annotations

import json
import resource
import sys
import time
from pathlib import Path

import numpy as np

from echofusion.config import to_dict
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io import run_folder
from echofusion.io.atomic import write_text
from echofusion.io.run_folder import RunFolder
from echofusion.io.trajectory import write_tum
from echofusion.pipeline.stages import STAGES, timed
from echofusion.segment.base import Segmenter


def make_segmenter(kind: str, sequence, weights: str | Path | None = None,
                   target: str | None = None, threads: int | None = None, precision: str = "auto",
                   flips: int | None = None) -> Segmenter:
    """The segmenter a command asks for: ``"unet"`` (the network: ``weights``, or the weights shipped
    for ``target``, by default the sequence's own ``target`` when weights are shipped for it and the
    fetal head otherwise) or ``"oracle"`` (the sequence's own labels). ``threads``: the network's
    inference threads (None: the backend's default); ``precision``: ``auto``, ``f32`` or ``int8``
    (:func:`~echofusion.segment.inference.make_runner`); ``flips``: test-time flips
    (:func:`~echofusion.segment.inference.flip_sets`; None: the segmenter's default)."""
    if kind == "oracle":
        from echofusion.segment.oracle import OracleSegmenter

        return OracleSegmenter(sequence)
    if kind == "unet":
        from echofusion.segment.inference import load_segmenter
        from echofusion.segment.weights import choose_target

        return load_segmenter(weights, target=choose_target(target, sequence.target if sequence is not None else None, weights),
                              threads=threads, precision=precision, flips=flips)
    raise InputError(f"unknown segmenter '{kind}' (unet or oracle)")


def write_outputs(pipe, run: RunFolder) -> dict:
    """Every output of ``pipe`` (a :class:`~echofusion.pipeline.Pipeline` whose frames are all
    decided) into ``run``, sealed; returns the metrics."""
    config, geometry = pipe.config, pipe.geometry
    tracker = geometry.tracker
    seconds = {s: pipe.setup_seconds.get(s, 0.0) for s in STAGES}
    for result in pipe.results:
        for stage, value in result.seconds.items():
            seconds[stage] = seconds.get(stage, 0.0) + value
    times = np.asarray(pipe._times, float)
    frame_index = list(pipe._frame_index)
    n = len(frame_index)
    with timed(seconds, "output"):
        fragments_doc = _fragments_doc(tracker, times, config.tracking.on_loss, frame_index)
        for fragment in tracker.fragments:
            numbers = sorted(fragment.poses)
            poses = [fragment.poses[i] @ geometry.T_camera_from_volume for i in numbers]
            write_tum(run.path / run.fragment_trajectory_name(fragment.id), times[numbers], poses,
                      units=config.trajectory_units)
        if not tracker.fragments:
            write_tum(run.trajectory, [], [], units=config.trajectory_units)
        write_text(run.fragments, json.dumps(fragments_doc, indent=1))
        vertices, triangles = tracker.main_mesh()
        from echofusion.io.mesh import write_mesh

        write_mesh(run.mesh, vertices, triangles)
        pipe._store.move_labels(lambda number: run.segmentation(frame_index[number]))
    if config.compound_enabled:
        with timed(seconds, "compound"):
            result, covered = compound_run(pipe.compounder, vertices, pipe._store.volume, pipe._store.volume(0))
            from echofusion.io.volume import write_volume

            write_volume(result, run.compounded)
            # where a volume reached (a compounded value of 0 can be real, e.g. an anechoic voxel)
            write_volume(result.with_array(covered.astype(np.uint8)), run.covered)

    from echofusion.evaluate.robustness import robustness

    table = robustness(fragments_doc)
    total = time.perf_counter() - pipe._t_start + pipe.setup_seconds.get("geometry", 0.0)
    per_frame = {k: v / n for k, v in seconds.items()}
    per_frame["total"] = total / n
    camera = geometry.camera
    sequence = pipe.sequence
    metrics = {
        "frames": n,
        "tracked_frames": table["localised_frames"],
        "tracking_losses": table["tracking_losses"],
        "longest_tracked_run": table["longest_tracked_run"],
        "relocalisations": table["relocalisations"],
        "fragments": len(tracker.fragments),
        "policy": config.tracking.on_loss,
        "seconds_per_frame": per_frame,
        "seconds_total": total,
        "peak_memory_mb": _peak_memory_mb(),
        "model_memory_mb": tracker.model_engine.memory_bytes() / 2**20,
        "mesh_vertices": int(len(vertices)),
        # how far the final refinement moved the model frame (tracking.refine_first): 0 when it did not
        "model_frame_rebased": {"deg": se3.rotation_angle_deg(tracker.T_model_from_fused),
                                "mm": se3.translation_norm_mm(tracker.T_model_from_fused)},
        "image_size_px": [camera.width_px, camera.height_px],
        "sector": geometry.sector.to_json(),
        "camera": camera.to_json(),
        "config": {"tracking": to_dict(config.tracking), "image_size_px": config.image_size_px,
                   "sector": config.sector, "compound": to_dict(config.compound)},
        "input": str(sequence.root) if sequence is not None and sequence.root is not None else None,
        "command_line": _command_line(),
        "segmenter": _describe_segmenter(pipe.segmenter),
    }
    write_text(run.metrics, json.dumps(metrics, indent=1))
    run_folder.seal(run, frame_indices=frame_index, mesh_vertices=len(vertices), mesh_triangles=len(triangles))
    return metrics


def compound_run(compounder, vertices: np.ndarray, volume, first=None):
    """The compounded volume (model frame) of the frames of ``compounder``
    (:class:`~echofusion.compound.incremental.IncrementalCompounder`; ``volume(number)`` reads a
    frame again) on the lattice grid around the fused surface ``vertices``, and where a volume
    reached ((Z, Y, X) bool). Nothing localised: an empty volume on the grid of ``first``."""
    from echofusion.io.volume import Volume

    if compounder.poses and len(vertices):
        comp = compounder.result(vertices, volume)
        return comp.result(), comp.covered()
    if first is None:
        return None, None
    result = Volume(np.zeros(first.shape, np.float32), first.spacing_zyx_mm, first.origin_xyz_mm, first.direction)
    return result, np.zeros(first.shape, bool)


def _peak_memory_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: KiB


def _command_line() -> str:
    """The command that is running, as a user would type it."""
    import shlex

    argv = list(sys.argv)
    if argv and Path(argv[0]).name in ("echofusion", "__main__.py"):
        argv[0] = "echofusion"
    return shlex.join(argv)


def _describe_segmenter(segmenter) -> dict:
    """Which segmentation a run used: the oracle, or the network's weights (target, training data,
    commit and step from the weights' JSON), backend, post-processing and test-time flips."""
    info = getattr(segmenter, "info", None)
    if info is None:
        return {"kind": type(segmenter).__name__.replace("Segmenter", "").lower() or "custom"}
    training = info.training or {}
    return {"kind": "unet", "target": info.target, "training_data": training.get("data"),
            "git_commit": training.get("git_commit"), "step": training.get("step"),
            "backend": getattr(segmenter, "backend", None), "postprocess": getattr(segmenter, "postprocess", None),
            "flips": getattr(segmenter, "flips", 0)}


def _fragments_doc(tracker, times: np.ndarray, policy: str, frame_index: list[int]) -> dict:
    """``fragments.json``; ``index``, ``first`` and ``last`` are the sequence's frame indices
    (``sequence.json``), ``frame_index[k]`` being that of the k-th frame given to the tracker."""
    frames = [{"index": frame_index[r.index], "time_s": float(times[r.index]), "status": r.status,
               "fragment": r.fragment, **({"reason": r.reason} if r.reason else {})} for r in tracker.records]
    fragments = [{"id": f.id, "first": frame_index[f.first], "last": frame_index[f.last], "frames": len(f.poses),
                  "trajectory": RunFolder.fragment_trajectory_name(f.id)}
                 for f in tracker.fragments]
    return {"policy": policy, "main_fragment": 0, "frames": frames, "fragments": fragments}
