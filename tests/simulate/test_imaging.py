"""Image formation against known answers: Rayleigh speckle, shadow depth behind bone, sector."""

import dataclasses
import math

import numpy as np
import pytest

from echofusion.geometry.sector import SectorGeometry
from echofusion.simulate.config import ImagingConfig
from scipy import ndimage

from echofusion.simulate.imaging import envelope_from_tissue, iq_from_tissue, log_compress, make_beam_grid, scan_convert
from echofusion.simulate.tissues import ATTENUATION_DB_MM, ID, IMPEDANCE_MRAYL

SECTOR = SectorGeometry(apex_mm=(0.0, -10.0, 0.0), azimuth_fov_deg=60, elevation_fov_deg=50,
                        radius_min_mm=10.0, radius_max_mm=75.0)


@pytest.fixture(scope="module")
def beams():
    return make_beam_grid(SECTOR, (48, 48, 48), 1.5, (-35.25, 0.0, -35.25), ImagingConfig())


def test_homogeneous_speckle_has_rayleigh_snr(beams):
    """Envelope of band-limited complex Gaussian scatterers: mean/std = sqrt(pi / (4 - pi)) = 1.913."""
    cfg = ImagingConfig(noise_floor_db=-200.0)
    tissue = np.full(beams.shape, ID["fetal_soft"], np.uint8)
    env = envelope_from_tissue(tissue, beams, cfg, np.random.default_rng(0))
    core = env[5:-5, 5:-5, 5:-5]
    snr = core.mean(axis=(1, 2)) / core.std(axis=(1, 2))       # per depth: gain varies only with range
    rayleigh = math.sqrt(math.pi / (4 - math.pi))
    assert abs(np.median(snr) - rayleigh) < 0.1
    # scan conversion interpolates I and Q linearly: the Cartesian envelope stays Rayleigh
    re, im = iq_from_tissue(tissue, beams, cfg, np.random.default_rng(0))
    vol = np.hypot(scan_convert(re, beams), scan_convert(im, beams))
    core = ndimage.binary_erosion(beams.inside, iterations=2)
    for y0 in (8, 20, 32):                 # slabs 8 voxels thick across the sector
        region = core.copy()
        region[:, :y0] = False
        region[:, y0 + 8:] = False
        assert abs(vol[region].mean() / vol[region].std() - rayleigh) < 0.15


def test_shadow_behind_bone_matches_attenuation_and_reflection(beams):
    """A bone plate across half of the beams: behind it the envelope drops by the round-trip loss
    2 (alpha d + 2 * 10 log10(1 / (1 - R^2))) dB, known from the tissue table."""
    cfg = ImagingConfig(noise_floor_db=-200.0)
    n_r, n_az, n_el = beams.shape
    tissue = np.full(beams.shape, ID["fetal_soft"], np.uint8)
    k0, thick = n_r // 3, 3
    tissue[k0:k0 + thick, : n_az // 2] = ID["bone"]
    env = envelope_from_tissue(tissue, beams, cfg, np.random.default_rng(1))
    behind = slice(k0 + thick + 3, k0 + thick + 15)
    shadowed = env[behind, 3: n_az // 2 - 3].mean()
    clear = env[behind, n_az // 2 + 3: -3].mean()
    drop_db = 20 * math.log10(clear / shadowed)
    zs, zb = IMPEDANCE_MRAYL[ID["fetal_soft"]], IMPEDANCE_MRAYL[ID["bone"]]
    r = abs(zb - zs) / (zb + zs)
    dr = beams.range_step_mm
    expected = 2 * (ATTENUATION_DB_MM[ID["bone"]] - ATTENUATION_DB_MM[ID["fetal_soft"]]) * thick * dr \
        + 2 * 2 * 10 * math.log10(1 / (1 - r ** 2))
    assert drop_db > 10.0
    assert abs(drop_db - expected) < 1.0
    # along the same beams: in front of the plate vs behind it, the bone's loss plus the known net
    # depth dependence of soft tissue (depth gain minus attenuation) between the two windows
    front = slice(k0 - 15, k0 - 3)
    in_front = env[front, 3: n_az // 2 - 3].mean()
    front_back_db = 20 * math.log10(in_front / shadowed)
    soft = ATTENUATION_DB_MM[ID["fetal_soft"]]
    gain_db_per_mm = cfg.tgc_fraction * 2 * cfg.soft_tissue_attenuation_db_mm
    distance_mm = (behind.start - front.start) * dr           # between matching samples of the windows
    expected_fb = expected + (2 * soft - gain_db_per_mm) * distance_mm
    assert front_back_db > 10.0
    assert abs(front_back_db - expected_fb) < 1.0


def test_log_compression_and_sector_mask(beams):
    cfg = ImagingConfig()
    grey = log_compress(np.array([0.0, 10 ** (-cfg.dynamic_range_db / 20), 1.0, 10.0]), cfg)
    assert grey[0] == 1.0 and grey[1] == pytest.approx(1.0) and grey[2] == 255 and grey[3] == 255
    ones = scan_convert(np.ones(beams.shape, np.float32), beams)
    assert np.allclose(ones[beams.inside], 1.0, atol=1e-6) and np.all(ones[~beams.inside] == 0.0)


@pytest.mark.parametrize("axis", ["+x", "-z"])
def test_other_beam_axes_and_curvilinear_sectors(axis):
    sector = SectorGeometry(apex_mm=(-50.0, 0.0, 0.0) if axis == "+x" else (0.0, 30.0, 50.0), beam_axis=axis,
                            azimuth_fov_deg=60, elevation_fov_deg=50, radius_min_mm=15.0, radius_max_mm=90.0,
                            azimuth_offset_mm=12.0)
    beams = make_beam_grid(sector, (32, 32, 32), 2.0, (-31.0, 0.0, -31.0), ImagingConfig())
    pts = beams.points_volume_mm.reshape(-1, 3)
    az, el, r = sector.beam_coordinates(pts)
    # the samples lie on their beams: the radii and angles they were built from come back
    assert np.allclose(r.reshape(beams.shape), beams.radius_mm[:, None, None], atol=1e-3)
    assert np.allclose(az.reshape(beams.shape), beams.azimuth_rad[None, :, None], atol=1e-6)
    assert np.allclose(el.reshape(beams.shape), beams.elevation_rad[None, None, :], atol=1e-6)
    # the samples cover the sector's fields of view and its radii down to the volume's far side
    assert abs(np.abs(az).max() - math.radians(30)) < 1e-6 and abs(np.abs(el).max() - math.radians(25)) < 1e-6
    assert r.min() == pytest.approx(15.0, abs=1e-3) and r.max() <= 90.0 + 2 * 2.0   # + a spacing and a step
    assert beams.inside.any() and not beams.inside.all()


def test_shadow_behind_the_skull_in_a_simulated_phantom_frame():
    """Gel behind the fetal head (beams through the skull) vs gel at the same range on beams that met
    nothing: darker by the round-trip loss the tissue table predicts along each beam (within 2 dB),
    and by at least 10 dB."""
    from echofusion.geometry import se3
    from echofusion.simulate import SimulationConfig
    from echofusion.simulate.simulator import _scene_tissue, build_scene
    from echofusion.simulate.tissues import IMPEDANCE_MRAYL as Z

    cfg = SimulationConfig(preset="phantom", frames=1, seed=6, size=64, spacing_mm=2.0)
    scene = build_scene(cfg)
    imaging = dataclasses.replace(cfg.imaging, noise_floor_db=-200.0)
    beams = make_beam_grid(scene.sector, (64,) * 3, 2.0, cfg.origin_xyz_mm(), imaging)
    body, grid = scene.fetus.rasterise(1.6)
    T_wv = scene.motion.T_world_from_volume[0]
    T_fv = se3.invert(scene.motion.T_world_from_fetus[0]) @ T_wv
    T_mv = se3.invert(scene.motion.T_world_from_mother[0]) @ T_wv
    tissue = _scene_tissue(beams.points_volume_mm.reshape(-1, 3), [(T_fv, body, grid)], T_mv,
                           scene.mother).reshape(beams.shape)
    env = envelope_from_tissue(tissue, beams, imaging, np.random.default_rng(0))
    # predicted round-trip loss (dB) along every beam down to each range (attenuation + interfaces)
    z = Z[tissue]
    refl = np.zeros_like(z)
    refl[1:] = np.abs(z[1:] - z[:-1]) / (z[1:] + z[:-1])
    one_way = ATTENUATION_DB_MM[tissue] * beams.range_step_mm - 10 * np.log10(1 - refl ** 2)
    loss = 2 * np.cumsum(one_way, axis=0)
    gel = tissue == ID["gel"]
    crossed = np.cumsum(~np.isin(tissue, [ID["gel"], ID["phantom_skin"]]), axis=0) > 0
    bone = np.cumsum(tissue == ID["bone"], axis=0) > 0
    drops = []
    for k in range(beams.shape[0] // 2, beams.shape[0] - 3):
        # beams well inside a shadow or well clear of anything (no PSF spill from the edges)
        # (shadowed gel at least 6 samples behind the fetus, so no echo of the head spills into it)
        shadow = ndimage.binary_erosion(bone[k] & np.all(gel[k - 6:k + 1], axis=0), iterations=3)
        clear = ndimage.binary_erosion(gel[k] & ~crossed[k], iterations=3)
        if shadow.sum() < 30 or clear.sum() < 30:
            continue
        measured = 20 * math.log10(env[k][clear].mean() / env[k][shadow].mean())
        predicted = 20 * math.log10(np.mean(10 ** (-loss[k][clear] / 20)) / np.mean(10 ** (-loss[k][shadow] / 20)))
        drops.append((measured, predicted))
    drops = np.array(drops)
    assert len(drops) >= 5
    assert np.median(drops[:, 0]) > 10.0
    assert np.median(np.abs(drops[:, 0] - drops[:, 1])) < 2.0
