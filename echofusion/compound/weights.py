"""Per-voxel masks and quality weights of one volume, computed on its own grid.

Arrays are (Z, Y, X) float32 on the volume's grid. The weights follow what makes an ultrasound
voxel less trustworthy: depth (attenuation), shadow behind bright reflectors, and the sector edge.
"""

from __future__ import annotations

import numpy as np

from echofusion.compound.config import CompoundConfig
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume

def sector_mask(volume: Volume, sector: SectorGeometry | None) -> np.ndarray:
    """(Z, Y, X) float32: 1 for voxels inside ``sector`` (all voxels when it is None), else 0."""
    if sector is None:
        return np.ones(volume.shape, np.float32)
    return sector.grid_contains(volume.T_volume_from_index(), volume.shape).astype(np.float32)


def _ramp(x: np.ndarray, width: float) -> np.ndarray:
    if width <= 0:
        return (x >= 0).astype(np.float64)
    return np.clip(x / width, 0.0, 1.0)


def _face_distance_mm(volume: Volume) -> np.ndarray:
    """(Z, Y, X) distance of each voxel centre to the nearest face of the grid box, mm."""
    out = np.full(volume.shape, np.inf)
    for axis, (n, s) in enumerate(zip(volume.shape, volume.spacing_zyx_mm)):
        d = np.minimum(np.arange(n), np.arange(n)[::-1]) * s
        shape = [1, 1, 1]
        shape[axis] = n
        out = np.minimum(out, d.reshape(shape))
    return out


def _beam_axis_of_array(volume: Volume, sector: SectorGeometry | None) -> tuple[int, int]:
    """(array axis, +1/-1) along which the beams travel on this grid (nearest grid axis)."""
    b = sector.axes()[0] if sector is not None else np.array([0.0, 1.0, 0.0])
    index_dir = volume.direction.T @ b  # beam direction in index (x, y, z) coordinates
    k = int(np.argmax(np.abs(index_dir)))
    return (2 - k), (1 if index_dir[k] > 0 else -1)


def shadow_weight(volume: Volume, sector: SectorGeometry | None, threshold: float, strength: float) -> np.ndarray:
    """(Z, Y, X) weight ``exp(-strength * E)``, E the reflector excess in front of each voxel.

    E sums ``max(I / max(I) - threshold, 0) * step_mm`` over the voxels between the probe and this
    voxel along the grid axis nearest to the beam (parallel-beam approximation of the fan).
    """
    array = volume.array
    peak = float(array.max())
    if peak <= 0 or strength <= 0:
        return np.ones(volume.shape, np.float32)
    axis, sign = _beam_axis_of_array(volume, sector)
    step_mm = volume.spacing_zyx_mm[axis]
    if array.dtype == np.uint8:          # the excess of every grey value from a table: one pass, no temporaries
        grey = np.arange(256, dtype=np.float32)
        excess = (np.maximum(grey / np.float32(peak) - np.float32(threshold), 0) * np.float32(step_mm))[array]
    else:
        excess = np.maximum(array.astype(np.float32) / np.float32(peak) - np.float32(threshold), 0)
        excess *= np.float32(step_mm)
    if sign < 0:
        excess = np.flip(excess, axis)
    in_front = np.cumsum(excess, axis=axis, dtype=np.float32)
    in_front -= excess
    in_front *= np.float32(-strength)
    np.exp(in_front, out=in_front)
    return np.flip(in_front, axis) if sign < 0 else in_front


def geometric_weights(volume: Volume, sector: SectorGeometry | None,
                      config: CompoundConfig) -> tuple[np.ndarray, np.ndarray]:
    """The parts of the ``weighted`` mode's weight that depend only on the grid and the sector:
    ``(depth_weight, taper)``, (Z, Y, X) float32 each; ``taper`` is 0 outside the sector and ramps
    to 1 over the falloffs inside it. The same for every frame of a sequence: cache it."""
    face = _ramp(_face_distance_mm(volume), config.edge_falloff_mm)
    if sector is not None:
        az, el, r = sector.grid_beam_coordinates(volume.T_volume_from_index(), volume.shape)
        inside = sector.beam_inside(az, el, r)
        margin_deg = np.minimum(sector.azimuth_fov_deg / 2 - np.degrees(np.abs(az)),
                                sector.elevation_fov_deg / 2 - np.degrees(np.abs(el)))
        edge = _ramp(margin_deg, config.edge_falloff_deg)
        edge *= _ramp(np.minimum(r - sector.radius_min_mm, sector.radius_max_mm - r), config.edge_falloff_mm)
        depth_mm = np.maximum(r - sector.radius_min_mm, 0.0)
    else:
        inside = np.ones(volume.shape, bool)
        edge = np.ones(volume.shape)
        axis, sign = _beam_axis_of_array(volume, None)
        n, s = volume.shape[axis], volume.spacing_zyx_mm[axis]
        d = (np.arange(n) if sign > 0 else np.arange(n)[::-1]) * s
        shape = [1, 1, 1]
        shape[axis] = n
        depth_mm = np.broadcast_to(d.reshape(shape), volume.shape)
    depth_weight = np.exp(-config.depth_attenuation_per_mm * depth_mm).astype(np.float32)
    taper = np.where(inside, edge * face, 0.0).astype(np.float32)
    return depth_weight, taper


def quality_weights(volume: Volume, sector: SectorGeometry | None, config: CompoundConfig,
                    geometry: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """(Z, Y, X) float32 weights of the ``weighted`` mode: 0 outside the sector, in
    ``[min_weight, 1]`` inside (depth x shadow x edge), tapering to 0 over the falloff at the edges.

    geometry: :func:`geometric_weights` of this grid and sector, when cached by the caller.
    """
    depth_weight, taper = geometry if geometry is not None else geometric_weights(volume, sector, config)
    quality = shadow_weight(volume, sector, config.shadow_threshold, config.shadow_strength)   # a new array: in place
    quality *= depth_weight
    np.maximum(quality, np.float32(config.min_weight), out=quality)
    # the edge taper multiplies after the floor, so that the weight still falls to 0 at the edge
    quality *= taper
    return quality
