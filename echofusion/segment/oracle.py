"""The oracle segmenter: the sequence's own labels, to tell tracking errors from segmentation errors."""

from __future__ import annotations

from echofusion.errors import InputError
from echofusion.io.sequence import Sequence
from echofusion.io.volume import Volume
from echofusion.segment.base import SegmentationResult


class OracleSegmenter:
    """Returns label ``frame_index`` of ``sequence`` (uint8, 1 = target) as a :class:`SegmentationResult`."""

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
        return SegmentationResult.from_mask(label.array)
