"""Frames to compound, from a sequence with a TUM trajectory or from a PLUS tracked sequence."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

import numpy as np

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


def sequence_frames(sequence_path: str | Path, poses_path: str | Path,
                    max_diff_s: float = 0.01) -> tuple[list[FrameSource], Sequence]:
    """The frames of a sequence that have a pose in a TUM file (matched by timestamp)."""
    from echofusion.evaluate.trajectory import associate

    sequence = read_sequence(sequence_path)
    times, poses = read_tum(poses_path)
    i_frame, i_pose = associate(sequence.times_s, times, max_diff_s)
    if len(i_frame) == 0:
        raise InputError(f"no pose of {poses_path} matches a frame time of {sequence_path}")
    order = np.argsort(i_frame)
    frames = [FrameSource(int(i), (lambda i=int(i): sequence.volume(i)), poses[j], sequence.probe)
              for i, j in zip(i_frame[order], i_pose[order])]
    return frames, sequence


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
    pixel_mm = float(np.linalg.norm(config.T_probe_from_image[:3, :2], axis=0).mean())
    shrink = max(1, int(round(spacing / pixel_mm))) if spacing else 1
    seq = read_plus_sequence(path, config.T_probe_from_image, slab_thickness_mm=spacing or 0.5, shrink=shrink)
    frames = [FrameSource(k, (lambda v=v: v), T) for k, v, T in
              zip(seq.frame_numbers, seq.volumes, seq.T_reference_from_volume)]
    return frames, (config.output_spacing_mm[0] if config.output_spacing_mm else None)
