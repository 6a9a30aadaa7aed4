"""The second image-formation model ("psf" style), written apart from the beam-wise one.

The beam-wise model (``imaging.py``) forms the echo along the beams of the sector and
scan-converts it. This one works on the Cartesian volume grid itself:

* a scatterer field on the voxels: complex Gaussian amplitudes scaled by the tissue's echo, plus
  interface reflections from the gradient of the acoustic impedance, weighted by the angle between
  that gradient and the beam direction at the voxel (the ray from the apex);
* convolved with a depth-dependent point-spread function: a Gaussian with a fixed axial width and
  lateral (azimuth) and elevation widths that grow linearly with the distance from the apex,
  applied as a blend of a few depth bands (each band filtered with its own width);
* multiplied by the round-trip transmission (attenuation and interface losses, integrated along the
  beams and scan-converted), the depth gain and an electronic noise floor; log-compressed with the
  same display settings (dynamic range, gain, grey map) as the beam-wise model.

Speckle here has the texture of a voxel-grid PSF (axis-aligned, not fanning out with the beams),
the bright skull is thicker and smoother, and shadows are scan-converted rather than formed per
beam: a network trained on one style and tested on the other meets a different world.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from echofusion.simulate.config import ImagingConfig
from echofusion.simulate.imaging import (BeamGrid, depth_gain_db, psf_power, scan_convert, scatter_amplitude,
                                         volume_points)
from echofusion.simulate.tissues import IMPEDANCE_MRAYL

DEPTH_BANDS = 4          # PSF widths are exact at this many depths and blended linearly between them


def psf_grey(tissue_zyx: np.ndarray, tissue_beam: np.ndarray, beams: BeamGrid, spacing_mm: float,
             origin_xyz_mm, config: ImagingConfig, rng: np.random.Generator) -> np.ndarray:
    """(Z, Y, X) uint8 grey image of the "psf" style; 0 outside the sector.

    ``tissue_zyx``: (Z, Y, X) uint8 tissue ids at the voxel centres; ``tissue_beam``: the same scene
    sampled on ``beams`` (used for the transmission losses along the beams only)."""
    inside = beams.inside
    sector = beams.sector
    pts = volume_points(tissue_zyx.shape, spacing_mm, origin_xyz_mm).astype(np.float32)      # (Z, Y, X, 3)
    ray = pts - np.asarray(sector.apex_mm, np.float32)
    dist = np.linalg.norm(ray, axis=-1)
    ray /= np.maximum(dist, 1e-6)[..., None]
    amp = config.echo_table()[tissue_zyx]
    # interface reflections: |grad Z| / (2 Z) along the beam, x cos(incidence)^power
    z = ndimage.gaussian_filter(IMPEDANCE_MRAYL[tissue_zyx], 0.7, mode="nearest")
    grad = np.stack(np.gradient(z, spacing_mm), axis=-1)[..., ::-1]                         # (x, y, z) order
    gnorm = np.linalg.norm(grad, axis=-1)
    cos = np.abs((grad * ray).sum(-1)) / np.maximum(gnorm, 1e-9)
    refl = gnorm * spacing_mm / (2.0 * z)
    amp = amp + config.specular_gain * refl * cos ** config.specular_power
    rf = [amp * rng.standard_normal(amp.shape, dtype=np.float32) for _ in range(2)]
    rf = [_depth_dependent_psf(x, dist, inside, spacing_mm, config) for x in rf]
    # transmission along the beams (from the beam-wise losses), depth gain and noise
    _, loss_beam = scatter_amplitude(tissue_beam, beams, config, rng)
    loss_db = scan_convert(loss_beam, beams, order=1)
    depth = np.maximum(dist - float(sector.radius_min_mm), 0.0)
    tgc_db = depth_gain_db(depth, config)
    ln10_20 = math.log(10.0) / 20.0
    trans = np.exp((tgc_db - loss_db) * ln10_20).astype(np.float32)
    noise = np.float32(10.0 ** (config.noise_floor_db / 20.0) / math.sqrt(2.0)) * np.exp(tgc_db * ln10_20)
    re = rf[0] * trans + noise * rng.standard_normal(amp.shape, dtype=np.float32)
    im = rf[1] * trans + noise * rng.standard_normal(amp.shape, dtype=np.float32)
    env = np.hypot(re, im)
    db = 20.0 * np.log10(env + 1e-12)
    window = np.clip((db + config.dynamic_range_db) / config.dynamic_range_db, 0.0, 1.0) ** config.grey_gamma
    grey = np.zeros(tissue_zyx.shape, np.uint8)
    grey[inside] = np.rint(np.clip(window[inside] * 255.0, 1.0, 255.0)).astype(np.uint8)
    return grey


def _depth_dependent_psf(field: np.ndarray, dist_mm: np.ndarray, inside: np.ndarray, spacing_mm: float,
                         config: ImagingConfig) -> np.ndarray:
    """``field`` (Z, Y, X) convolved with a Gaussian PSF whose lateral and elevation widths grow with
    the distance from the apex (``dist_mm``): filtered at ``DEPTH_BANDS`` depths, blended linearly.
    Widths: axial ``axial_psf_samples`` voxels; lateral ``lateral_psf_samples`` x 1.6 voxels at the
    deepest point inside the sector, proportionally less nearer the apex (a constant angular beam
    width, as in the beam-wise model); elevation the same x elevation/azimuth ratio."""
    d = dist_mm[inside]
    d_lo, d_hi = float(d.min()), float(d.max())
    depths = np.linspace(d_lo, d_hi, DEPTH_BANDS)
    ratio = config.elevation_psf / config.lateral_psf_samples
    out = np.zeros_like(field)
    weight_sum = np.zeros_like(field)
    step = (d_hi - d_lo) / max(DEPTH_BANDS - 1, 1)
    for k, depth in enumerate(depths):
        lateral = max(config.lateral_psf_samples * 1.6 * depth / d_hi, 0.3)
        sigma = (lateral * ratio, config.axial_psf_samples, lateral)                         # (z, y, x) voxels
        w = np.clip(1.0 - np.abs(dist_mm - depth) / max(step, 1e-6), 0.0, 1.0).astype(np.float32)
        if k == 0:
            w[dist_mm < depth] = 1.0
        if k == DEPTH_BANDS - 1:
            w[dist_mm > depth] = 1.0
        if not w.any():
            continue
        # each band at unit mean-square amplitude for a homogeneous unit-echo region
        norm = np.float32(1.0 / math.sqrt(psf_power(sigma)))
        out += (w * norm) * ndimage.gaussian_filter(field, sigma, mode="nearest", truncate=3.0)
        weight_sum += w
    return out / np.maximum(weight_sum, 1e-6)

