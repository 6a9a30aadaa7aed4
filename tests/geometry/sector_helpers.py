"""Synthetic sector volumes with known geometry (no simulator needed), and the tolerance check of a
found sector; shared by the probe-geometry tests and benchmarks/probe_geometry.py."""

import dataclasses
import math

import numpy as np
import pytest

from echofusion.conventions import BEAM_AXES
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume


def sector_grid(n: int = 64, spacing_mm: float = 1.0, beam_axis: str = "+y") -> Volume:
    """An empty (n, n, n) grid whose face at coordinate 0 along the beam is the probe side and whose
    two lateral axes are centred on 0 (the simulator's layout for a +y beam)."""
    b = np.array(BEAM_AXES[beam_axis])
    origin = np.full(3, -(n - 1) / 2 * spacing_mm)
    k = int(np.argmax(np.abs(b)))
    origin[k] = 0.0 if b[k] > 0 else -(n - 1) * spacing_mm
    return Volume(np.zeros((n, n, n), np.uint8), spacing_zyx_mm=(spacing_mm,) * 3, origin_xyz_mm=tuple(origin))


def fill_sector(grid: Volume, sector: SectorGeometry, rng: np.random.Generator, blob_mm: float = 0.0) -> Volume:
    """Rayleigh-like speckle (uint8, some exact zeros) inside ``sector``, 0 outside; with
    ``blob_mm`` > 0 a dark (0) fluid ball of that radius touching the azimuth edge on the +u side."""
    nz, ny, nx = grid.shape
    idx = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1)  # (x, y, z)
    pts = grid.physical_points(idx.reshape(-1, 3)).reshape(nx, ny, nz, 3).transpose(2, 1, 0, 3)  # (z, y, x, 3)
    inside = sector.contains(pts)
    speckle = rng.rayleigh(60.0, size=inside.shape)
    values = np.clip(speckle, 0, 255).astype(np.uint8)   # values < 1 become 0: holes in the mask
    array = np.where(inside, values, 0).astype(np.uint8)
    if blob_mm > 0:
        b, u, _ = sector.axes()
        centre_of_box = grid.physical_points([[(nx - 1) / 2, (ny - 1) / 2, (nz - 1) / 2]])[0]
        face = np.radians(sector.face_angles_deg()[1])  # the +u azimuth face
        depth = (centre_of_box - np.asarray(sector.apex_mm)) @ b / np.cos(face)
        depth = float(np.clip(depth, sector.radius_min_mm + blob_mm, sector.radius_max_mm - blob_mm))
        centre = sector.points_from_beam(face, np.radians(sector.elevation_tilt_deg), depth)
        centre = centre - 0.5 * blob_mm * u   # half inside the sector: it cuts the edge
        ball = np.linalg.norm(pts - centre, axis=-1) <= blob_mm
        array[ball] = 0
    return grid.with_array(array)




def assert_sector_close(found: SectorGeometry, truth: SectorGeometry, apex_tol_mm: float = 1.0,
                        fov_tol_deg: float = 1.0) -> None:
    """The issue's accuracy: apex within 1 mm, both fields of view within 1 degree (and the offsets
    of a curvilinear probe's second apex within 1 mm, the same beam axis)."""
    assert found.beam_axis == truth.beam_axis
    np.testing.assert_allclose(found.apex_mm, truth.apex_mm, atol=apex_tol_mm)
    assert found.azimuth_fov_deg == pytest.approx(truth.azimuth_fov_deg, abs=fov_tol_deg)
    assert found.elevation_fov_deg == pytest.approx(truth.elevation_fov_deg, abs=fov_tol_deg)
    assert found.azimuth_offset_mm == pytest.approx(truth.azimuth_offset_mm, abs=apex_tol_mm)
    assert found.elevation_offset_mm == pytest.approx(truth.elevation_offset_mm, abs=apex_tol_mm)


def rotation(axis, angle_rad: float) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    axis = np.asarray(axis, float)
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle_rad).as_matrix()


def fan_grid(sector: SectorGeometry, spacing_xyz, direction=np.eye(3), depth_mm: float | None = None,
             cut: float = 0.04) -> Volume:
    """An empty grid (index axes along ``direction``'s columns) around the sector's fan up to
    ``depth_mm`` (default radius_max): the bounding box of the fan, cut by ``cut`` of its size on
    every side, so that the box cuts the sector as an export does."""
    depth = sector.radius_max_mm if depth_mm is None else depth_mm
    angles = np.radians(sector.face_angles_deg())
    az = np.linspace(angles[0], angles[1], 9)
    el = np.linspace(angles[2], angles[3], 9)
    A, E = np.meshgrid(az, el)
    pts = np.concatenate([sector.points_from_beam(A.ravel(), E.ravel(), np.full(A.size, r))
                          for r in (sector.radius_min_mm, depth)])
    direction = np.asarray(direction, float)
    local = pts @ direction  # coordinates along the index axes
    lo, hi = local.min(axis=0), local.max(axis=0)
    lo, hi = lo + cut * (hi - lo), hi - cut * (hi - lo)
    spacing = np.asarray(spacing_xyz, float)
    size_xyz = np.maximum(np.ceil((hi - lo) / spacing).astype(int) + 1, 8)
    origin = direction @ lo
    return Volume(np.zeros(tuple(size_xyz[::-1]), np.uint8), spacing_zyx_mm=tuple(spacing[::-1]),
                  origin_xyz_mm=tuple(origin), direction=direction)


def signed_axis_rotation(name: str) -> np.ndarray:
    """A rotation taking the +y beam to the named axis."""
    target = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1),
              "-z": (0, 0, -1)}[name]
    y, t = np.array([0.0, 1.0, 0.0]), np.array(target, float)
    axis = np.cross(y, t)
    if np.linalg.norm(axis) < 1e-9:
        return np.eye(3) if t[1] > 0 else rotation([0, 0, 1], math.pi)
    return rotation(axis, math.acos(np.clip(y @ t, -1, 1)))


def turned(sector: SectorGeometry, R: np.ndarray) -> SectorGeometry:
    """The sector rotated by R about the origin (its apex, beam and azimuth axis turn with it)."""
    b, u, _ = sector.axes()
    return dataclasses.replace(sector, apex_mm=tuple(R @ np.asarray(sector.apex_mm)), beam_direction=tuple(R @ b),
                               azimuth_direction=tuple(R @ u))


def ie33_case(i: int, rng) -> tuple[SectorGeometry, Volume, str]:
    """The issue's iE33 export: beam +z, direction diag(-1, -1, 1), azimuth faces 37.0 / 39.2 deg,
    elevation +-34.16 deg, far surface 175 mm on the axis and 184 mm at the corners (a sphere of
    radius 203.6 mm about a point 28.6 mm behind the apex), the box the fan's bounding box."""
    fine = i % 2 == 0
    shape_xyz, spacing = ((56, 52, 56), (3.78, 3.72, 3.29)) if fine else ((38, 35, 38), (5.57, 5.53, 4.84))
    truth = SectorGeometry(apex_mm=(float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), -4.0), beam_axis="+z",
                           azimuth_fov_deg=76.2, azimuth_tilt_deg=1.1, elevation_fov_deg=68.32,
                           radius_min_mm=6.0, radius_max_mm=190.0)
    direction = np.diag([-1.0, -1.0, 1.0])
    extent = (np.array(shape_xyz) - 1) * np.array(spacing)
    # lateral: centred on the beam; along the beam: from the apex's plane to 184 mm below it
    origin = np.array([extent[0] / 2, extent[1] / 2, truth.apex_mm[2]])
    grid = Volume(np.zeros(tuple(shape_xyz[::-1]), np.uint8), spacing_zyx_mm=tuple(spacing[::-1]),
                  origin_xyz_mm=tuple(origin), direction=direction)
    volume = fill_sector(grid, truth, rng, blob_mm=0.0)
    nz, ny, nx = grid.shape
    idx = np.argwhere(np.ones(grid.shape, bool))[:, ::-1].astype(float)
    pts = grid.physical_points(idx)
    centre = np.asarray(truth.apex_mm) - 28.6 * np.array([0.0, 0.0, 1.0])
    beyond = (np.linalg.norm(pts - centre, axis=1) > 203.6).reshape(grid.shape)
    array = volume.array.copy()
    array[beyond] = 0
    _, _, r = truth.beam_coordinates(pts[~beyond.ravel() & (array.ravel() > 0)])
    truth = dataclasses.replace(truth, radius_max_mm=float(np.quantile(r, 0.999)))
    return truth, volume.with_array(array), f"iE33 {'56x52x56' if fine else '38x35x38'} frame {i // 2}"
