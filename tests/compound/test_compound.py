"""Compounding against analytic volumes with known poses."""

import numpy as np
import pytest

from echofusion.compound import (CompoundConfig, Compounder, compound_volumes, grid_around, grid_for_volumes,
                                 quality_weights, sector_mask)
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume

N = 48  # voxels a side, 1 mm
ORIGIN = (-(N - 1) / 2, 0.0, -(N - 1) / 2)  # the simulator's convention: beams along +y from y < 0
SECTOR = SectorGeometry(apex_mm=(0.0, -10.0, 0.0), azimuth_fov_deg=70, elevation_fov_deg=60,
                        radius_min_mm=10.0, radius_max_mm=80.0)
GRADIENT = np.array([0.5, -0.3, 0.8])  # grey value per mm along model x, y, z


def ramp_model(points_model_mm):
    return points_model_mm @ GRADIENT + 100.0


def view_of(field, T_model_from_volume, value_dtype=np.float32):
    """A volume whose voxels hold ``field`` (a function of model-frame points) seen with this pose."""
    grid = Volume(np.zeros((N, N, N), np.float32), (1.0, 1.0, 1.0), ORIGIN)
    nz, ny, nx = grid.shape
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    pts = grid.physical_points(np.stack([i, j, k], -1).reshape(-1, 3).astype(float))
    values = field(se3.apply(T_model_from_volume, pts)).reshape(grid.shape)
    return grid.with_array(values.astype(value_dtype))


POSES = [se3.from_rotvec_deg([0, 0, 0], [0, 0, 0]),
         se3.from_rotvec_deg([0, 20, 8], [6.0, -2.0, 3.0]),
         se3.from_rotvec_deg([-12, -25, 0], [-5.0, 3.0, -4.0])]


@pytest.mark.parametrize("mode", ["mean", "weighted", "max", "latest"])
def test_ramp_seen_in_rotated_partial_views_is_reconstructed(mode):
    """A linear ramp fixed in the model frame, seen through shifted/rotated sector views with known
    poses: every mode gives back the ramp where the views reach (all views agree there)."""
    volumes = [view_of(ramp_model, T) for T in POSES]
    config = CompoundConfig(mode=mode, spacing_mm=1.0, margin_mm=0.0)
    grid = grid_for_volumes(volumes, POSES, 1.0, 0.0, [SECTOR] * 3)
    comp = Compounder(grid, config)
    for v, T in zip(volumes, POSES):
        comp.add(v, T, SECTOR)
    result, covered = comp.result(), comp.covered()
    pts = result.physical_points(np.stack(np.meshgrid(*[np.arange(s) for s in result.shape[::-1]], indexing="ij"),
                                          -1).transpose(2, 1, 0, 3).reshape(-1, 3).astype(float))
    expected = ramp_model(pts).reshape(result.shape)
    assert covered.sum() > 20_000  # the views really overlap the grid
    err = np.abs(result.array - expected)[covered]
    # linear interpolation of a linear field is exact away from the masks' borders; at a border the
    # normalised interpolation mixes neighbours less than one voxel away: |gradient| * sqrt(3) mm at most
    assert err.max() < np.linalg.norm(GRADIENT) * np.sqrt(3) + 1e-3
    # weighted: the smoothly varying weights skew the interpolation within a voxel a little
    assert np.median(err) < (0.05 if mode == "weighted" else 1e-3)
    assert np.all(result.array[~covered] == 0)


def test_partial_views_are_partial():
    """The sector limits what a view contributes: a voxel outside every sector stays uncovered."""
    v = view_of(ramp_model, POSES[0])
    grid = grid_for_volumes([v], [POSES[0]], 1.0, 0.0)
    comp = Compounder(grid, CompoundConfig(mode="mean"))
    comp.add(v, POSES[0], SECTOR)
    w = comp.weight().array
    mask = sector_mask(v, SECTOR)
    assert grid.same_grid(v)  # identity pose, 1 mm: the grid is the volume's own grid
    assert np.all(w[mask == 0] < 1.0) and np.all(w[(mask == 1)] > 0)
    assert 0.1 < mask.mean() < 0.9


def _constant_views():
    """Three constant volumes (10, 20, 60) shifted along x by 0, 8, 16 mm, added in that order."""
    poses = [se3.make_pose(translation_mm=(dx, 0, 0)) for dx in (0.0, 8.0, 16.0)]
    volumes = [Volume(np.full((20, 20, 20), c, np.float32), (1, 1, 1), (0, 0, 0)) for c in (10.0, 20.0, 60.0)]
    grid = grid_around(np.array([[0, 0, 0], [35, 19, 19]], float), 1.0, 0.0)
    return volumes, poses, grid


@pytest.mark.parametrize("mode, all_three, only_first, first_two", [
    ("mean", 30.0, 10.0, 15.0), ("max", 60.0, 10.0, 20.0), ("latest", 60.0, 10.0, 20.0)])
def test_mode_semantics_on_overlapping_constants(mode, all_three, only_first, first_two):
    volumes, poses, grid = _constant_views()
    out = compound_volumes(volumes, poses, CompoundConfig(mode=mode, interpolation="nearest"), grid=grid)
    a = out.array
    # grid x index = model x in mm; volumes cover x in [0,19], [8,27], [16,35]
    assert a[10, 10, 17] == pytest.approx(all_three)
    assert a[10, 10, 3] == pytest.approx(only_first)
    assert a[10, 10, 12] == pytest.approx(first_two)


def test_latest_follows_insertion_order_and_max_ignores_it():
    volumes, poses, grid = _constant_views()
    order = [2, 1, 0]
    latest = compound_volumes([volumes[i] for i in order], [poses[i] for i in order],
                              CompoundConfig(mode="latest", interpolation="nearest"), grid=grid).array
    mx = compound_volumes([volumes[i] for i in order], [poses[i] for i in order],
                          CompoundConfig(mode="max", interpolation="nearest"), grid=grid).array
    assert latest[10, 10, 17] == pytest.approx(10.0)
    assert mx[10, 10, 17] == pytest.approx(60.0)


def test_incremental_equals_batch():
    volumes = [view_of(ramp_model, T) for T in POSES]
    config = CompoundConfig(mode="weighted", spacing_mm=1.5, margin_mm=2.0)
    batch = compound_volumes(volumes, POSES, config, sectors=SECTOR)
    comp = Compounder(batch, config)
    for v, T in zip(volumes, POSES):
        comp.add(v, T, SECTOR)
    np.testing.assert_allclose(comp.result().array, batch.array, atol=1e-4)
    assert batch.spacing_zyx_mm == (1.5, 1.5, 1.5)


def test_weighted_prefers_shallow_over_deep():
    """Two views disagree about one point: the view that sees it shallow wins in weighted mode."""
    shallow = Volume(np.full((N, N, N), 100.0, np.float32), (1, 1, 1), ORIGIN)
    deep = shallow.with_array(np.full((N, N, N), 200.0, np.float32))
    point_model = np.array([0.0, 10.0, 0.0])
    T_shallow = se3.make_pose()  # the point sits 10 mm below the top face
    T_deep = se3.make_pose(translation_mm=(0.0, -30.0, 0.0))  # 40 mm below the top face of this view
    sector = SectorGeometry(apex_mm=(0.0, -10.0, 0.0), azimuth_fov_deg=90, elevation_fov_deg=90,
                            radius_min_mm=5.0, radius_max_mm=100.0)
    grid = grid_around(point_model[None], 1.0, 2.0)
    cfg = CompoundConfig(mode="weighted", depth_attenuation_per_mm=0.03, shadow_strength=0.0)
    w = compound_volumes([shallow, deep], [T_shallow, T_deep], cfg, grid=grid, sectors=sector).array[2, 2, 2]
    m = compound_volumes([shallow, deep], [T_shallow, T_deep], CompoundConfig(mode="mean"), grid=grid,
                         sectors=sector).array[2, 2, 2]
    assert m == pytest.approx(150.0, abs=1e-3)
    # weights exp(-0.03 * 20) and exp(-0.03 * 50): expected weighted mean 100 + 100 * w_deep / (w_s + w_d)
    ws, wd = np.exp(-0.03 * 20.0), np.exp(-0.03 * 50.0)
    assert w == pytest.approx(100.0 + 100.0 * wd / (ws + wd), abs=0.5)


def test_quality_weights_depth_shadow_edge():
    v = Volume(np.full((N, N, N), 50.0, np.float32), (1, 1, 1), ORIGIN)
    arr = v.array.copy()
    arr[:, 15:18, 26:34] = 255.0  # a bright reflector slab across the beam, x in [26, 34), 3 mm thick
    v = v.with_array(arr)
    cfg = CompoundConfig(edge_falloff_deg=5.0, shadow_strength=3.0, shadow_threshold=0.7)
    w = quality_weights(v, SECTOR, cfg)
    inside = sector_mask(v, SECTOR) > 0
    assert np.all(w[~inside] == 0) and np.mean(w[inside] > 0) > 0.9 and w.max() <= 1.0
    # shadow: behind the reflector (x index 30) vs at the same depth beside it, mirrored about the
    # centre line x = 23.5 (x index 17): excess (1 - 0.7) * 3 mm -> weight ratio exp(-3 * 0.9)
    behind, beside = w[24, 30, 30], w[24, 30, 47 - 30]
    assert behind / beside == pytest.approx(np.exp(-3.0 * 0.9), rel=1e-3)
    assert w[24, 10, 30] == pytest.approx(w[24, 10, 17], rel=1e-5)  # in front of the reflector: no shadow
    beam = w[23, 20:45, 23]
    assert np.all(np.diff(beam[beam > 0]) <= 1e-6) and beam[-1] < beam[0]
    # edge: weight ramps to 0 toward the sector edge along azimuth at fixed depth
    row = w[23, 40, :23]
    nz = row[row > 0]
    assert nz[0] < 0.5 * nz[-1]


def test_bad_inputs_raise_input_error():
    v = Volume(np.zeros((8, 8, 8), np.float32))
    with pytest.raises(InputError, match="mode"):
        compound_volumes([v], [np.eye(4)], CompoundConfig(mode="median"))
    with pytest.raises(InputError, match="rigid"):
        compound_volumes([v], [np.diag([2.0, 1, 1, 1])])
    with pytest.raises(InputError, match="poses"):
        compound_volumes([v, v], [np.eye(4)])
    with pytest.raises(InputError, match="exceeds"):
        grid_around(np.array([[0, 0, 0], [1000, 1000, 1000]], float), 0.1, 0.0)
    with pytest.raises(InputError):
        compound_volumes([], [])


def test_grid_around_contains_points_with_margin():
    pts = np.array([[-3.0, 2.0, 5.0], [10.0, 7.5, 9.0]])
    g = grid_around(pts, 0.5, 2.0)
    assert g.spacing_zyx_mm == (0.5, 0.5, 0.5)
    np.testing.assert_allclose(g.origin_xyz_mm, pts.min(0) - 2.0)
    far = g.physical_points(np.array([[g.shape[2] - 1, g.shape[1] - 1, g.shape[0] - 1]], float))[0]
    assert np.all(far >= pts.max(0) + 2.0 - 1e-9) and np.all(far < pts.max(0) + 2.0 + 0.5)


def test_compound_a_sequence_with_a_trajectory():
    """trajectory_frames + compound_frames (what `echofusion compound` and the pipeline use): frames
    without a pose are skipped, the grid is made around the given points."""
    from echofusion.compound import compound_frames, trajectory_frames
    from echofusion.io.sequence import Frame, Sequence

    volumes = [view_of(ramp_model, T) for T in POSES]
    seq = Sequence(frames=[Frame(index=i, time_s=0.25 * i) for i in range(3)], probe=SECTOR, _in_memory=volumes)
    frames = trajectory_frames(seq, [0.0, 0.5], np.stack([POSES[0], POSES[2]]))
    assert [f.index for f in frames] == [0, 2]
    comp = compound_frames(frames, CompoundConfig(mode="mean", spacing_mm=1.0, margin_mm=0.0),
                           grid_points_model_mm=np.array([[-10.0, 10.0, -10.0], [10.0, 30.0, 10.0]]))
    assert comp.grid.shape == (21, 21, 21) and comp.frames_added == 2
    pts = comp.grid.physical_points(np.argwhere(comp.covered())[:, ::-1].astype(float))
    np.testing.assert_allclose(comp.result().array[comp.covered()], ramp_model(pts), atol=2.0)
    with pytest.raises(InputError, match="matches"):
        trajectory_frames(seq, [9.0], POSES[:1])


@pytest.mark.parametrize("interpolation", ["linear", "nearest"])
def test_sphere_seen_in_rotated_partial_views(interpolation):
    """A sphere (radius 9 mm, centre off-axis) fixed in the model frame, seen through three rotated
    partial sector views: the compounded volume thresholded at half its contrast is the sphere."""
    centre = np.array([2.0, 22.0, -3.0])

    def sphere(points_model_mm):
        return np.where(np.linalg.norm(points_model_mm - centre, axis=1) <= 9.0, 200.0, 20.0)

    volumes = [view_of(sphere, T) for T in POSES]
    grid = grid_around(np.array([centre - 12, centre + 12]), 0.5, 0.0)
    comp = Compounder(grid, CompoundConfig(mode="mean", interpolation=interpolation))
    for v, T in zip(volumes, POSES):
        comp.add(v, T, SECTOR)
    covered = comp.covered()
    assert covered.mean() > 0.95
    pts = grid.physical_points(np.argwhere(np.ones(grid.shape, bool))[:, ::-1].astype(float))
    truth = (np.linalg.norm(pts - centre, axis=1) <= 9.0).reshape(grid.shape)
    recon = comp.result().array > 110.0
    both = covered
    dice = 2 * (recon & truth & both).sum() / ((recon & both).sum() + (truth & both).sum())
    assert dice > 0.95
    # the boundary is within one source voxel (1 mm) of the true sphere
    wrong = pts[((recon != truth) & both).ravel()]
    assert np.all(np.abs(np.linalg.norm(wrong - centre, axis=1) - 9.0) < 1.0)


def test_subgrid_restriction_loses_nothing():
    """Resampling only the part of the grid a volume's footprint reaches gives the same result as
    resampling the whole grid."""

    class WholeGrid(Compounder):
        def _subgrid(self, volume, T, sector):
            return tuple(slice(0, n) for n in self.grid.shape)

    sector = SectorGeometry(apex_mm=(0.0, -10.0, 0.0), azimuth_fov_deg=80, elevation_fov_deg=75,
                            radius_min_mm=10.0, radius_max_mm=70.0)
    volumes = [view_of(ramp_model, T) for T in POSES]
    grid = grid_around(np.array([[-45.0, -20.0, -45.0], [45.0, 75.0, 45.0]]), 1.0, 0.0)
    for mode in ("weighted", "latest"):
        a, b = Compounder(grid, CompoundConfig(mode=mode)), WholeGrid(grid, CompoundConfig(mode=mode))
        for v, T in zip(volumes, POSES):
            a.add(v, T, sector)
            b.add(v, T, sector)
        np.testing.assert_array_equal(a.covered(), b.covered())
        np.testing.assert_allclose(a.result().array, b.result().array, atol=1e-4)
