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


def test_surface_distances_by_side_on_a_shifted_sphere():
    """A predicted ball shifted 1.5 mm along the beam against the true sphere: a point at angle t from
    the beam is 1.5 |cos t| mm off, and |cos t| is uniform over a sphere's area, so the probe-facing
    and far sides (|cos t| in [0.5, 1]) have a median of 1.125 mm, the flanks (|cos t| <= 0.5) 0.375
    mm; a cut by the sector edge is left out."""
    from skimage.measure import marching_cubes

    from echofusion.io.volume import Volume
    from echofusion.segment.accuracy import surface_distances_by_side

    n, r = 64, 18.0
    vol = Volume(np.zeros((n, n, n), np.float32), spacing_zyx_mm=(1.0, 1.0, 1.0), origin_xyz_mm=(0.0, 0.0, 0.0))
    z, y, x = np.meshgrid(*(np.arange(n, dtype=float),) * 3, indexing="ij")
    c = np.array([32.0, 32.0, 32.0])
    sdf = np.sqrt((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) - r
    verts, faces, _, _ = marching_cubes(sdf, 0.0)
    true_v = verts[:, ::-1]                                    # (x, y, z) mm: identity grid
    shifted = np.sqrt((x - c[0]) ** 2 + (y - c[1] - 1.5) ** 2 + (z - c[2]) ** 2) - r
    prob = 1.0 / (1.0 + np.exp(shifted / 0.7))                 # a soft ball, 0.5 on its surface
    apex = (32.0, -40.0, 32.0)                                 # the beam runs along +y
    d = surface_distances_by_side(prob, vol, true_v, faces, apex)
    for side in ("probe_facing", "far_side"):
        assert np.median(d[side]) == pytest.approx(1.125, abs=0.1)
    assert np.median(d["flanks"]) == pytest.approx(0.375, abs=0.1)
    inside = np.ones((n, n, n), bool)
    inside[:, 40:, :] = False                                  # the sector ends at y = 40
    cut = surface_distances_by_side(prob, vol, true_v, faces, apex, inside=inside)
    assert len(cut["far_side"]) < 0.2 * len(d["far_side"]) and len(cut["probe_facing"]) == len(d["probe_facing"])


def test_sides_and_the_sector_edge_margin():
    """The sides follow the angle to the beam through the centre (limits at 60 degrees); a point is
    kept when it is on the grid and more than the margin from the sector's edge."""
    from echofusion.io.volume import Volume
    from echofusion.segment.accuracy import away_from_sector_edge, side_masks
    from echofusion.slam.label_observation import sector_edge_distance_mm

    centre, apex = np.array([10.0, 10.0, 10.0]), np.array([10.0, -30.0, 10.0])     # beam along +y
    angles = np.radians([0.0, 55.0, 65.0, 90.0, 115.0, 125.0, 180.0])           # from the beam
    points = centre + 5.0 * np.stack([np.sin(angles), np.cos(angles), np.zeros_like(angles)], axis=1)
    sides = side_masks(points, centre, apex)
    assert sides["far_side"].tolist() == [True, True, False, False, False, False, False]
    assert sides["flanks"].tolist() == [False, False, True, True, True, False, False]
    assert sides["probe_facing"].tolist() == [False, False, False, False, False, True, True]
    vol = Volume(np.zeros((20, 20, 20), np.float32), spacing_zyx_mm=(1.0, 1.0, 1.0), origin_xyz_mm=(0.0, 0.0, 0.0))
    inside = np.zeros((20, 20, 20), bool)
    inside[:, :, :15] = True                                                    # the sector ends at x = 15
    edge = sector_edge_distance_mm(inside, vol.spacing_zyx_mm)
    xs = np.array([[10.0, 10, 10], [12.5, 10, 10], [13.5, 10, 10], [10, 10, 25.0]])
    assert away_from_sector_edge(xs, vol, edge, 2.0).tolist() == [True, True, False, False]
    assert away_from_sector_edge(xs, vol, None, 2.0).tolist() == [True, True, True, False]
