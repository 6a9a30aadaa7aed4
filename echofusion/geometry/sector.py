"""The 3D ultrasound sector: where a probe's beams lie in its volume frame.

A sector is described in the volume frame (mm) by the beam axis ``b`` (a unit vector, one of
:data:`echofusion.conventions.BEAM_AXES`), the lateral azimuth axis ``u`` and elevation axis ``v``
(see :func:`sector_axes`), the azimuth and elevation fields of view and a range of radii.

Two fans make the sector. The azimuth fan has its apex ``azimuth_offset_mm`` behind ``apex_mm``
(along ``-b``); the elevation fan has its apex ``elevation_offset_mm`` behind it. A pyramid (matrix
array) probe has both offsets 0; a curvilinear/mechanically swept probe has two different apexes,
and ``apex_mm`` is the nearer of the two (one offset is 0), as in DESIGN.md: that is where the
virtual camera goes. A point's azimuth angle is measured in the plane spanned by ``u`` and ``b``
from the azimuth apex, its elevation angle in the plane of ``v`` and ``b`` from the elevation apex,
and its range is the distance to the azimuth apex.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from echofusion.conventions import BEAM_AXES, DEFAULT_BEAM_AXIS
from echofusion.errors import InputError

# beam axis -> (azimuth axis u, elevation axis v); azimuth lies in the plane through the beam and u.
_LATERAL_AXES = {"x": ("y", "z"), "y": ("x", "z"), "z": ("x", "y")}
_UNIT = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
# keys a ``probe`` entry must give (DESIGN.md); the radii and apex offsets have defaults
REQUIRED_PROBE_KEYS = ("apex_mm", "beam_axis", "azimuth_fov_deg", "elevation_fov_deg")


def sector_axes(beam_axis: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit vectors ``(b, u, v)`` in the volume frame: beam, azimuth and elevation axis.

    For the paper's ``+y`` beam: b = +y, u = +x (azimuth in the xy-plane), v = +z (elevation in
    the yz-plane).
    """
    if beam_axis not in BEAM_AXES:
        raise InputError(f"beam axis must be one of {', '.join(BEAM_AXES)}, got '{beam_axis}'")
    u_name, v_name = _LATERAL_AXES[beam_axis[1]]
    return np.array(BEAM_AXES[beam_axis]), np.array(_UNIT[u_name]), np.array(_UNIT[v_name])


@dataclasses.dataclass(frozen=True)
class SectorGeometry:
    """A 3D sector in the volume frame. Lengths in mm, angles in degrees."""

    apex_mm: tuple[float, float, float] = (0.0, -20.0, 0.0)
    beam_axis: str = DEFAULT_BEAM_AXIS
    azimuth_fov_deg: float = 70.0
    elevation_fov_deg: float = 60.0
    radius_min_mm: float = 20.0
    radius_max_mm: float = 150.0
    azimuth_offset_mm: float = 0.0
    elevation_offset_mm: float = 0.0

    def __post_init__(self):
        if not (0.0 < self.azimuth_fov_deg < 180.0 and 0.0 < self.elevation_fov_deg < 180.0):
            raise InputError("sector fields of view must lie in (0, 180) degrees")
        if not self.radius_min_mm >= 0.0:
            raise InputError(f"sector radius_min_mm must be >= 0, got {self.radius_min_mm}")
        if self.radius_max_mm <= self.radius_min_mm:
            raise InputError("sector radius_max_mm must exceed radius_min_mm")
        if min(self.azimuth_offset_mm, self.elevation_offset_mm) != 0.0:
            raise InputError("one sector apex offset must be 0 and neither negative (apex_mm is the nearer apex)")
        sector_axes(self.beam_axis)

    @property
    def is_pyramid(self) -> bool:
        return self.azimuth_offset_mm == 0.0 and self.elevation_offset_mm == 0.0

    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return sector_axes(self.beam_axis)

    def azimuth_apex_mm(self) -> np.ndarray:
        b, _, _ = self.axes()
        return np.asarray(self.apex_mm, float) - self.azimuth_offset_mm * b

    def elevation_apex_mm(self) -> np.ndarray:
        b, _, _ = self.axes()
        return np.asarray(self.apex_mm, float) - self.elevation_offset_mm * b

    def to_json(self) -> dict:
        """The ``probe`` entry of ``sequence.json`` (keys of DESIGN.md, plus the extra shape keys)."""
        d = dataclasses.asdict(self)
        d["apex_mm"] = [float(c) for c in self.apex_mm]
        return d

    @classmethod
    def from_json(cls, d: dict) -> "SectorGeometry":
        """From a ``probe`` entry; extra keys (e.g. ``camera``) are ignored, bad values are an InputError."""
        if not isinstance(d, dict):
            raise InputError(f"a sector (probe) entry must be an object, got {d!r}")
        missing = [key for key in REQUIRED_PROBE_KEYS if key not in d]
        if missing:
            raise InputError(f"the sector (probe) entry lacks {', '.join(missing)} (required: "
                             f"{', '.join(REQUIRED_PROBE_KEYS)})")
        kwargs = {}
        try:
            for f in dataclasses.fields(cls):
                if f.name not in d:
                    continue
                value = d[f.name]
                if f.name == "apex_mm":
                    value = tuple(float(c) for c in value)
                    if len(value) != 3:
                        raise ValueError("apex_mm needs 3 coordinates")
                elif f.name != "beam_axis":
                    value = float(value)
                if not np.all(np.isfinite(value if f.name != "beam_axis" else 0.0)):
                    raise ValueError(f"{f.name} is not finite")
                kwargs[f.name] = value
        except (TypeError, ValueError) as exc:
            raise InputError(f"bad sector (probe) entry: {exc}") from None
        return cls(**kwargs)

    # --- beam space <-> volume frame -------------------------------------------------------

    def beam_coordinates(self, points_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Azimuth angle (rad), elevation angle (rad) and range (mm) of (..., 3) points (x, y, z)."""
        p = np.asarray(points_mm, dtype=np.float64)
        b, u, v = self.axes()
        d = p - np.asarray(self.apex_mm, float)
        w, du, dv = d @ b, d @ u, d @ v
        azimuth = np.arctan2(du, w + self.azimuth_offset_mm)
        elevation = np.arctan2(dv, w + self.elevation_offset_mm)
        radius = np.sqrt(du**2 + dv**2 + (w + self.azimuth_offset_mm) ** 2)
        return azimuth, elevation, radius

    def points_from_beam(self, azimuth_rad, elevation_rad, radius_mm) -> np.ndarray:
        """Inverse of :meth:`beam_coordinates`: (..., 3) points (x, y, z) in the volume frame, mm."""
        ta, te = np.tan(azimuth_rad), np.tan(elevation_rad)
        r = np.asarray(radius_mm, dtype=np.float64)
        a, e = self.azimuth_offset_mm, self.elevation_offset_mm
        # s = w + a; u = s ta; v = (s + e - a) te; r^2 = s^2 (1 + ta^2) + (s + e - a)^2 te^2
        c = e - a
        A = 1.0 + ta**2 + te**2
        B = 2.0 * c * te**2
        C = c**2 * te**2 - r**2
        s = (-B + np.sqrt(np.maximum(B**2 - 4 * A * C, 0.0))) / (2 * A)
        b, u, v = self.axes()
        w = s - a
        du = s * ta
        dv = (s + c) * te
        apex = np.asarray(self.apex_mm, float)
        return apex + w[..., None] * b + du[..., None] * u + dv[..., None] * v

    def contains(self, points_mm: np.ndarray) -> np.ndarray:
        """Boolean mask of (..., 3) points (x, y, z, mm) that lie inside the sector."""
        az, el, r = self.beam_coordinates(points_mm)
        half_az = math.radians(self.azimuth_fov_deg) / 2
        half_el = math.radians(self.elevation_fov_deg) / 2
        return (np.abs(az) <= half_az) & (np.abs(el) <= half_el) & (r >= self.radius_min_mm) & (r <= self.radius_max_mm)
