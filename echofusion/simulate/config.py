"""Settings of the 4D freehand ultrasound simulator (typed, with defaults from the paper's data).

The volume grid is ``(size, size, size)`` voxels (Z, Y, X), isotropic ``spacing_mm``, identity
direction and origin ``(-(n-1)/2 s, 0, -(n-1)/2 s)``: x = z = 0 is the volume's centre line, y = 0
its top face; the probe apex lies at y < 0 and the beams point along +y (``sector.beam_axis``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry
from echofusion.simulate.tissues import ECHO, ID

PRESETS = ("fetal-head", "phantom")
PROBES = ("pyramid", "curvilinear")
STYLES = ("beam", "psf")                # two image-formation models, written separately
APPEARANCES = ("fixed", "randomised")
GA_RANGE_WEEKS = (23.0, 34.0)   # the paper's real fetuses
PHANTOM_GA_WEEKS = 20.0         # Kyotokagaku UTU-1: about 20 weeks


@dataclasses.dataclass(frozen=True)
class ImagingConfig:
    """Image formation along the beams. Attenuation in dB/mm one way at the imaging frequency."""

    range_step_vox: float = 1.0          # beam-space range sample step, in voxels
    lateral_step_vox: float = 1.6        # beam spacing at the deepest imaged range, in voxels
    axial_psf_samples: float = 0.8       # Gaussian sigma of the pulse along the range, in samples
    lateral_psf_samples: float = 0.8     # Gaussian sigma of the beam across azimuth/elevation, in beams
    soft_tissue_attenuation_db_mm: float = 0.06
    tgc_fraction: float = 0.75           # depth gain compensates this fraction of soft-tissue attenuation
    noise_floor_db: float = -62.0        # electronic noise (complex Gaussian), dB re. a unit scatterer
    dynamic_range_db: float = 55.0       # log compression window
    gain_db: float = -12.0                # overall gain added before log compression
    specular_gain: float = 4.0           # amplitude of interface reflections relative to scattering
    specular_power: float = 2.0          # angle dependence: reflection x cos(incidence)^power
    particle_density: float = 4e-4       # floating particles in fluid, per beam-space sample
    particle_echo: float = 0.35          # their scattering amplitude
    elevation_psf_samples: float | None = None   # beam width across elevation, in beams (None: as azimuth)
    bone_patchiness: float = 0.0         # std of the log-amplitude of a smooth random field on bone echoes
    clutter_level: float = 0.0           # near-field reverberation haze, amplitude relative to soft tissue
    clutter_depth_mm: float = 15.0       # its e-folding depth below the skin line (the sector's top)
    echo_scales: tuple = ()              # ((tissue name, amplitude factor), ...): per-tissue echogenicity
    grey_gamma: float = 1.0              # grey map after log compression: grey = 255 * window^gamma

    def echo_table(self) -> np.ndarray:
        """Per-tissue backscatter amplitudes (``tissues.ECHO``) with ``echo_scales`` applied."""
        table = ECHO.copy()
        for name, factor in self.echo_scales:
            if name not in ID:
                raise InputError(f"unknown tissue {name!r} in echo_scales")
            table[ID[name]] *= np.float32(factor)
        return table

    @property
    def elevation_psf(self) -> float:
        return self.lateral_psf_samples if self.elevation_psf_samples is None else self.elevation_psf_samples


@dataclasses.dataclass(frozen=True)
class SimulationConfig:
    """What to simulate. Lengths in mm, angles in degrees, times in seconds.

    ``sector=None`` draws a realistic sector from the seed; ``gestational_age_weeks=None`` draws the
    age from the seed in [23, 34] (the phantom is always about 20 weeks).
    """

    preset: str = "fetal-head"
    frames: int = 40
    seed: int = 0
    size: int = 128
    spacing_mm: float = 1.0
    sector: SectorGeometry | None = None
    probe: str = "pyramid"
    absent_frames: int = 0
    breathing: bool = True
    gestational_age_weeks: float | None = None
    volume_rate_hz: float = 4.0          # volumes per second of the 4D probe
    sweep_deg: float | None = None       # total probe sweep; None: 110-150 deg, at most ~3 deg a frame
    keep_envelope: bool = False          # SimulatedFrame.envelope: the scan-converted envelope (slower)
    keep_tissue: bool = False            # SimulatedFrame.tissue: the scan-converted tissue classes (slower)
    imaging: ImagingConfig = dataclasses.field(default_factory=ImagingConfig)
    style: str = "beam"                  # image formation: "beam" (along the beams) or "psf" (Cartesian
                                         # scatterers convolved with a depth-dependent PSF), see STYLES
    appearance: str = "fixed"            # "fixed": ``imaging`` as given; "randomised": drawn per sequence
                                         # from the seed (domain randomisation, simulate/appearance.py)

    def validate(self) -> "SimulationConfig":
        """Raise :class:`InputError` on settings that cannot be simulated; return self."""
        if self.preset not in PRESETS:
            raise InputError(f"unknown preset '{self.preset}' (choose {' or '.join(PRESETS)})")
        if self.style not in STYLES:
            raise InputError(f"unknown style '{self.style}' (choose {' or '.join(STYLES)})")
        if self.appearance not in APPEARANCES:
            raise InputError(f"unknown appearance '{self.appearance}' (choose {' or '.join(APPEARANCES)})")
        if self.probe not in PROBES:
            raise InputError(f"unknown probe '{self.probe}' (choose {' or '.join(PROBES)})")
        if isinstance(self.seed, bool) or int(self.seed) != self.seed or self.seed < 0:
            raise InputError(f"seed must be a non-negative integer, got {self.seed!r}")
        if int(self.frames) != self.frames or self.frames < 1:
            raise InputError(f"frames must be a positive integer, got {self.frames}")
        if int(self.size) != self.size or not 16 <= self.size <= 512:
            raise InputError(f"size must be an integer in [16, 512] voxels, got {self.size}")
        if not (np.isfinite(self.spacing_mm) and 0.2 <= self.spacing_mm <= 5.0):
            raise InputError(f"spacing must lie in [0.2, 5] mm, got {self.spacing_mm}")
        if int(self.absent_frames) != self.absent_frames or not 0 <= self.absent_frames < self.frames:
            raise InputError(f"absent frames must be an integer in [0, frames), got {self.absent_frames}")
        ga = self.gestational_age_weeks
        if ga is not None and not (15.0 <= ga <= 42.0):
            raise InputError(f"gestational age must lie in [15, 42] weeks, got {ga}")
        if self.volume_rate_hz <= 0:
            raise InputError("volume rate must be positive")
        if self.sweep_deg is not None and not 0 <= self.sweep_deg <= 170:
            raise InputError("sweep must lie in [0, 170] degrees")
        return self

    @property
    def extent_mm(self) -> float:
        return float(self.size * self.spacing_mm)

    def origin_xyz_mm(self) -> tuple[float, float, float]:
        half = (self.size - 1) / 2.0 * self.spacing_mm
        return (-half, 0.0, -half)

    def to_json(self) -> dict:
        """A JSON-friendly dict (the ``simulation.config`` entry of a simulated ``sequence.json``)."""
        d = dataclasses.asdict(self)
        d["sector"] = self.sector.to_json() if self.sector is not None else None
        return d

    @classmethod
    def from_json(cls, d: dict) -> "SimulationConfig":
        """The config back from :meth:`to_json` (e.g. to rebuild a sequence's scene); unknown keys raise."""
        fields = {f.name for f in dataclasses.fields(cls)}
        unknown = set(d) - fields
        if unknown:
            raise InputError(f"unknown simulation settings: {', '.join(sorted(unknown))}")
        kwargs = dict(d)
        if kwargs.get("sector") is not None:
            kwargs["sector"] = SectorGeometry.from_json(kwargs["sector"])
        if isinstance(kwargs.get("imaging"), dict):
            kwargs["imaging"] = imaging_from_json(kwargs["imaging"])
        return cls(**kwargs)


def draw_sector(cfg: SimulationConfig, rng: np.random.Generator) -> SectorGeometry:
    """A realistic sector for ``cfg``'s volume: apex above the top face, fields of view of 4D probes,
    depth reaching the bottom of the volume. Pyramid: one apex; curvilinear: the azimuth fan's apex
    lies further back than the elevation (mechanical sweep) fan's."""
    L = cfg.extent_mm
    apex_depth = float(rng.uniform(0.12, 0.22) * L)
    az = float(rng.uniform(64.0, 78.0))
    el = float(rng.uniform(55.0, 68.0))
    az_offset = 0.0
    if cfg.probe == "curvilinear":
        az_offset = float(rng.uniform(0.25, 0.4) * L)   # convex array's radius of curvature
        az = float(rng.uniform(55.0, 68.0))
    r_min = apex_depth * float(rng.uniform(0.95, 1.05)) + az_offset
    r_max = float(np.hypot(L + apex_depth + az_offset, 0.0)) * 1.02
    return SectorGeometry(apex_mm=(0.0, -apex_depth, 0.0), beam_axis="+y", azimuth_fov_deg=az,
                          elevation_fov_deg=el, radius_min_mm=r_min, radius_max_mm=r_max,
                          azimuth_offset_mm=az_offset, elevation_offset_mm=0.0)


def imaging_from_json(d: dict) -> ImagingConfig:
    """An :class:`ImagingConfig` from its ``dataclasses.asdict`` form (``echo_scales`` as lists)."""
    kwargs = dict(d)
    kwargs["echo_scales"] = tuple((str(n), float(f)) for n, f in kwargs.get("echo_scales", ()))
    return ImagingConfig(**kwargs)
