"""Ultrasound image formation along the beams of a 3D sector, then scan conversion.

Beam space is (range, azimuth, elevation): ``n_r`` samples along each beam from the sector's
minimum radius to the deepest point of the volume, ``n_az`` x ``n_el`` beams across the fields of
view. Per sample the scene gives a tissue id; the echo model is

    rf = PSF * (echo * w + specular * R * w')     (w, w': complex Gaussian scatterers, Rayleigh envelope)
    envelope = |rf * T(r) + noise| * tgc(r)

with the round-trip transmission T(r) falling with the integrated attenuation and the
transmission losses at interfaces (bone: strong reflection, shadow behind), the depth gain
tgc(r) compensating most of the soft-tissue attenuation, and an electronic noise floor. The
log-compressed image is scan-converted to the Cartesian volume grid (zero outside the sector).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import ndimage

from echofusion.geometry.sector import SectorGeometry
from echofusion.simulate.config import ImagingConfig
from echofusion.simulate.tissues import ATTENUATION_DB_MM, ID, IMPEDANCE_MRAYL


@dataclasses.dataclass
class BeamGrid:
    """Beam-space sample grid of a sector over a volume grid, with its scan-conversion map.

    ``points_volume_mm`` (n_r, n_az, n_el, 3) float32 sample positions in the volume frame;
    ``radius_mm`` (n_r,); ``inside`` (Z, Y, X) bool sector mask of the volume grid; ``coords``
    (3, n_inside) float32 fractional beam-space indices (r, az, el) of the inside voxels.
    """

    sector: SectorGeometry
    shape_zyx: tuple[int, int, int]
    radius_mm: np.ndarray
    azimuth_rad: np.ndarray
    elevation_rad: np.ndarray
    points_volume_mm: np.ndarray
    inside: np.ndarray
    coords: np.ndarray
    _linear: object = None       # sparse (n_inside, n_beam) trilinear interpolation matrix, built on first use

    def linear_matrix(self):
        """The scan conversion as a sparse matrix: trilinear weights of the 8 beam samples around each
        inside voxel (the same as ``map_coordinates(order=1, mode='nearest')``)."""
        if self._linear is None:
            from scipy import sparse

            shape = np.array(self.shape)
            c = np.clip(self.coords, 0, (shape - 1)[:, None].astype(np.float32))
            base = np.minimum(np.floor(c).astype(np.int64), (shape - 2)[:, None].clip(0))
            frac = (c - base).astype(np.float32)
            weights = (1.0 - frac, frac)                                    # per axis: lower, upper corner
            strides = (shape[1] * shape[2], shape[2], 1)
            flat = base[0] * strides[0] + base[1] * strides[1] + base[2]
            n = c.shape[1]
            cols = np.empty((n, 8), np.int32)
            vals = np.empty((n, 8), np.float32)
            for corner in range(8):
                bits = ((corner >> 2) & 1, (corner >> 1) & 1, corner & 1)
                vals[:, corner] = weights[bits[0]][0] * weights[bits[1]][1] * weights[bits[2]][2]
                cols[:, corner] = flat + sum(b * st for b, st in zip(bits, strides))
            indptr = np.arange(0, 8 * n + 1, 8, dtype=np.int64)
            self._linear = sparse.csr_matrix((vals.ravel(), cols.ravel(), indptr), shape=(n, int(np.prod(shape))))
        return self._linear

    @property
    def shape(self) -> tuple[int, int, int]:
        return self.points_volume_mm.shape[:3]

    @property
    def range_step_mm(self) -> float:
        return float(self.radius_mm[1] - self.radius_mm[0]) if len(self.radius_mm) > 1 else 1.0


def volume_points(shape_zyx, spacing_mm: float, origin_xyz_mm) -> np.ndarray:
    """(Z, Y, X, 3) float64 voxel-centre positions (x, y, z mm) of an identity-direction grid."""
    nz, ny, nx = shape_zyx
    o = np.asarray(origin_xyz_mm, float)
    zz, yy, xx = np.meshgrid(o[2] + spacing_mm * np.arange(nz), o[1] + spacing_mm * np.arange(ny),
                             o[0] + spacing_mm * np.arange(nx), indexing="ij")
    return np.stack([xx, yy, zz], axis=-1)


def make_beam_grid(sector: SectorGeometry, shape_zyx, spacing_mm: float, origin_xyz_mm,
                   config: ImagingConfig) -> BeamGrid:
    """The beam-space grid of ``sector`` that covers the volume grid, and its scan-conversion map."""
    pts = volume_points(shape_zyx, spacing_mm, origin_xyz_mm)
    inside = sector.contains(pts)
    az, el, r = sector.beam_coordinates(pts[inside])
    r_in = r
    r_lo = float(sector.radius_min_mm)
    r_hi = float(min(sector.radius_max_mm, r_in.max() if r_in.size else sector.radius_max_mm)) + spacing_mm
    dr = config.range_step_vox * spacing_mm
    n_r = max(int(math.ceil((r_hi - r_lo) / dr)) + 1, 2)
    half_az, half_el = math.radians(sector.azimuth_fov_deg) / 2, math.radians(sector.elevation_fov_deg) / 2
    lateral = config.lateral_step_vox * spacing_mm
    n_az = max(int(math.ceil(2 * half_az * r_hi / lateral)) + 1, 3)
    n_el = max(int(math.ceil(2 * half_el * (r_hi - sector.elevation_offset_mm + sector.azimuth_offset_mm)
                             / lateral)) + 1, 3)
    radius = r_lo + dr * np.arange(n_r)
    azimuth = np.linspace(-half_az, half_az, n_az)
    elevation = np.linspace(-half_el, half_el, n_el)
    A, E, R = np.meshgrid(azimuth, elevation, radius, indexing="ij")
    points = sector.points_from_beam(A, E, R).transpose(2, 0, 1, 3).astype(np.float32)   # (r, az, el, 3)
    coords = np.stack([(r - r_lo) / dr,
                       (az + half_az) / (2 * half_az) * (n_az - 1),
                       (el + half_el) / (2 * half_el) * (n_el - 1)]).astype(np.float32)
    return BeamGrid(sector=sector, shape_zyx=tuple(shape_zyx), radius_mm=radius, azimuth_rad=azimuth,
                    elevation_rad=elevation, points_volume_mm=points, inside=inside, coords=coords)


def envelope_from_tissue(tissue: np.ndarray, beams: BeamGrid, config: ImagingConfig,
                         rng: np.random.Generator) -> np.ndarray:
    """(n_r, n_az, n_el) float32 envelope (after depth gain, before log compression) of a beam-space
    tissue-id array of the same shape."""
    re, im = iq_from_tissue(tissue, beams, config, rng)
    return np.sqrt(re * re + im * im)


def iq_from_tissue(tissue: np.ndarray, beams: BeamGrid, config: ImagingConfig,
                   rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """In-phase and quadrature parts (n_r, n_az, n_el) float32 of the demodulated echo (after depth
    gain) of a beam-space tissue-id array; the envelope is their magnitude. Scan-converting I and Q
    linearly keeps the envelope Rayleigh-distributed (a linear mix of complex Gaussians)."""
    amp, loss_db = scatter_amplitude(tissue, beams, config, rng)
    shape = amp.shape
    rf_re = amp * rng.standard_normal(shape, dtype=np.float32)
    rf_im = amp * rng.standard_normal(shape, dtype=np.float32)
    sigma = (config.axial_psf_samples, config.lateral_psf_samples, config.elevation_psf)
    rf_re = ndimage.gaussian_filter(rf_re, sigma, mode="nearest", truncate=3.0)
    rf_im = ndimage.gaussian_filter(rf_im, sigma, mode="nearest", truncate=3.0)
    # normalise the PSF so that a homogeneous unit-echo region has unit mean-square amplitude;
    # depth gain (TGC) in dB per range sample
    norm = 1.0 / math.sqrt(psf_power(sigma))
    tgc_db = depth_gain_db(beams.radius_mm - beams.radius_mm[0], config)
    ln10_20 = np.float32(math.log(10.0) / 20.0)
    gain = np.exp((tgc_db * ln10_20)).astype(np.float32)[:, None, None]
    trans = np.exp((tgc_db.astype(np.float32)[:, None, None] - loss_db) * ln10_20) * np.float32(norm)
    noise = np.float32(10.0 ** (config.noise_floor_db / 20.0) / math.sqrt(2.0)) * gain
    rf_re *= trans
    rf_re += noise * rng.standard_normal(shape, dtype=np.float32)
    rf_im *= trans
    rf_im += noise * rng.standard_normal(shape, dtype=np.float32)
    return rf_re, rf_im


def depth_gain_db(depth_mm: np.ndarray, config: ImagingConfig) -> np.ndarray:
    """The depth gain (TGC plus overall gain) in dB at ``depth_mm`` below the sector's top."""
    return config.tgc_fraction * 2.0 * config.soft_tissue_attenuation_db_mm * depth_mm + config.gain_db


def scatter_amplitude(tissue: np.ndarray, beams: BeamGrid, config: ImagingConfig,
                      rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Per beam sample of a (n_r, n_az, n_el) tissue-id array: the scattering amplitude (tissue echo,
    angle-dependent interface reflections, patchy bone, particles in fluid, near-field clutter) and
    the round-trip loss in dB in front of it (attenuation and transmission losses at interfaces:
    bone reflects strongly and shadows what lies behind). Both float32, same shape."""
    echo = config.echo_table()[tissue]
    att = ATTENUATION_DB_MM[tissue]
    z = IMPEDANCE_MRAYL[tissue]
    dr = np.float32(beams.range_step_mm)
    # interface reflection coefficients between consecutive range samples (sparse: interfaces only)
    edge = np.flatnonzero((tissue[1:] != tissue[:-1]).ravel()) + tissue[0].size
    z_flat = z.ravel()
    z_prev = z_flat[edge - tissue[0].size]
    refl = np.abs(z_flat[edge] - z_prev) / (z_flat[edge] + z_prev)
    # round trip: attenuation (2 x one-way) and transmission losses (1 - R^2) in both directions
    # (losses of the path in front of a sample, plus half of the sample's own attenuation)
    one_way = att * dr
    one_way.ravel()[edge] -= 10.0 * np.log10(1.0 - refl ** 2 + 1e-6)
    loss_db = 2.0 * (np.cumsum(one_way, axis=0) - one_way) + att * dr
    amp = echo
    amp.ravel()[edge] += config.specular_gain * refl * _incidence_weight(z, edge, beams, config.specular_power)
    if config.bone_patchiness > 0:
        bone = np.isin(tissue, (ID["bone"], ID["thin_bone"]))
        if bone.any():
            amp[bone] *= np.exp(config.bone_patchiness * smooth_field(tissue.shape, 6.0, rng)[bone])
    if config.particle_density > 0:
        # floating particles (vernix, debris) in fluid: sparse bright point scatterers
        picks = rng.integers(0, amp.size, size=int(config.particle_density * amp.size))
        picks = picks[tissue.ravel()[picks] == ID["fluid"]]
        amp.ravel()[picks] += np.float32(config.particle_echo)
    if config.clutter_level > 0:
        depth = beams.radius_mm - beams.radius_mm[0]
        amp += (config.clutter_level * np.exp(-depth / config.clutter_depth_mm)).astype(np.float32)[:, None, None]
    return amp, loss_db


def smooth_field(shape, correlation_samples: float, rng: np.random.Generator) -> np.ndarray:
    """A (shape) float32 Gaussian random field of unit std, correlated over about
    ``correlation_samples`` samples (white noise on a coarse grid, upsampled linearly)."""
    coarse = [max(2, int(math.ceil(n / correlation_samples)) + 1) for n in shape]
    field = rng.standard_normal(coarse).astype(np.float32)
    out = ndimage.zoom(field, [n / c for n, c in zip(shape, coarse)], order=1, mode="nearest", grid_mode=True)
    out = out[tuple(slice(0, n) for n in shape)]
    return (out - out.mean()) / max(float(out.std()), 1e-6)


def _incidence_weight(z: np.ndarray, edge: np.ndarray, beams: BeamGrid, power: float) -> np.ndarray:
    """cos(angle between beam and interface normal)^power at the interface samples ``edge`` (flat
    indices), from central differences of the smoothed impedance in beam space (range, azimuth and
    elevation steps converted to mm): interfaces facing the probe reflect strongly, interfaces along
    the beam hardly at all."""
    if power == 0 or edge.size == 0:
        return np.ones(edge.size, np.float32)
    zs = ndimage.gaussian_filter(z, 1.0, mode="nearest", truncate=2.0).ravel()
    n_r, n_az, n_el = z.shape
    ir, ia, ie = np.unravel_index(edge, z.shape)
    step = (n_az * n_el, n_el, 1)
    grads = []
    for k, (i, n) in enumerate(((ir, n_r), (ia, n_az), (ie, n_el))):
        up = np.where(i < n - 1, edge + step[k], edge)
        down = np.where(i > 0, edge - step[k], edge)
        grads.append((zs[up] - zs[down]) / np.maximum(((i < n - 1).astype(np.float32) + (i > 0)), 1))
    r = beams.radius_mm.astype(np.float32)[ir]
    g_r = grads[0] / np.float32(beams.range_step_mm)
    g_a = grads[1] / (r * np.float32(beams.azimuth_rad[1] - beams.azimuth_rad[0]))
    g_e = grads[2] / (r * np.float32(beams.elevation_rad[1] - beams.elevation_rad[0]))
    cos2 = g_r * g_r / (g_r * g_r + g_a * g_a + g_e * g_e + np.float32(1e-12))
    return (cos2 ** np.float32(power / 2.0)).astype(np.float32)


def psf_power(sigma) -> float:
    """Sum of squares of the normalised separable Gaussian kernel (the variance gain of the filter)."""
    power = 1.0
    for s in sigma:
        if s <= 0:
            continue
        radius = int(3.0 * s + 0.5)
        x = np.arange(-radius, radius + 1)
        k = np.exp(-0.5 * (x / s) ** 2)
        k /= k.sum()
        power *= float((k ** 2).sum())
    return power


def log_compress(envelope: np.ndarray, config: ImagingConfig) -> np.ndarray:
    """Envelope -> grey values in [1, 255] (float32): 20 log10, a ``dynamic_range_db`` window below
    0 dB, then the grey map ``window ** grey_gamma``."""
    db = 20.0 * np.log10(envelope + 1e-12)
    window = np.clip((db + config.dynamic_range_db) / config.dynamic_range_db, 0.0, 1.0)
    if config.grey_gamma != 1.0:
        window = window ** np.float32(config.grey_gamma)
    return np.clip(window * 255.0, 1.0, 255.0)


def scan_convert(beam_array: np.ndarray, beams: BeamGrid, order: int = 1) -> np.ndarray:
    """Resample a beam-space array onto the Cartesian volume grid (Z, Y, X) float32; 0 outside the sector."""
    out = np.zeros(beams.shape_zyx, np.float32)
    if order == 1:
        out[beams.inside] = beams.linear_matrix() @ np.ascontiguousarray(beam_array, np.float32).ravel()
    else:
        out[beams.inside] = ndimage.map_coordinates(beam_array, beams.coords, order=order, mode="nearest",
                                                    prefilter=False)
    return out
