"""Synthetic sector volumes with known geometry (no simulator needed), and the tolerance check of a
found sector; shared by the probe-geometry tests and benchmarks/probe_geometry.py."""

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
