"""Frames to compound, from a sequence with a TUM trajectory or from a PLUS tracked sequence."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

import numpy as np

from echofusion.compound.config import with_spacing_of
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.sequence import Sequence, read_sequence
from echofusion.io.trajectory import read_tum
from echofusion.io.volume import Volume


@dataclasses.dataclass
class FrameSource:
    """One frame to compound: a lazy volume, its pose ``T_model_from_volume`` and optional sector."""

    index: int
    volume: Callable[[], Volume]
    T_model_from_volume: np.ndarray
    sector: SectorGeometry | None = None


def trajectory_frames(sequence: Sequence, times_s: np.ndarray, T_model_from_volume: np.ndarray,
                      max_diff_s: float = 0.01) -> list[FrameSource]:
    """The frames of ``sequence`` that have a pose in ``(times_s (N,), T_model_from_volume (N, 4, 4))``,
    matched by timestamp within ``max_diff_s``, in frame order."""
    from echofusion.evaluate.trajectory import associate

    i_frame, i_pose = associate(sequence.times_s, np.asarray(times_s, float), max_diff_s)
    if len(i_frame) == 0:
        raise InputError("no pose of the trajectory matches a frame time of the sequence")
    order = np.argsort(i_frame)
    poses = np.asarray(T_model_from_volume, float)
    return [FrameSource(int(i), (lambda i=int(i): sequence.volume(i)), poses[j], sequence.probe)
            for i, j in zip(i_frame[order], i_pose[order])]


def sequence_frames(sequence_path: str | Path, poses_path: str | Path, max_diff_s: float = 0.01,
                    frame_interval_s: float | None = None) -> tuple[list[FrameSource], Sequence]:
    """The frames of a sequence that have a pose in a TUM file (matched by timestamp);
    ``frame_interval_s`` as in :func:`~echofusion.io.sequence.read_sequence`."""
    sequence = read_sequence(sequence_path, frame_interval_s)
    times, poses = read_tum(poses_path)
    return trajectory_frames(sequence, times, poses, max_diff_s), sequence


def compound_frames(frames: list[FrameSource], config, grid: Volume | None = None,
                    grid_points_model_mm: np.ndarray | None = None, progress: bool = False):
    """Compound ``frames`` into ``grid`` (None: around ``grid_points_model_mm`` when given, e.g. the
    fused surface's vertices, else around the frames' footprints), with ``config.spacing_mm`` (None:
    the first frame's finest voxel spacing) and
    ``config.margin_mm``. Returns the :class:`~echofusion.compound.Compounder` (``.result()``,
    ``.covered()``). ``progress`` prints frames done and the rate on stderr."""
    import sys
    import time

    from echofusion.compound.compounder import Compounder
    from echofusion.compound.grid import grid_around, grid_for_volumes

    if not frames:
        raise InputError("no frames to compound")
    if grid is None:
        config = with_spacing_of(config, frames[0].volume())
        if grid_points_model_mm is not None and len(grid_points_model_mm):
            grid = grid_around(grid_points_model_mm, config.spacing_mm, config.margin_mm, config.max_voxels)
        else:
            grid = grid_for_volumes([f.volume() for f in frames], [f.T_model_from_volume for f in frames],
                                    config.spacing_mm, config.margin_mm, [f.sector for f in frames],
                                    config.max_voxels)
    comp = Compounder(grid, config)
    start = time.perf_counter()
    for n, f in enumerate(frames, start=1):
        comp.add(f.volume(), f.T_model_from_volume, f.sector)
        if progress:
            rate = n / max(time.perf_counter() - start, 1e-9)
            print(f"\rcompound: {n}/{len(frames)} frames, {rate:.1f} frames/s", end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    return comp


def target_points_model(sequence: Sequence, frames: list[FrameSource], step: int = 4) -> np.ndarray | None:
    """Points of the target (label voxels, every ``step``-th along each axis) in the model frame,
    for a grid around the fused target; None when the sequence has no labels."""
    if not sequence.has_labels():
        return None
    pts = []
    for f in frames:
        label = sequence.label(f.index)
        idx = np.argwhere(label.array[::step, ::step, ::step] > 0) * step  # (z, y, x)
        if len(idx):
            pts.append(se3.apply(f.T_model_from_volume, label.physical_points(idx[:, ::-1].astype(float))))
    return np.concatenate(pts) if pts else None


def plus_frames(path: str | Path, config_xml: str | Path,
                spacing_mm: float | None = None) -> tuple[list[FrameSource], float | None]:
    """The frames of a PLUS ``.igs.mha`` as thin volumes in its reference frame (the model frame
    here), averaged to about the output spacing; returns ``(frames, the configuration's spacing)``."""
    from echofusion.io.plus import read_plus_config, read_plus_sequence

    config = read_plus_config(config_xml)
    spacing = spacing_mm or (config.output_spacing_mm[0] if config.output_spacing_mm else None)
    shrink = 1
    if config.T_probe_from_image is not None:  # else ImageToReference per frame, already at its pixel size
        pixel_mm = float(np.linalg.norm(config.T_probe_from_image[:3, :2], axis=0).mean())
        shrink = max(1, int(round(spacing / pixel_mm))) if spacing else 1
    seq = read_plus_sequence(path, config.T_probe_from_image, slab_thickness_mm=spacing or 0.5, shrink=shrink)
    frames = [FrameSource(k, (lambda v=v: v), T) for k, v, T in
              zip(seq.frame_numbers, seq.volumes, seq.T_reference_from_volume)]
    return frames, (config.output_spacing_mm[0] if config.output_spacing_mm else None)
