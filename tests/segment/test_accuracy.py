"""The accuracy measures on a case with known answers: a perfect and a grown segmentation."""

import numpy as np
import pytest

from echofusion.geometry.sector import SectorGeometry
from echofusion.io.sequence import SequenceWriter, read_sequence
from echofusion.io.volume import Volume
from echofusion.segment.accuracy import dice, evaluate_sequence, summarise
from echofusion.segment.base import SegmentationResult


def ball(n=48, r=12.0):
    z, y, x = np.mgrid[:n, :n, :n]
    return (((z - 23.5) ** 2 + (y - 26) ** 2 + (x - 23.5) ** 2) <= r ** 2).astype(np.uint8)


class Grown:
    """Returns a ball ``grow`` voxels larger than the label's (the same ball when 0), empty when the label is."""

    def __init__(self, seq, grow):
        self.seq, self.grow = seq, grow

    def segment(self, volume, frame_index=None):
        lab = self.seq.label(frame_index).array
        return SegmentationResult.from_mask(ball(r=12.0 + self.grow) if lab.any() else lab)


@pytest.fixture(scope="module")
def sequence(tmp_path_factory):
    n = 48
    origin = (-(n - 1) / 2, 0.0, -(n - 1) / 2)            # the simulator's grid: x = z = 0 is the centre line
    head = ball(n)
    probe = SectorGeometry(apex_mm=(0.0, -20.0, 0.0), azimuth_fov_deg=70, elevation_fov_deg=60,
                           radius_min_mm=20, radius_max_mm=90)
    out = tmp_path_factory.mktemp("acc") / "seq"
    with SequenceWriter(out, target="fetal-head", probe=probe) as w:
        w.add_frame(Volume(head * 100, origin_xyz_mm=origin), 0.0, label=Volume(head, origin_xyz_mm=origin))
        empty = np.zeros_like(head)
        w.add_frame(Volume(empty, origin_xyz_mm=origin), 0.25, label=Volume(empty, origin_xyz_mm=origin))
    return read_sequence(out)


def test_dice():
    a = np.zeros((4, 4, 4), bool)
    a[:2] = True
    assert dice(a, a) == 1.0 and dice(a, ~a) == 0.0 and dice(np.zeros_like(a), np.zeros_like(a)) == 1.0


def test_perfect_and_grown_segmentation(sequence):
    perfect = summarise(evaluate_sequence(Grown(sequence, 0), sequence))
    assert perfect["visible_frames"] == 1 and perfect["absent_frames"] == 1
    assert perfect["dice_mean"] == 1.0
    assert perfect["surface_mm_mean"] < 0.7                        # marching cubes vs voxel boundary
    assert perfect["absent_foreground_mean"] == 0.0
    grown = summarise(evaluate_sequence(Grown(sequence, 3), sequence))
    assert grown["surface_mm_mean"] == pytest.approx(3.0, abs=0.6)   # every surface point 3 mm out
    assert grown["dice_mean"] < 0.9
