"""The streaming pipeline, one frame at a time: segment -> (sector geometry, once per sequence)
-> depth image -> track -> integrate; then mesh extraction, compounding, outputs and the report.

``run_pipeline(sequence, out, config, segmenter)`` writes the run folder ``out``
(:mod:`echofusion.io.run_folder`: built beside ``out``, completion record last, then put in place):
``trajectory.tum`` (``T_model_from_volume`` of the frames localised in fragment 0, the main model),
``fragments/fragment_K.tum`` (other fragments, reset policy), ``fragments.json``, ``mesh.ply`` (mm,
model frame), ``compounded.nii.gz`` with ``compounded_covered.nii.gz`` (uint8, 1 where a volume
reached), ``segmentations/NNNN.nii.gz`` (the network's label of each
frame; not with the oracle), ``metrics.json``, ``run.json`` (the completion record) and ``report.html``.
"""

from __future__ import annotations

import dataclasses
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np

from echofusion.config import between, to_dict
from echofusion.config import check as check_config
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.atomic import write_text
from echofusion.io.run_folder import RunFolder, seal, write_run
from echofusion.io.sequence import Sequence
from echofusion.io.trajectory import check_units, write_tum
from echofusion.resources import require_memory, run_memory_bytes
from echofusion.segment.base import Segmenter
from echofusion.slam.config import TrackingConfig


def _compound_config():
    from echofusion.compound import CompoundConfig

    return CompoundConfig()


@dataclasses.dataclass
class PipelineConfig:
    """Settings of ``echofusion run``. ``sector``: ``"auto"`` (the sequence's probe geometry when
    ``sequence.json`` has one, else detected), ``"detect"`` (always detected from the volumes) or
    the path of a sector JSON file (``probe-geometry --json``). ``beam_axis``: the beam for the
    detection: ``"auto"``, ``+x`` ... ``-z`` or a direction ``X,Y,Z`` (volume frame)."""

    tracking: TrackingConfig = dataclasses.field(default_factory=TrackingConfig)
    image_size_px: int = 480
    sector: str = "auto"
    sector_frames: int = 3
    beam_axis: str = "auto"
    compound: object = dataclasses.field(default_factory=_compound_config)
    compound_enabled: bool = True
    write_segmentations: bool = True    # the network's label of every frame into OUT/segmentations/ (not the oracle's)
    report: bool = True
    progress: bool = True
    trajectory_units: str = "mm"        # of trajectory.tum and fragments/*.tum: "mm" or "m" (TUM's and evo's metres)

    # sector: auto, detect or a JSON file, checked by geometry.sector_detect.choose_sector
    LIMITS = {"image_size_px": between(16, 4096), "sector_frames": between(1, 100)}


STAGES = ("segment", "geometry", "depth", "label", "track", "integrate", "raycast", "relocalise", "volumetric",
          "compound", "output")


def _sector(sequence: Sequence, config: PipelineConfig):
    from echofusion.geometry.sector import parse_beam_direction
    from echofusion.geometry.sector_detect import choose_sector

    return choose_sector(config.sector, sequence.probe, sequence.volume, len(sequence),
                         parse_beam_direction(config.beam_axis), config.sector_frames)


def _peak_memory_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: KiB


def make_segmenter(kind: str, sequence: Sequence, weights: str | Path | None = None,
                   target: str | None = None, threads: int | None = None) -> Segmenter:
    """The segmenter a command asks for: ``"unet"`` (the network: ``weights``, or the weights shipped
    for ``target``, by default the sequence's own ``target`` when weights are shipped for it and the
    fetal head otherwise) or ``"oracle"`` (the sequence's own labels). ``threads``: the network's
    inference threads (None: the backend's default)."""
    if kind == "oracle":
        from echofusion.segment.oracle import OracleSegmenter

        return OracleSegmenter(sequence)
    if kind == "unet":
        from echofusion.segment.inference import load_segmenter
        from echofusion.segment.weights import choose_target

        return load_segmenter(weights, target=choose_target(target, sequence.target, weights), threads=threads)
    raise InputError(f"unknown segmenter '{kind}' (unet or oracle)")


def run_pipeline(sequence: Sequence, out: str | Path, config: PipelineConfig | None = None,
                 segmenter: Segmenter | None = None, overwrite: bool = False) -> dict:
    """Track and reconstruct ``sequence``; write the outputs into the run folder ``out``; return the
    metrics dict. The run is built beside ``out`` and replaces it only once complete
    (:func:`echofusion.io.run_folder.write_run`); an existing ``out`` is replaced only with ``overwrite``."""
    config = config or PipelineConfig()
    if segmenter is None:
        raise InputError("run_pipeline needs a segmenter")
    if len(sequence) == 0:
        raise InputError("the sequence has no frames")
    check_config(config, "pipeline config")   # every bad setting fails now, before any output
    require_memory(run_memory_bytes(config.image_size_px), f"image_size_px = {config.image_size_px}")
    from echofusion.compound.compounder import _check_config as check_compound_config

    check_compound_config(config.compound)
    check_units(config.trajectory_units)
    with write_run(out, overwrite=overwrite, inputs=[sequence.root]) as run:
        metrics = _run_into(run, sequence, config, segmenter)
        if config.report:
            from echofusion.report.html import write_run_report

            write_run_report(run, sequence if sequence.root is not None else None)
    return metrics


def _run_into(run: RunFolder, sequence: Sequence, config: PipelineConfig, segmenter: Segmenter) -> dict:
    """The pipeline proper, writing into the staging folder ``run``, sealed at the end."""
    from echofusion.depth import DepthRenderer
    from echofusion.geometry.camera import camera_from_sector
    from echofusion.slam.tracker import Tracker

    seconds = {s: 0.0 for s in STAGES}
    t_start = time.perf_counter()

    t = time.perf_counter()
    sector = _sector(sequence, config)
    camera = camera_from_sector(sector, config.image_size_px)
    renderer = DepthRenderer(camera)
    T_volume_from_camera = camera.T_volume_from_camera
    T_camera_from_volume = se3.invert(T_volume_from_camera)
    # The model frame of each fragment is the volume frame of its first frame.
    tracker = Tracker(camera.K(), camera.width_px, camera.height_px, config.tracking, T_volume_from_camera,
                      T_volume_from_camera=T_volume_from_camera)
    seconds["geometry"] += time.perf_counter() - t
    labels = _LabelObserver(sector, config.tracking.volumetric) if config.tracking.volumetric.enabled else None
    structures = (_LabelObserver(sector, config.tracking.structures)
                  if config.tracking.volumetric.enabled and config.tracking.structures.enabled else None)

    from echofusion.segment.oracle import OracleSegmenter

    write_labels = config.write_segmentations and not isinstance(segmenter, OracleSegmenter)
    n = len(sequence)
    for i in range(n):
        t = time.perf_counter()
        volume = sequence.volume(i)
        segmentation = segmenter.segment(volume, frame_index=i)
        seconds["segment"] += time.perf_counter() - t
        if write_labels:
            t = time.perf_counter()
            _write_segmentation(run, sequence.frames[i].index, segmentation.mask, volume)
            seconds["output"] += time.perf_counter() - t
        t = time.perf_counter()
        depth = renderer.render(segmentation, volume)
        seconds["depth"] += time.perf_counter() - t
        depth_mm = np.zeros_like(depth.depth_mm) if depth.empty else depth.depth_mm
        t = time.perf_counter()
        label = labels(segmentation.mask, volume) if labels is not None and not depth.empty else None
        inner = (structures(segmentation.structures, volume)
                 if label is not None and structures is not None and segmentation.structures is not None else None)
        seconds["label"] += time.perf_counter() - t
        record = tracker.track(depth_mm, label, inner)
        for stage in ("raycast", "track", "integrate", "relocalise", "volumetric"):
            seconds[stage] += tracker.timings.get(stage, 0.0)
        if config.progress and (i + 1 == n or (i + 1) % 5 == 0):
            rate = (i + 1) / max(time.perf_counter() - t_start, 1e-9)
            print(f"\rtracking: {i + 1}/{n} frames ({rate:.1f} frames/s), last: {record.status}",
                  end="\n" if i + 1 == n else "", file=sys.stderr, flush=True)

    times = sequence.times_s
    t = time.perf_counter()
    fragments_doc = _fragments_doc(tracker, times, config.tracking.on_loss, [f.index for f in sequence.frames])
    T_model_from_volume = {}
    for fragment in tracker.fragments:
        indices = sorted(fragment.poses)
        poses = [fragment.poses[i] @ T_camera_from_volume for i in indices]
        write_tum(run.path / run.fragment_trajectory_name(fragment.id), times[indices], poses,
                  units=config.trajectory_units)
        if fragment.id == 0:
            T_model_from_volume = dict(zip(indices, poses))
    if not tracker.fragments:
        write_tum(run.trajectory, [], [], units=config.trajectory_units)
    write_text(run.fragments, json.dumps(fragments_doc, indent=1))
    vertices, triangles = tracker.model_engine.extract_mesh()
    from echofusion.io.mesh import write_mesh

    write_mesh(run.mesh, vertices, triangles)
    seconds["output"] += time.perf_counter() - t

    t = time.perf_counter()
    if config.compound_enabled:
        _compound(sequence, T_model_from_volume, vertices, sector, config, run)
    seconds["compound"] += time.perf_counter() - t

    from echofusion.evaluate.robustness import robustness

    table = robustness(fragments_doc)
    total = time.perf_counter() - t_start
    per_frame = {k: v / n for k, v in seconds.items()}
    per_frame["total"] = total / n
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
        "image_size_px": [camera.width_px, camera.height_px],
        "sector": sector.to_json(),
        "camera": camera.to_json(),
        "config": {"tracking": to_dict(config.tracking), "image_size_px": config.image_size_px,
                   "sector": config.sector, "compound": to_dict(config.compound)},
        "input": str(sequence.root) if sequence.root is not None else None,
        "command_line": _command_line(),
        "segmenter": _describe_segmenter(segmenter),
    }
    write_text(run.metrics, json.dumps(metrics, indent=1))
    seal(run, frame_indices=[f.index for f in sequence.frames], mesh_vertices=len(vertices),
         mesh_triangles=len(triangles))
    return metrics


class _LabelObserver:
    """Per frame: the label's boundary points and signed distance for the volumetric alignment; the
    sector's edge distance is computed once per volume grid."""

    def __init__(self, sector, config):
        self.sector, self.config = sector, config
        self._edge = None
        self._grid = None

    def __call__(self, mask: np.ndarray, volume):
        from echofusion.slam.label_observation import observation_edge_mm, observe_label

        grid = (volume.shape, volume.spacing_zyx_mm, tuple(volume.origin_xyz_mm), volume.direction.tobytes())
        if grid != self._grid:
            self._edge = observation_edge_mm(self.sector.contains, volume.T_volume_from_index(), volume.shape,
                                             volume.spacing_zyx_mm, self.config)
            self._grid = grid
        return observe_label(np.asarray(mask) > 0, self._edge, volume.T_volume_from_index(), volume.spacing_zyx_mm,
                             self.config)


def _write_segmentation(run: RunFolder, frame_index: int, mask: np.ndarray, volume) -> None:
    """OUT/segmentations/NNNN.nii.gz: the frame's label (uint8, the volume's grid), as ``evaluate``
    reads it for the Dice."""
    from echofusion.io.volume import write_volume

    write_volume(volume.with_array((np.asarray(mask) > 0).astype(np.uint8)), run.segmentation(frame_index))


def _command_line() -> str:
    """The command that is running, as a user would type it."""
    import shlex

    argv = list(sys.argv)
    if argv and Path(argv[0]).name in ("echofusion", "__main__.py"):
        argv[0] = "echofusion"
    return shlex.join(argv)


def _describe_segmenter(segmenter) -> dict:
    """Which segmentation a run used: the oracle, or the network's weights (target, training data,
    commit and step from the weights' JSON) and backend."""
    info = getattr(segmenter, "info", None)
    if info is None:
        return {"kind": type(segmenter).__name__.replace("Segmenter", "").lower() or "custom"}
    training = info.training or {}
    return {"kind": "unet", "target": info.target, "training_data": training.get("data"),
            "git_commit": training.get("git_commit"), "step": training.get("step"),
            "backend": getattr(segmenter, "backend", None)}


def _fragments_doc(tracker, times: np.ndarray, policy: str, frame_index: list[int]) -> dict:
    """``fragments.json``; ``index``, ``first`` and ``last`` are the sequence's frame indices
    (``sequence.json``), ``frame_index[k]`` being that of the k-th frame given to the tracker."""
    frames = [{"index": frame_index[r.index], "time_s": float(times[r.index]), "status": r.status,
               "fragment": r.fragment, **({"reason": r.reason} if r.reason else {})} for r in tracker.records]
    fragments = [{"id": f.id, "first": frame_index[f.first], "last": frame_index[f.last], "frames": len(f.poses),
                  "trajectory": RunFolder.fragment_trajectory_name(f.id)}
                 for f in tracker.fragments]
    return {"policy": policy, "main_fragment": 0, "frames": frames, "fragments": fragments}


def _compound(sequence: Sequence, T_model_from_volume: dict, vertices: np.ndarray, sector, config,
              run: RunFolder) -> None:
    from echofusion.compound.sources import FrameSource, compound_frames
    from echofusion.io.volume import Volume, write_volume

    if T_model_from_volume and len(vertices):
        frames = [FrameSource(i, (lambda i=i: sequence.volume(i)), T, sector)
                  for i, T in sorted(T_model_from_volume.items())]
        comp = compound_frames(frames, config.compound, grid_points_model_mm=vertices)
        result, covered = comp.result(), comp.covered()
    else:  # nothing localised: an empty volume on the first frame's grid, so every output exists
        first = sequence.volume(0)
        result = Volume(np.zeros(first.shape, np.float32), first.spacing_zyx_mm, first.origin_xyz_mm, first.direction)
        covered = np.zeros(first.shape, bool)
    write_volume(result, run.compounded)
    # where a volume reached (a compounded value of 0 can be real, e.g. an anechoic voxel)
    write_volume(result.with_array(covered.astype(np.uint8)), run.covered)
