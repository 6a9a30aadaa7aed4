"""The 3D ultrasound sector: where a probe's beams lie in its volume frame.

A sector is described in the volume frame (mm) by the beam axis ``b`` (a unit vector: one of
:data:`echofusion.conventions.BEAM_AXES`, or any direction given by ``beam_direction``), the
lateral azimuth axis ``u`` and elevation axis ``v`` (see :func:`sector_axes` and
:meth:`SectorGeometry.axes`), the azimuth and elevation fields of view and a range of radii.

A fan need not be symmetric about the beam: ``azimuth_tilt_deg`` is the signed angle from ``b``
(towards ``+u``) of the bisector of the two azimuth faces, so those faces lie at
``azimuth_tilt_deg -+ azimuth_fov_deg / 2`` from the beam; the same for elevation (towards ``+v``).
Each face is a plane through its fan's apex: the two azimuth faces meet in a line along ``v``, the
two elevation faces in a line along ``u``, and ``b = +-(u x v)`` is the common perpendicular of
those lines (DESIGN.md's keys keep their meaning; the new keys default to the old sector).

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


def nearest_beam_axis(direction) -> str:
    """The name (``+x`` ... ``-z``) of the signed volume axis nearest to a direction (x, y, z)."""
    d = np.asarray(direction, dtype=np.float64).reshape(3)
    k = int(np.argmax(np.abs(d)))
    return ("+" if d[k] > 0 else "-") + "xyz"[k]


def parse_beam_direction(text: str) -> str | tuple[float, float, float]:
    """A beam axis as written on the command line: ``auto``, a name (``+x`` ... ``-z``, ``x`` for
    ``+x``) or a direction ``X,Y,Z`` in the volume frame (normalised). Raises InputError otherwise."""
    t = str(text).strip().lower()
    if t == "auto" or t in BEAM_AXES:
        return t
    if t in ("x", "y", "z"):
        return "+" + t
    try:
        d = np.array([float(c) for c in t.split(",")])
    except ValueError:
        d = np.zeros(0)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) < 1e-9:
        raise InputError(f"a beam axis is 'auto', one of {', '.join(BEAM_AXES)} or a direction X,Y,Z; got '{text}'")
    return tuple(float(c) for c in d / np.linalg.norm(d))


def _unit(values, name: str) -> np.ndarray:
    d = np.asarray(values, dtype=np.float64).reshape(-1)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) < 1e-9:
        raise InputError(f"sector {name} must be a non-zero 3-vector, got {values!r}")
    return d / np.linalg.norm(d)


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
    # Optional, beyond DESIGN.md's keys: a beam in any direction (x, y, z), the azimuth axis u that
    # fixes the roll about it, and fans tilted away from the beam (see the module docstring). With a
    # beam_direction, beam_axis is set to the nearest named axis.
    beam_direction: tuple[float, float, float] | None = None
    azimuth_direction: tuple[float, float, float] | None = None
    azimuth_tilt_deg: float = 0.0
    elevation_tilt_deg: float = 0.0

    def __post_init__(self):
        if not (0.0 < self.azimuth_fov_deg < 180.0 and 0.0 < self.elevation_fov_deg < 180.0):
            raise InputError("sector fields of view must lie in (0, 180) degrees")
        if not self.radius_min_mm >= 0.0:
            raise InputError(f"sector radius_min_mm must be >= 0, got {self.radius_min_mm}")
        if self.radius_max_mm <= self.radius_min_mm:
            raise InputError("sector radius_max_mm must exceed radius_min_mm")
        if min(self.azimuth_offset_mm, self.elevation_offset_mm) != 0.0:
            raise InputError("one sector apex offset must be 0 and neither negative (apex_mm is the nearer apex)")
        if self.beam_direction is not None:
            b = _unit(self.beam_direction, "beam_direction")
            object.__setattr__(self, "beam_direction", tuple(float(c) for c in b))
            object.__setattr__(self, "beam_axis", nearest_beam_axis(b))
        if self.azimuth_direction is not None:
            u = _unit(self.azimuth_direction, "azimuth_direction")
            b = self.axes()[0] if self.beam_direction is not None else sector_axes(self.beam_axis)[0]
            u = u - (u @ b) * b
            if np.linalg.norm(u) < 1e-6:
                raise InputError("sector azimuth_direction must not be parallel to the beam")
            object.__setattr__(self, "azimuth_direction", tuple(float(c) for c in u / np.linalg.norm(u)))
        for name in ("azimuth", "elevation"):
            half, tilt = getattr(self, f"{name}_fov_deg") / 2.0, getattr(self, f"{name}_tilt_deg")
            if not abs(tilt) + half < 90.0:
                raise InputError(f"sector {name} faces must lie within 90 degrees of the beam (tilt {tilt:g}, "
                                 f"field of view {2 * half:g})")
        sector_axes(self.beam_axis)

    @property
    def is_pyramid(self) -> bool:
        return self.azimuth_offset_mm == 0.0 and self.elevation_offset_mm == 0.0

    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors ``(b, u, v)`` in the volume frame. Without ``beam_direction`` those of
        :func:`sector_axes`; with it, ``u`` is ``azimuth_direction`` (or the named axis's ``u``
        made orthogonal to ``b``) and ``v`` completes the frame with the named axis's handedness."""
        b0, u0, v0 = sector_axes(self.beam_axis)
        if self.beam_direction is None and self.azimuth_direction is None:
            return b0, u0, v0
        b = np.asarray(self.beam_direction, float) if self.beam_direction is not None else b0
        u = np.asarray(self.azimuth_direction, float) if self.azimuth_direction is not None else u0
        u = u - (u @ b) * b
        if np.linalg.norm(u) < 1e-6:  # the named u lies along this beam: take the named v's partner
            u = np.cross(v0, b)
        u = u / np.linalg.norm(u)
        handedness = float(np.sign(np.dot(b0, np.cross(u0, v0))))
        return b, u, handedness * np.cross(b, u)

    def face_angles_deg(self) -> tuple[float, float, float, float]:
        """The four faces' signed angles from the beam: (azimuth -u side, azimuth +u side,
        elevation -v side, elevation +v side), degrees."""
        ha, he = self.azimuth_fov_deg / 2.0, self.elevation_fov_deg / 2.0
        return (self.azimuth_tilt_deg - ha, self.azimuth_tilt_deg + ha,
                self.elevation_tilt_deg - he, self.elevation_tilt_deg + he)

    def max_half_angle_deg(self) -> float:
        """The largest angle of a face from the beam (what a camera along the beam must see)."""
        return max(abs(a) for a in self.face_angles_deg())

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
        for key in ("beam_direction", "azimuth_direction"):
            if d[key] is None:
                del d[key]  # the plain sector's JSON stays as it was
            else:
                d[key] = [float(c) for c in d[key]]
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
                if f.name in ("apex_mm", "beam_direction", "azimuth_direction"):
                    if value is None and f.name != "apex_mm":
                        continue
                    value = tuple(float(c) for c in value)
                    if len(value) != 3:
                        raise ValueError(f"{f.name} needs 3 coordinates")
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

    def grid_beam_coordinates(self, T_volume_from_index: np.ndarray, shape_zyx) -> tuple[np.ndarray, ...]:
        """:meth:`beam_coordinates` of every voxel centre of a grid (``T_volume_from_index``: 4x4
        from (x, y, z) voxel index to the volume frame, mm): (Z, Y, X) float32 azimuth (rad),
        elevation (rad) and range (mm). The grid is affine, so each component along ``b``, ``u``,
        ``v`` is a sum of three 1D terms: no (N, 3) array of points (a 128^3 grid in a few tens
        of ms, not seconds)."""
        T = np.asarray(T_volume_from_index, float)
        nz, ny, nx = (int(n) for n in shape_zyx)
        b, u, v = self.axes()
        origin = T[:3, 3] - np.asarray(self.apex_mm, float)

        def along(axis):   # (Z, Y, X) float32 component of (p - apex) along ``axis``
            step = T[:3, :3].T @ axis          # per unit index step in x, y, z
            return (np.float32(origin @ axis) + (np.arange(nz, dtype=np.float32) * np.float32(step[2]))[:, None, None]
                    + (np.arange(ny, dtype=np.float32) * np.float32(step[1]))[None, :, None]
                    + (np.arange(nx, dtype=np.float32) * np.float32(step[0]))[None, None, :])

        w, du, dv = along(b), along(u), along(v)
        wa = w + np.float32(self.azimuth_offset_mm)
        azimuth = np.arctan2(du, wa)
        elevation = np.arctan2(dv, w + np.float32(self.elevation_offset_mm))
        radius = np.sqrt(du * du + dv * dv + wa * wa)
        return azimuth, elevation, radius

    def grid_contains(self, T_volume_from_index: np.ndarray, shape_zyx) -> np.ndarray:
        """(Z, Y, X) bool: :meth:`contains` of every voxel centre of a grid (see
        :meth:`grid_beam_coordinates`)."""
        return self.beam_inside(*self.grid_beam_coordinates(T_volume_from_index, shape_zyx))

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
        return self.beam_inside(*self.beam_coordinates(points_mm))

    def beam_inside(self, az, el, r) -> np.ndarray:
        """Boolean mask of beam coordinates (azimuth, elevation rad; range mm) inside the sector."""
        half_az = math.radians(self.azimuth_fov_deg) / 2
        half_el = math.radians(self.elevation_fov_deg) / 2
        az = az - math.radians(self.azimuth_tilt_deg)
        el = el - math.radians(self.elevation_tilt_deg)
        return (np.abs(az) <= half_az) & (np.abs(el) <= half_el) & (r >= self.radius_min_mm) & (r <= self.radius_max_mm)
