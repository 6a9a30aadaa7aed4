"""Domain randomisation: the simulator as a family of worlds, one drawn per sequence.

With ``SimulationConfig.appearance = "randomised"`` every image-formation setting is drawn from the
sequence's seed (its own random stream, so the anatomy, the motion and the speckle of a seed do not
change with it). The ranges and why (sources in ``docs/simulation.md``):

======================  ==============  =====================================================================
setting                 range           why
======================  ==============  =====================================================================
dynamic range           45-70 dB        displayed after TGC: 50-60 dB is typical, presets span about 40-70 dB
gain                    -18 to -6 dB    the operator's overall gain: dim to washed-out images
TGC                     50-100 %        of the soft-tissue attenuation compensated: dark or bright far field
noise floor             -70 to -55 dB   electronic noise: visible in the far field and in fluid at high gain
attenuation             0.04-0.09       dB/mm one way: 0.5-0.7 dB/cm/MHz at 2-5 MHz, less through fluid
axial PSF               0.6-1.4         samples (pulse length): speckle cell size along the beam
lateral PSF             0.6-1.4         beams; a fixed angular width, so the lateral cell grows with depth
elevation PSF           1.0-1.8 x lat.  matrix and mechanical probes resolve worse across elevation
specular gain, power    2-6, 1-4        how bright the skull is where the beam meets it square, how fast it
                                        fades where oblique
bone patchiness         0-0.8           std of the log-amplitude on bone: real skulls are patchy, not a ring
particles in fluid      0-1.5e-3, echo  echogenic debris (vernix): from clear to speckled fluid
                        0.15-0.6
near-field clutter      0-0.35, 8-25    reverberation haze under the abdominal wall (amplitude, depth mm)
echogenicity            x 0.5-3         per tissue (fluid, csf, brain, fat, placenta, myometrium, fetal soft
                                        tissue and skin, bone): scanners, frequencies and patients differ
grey map gamma          0.7-1.5         vendor grey maps after log compression
======================  ==============  =====================================================================
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.simulate.config import ImagingConfig

# tissue: (low, high) factor on the backscatter amplitude, drawn log-uniformly
ECHO_SCALE_RANGES = {
    "fluid": (0.5, 3.0),
    "csf": (0.5, 3.0),
    "brain": (0.6, 1.7),
    "fat": (0.6, 1.5),
    "placenta": (0.7, 1.5),
    "myometrium": (0.7, 1.5),
    "fetal_soft": (0.7, 1.4),
    "fetal_skin": (0.5, 1.5),
    "bone": (0.6, 1.3),
    "thin_bone": (0.6, 1.3),
    "choroid": (0.6, 1.4),
}


def draw_imaging(rng: np.random.Generator, base: ImagingConfig | None = None) -> ImagingConfig:
    """An :class:`ImagingConfig` drawn from the ranges of the module docstring (``base`` gives the
    settings that are not randomised)."""
    base = base or ImagingConfig()
    u = rng.uniform
    lateral = float(u(0.6, 1.4))
    scales = tuple((name, float(np.exp(u(np.log(lo), np.log(hi))))) for name, (lo, hi) in ECHO_SCALE_RANGES.items())
    return dataclasses.replace(
        base,
        dynamic_range_db=float(u(45.0, 70.0)),
        gain_db=float(u(-18.0, -6.0)),
        tgc_fraction=float(u(0.5, 1.0)),
        noise_floor_db=float(u(-70.0, -55.0)),
        soft_tissue_attenuation_db_mm=float(u(0.04, 0.09)),
        axial_psf_samples=float(u(0.6, 1.4)),
        lateral_psf_samples=lateral,
        elevation_psf_samples=lateral * float(u(1.0, 1.8)),
        specular_gain=float(u(2.0, 6.0)),
        specular_power=float(u(1.0, 4.0)),
        bone_patchiness=float(u(0.0, 0.8)),
        particle_density=float(u(0.0, 1.5e-3)),
        particle_echo=float(u(0.15, 0.6)),
        clutter_level=float(u(0.0, 0.35)),
        clutter_depth_mm=float(u(8.0, 25.0)),
        echo_scales=scales,
        grey_gamma=float(u(0.7, 1.5)),
    )


def draw_depth_fraction(rng: np.random.Generator, randomised: bool) -> float:
    """Where the target centre sits along the beam, as a fraction of the volume's depth: 50-60 % for
    the fixed world, 38-72 % randomised (heads near the probe, and heads cut by the far edge)."""
    return float(rng.uniform(0.38, 0.72) if randomised else rng.uniform(0.5, 0.6))
