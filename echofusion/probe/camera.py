"""The virtual pinhole camera that looks into a volume from its probe's apex.

Camera frame: x right, y down, z forward (along the beams), mm. For a sector with beam axis ``b``
and azimuth axis ``u`` (:func:`echofusion.geometry.sector.sector_axes`) the camera's axes in the
volume frame are ``x = u``, ``y = b x u``, ``z = b``: for the paper's ``+y`` beam, x = +x, y = -z,
z = +y. The camera sits at the sector's ``apex_mm`` (on the beam axis at the nearer of the two fan
apexes; the paper's line x = z = 0 for its volumes).

Pixel convention (the contract): the integer pixel (u, v) = (column, row) is the image point
(u, v); its ray goes through ``K^-1 [u, v, 1]``, the convention of Open3D's integration and
odometry back-projection. ``cx = cy = (w - 1) / 2`` so that the image is symmetric about the
optical axis and the outer edges of the first and last pixels lie at +-view_angle/2; the focal
length is the paper's ``f = (w / 2) / tan(alpha / 2)``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from echofusion.conventions import DEFAULT_IMAGE_SIZE_PX
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry


@dataclasses.dataclass(frozen=True)
class VirtualCamera:
    """A pinhole camera in a volume: intrinsics in pixels, pose ``T_volume_from_camera`` (4x4, mm)."""

    width_px: int
    height_px: int
    focal_px: float
    cx: float
    cy: float
    view_angle_deg: float
    T_volume_from_camera: np.ndarray = dataclasses.field(default_factory=lambda: np.eye(4))

    def __post_init__(self):
        if self.width_px < 1 or self.height_px < 1 or not self.focal_px > 0:
            raise InputError("a camera needs a positive image size and focal length")
        T = np.asarray(self.T_volume_from_camera, dtype=np.float64)
        if not se3.is_pose(T):
            raise InputError("T_volume_from_camera must be a rigid 4x4 pose")
        object.__setattr__(self, "T_volume_from_camera", T)

    @property
    def T_camera_from_volume(self) -> np.ndarray:
        return se3.invert(self.T_volume_from_camera)

    @property
    def position_mm(self) -> np.ndarray:
        """The camera centre in the volume frame, mm."""
        return self.T_volume_from_camera[:3, 3].copy()

    def K(self) -> np.ndarray:
        """3x3 intrinsic matrix (pixels)."""
        return np.array([[self.focal_px, 0.0, self.cx], [0.0, self.focal_px, self.cy], [0.0, 0.0, 1.0]])

    def project(self, points_camera_mm: np.ndarray) -> np.ndarray:
        """(N, 3) points in the camera frame (mm, z > 0) -> (N, 2) image points (u, v) in pixels."""
        p = np.asarray(points_camera_mm, dtype=np.float64).reshape(-1, 3)
        z = p[:, 2]
        return np.stack([self.focal_px * p[:, 0] / z + self.cx, self.focal_px * p[:, 1] / z + self.cy], axis=1)

    def pixel_rays(self) -> np.ndarray:
        """(H, W, 3) ray directions in the camera frame through each pixel (u, v), scaled to z = 1."""
        v, u = np.mgrid[0:self.height_px, 0:self.width_px].astype(np.float64)
        return np.stack([(u - self.cx) / self.focal_px, (v - self.cy) / self.focal_px, np.ones_like(u)], axis=-1)

    def unproject(self, depth_mm: np.ndarray) -> np.ndarray:
        """(H, W) z-depth image (mm, 0 = none) -> (H, W, 3) points in the camera frame, mm (0 where none)."""
        depth = np.asarray(depth_mm, dtype=np.float64)
        if depth.shape != (self.height_px, self.width_px):
            raise InputError(f"depth image of shape {depth.shape} does not fit a {self.height_px}x{self.width_px} camera")
        return self.pixel_rays() * depth[..., None]

    def to_json(self) -> dict:
        """The ``camera`` entry of ``echofusion probe-geometry --json`` (volume frame, mm, degrees, pixels)."""
        return {"position_mm": [float(c) for c in self.position_mm], "view_angle_deg": float(self.view_angle_deg),
                "focal_px": float(self.focal_px), "width_px": int(self.width_px), "height_px": int(self.height_px),
                "cx": float(self.cx), "cy": float(self.cy),
                "T_volume_from_camera": [[float(c) for c in row] for row in self.T_volume_from_camera]}

    @classmethod
    def from_json(cls, d: dict) -> "VirtualCamera":
        w, h = int(d["width_px"]), int(d["height_px"])
        return cls(width_px=w, height_px=h, focal_px=float(d["focal_px"]), cx=float(d.get("cx", (w - 1) / 2)),
                   cy=float(d.get("cy", (h - 1) / 2)), view_angle_deg=float(d["view_angle_deg"]),
                   T_volume_from_camera=np.array(d["T_volume_from_camera"], dtype=np.float64))


def camera_rotation(beam_axis: "str | SectorGeometry") -> np.ndarray:
    """3x3 rotation ``R_volume_from_camera`` for a beam axis name or a sector (any beam direction):
    columns x = u, y = b x u, z = b."""
    sector = beam_axis if isinstance(beam_axis, SectorGeometry) else SectorGeometry(beam_axis=beam_axis)
    b, u, _ = sector.axes()
    return np.stack([u, np.cross(b, u), b], axis=1)


def camera_from_sector(sector: SectorGeometry, width_px: int = DEFAULT_IMAGE_SIZE_PX) -> VirtualCamera:
    """The paper's virtual camera of a sector: at ``sector.apex_mm`` looking along the beam, view
    angle the wider of the two fields of view, square ``width_px`` x ``width_px`` image,
    ``f = (w / 2) / tan(alpha / 2)``. A fan tilted from the beam widens the view angle to twice the
    largest face angle, so that the camera still sees the whole fan."""
    if int(width_px) < 2:
        raise InputError("the camera image must be at least 2 pixels wide")
    width_px = int(width_px)
    alpha = max(sector.azimuth_fov_deg, sector.elevation_fov_deg, 2.0 * sector.max_half_angle_deg())
    focal = (width_px / 2.0) / math.tan(math.radians(alpha) / 2.0)
    T = se3.make_pose(camera_rotation(sector), sector.apex_mm)
    c = (width_px - 1) / 2.0
    return VirtualCamera(width_px=width_px, height_px=width_px, focal_px=focal, cx=c, cy=c,
                         view_angle_deg=alpha, T_volume_from_camera=T)
