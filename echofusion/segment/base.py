"""What every segmenter returns, so the pipeline does not care which one runs (network or oracle)."""

from __future__ import annotations

import dataclasses
from typing import Protocol

import numpy as np

from echofusion.io.volume import Volume


@dataclasses.dataclass
class SegmentationResult:
    """Foreground probability (Z, Y, X) float32 in [0, 1] and the binary mask (Z, Y, X) uint8 (1 = target),
    on the grid of the input volume; ``structures`` (Z, Y, X) uint8, 1 = the target's internal
    structures inside the mask (falx, choroid plexus, ventricles, eyes: they pin the target's
    orientation down), or None when the segmenter does not give them; ``structure_probability``
    (Z, Y, X) float32 theirs, when the segmenter gives it."""

    probability: np.ndarray
    mask: np.ndarray
    structures: np.ndarray | None = None
    structure_probability: np.ndarray | None = None

    @classmethod
    def from_mask(cls, mask: np.ndarray, structures: np.ndarray | None = None) -> "SegmentationResult":
        mask = (np.asarray(mask) > 0).astype(np.uint8)
        if structures is not None:
            structures = ((np.asarray(structures) > 0) & (mask > 0)).astype(np.uint8)
        return cls(probability=mask.astype(np.float32), mask=mask, structures=structures)

    @property
    def foreground_fraction(self) -> float:
        return float(self.mask.mean())


class Segmenter(Protocol):
    """Anything that segments one volume of a sequence. ``frame_index`` (the frame's place in the
    run, 0-based) lets an oracle look up the sequence's own label; a network ignores it.
    ``is_oracle``: the labels are the sequence's own (a run does not write them again into
    ``segmentations/``, and they are no segmentation result to evaluate); a segmenter without the
    attribute counts as not an oracle."""

    is_oracle: bool

    def segment(self, volume: Volume, frame_index: int | None = None) -> SegmentationResult: ...
