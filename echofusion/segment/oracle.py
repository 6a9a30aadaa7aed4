"""The oracle segmenter: the sequence's own labels, to tell tracking errors from segmentation errors."""

from __future__ import annotations

from echofusion.errors import InputError
from echofusion.io.sequence import Sequence
from echofusion.io.volume import Volume
from echofusion.segment.base import SegmentationResult


STRUCTURE_KEY = "structure_label"     # sequence.json's per-frame key of the internal structures (simulator)


class OracleSegmenter:
    """Returns label ``frame_index`` of ``sequence`` (uint8, 1 = target) as a :class:`SegmentationResult`,
    with the frame's internal structures (``structure_label``) when the sequence has them."""

    is_oracle = True

    def __init__(self, sequence: Sequence):
        if not sequence.has_labels():
            raise InputError("--segmenter oracle needs a sequence with labels (labels/ in sequence.json)")
        self.sequence = sequence

    def segment(self, volume: Volume, frame_index: int | None = None) -> SegmentationResult:
        if frame_index is None:
            raise InputError("the oracle segmenter needs the frame index")
        label = self.sequence.label(frame_index)
        if label is None or label.shape != volume.shape:
            raise InputError(f"frame {frame_index}: the label does not match the volume grid")
        structures = self.sequence.extra_volume(frame_index, STRUCTURE_KEY) if self.gives_structures else None
        return SegmentationResult.from_mask(label.array, None if structures is None else structures.array)

    @property
    def gives_structures(self) -> bool:
        """Whether the sequence holds internal-structure labels (every frame names one)."""
        return bool(self.sequence.frames) and all(STRUCTURE_KEY in f.extra for f in self.sequence.frames)
