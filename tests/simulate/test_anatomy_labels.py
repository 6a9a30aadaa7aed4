"""Anatomy, labels and configuration: exact label rasterisation, limbs, targets, phantom, sectors."""

import math

import numpy as np
import pytest
from scipy import ndimage

from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry
from echofusion.simulate import SimulationConfig, build_scene, iter_frames, target_surface_mesh
from echofusion.simulate.anatomy import build_fetus
from echofusion.simulate.imaging import volume_points
from echofusion.simulate.labels import shape_mask
from echofusion.simulate.shapes import Capsule, Ellipsoid
from echofusion.simulate.tissues import ID


def test_coarse_to_fine_label_equals_voxelwise_evaluation():
    cfg = SimulationConfig(frames=3, seed=2, size=64, spacing_mm=2.0)
    scene = build_scene(cfg)
    pts = volume_points((64,) * 3, 2.0, cfg.origin_xyz_mm()).astype(np.float32)
    for i in range(3):
        T = np.linalg.inv(scene.motion.T_world_from_fetus[i]) @ scene.motion.T_world_from_volume[i]
        fast = shape_mask(scene.fetus.target, T, pts, 2.0, scene.target_radius_mm, scene.fetus.target_centre_mm)
        exact = shape_mask(scene.fetus.target, T, pts, 2.0, 1e4, scene.fetus.target_centre_mm, stride=1)
        assert fast.sum() > 1000 and np.array_equal(fast, exact)


def test_ellipsoid_and_capsule_signed_distances_are_exact_on_known_points():
    e = Ellipsoid((1.0, 2.0, 3.0), (10.0, 20.0, 30.0))
    pts = np.array([[11.0, 2, 3], [1, 22, 3], [1, 2, 33], [1, 2, 3], [16.0, 2, 3]], np.float32)
    d = e.signed(pts)
    assert np.allclose(d[:3], 0, atol=1e-4) and d[3] < 0 and d[4] == pytest.approx(5.0, abs=1e-3)
    c = Capsule((0, 0, 0), (0, 0, 10), 2.0, 2.0)
    d = c.signed(np.array([[0, 0, 5], [3, 0, 5], [0, 0, 13]], np.float32))
    assert np.allclose(d, [-2.0, 1.0, 1.0], atol=1e-5)


def test_limbs_kick_and_the_cached_grid_equals_a_fresh_one():
    fetus = build_fetus(np.random.default_rng(0), 28.0, whole_body_target=False)
    body, grid = fetus.rasterise_body(1.5)
    rest = np.array([limb.rest_deg for limb in fetus.limbs])
    kick = rest.copy()
    kick[3] -= (40.0, 30.0)
    cache = {}
    a = fetus.with_limbs(body, grid, rest, cache).copy()
    b = fetus.with_limbs(body, grid, kick, cache).copy()
    again = fetus.with_limbs(body, grid, rest, cache)
    assert np.array_equal(a, again)
    assert np.array_equal(b, fetus.with_limbs(body, grid, kick))
    moved = a != b
    assert moved.sum() > 500                                  # the kicking leg moved
    assert np.all(np.isin(a[moved], [0, ID["fetal_soft"], ID["fetal_skin"], ID["bone"]]))
    assert (a == ID["bone"]).sum() > (body == ID["bone"]).sum()   # limb bones are painted


@pytest.mark.parametrize("preset", ["fetal-head", "phantom"])
def test_target_is_head_or_head_and_body_without_limbs(preset):
    scene = build_scene(SimulationConfig(preset=preset, frames=2, seed=1))
    fetus = scene.fetus
    torso_centre = [e for _, e in fetus.strokes if isinstance(e, Ellipsoid) and e.axes[2] > 1.4 * fetus.bpd_mm / 2]
    assert torso_centre
    inside_torso = fetus.target.signed(np.array([torso_centre[0].centre], np.float32))[0] < 0
    assert inside_torso == (preset == "phantom")
    assert fetus.target.signed(np.zeros((1, 3), np.float32))[0] < 0        # the head centre
    for limb in fetus.limbs:
        hand_or_foot = limb.strokes(limb.rest_deg)[2][1]
        assert fetus.target.signed(np.array([hand_or_foot.b], np.float32))[0] > 0


def test_target_surface_mesh_is_closed_and_encloses_the_target_volume():
    cfg = SimulationConfig(frames=1, seed=4)
    v, t = target_surface_mesh(cfg, spacing_mm=1.0)
    # signed volume of a closed, consistently oriented mesh (divergence theorem)
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    mesh_volume = abs(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
    fetus = build_scene(cfg).fetus
    lo, hi = fetus.target.bounds(0.0)
    axes = [np.arange(lo[k], hi[k] + 1.0, 1.0) for k in range(3)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3).astype(np.float32)
    voxel_volume = float((fetus.target.signed(g) <= 0).sum())
    assert mesh_volume == pytest.approx(voxel_volume, rel=0.02)
    edges = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2)                                               # watertight


def test_envelope_in_the_phantom_gel_is_rayleigh():
    """Homogeneous gel in simulated phantom frames: envelope SNR near sqrt(pi / (4 - pi)) = 1.913."""
    cfg = SimulationConfig(preset="phantom", frames=2, seed=6, size=64, spacing_mm=2.0, keep_envelope=True,
                           keep_tissue=True)
    rayleigh = math.sqrt(math.pi / (4 - math.pi))
    snrs = []
    pts = volume_points((cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm())
    origin = np.asarray(cfg.origin_xyz_mm())
    for f in iter_frames(cfg):
        sector = f.volume.array > 0
        gel = ndimage.binary_erosion((f.tissue == ID["gel"]) & sector, iterations=2)
        # keep the gel whose beam from the apex crosses nothing but gel (no shadow, no fetal echo)
        other = (sector & ~np.isin(f.tissue, [ID["gel"], ID["phantom_skin"]])).astype(np.uint8)
        other = ndimage.binary_dilation(other, iterations=3).astype(np.uint8)   # PSF spill of bright echoes
        cand = np.argwhere(gel)
        apex = np.asarray(f.sector.apex_mm)
        clear = np.ones(len(cand), bool)
        for t in np.linspace(0.05, 1.0, 40):
            p = apex + t * (pts[tuple(cand.T)] - apex)
            idx = ((p - origin) / cfg.spacing_mm)[:, ::-1].T
            clear &= ndimage.map_coordinates(other, idx, order=0, mode="constant", cval=0) == 0
        region_all = np.zeros_like(gel)
        region_all[tuple(cand[clear].T)] = True
        for y0 in range(8, 60, 8):            # slabs of 8 voxels: the depth gain hardly changes within one
            region = region_all.copy()
            region[:, :y0] = False
            region[:, y0 + 8:] = False
            if region.sum() > 1000:
                env = f.envelope[region]
                snrs.append(env.mean() / env.std())
    assert len(snrs) >= 4
    assert abs(np.median(snrs) - rayleigh) < 0.15


def test_other_beam_axis_sector():
    sector = SectorGeometry(apex_mm=(-80.0, 32.0, 0.0), beam_axis="+x", azimuth_fov_deg=70, elevation_fov_deg=60,
                            radius_min_mm=20.0, radius_max_mm=160.0)
    cfg = SimulationConfig(frames=1, seed=3, size=48, spacing_mm=2.5, sector=sector)
    f = next(iter(iter_frames(cfg)))
    pts = volume_points((48,) * 3, 2.5, cfg.origin_xyz_mm())
    inside = sector.contains(pts)
    assert np.all(f.volume.array[~inside] == 0) and np.all(f.volume.array[inside] > 0)
    assert f.target_visible and f.weak_label.array.sum() > 0


@pytest.mark.parametrize("kwargs", [dict(frames=0), dict(preset="uterus"), dict(probe="linear"), dict(size=8),
                                    dict(spacing_mm=0.0), dict(absent_frames=3, frames=3),
                                    dict(gestational_age_weeks=50.0), dict(sweep_deg=200.0)])
def test_bad_settings_raise_input_error(kwargs):
    with pytest.raises(InputError):
        SimulationConfig(**kwargs).validate()


def test_head_in_view_in_most_frames_of_a_forty_frame_sweep():
    cfg = SimulationConfig(frames=40, seed=9, size=40, spacing_mm=3.2)
    visible = [f.target_visible for f in iter_frames(cfg)]
    assert np.mean(visible) >= 0.9
