"""What one frame's label gives the volumetric alignment (:mod:`echofusion.slam.volumetric`): the
boundary points of the target and its truncated signed distance, on a grid coarsened to
``label_spacing_mm``.

The label is reduced by block means (its occupancy keeps sub-voxel information), blurred and cut at
0.5 with marching cubes: the vertices are the boundary points. Near a locally flat boundary the
blurred label is a Gaussian step, so the signed distance there has a closed form. On the default
2 mm grid the blur reaches the whole truncation and that is all; on finer grids a chamfer distance
stands in beyond the blur's reach. The sector cuts the label: a voxel's distance is trusted only when it is
smaller than its distance to the sector's edge (then the nearest label boundary lies inside the
sector and is a real surface point), and boundary points on the cut are dropped.

Arrays are (Z, Y, X); points are (N, 3) x, y, z in mm in the volume frame.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy import ndimage

from echofusion.errors import ConfigError
from echofusion.geometry import se3
from echofusion.slam.config import VolumetricConfig


@dataclasses.dataclass
class LabelObservation:
    """What one frame's label gives the aligner: boundary points (N, 3) mm in the volume frame and
    the signed distance (Z, Y, X) float32 mm (negative inside) with its validity mask, on the grid
    ``T_volume_from_index``; ``weights`` (N,) in [0, 1]: each point's confidence in the alignment
    (None: all 1; :func:`boundary_confidence`)."""

    points_volume_mm: np.ndarray
    sdf_mm: np.ndarray
    valid: np.ndarray
    T_volume_from_index: np.ndarray
    weights: np.ndarray | None = None

    @property
    def empty(self) -> bool:
        return len(self.points_volume_mm) == 0


def sector_edge_distance_mm(inside: np.ndarray, spacing_zyx_mm) -> np.ndarray:
    """(Z, Y, X) float32: distance (mm) from each voxel centre to the nearest voxel outside the
    sector (0 outside). ``inside`` (Z, Y, X) bool; the volume's faces count as the sector's edge."""
    padded = np.pad(np.asarray(inside, bool), 1, constant_values=False)
    d = ndimage.distance_transform_edt(padded, sampling=spacing_zyx_mm)[1:-1, 1:-1, 1:-1]
    return d.astype(np.float32)


def observation_edge_mm(contains, T_volume_from_index: np.ndarray, shape_zyx, spacing_zyx_mm,
                        config: VolumetricConfig) -> np.ndarray:
    """The sector-edge distance (mm) on the grid :func:`observe_label` works on (coarsened by
    :func:`label_factor`), computed there directly: ``contains`` maps (N, 3) points (x, y, z mm,
    volume frame) to bool (the sector's ``contains``). On a coarse grid: the distance of each block's
    centre less the block's half diagonal, which stands in for :func:`coarse_edge` of the fine
    distances (the blocks' minimum) at a twenty-fifth of the cost (37 against 940 ms for a 128^3 pyramid
    sector at 1 mm on this machine). The two differ by -0.9 to +1.1 mm (median +0.13 mm) for 1 mm
    isotropic voxels, by up to about one coarse voxel less the half diagonal on anisotropic grids
    (+1.5 mm for (0.8, 1.0, 1.2) mm): well inside the 3-sigma blur margin of 6 mm that
    :func:`observe_label` adds."""
    spacing = np.asarray(spacing_zyx_mm, float)
    factor = label_factor(spacing, shape_zyx, config)
    T = coarse_index_transform(T_volume_from_index, factor)
    shape = tuple(int(n) // factor for n in shape_zyx)
    k, j, i = np.meshgrid(*(np.arange(n) for n in shape), indexing="ij")
    points = se3.apply(T, np.stack([i, j, k], axis=-1).reshape(-1, 3).astype(float))
    inside = np.asarray(contains(points), bool).reshape(shape)
    edge = sector_edge_distance_mm(inside, spacing * factor)
    if factor > 1:
        edge = np.maximum(edge - 0.5 * (factor - 1) * float(np.linalg.norm(spacing)), 0.0).astype(np.float32)
    return edge


def boundary_confidence(probability: np.ndarray, T_volume_from_index: np.ndarray, points_volume_mm: np.ndarray,
                        config: VolumetricConfig) -> np.ndarray:
    """(N,) weights in [0, 1] of boundary points (N, 3) x, y, z mm in the volume frame from the
    segmenter's probability (Z, Y, X) float32 on the grid ``T_volume_from_index``: the probability's
    drop ``c`` across the point, ``confidence_mm`` each way along the probability's gradient (its
    direction from central differences along the volume's axes), gives ``(c - confidence_low) /
    (1 - confidence_low)`` clipped to [0, 1]. A network is less exact where its boundary is
    blurred: on the stage-6 network's labels of tuning seed 9601 the fifth of the boundary points
    with the smallest drop (0.11-0.92) lay 1.5 mm (median) / 3.4 mm (90th percentile) off the true
    surface, the fifth with the largest (0.99-1.00) 0.6 / 1.3 mm."""
    points = np.asarray(points_volume_mm, float)
    if len(points) == 0:
        return np.zeros(0)
    h = float(config.confidence_mm)
    T_index_from_volume = np.linalg.inv(np.asarray(T_volume_from_index, float))
    p = np.asarray(probability, np.float32)

    def at(q):
        xyz = se3.apply(T_index_from_volume, q)
        return ndimage.map_coordinates(p, xyz[:, ::-1].T, order=1, mode="nearest")

    gradient = np.stack([at(points + h * e) - at(points - h * e) for e in np.eye(3)], axis=1)
    inward = gradient / np.maximum(np.linalg.norm(gradient, axis=1, keepdims=True), 1e-9)
    contrast = np.clip(at(points + h * inward) - at(points - h * inward), 0.0, 1.0)
    low = float(config.confidence_low)
    return np.clip((contrast - low) / (1.0 - low), 0.0, 1.0)


def observe_label(mask: np.ndarray, edge_mm: np.ndarray, T_volume_from_index: np.ndarray, spacing_zyx_mm,
                  config: VolumetricConfig, probability: np.ndarray | None = None) -> LabelObservation:
    """Boundary points and truncated signed distance of a (Z, Y, X) label ``mask`` (bool, inside the
    sector); ``edge_mm`` from :func:`sector_edge_distance_mm` on the same grid, or already on the
    coarse grid when ``label_spacing_mm`` coarsens it (:func:`observation_edge_mm`, once per sequence).
    ``probability``: the segmenter's (Z, Y, X) on the mask's grid, which weighs the points
    (:func:`boundary_confidence`) when ``confidence`` is on."""
    mask = np.asarray(mask, bool)
    spacing = np.asarray(spacing_zyx_mm, float)
    fine_T_volume_from_index = T_volume_from_index = np.asarray(T_volume_from_index, float)
    factor = label_factor(spacing, mask.shape, config)
    if factor > 1:
        # a coarser grid: the label's occupancy (block mean keeps sub-voxel information), the edge's minimum
        mask = _block_mean(mask, factor)
        if edge_mm.shape != mask.shape:
            edge_mm = coarse_edge(edge_mm, factor)
        spacing = spacing * factor
        T_volume_from_index = coarse_index_transform(T_volume_from_index, factor)
    if not (mask > 0.5).any():
        return LabelObservation(np.zeros((0, 3)), np.zeros(mask.shape, np.float32), np.zeros(mask.shape, bool),
                                T_volume_from_index)
    # signed distance on the bounding box of the mask grown by the truncation (the rest is invalid)
    grow = np.ceil(config.truncation_mm / spacing).astype(int) + 3
    occupied = mask > 0          # its extent per axis from projections: a tenth of np.nonzero's time
    spans = [np.flatnonzero(occupied.any(axis=axes)) for axes in ((1, 2), (0, 2), (0, 1))]       # z, y, x
    lo = np.maximum([int(span[0]) for span in spans] - grow, 0)
    hi = np.minimum([int(span[-1]) + 1 for span in spans] + grow, mask.shape)
    box = tuple(slice(a, b) for a, b in zip(lo, hi))
    # the voxels' own box blur: the label's voxels, and the block mean when coarsened
    box_var = 1.0 / 12.0 + (1.0 / (12.0 * factor ** 2) if factor > 1 else 0.0)
    sdf_box, valid_box, verts_zyx = _subvoxel_sdf(mask[box], edge_mm[box], spacing, config, box_var)
    sdf = np.zeros(mask.shape, np.float32)
    valid = np.zeros(mask.shape, bool)
    sdf[box], valid[box] = sdf_box, valid_box
    points = se3.apply(T_volume_from_index, verts_zyx[:, ::-1] + lo[::-1])
    weights = None
    if probability is not None and config.confidence:
        weights = boundary_confidence(probability, fine_T_volume_from_index, points, config)
    return LabelObservation(points, sdf, valid, T_volume_from_index, weights)


def _subvoxel_sdf(mask: np.ndarray, edge_mm: np.ndarray, spacing: np.ndarray, config: VolumetricConfig,
                  box_var_vox2: float = 1.0 / 12.0):
    """Signed distance (mm, negative inside) to the label's smoothed boundary: the 0.5 iso-surface of
    the mask (occupancy) blurred by ``smoothing_vox``. Near the surface (``near_field``):

    * ``"profile"``: the blurred label across a locally flat boundary is a Gaussian step, so the
      distance is ``-sigma_eff * ndtri(s)`` (``sigma_eff``: the blur and the voxels' own box blur,
      ``box_var_vox2``); exact for a plane, closed form, no search;
    * ``"plane"``: point-to-plane distance to the nearest marching-cubes vertex (a k-d tree search).

    Beyond the blur's reach (where the blurred label is exactly 0 or 1): chamfer/Euclidean distances
    of the mask, unless the reach covers ``truncation_mm`` (then those voxels are simply invalid).
    Returns the distance (clipped to +-``truncation_mm`` where invalid), its validity and the surface
    vertices (continuous z, y, x indices) farther than ``edge_margin_mm`` from the sector's edge."""
    from skimage.measure import marching_cubes

    soft = ndimage.gaussian_filter(np.asarray(mask, np.float32), config.smoothing_vox)
    if soft.max() <= 0.5 or soft.min() >= 0.5:
        return np.zeros(mask.shape, np.float32), np.zeros(mask.shape, bool), np.zeros((0, 3))
    verts, _, normals, _ = marching_cubes(soft, 0.5, spacing=tuple(spacing))     # mm (z, y, x)
    half = 0.5 * float(spacing.min())
    outside = soft < 0.5
    # gaussian_filter's kernel reaches int(4 sigma + 0.5) voxels: within that the blurred label is
    # neither 0 nor 1 and its profile gives the distance; when that covers the truncation no far
    # field is needed (the default 2 mm grid: 8 mm; the chamfer far field took 7.5 of the
    # observation's 21 ms)
    reach_mm = int(4.0 * config.smoothing_vox + 0.5) * float(spacing.min())
    profile_only = config.near_field == "profile" and reach_mm >= config.truncation_mm
    if profile_only:
        sdf = np.where(outside, np.float32(np.inf), np.float32(-np.inf))
    else:
        factor = 2 if float(spacing.max()) < 1.5 else 1      # fine grids: the far field on a coarser one
        sdf = _coarse_signed_distance(outside, spacing, factor)
    if config.near_field == "profile":
        from scipy.special import ndtri

        sigma_mm = float(np.mean(spacing)) * np.sqrt(config.smoothing_vox ** 2 + box_var_vox2)
        band = (soft > 0.0) & (soft < 1.0) if profile_only else (soft > 0.005) & (soft < 0.995)
        sdf[band] = -sigma_mm * ndtri(soft[band])
    elif config.near_field == "plane":
        from scipy.spatial import cKDTree

        near = np.argwhere(np.abs(sdf) < config.near_band_mm + factor * float(spacing.max()))   # coarse error
        zyx = near * spacing
        dist, nearest = cKDTree(verts).query(zyx, workers=-1)
        # skimage's normals point towards decreasing values of ``soft``: outwards
        plane = np.einsum("ni,ni->n", zyx - verts[nearest], normals[nearest])
        sdf[tuple(near.T)] = np.where(outside[tuple(near.T)], 1.0, -1.0) * np.minimum(np.abs(plane), dist)
    else:
        raise ConfigError(f"volumetric near_field must be 'profile' or 'plane', got {config.near_field!r}")
    # the blur bends the iso-surface within about 3 sigma of a cut: that far from the edge is not trusted
    blur_mm = 3.0 * config.smoothing_vox * float(spacing.max())
    valid = (np.abs(sdf) <= config.truncation_mm) & (edge_mm > np.abs(sdf) + half + blur_mm)
    keep = ndimage.map_coordinates(edge_mm, (verts / spacing).T, order=1) > config.edge_margin_mm + blur_mm
    sdf = np.clip(sdf, -config.truncation_mm, config.truncation_mm)    # no infinities where invalid
    return sdf.astype(np.float32), valid, (verts / spacing)[keep]


def label_factor(spacing_zyx_mm, shape_zyx, config: VolumetricConfig) -> int:
    """How many voxels a side one observation voxel spans (``label_spacing_mm`` over the spacing)."""
    if not config.label_spacing_mm:
        return 1
    factor = max(1, int(round(config.label_spacing_mm / float(np.min(spacing_zyx_mm)))))
    return factor if min(shape_zyx) >= 4 * factor else 1


def coarse_edge(edge_mm: np.ndarray, factor: int) -> np.ndarray:
    """The sector-edge distance on the observation grid (minimum over each block)."""
    return _block_reduce(edge_mm, factor, np.min) if factor > 1 else edge_mm


def coarse_index_transform(T_volume_from_index: np.ndarray, factor: int) -> np.ndarray:
    """``T_volume_from_index`` of the grid ``factor`` times coarser (block centres)."""
    T = np.asarray(T_volume_from_index, float) @ np.diag([factor, factor, factor, 1.0])
    T[:3, 3] += T[:3, :3] @ np.full(3, 0.5 * (factor - 1) / factor)
    return T


def _block_mean(mask: np.ndarray, factor: int) -> np.ndarray:
    """(Z, Y, X) bool -> float32 occupancy of ``factor``^3 blocks (a sum of strided views: about 15
    times faster than a float mean over a reshaped array)."""
    z, y, x = (n // factor for n in mask.shape)
    u = np.asarray(mask, bool).view(np.uint8)
    total = np.zeros((z, y, x), np.uint16)
    for dz in range(factor):
        for dy in range(factor):
            for dx in range(factor):
                total += u[dz:z * factor:factor, dy:y * factor:factor, dx:x * factor:factor]
    return total.astype(np.float32) / float(factor ** 3)


def _block_reduce(array: np.ndarray, factor: int, reduce) -> np.ndarray:
    """(Z, Y, X) array reduced over ``factor``^3 blocks (the remainder at the far faces is dropped)."""
    z, y, x = (n // factor for n in array.shape)
    a = np.asarray(array)[:z * factor, :y * factor, :x * factor].reshape(z, factor, y, factor, x, factor)
    return reduce(a, axis=(1, 3, 5)).astype(np.float32)


def _coarse_signed_distance(outside: np.ndarray, spacing: np.ndarray, factor: int = 2) -> np.ndarray:
    """(Z, Y, X) float32 signed distance (mm, negative inside) of a boolean ``outside`` mask: the far
    field. ``factor`` 1: chamfer distances on the grid itself; else Euclidean distances on a grid
    ``factor`` times coarser (within about a coarse voxel). The caller replaces the band near the
    surface by sub-voxel distances."""
    if factor == 1:   # a coarse grid already: chamfer (chessboard) distances, ~9 times faster than exact ones;
        # the far field only guides the first iterations, the band near the surface is exact
        step = float(np.mean(spacing))
        d = np.where(outside, ndimage.distance_transform_cdt(outside, metric="chessboard"),
                     -ndimage.distance_transform_cdt(~outside, metric="chessboard")).astype(np.float32) * step
        return d - np.sign(d) * 0.5 * step
    coarse = outside[::factor, ::factor, ::factor]
    step = spacing * factor
    d = np.where(coarse, ndimage.distance_transform_edt(coarse, sampling=step),
                 -ndimage.distance_transform_edt(~coarse, sampling=step)).astype(np.float32)
    d -= np.sign(d) * 0.5 * float(step.min())
    for axis in range(3):
        d = np.repeat(d, factor, axis=axis)
    return np.ascontiguousarray(d[:outside.shape[0], :outside.shape[1], :outside.shape[2]])
