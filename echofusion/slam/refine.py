"""The main model's frames aligned again against its final label models, once the last frame is in.

While tracking, frame k is aligned against the label models of frames 0..k-1: the first frames
meet a model of one or two views, with the far side and half the structures missing. Once every
frame is fused the models hold all the views, and each frame's outline and structures aligned
against them again (from its tracked pose, :func:`~echofusion.slam.volumetric.align_jointly`)
land closer to the truth. The first frame is aligned too (``refine_first``); its volume frame is
the model frame, so the tracker re-bases the model frame onto its refined pose
(:meth:`~echofusion.slam.tracker.Tracker.refine`: ``trajectory.tum`` still starts at the
identity). Measured with the shipped networks' labels on the tuning seeds
(``benchmarks/tuning.py --baseline-set tracking.refine=false``, ``docs/tracking.md``).

What an alignment needs of a frame is kept for this: its boundary points and their weights, an
even subsample of at most the alignment's ``max_points`` (float32: about 55 kB per frame with the
fetal head's 3000 outline and 1500 structure points), not the observations' signed-distance
volumes. The models are not fused again with the refined poses: a second pass that did
(re-fused, then aligned again) moved the tuning figures by 0.01 mm / 0.00 deg.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.slam.config import VolumetricConfig
from echofusion.slam.label_observation import LabelObservation
from echofusion.slam.volumetric import SDFModel, align_jointly, even_subsample, volumetric_ok


@dataclasses.dataclass(frozen=True)
class AlignmentPoints:
    """What :func:`~echofusion.slam.volumetric.align_jointly` reads of an observation: its boundary
    points (N, 3) float32 mm in the volume frame and their weights (N,) (None: all 1)."""

    points_volume_mm: np.ndarray
    weights: np.ndarray | None

    @classmethod
    def of(cls, observation: LabelObservation, max_points: int) -> "AlignmentPoints":
        """The points an alignment with ``max_points`` would use (the same even subsample)."""
        k = even_subsample(len(observation.points_volume_mm), int(max_points))
        weights = None if observation.weights is None else np.asarray(observation.weights, np.float32)[k]
        return cls(np.asarray(observation.points_volume_mm, np.float32)[k], weights)


def refine_poses(outline: SDFModel, structures: SDFModel, kept: dict[int, tuple[AlignmentPoints, AlignmentPoints]],
                 T_model_from_volume: dict[int, np.ndarray], gate: VolumetricConfig) -> dict[int, np.ndarray]:
    """Every frame of ``kept`` ({frame: (outline points, structure points)}) aligned again from its
    pose in ``T_model_from_volume`` ({frame: 4x4 mm}) against the final ``outline`` and
    ``structures`` models; returns {frame: refined ``T_model_from_volume``} of the frames whose
    structures pass ``gate`` (:func:`~echofusion.slam.volumetric.volumetric_ok`) at the new pose;
    the others keep theirs and are left out."""
    refined = {}
    for index in sorted(kept):
        outline_points, structure_points = kept[index]
        T, (_, check) = align_jointly([(outline, outline_points), (structures, structure_points)],
                                      T_model_from_volume[index])
        if volumetric_ok(check, gate)[0]:
            refined[index] = T
    return refined
