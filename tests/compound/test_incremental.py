"""Compounding as the frames come (compound/incremental.py) gives the one-pass answer on the final
grid, also where the canvas placed around the first frame missed what later frames reach."""

import itertools

import numpy as np
import pytest

from echofusion.compound import CompoundConfig
from echofusion.compound import incremental
from echofusion.compound.compounder import Compounder
from echofusion.compound.incremental import IncrementalCompounder, box_difference, target_box_mm
from echofusion.geometry import se3
from echofusion.io.sequence import read_sequence


def test_box_difference_tiles_the_rest():
    need = (slice(0, 10), slice(2, 12), slice(5, 9))
    for done in [(slice(3, 6), slice(0, 20), slice(6, 7)), (slice(20, 30), slice(0, 5), slice(0, 5)),
                 (slice(0, 10), slice(2, 12), slice(5, 9)), (slice(-5, 4), slice(8, 30), slice(7, 100))]:
        grid = np.zeros((10, 12, 9), int)
        for box in box_difference(need, done):
            grid[box] += 1
        inside = np.zeros_like(grid, bool)
        inside[need] = True
        done_mask = np.zeros_like(inside)
        done_mask[tuple(slice(max(d.start, 0), max(d.stop, 0)) for d in done)] = True
        np.testing.assert_array_equal(grid, (inside & ~done_mask).astype(int))   # each missing voxel once


@pytest.fixture(scope="module")
def frames(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = simulate_sequence(SimulationConfig(preset="fetal-head", frames=5, seed=11, size=48, spacing_mm=2.0),
                            tmp_path_factory.mktemp("inc") / "seq", progress=False)
    seq = read_sequence(out)
    G0 = seq.groundtruth_pose(0)
    return seq, [(i, seq.volume(i), se3.invert(G0) @ seq.groundtruth_pose(i), seq.label(i).array)
                 for i in range(len(seq)) if seq.groundtruth_pose(i) is not None]


@pytest.mark.parametrize("mode,slack", [("weighted", 20.0), ("weighted", -25.0), ("max", -25.0), ("latest", 0.0)])
def test_incremental_equals_one_pass_on_the_final_grid(frames, monkeypatch, mode, slack):
    seq, items = frames
    monkeypatch.setattr(incremental, "SLACK_MM", slack)   # negative: a canvas smaller than the target
    config = CompoundConfig(mode=mode, spacing_mm=2.0, margin_mm=6.0)
    inc = IncrementalCompounder(config, seq.probe)
    for i, volume, T, label in items:
        inc.add(i, volume, T, *target_box_mm(label, volume, T))
    points = np.concatenate([se3.apply(T, volume.physical_points(np.argwhere(label > 0)[:, ::-1].astype(float)))
                             for _, volume, T, label in items])
    got = inc.result(points, lambda i: seq.volume(i))
    one_pass = Compounder(got.grid, config)
    for _, volume, T, _ in items:
        one_pass.add(volume, T, seq.probe)
    np.testing.assert_allclose(got.result().array, one_pass.result().array, rtol=1e-4, atol=1e-4)
    np.testing.assert_array_equal(got.covered(), one_pass.covered())
    assert got.covered().mean() > 0.2
    if mode != "latest" and slack < 0:   # the canvas missed parts the frames reach: filled in at the end
        offset = np.rint((np.array(inc.canvas.grid.origin_xyz_mm) - got.grid.origin_xyz_mm) / 2.0).astype(int)[::-1]
        missing = [box_difference(got.reach(v, T, seq.probe),
                                  tuple(slice(d.start + o, d.stop + o) for d, o in zip(inc.done[i], offset))
                                  if inc.done[i] is not None else None)
                   for i, v, T, _ in items]
        assert any(itertools.chain.from_iterable(missing))


def test_a_moved_frame_is_compounded_at_its_new_pose(frames):
    """:meth:`IncrementalCompounder.move` (a pose refined after the frame was compounded): the result
    is the one-pass answer with the new pose, not a blend of the old and new placements."""
    seq, items = frames
    config = CompoundConfig(mode="weighted", spacing_mm=2.0, margin_mm=6.0)
    inc = IncrementalCompounder(config, seq.probe)
    for i, volume, T, label in items:
        inc.add(i, volume, T, *target_box_mm(label, volume, T))
    moved_index, moved_volume, T_old, _ = items[2]
    T_new = se3.from_rotvec_deg([0.0, 0.0, 4.0], [3.0, -2.0, 1.0]) @ T_old
    inc.move(moved_index, T_new)
    points = np.concatenate([se3.apply(T, volume.physical_points(np.argwhere(label > 0)[:, ::-1].astype(float)))
                             for _, volume, T, label in items])
    got = inc.result(points, lambda i: seq.volume(i))
    one_pass = Compounder(got.grid, config)
    for i, volume, T, _ in items:
        one_pass.add(volume, T_new if i == moved_index else T, seq.probe)
    np.testing.assert_allclose(got.result().array, one_pass.result().array, rtol=1e-4, atol=1e-4)
    stale = Compounder(got.grid, config)
    for _, volume, T, _ in items:
        stale.add(volume, T, seq.probe)
    assert np.abs(got.result().array - stale.result().array).max() > 1.0     # the move shows
    with pytest.raises(KeyError):
        inc.move(999, T_new)
