"""Volumetric alignment of the segmentation against a fused signed-distance model of the target.

Depth-only ICP (the paper's KinectFusion) sees the surface nearest to the probe, a cap of the head
that is close to a sphere: a rotation about the head's centre barely changes it. A 3D ultrasound
volume shows more: its segmentation holds the target within the whole sector (flanks, far side,
face). This module fuses the signed distance of each localised frame's label into a grid in the
model frame (a TSDF built from volumes rather than depth images) and aligns each new label against
it: the label's boundary points (iso-surface vertices, mm) moved by ``T_model_from_volume`` should
land on the model's zero level; Gauss-Newton on the point-to-SDF residuals with Huber weights.

The sector cuts the label: boundary faces on the sector's edge are not the target's surface, and a
voxel's signed distance is trusted only when it is smaller than its distance to the sector's edge
(then the nearest label boundary lies inside the sector and is a real surface point).

Frames: ``volume`` (a frame's own volume frame, mm), ``model`` (the fragment's model frame).
Arrays are (Z, Y, X); points are (N, 3) x, y, z in mm.

Measured on the simulator (docs/tracking.md): against a one-frame model the label of a frame 5 deg /
5 mm off comes back to 0.03-0.08 deg of the truth. The shape still leaves a near-symmetry (the head
is close to a spheroid): from some views a rotation of about 1 deg changes the residuals by less
than their noise. An intensity term (normalised, smoothed intensities inside the head against a
fused intensity model) was tried and dropped: ultrasound intensities depend on the view (shadowing,
incidence), and on its own it moved the truth by 5-15 deg.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy import ndimage

from echofusion.errors import ConfigError
from echofusion.geometry import se3


@dataclasses.dataclass
class VolumetricConfig:
    """Label-to-model alignment (:mod:`echofusion.slam.volumetric`). Lengths in mm."""

    enabled: bool = True
    spacing_mm: float = 2.0              # model grid spacing
    label_spacing_mm: float = 2.0        # labels are observed on a grid this coarse (block mean; 0: as given)
    truncation_mm: float = 8.0           # signed distances beyond this are not stored
    smoothing_vox: float = 1.0           # Gaussian sigma on the label before its 0.5 iso-surface (sub-voxel)
    near_field: str = "profile"          # sub-voxel distance near the surface: "profile" (closed form) or "plane"
    near_band_mm: float = 3.0            # near_field="plane": the band (mm) given point-to-plane distances
    edge_margin_mm: float = 1.5          # label faces closer than this to the sector's edge are cut faces
    grid_margin_mm: float = 25.0         # model grid: the first label's extent plus the volume's, plus this
    max_points: int = 3000               # boundary points used per alignment (an even subsample)
    iterations: int = 30
    huber_mm: float = 1.0
    min_points: int = 200                # fewer boundary points: the target is not seen well enough
    inlier_mm: float = 1.0               # |signed distance| below this after alignment: inlier
    min_overlap: float = 0.3             # points with model distance behind them / points
    min_inlier_ratio: float = 0.8        # inliers / overlapping points
    max_median_mm: float = 0.6           # median |signed distance| after alignment (U-Net labels: ~0.5 mm)
    icp_downsample: int = 4              # with labels, the depth ICP (the initial estimate) runs on images
                                         # this many times smaller, its raycast too
    max_weight: float = 64.0             # cap of the fused weight per voxel (a running mean beyond it)
    sdf_sigma_mm: float = 0.1            # residual scale (mm) of the point-to-SDF term


@dataclasses.dataclass
class LabelObservation:
    """What one frame's label gives the aligner: boundary points (N, 3) mm in the volume frame and
    the signed distance (Z, Y, X) float32 mm (negative inside) with its validity mask, on the grid
    ``T_volume_from_index``."""

    points_volume_mm: np.ndarray
    sdf_mm: np.ndarray
    valid: np.ndarray
    T_volume_from_index: np.ndarray

    @property
    def empty(self) -> bool:
        return len(self.points_volume_mm) == 0


@dataclasses.dataclass
class VolumetricCheck:
    """Residuals of an alignment: ``points`` used, ``overlap`` (fraction with model distance),
    ``inlier_ratio`` (|d| < inlier_mm among those), ``median_abs_mm`` and ``rms_mm``."""

    points: int
    overlap: float
    inlier_ratio: float
    median_abs_mm: float
    rms_mm: float


def sector_edge_distance_mm(inside: np.ndarray, spacing_zyx_mm) -> np.ndarray:
    """(Z, Y, X) float32: distance (mm) from each voxel centre to the nearest voxel outside the
    sector (0 outside). ``inside`` (Z, Y, X) bool; the volume's faces count as the sector's edge."""
    padded = np.pad(np.asarray(inside, bool), 1, constant_values=False)
    d = ndimage.distance_transform_edt(padded, sampling=spacing_zyx_mm)[1:-1, 1:-1, 1:-1]
    return d.astype(np.float32)


def observe_label(mask: np.ndarray, edge_mm: np.ndarray, T_volume_from_index: np.ndarray, spacing_zyx_mm,
                  config: VolumetricConfig) -> LabelObservation:
    """Boundary points and truncated signed distance of a (Z, Y, X) label ``mask`` (bool, inside the
    sector); ``edge_mm`` from :func:`sector_edge_distance_mm` on the same grid, or already reduced
    with :func:`coarse_edge` when ``label_spacing_mm`` coarsens the grid (computed once per sequence)."""
    mask = np.asarray(mask, bool)
    spacing = np.asarray(spacing_zyx_mm, float)
    T_volume_from_index = np.asarray(T_volume_from_index, float)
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
    nz = np.nonzero(mask > 0)
    lo = np.maximum([int(a.min()) for a in nz] - grow, 0)
    hi = np.minimum([int(a.max()) + 1 for a in nz] + grow, mask.shape)
    box = tuple(slice(a, b) for a, b in zip(lo, hi))
    # the voxels' own box blur: the label's voxels, and the block mean when coarsened
    box_var = 1.0 / 12.0 + (1.0 / (12.0 * factor ** 2) if factor > 1 else 0.0)
    sdf_box, valid_box, verts_zyx = _subvoxel_sdf(mask[box], edge_mm[box], spacing, config, box_var)
    sdf = np.zeros(mask.shape, np.float32)
    valid = np.zeros(mask.shape, bool)
    sdf[box], valid[box] = sdf_box, valid_box
    points = verts_zyx[:, ::-1] + lo[::-1]
    return LabelObservation(se3.apply(T_volume_from_index, points), sdf, valid, T_volume_from_index)


def _subvoxel_sdf(mask: np.ndarray, edge_mm: np.ndarray, spacing: np.ndarray, config: VolumetricConfig,
                  box_var_vox2: float = 1.0 / 12.0):
    """Signed distance (mm, negative inside) to the label's smoothed boundary: the 0.5 iso-surface of
    the mask (occupancy) blurred by ``smoothing_vox``. Near the surface (``near_field``):

    * ``"profile"``: the blurred label across a locally flat boundary is a Gaussian step, so the
      distance is ``-sigma_eff * ndtri(s)`` (``sigma_eff``: the blur and the voxels' own box blur,
      ``box_var_vox2``); exact for a plane, closed form, no search;
    * ``"plane"``: point-to-plane distance to the nearest marching-cubes vertex (a k-d tree search).

    Farther out: chamfer/Euclidean distances of the mask. Returns the distance, its validity and the
    surface vertices (continuous z, y, x indices) farther than ``edge_margin_mm`` from the sector's edge."""
    from skimage.measure import marching_cubes

    soft = ndimage.gaussian_filter(np.asarray(mask, np.float32), config.smoothing_vox)
    if soft.max() <= 0.5 or soft.min() >= 0.5:
        return np.zeros(mask.shape, np.float32), np.zeros(mask.shape, bool), np.zeros((0, 3))
    verts, _, normals, _ = marching_cubes(soft, 0.5, spacing=tuple(spacing))     # mm (z, y, x)
    half = 0.5 * float(spacing.min())
    outside = soft < 0.5
    factor = 2 if float(spacing.max()) < 1.5 else 1          # fine grids: the far field on a coarser one
    sdf = _coarse_signed_distance(outside, spacing, factor)
    if config.near_field == "profile":
        from scipy.special import ndtri

        sigma_mm = float(np.mean(spacing)) * np.sqrt(config.smoothing_vox ** 2 + box_var_vox2)
        band = (soft > 0.005) & (soft < 0.995)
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


def _skew(v: np.ndarray) -> np.ndarray:
    """(N, 3, 3) cross-product matrices of (N, 3) vectors."""
    z = np.zeros(len(v))
    return np.stack([np.stack([z, -v[:, 2], v[:, 1]], -1), np.stack([v[:, 2], z, -v[:, 0]], -1),
                     np.stack([-v[:, 1], v[:, 0], z], -1)], axis=1)


class SDFModel:
    """Fused truncated signed distance of the target on an axis-aligned grid in the model frame.

    ``origin_model_mm`` (3,) x, y, z of voxel (0, 0, 0); ``shape`` (Z, Y, X); isotropic
    ``spacing_mm``. :meth:`integrate` adds a frame, :meth:`align` finds ``T_model_from_volume``.
    """

    def __init__(self, origin_model_mm: np.ndarray, shape_zyx: tuple[int, int, int], config: VolumetricConfig):
        self.config = config
        self.spacing_mm = float(config.spacing_mm)
        self.origin_model_mm = np.asarray(origin_model_mm, float)
        self.shape = tuple(int(s) for s in shape_zyx)
        self.sdf_mm = np.zeros(self.shape, np.float32)     # weighted mean
        self.weight = np.zeros(self.shape, np.float32)
        self.frames_integrated = 0
        self._known: np.ndarray | None = None               # sdf_mm, NaN where nothing was fused (rebuilt lazily)

    @classmethod
    def around(cls, observation: LabelObservation, volume_shape_zyx, T_model_from_volume: np.ndarray,
               config: VolumetricConfig) -> "SDFModel":
        """A grid centred on ``observation``'s boundary points (model frame), wide enough for the
        whole target however the first view cut it: the volume's largest extent plus the margin."""
        centre = se3.apply(T_model_from_volume, observation.points_volume_mm).mean(axis=0)
        extent = np.linalg.norm(observation.T_volume_from_index[:3, :3], axis=0) * np.asarray(volume_shape_zyx)[::-1]
        half = 0.5 * float(extent.max()) + config.grid_margin_mm
        n = int(np.ceil(2 * half / config.spacing_mm)) + 1
        return cls(centre - half, (n, n, n), config)

    # --- grid <-> model frame ----------------------------------------------------------------

    def _index_xyz(self, points_model_mm: np.ndarray) -> np.ndarray:
        return (np.asarray(points_model_mm, float) - self.origin_model_mm) / self.spacing_mm

    def _sample(self, field: np.ndarray, index_xyz: np.ndarray, order: int = 1, cval: float = 0.0) -> np.ndarray:
        return ndimage.map_coordinates(field, index_xyz[:, ::-1].T, order=order, mode="constant", cval=cval)

    # --- fusion ------------------------------------------------------------------------------

    def integrate(self, observation: LabelObservation, T_model_from_volume: np.ndarray) -> int:
        """Fuse ``observation`` placed with ``T_model_from_volume``; returns the voxels updated."""
        if observation.empty:
            return 0
        n = self._fuse(observation.sdf_mm, observation.valid, observation.T_volume_from_index, T_model_from_volume)
        self.frames_integrated += 1
        self._known = None
        return n

    def _fuse(self, values: np.ndarray, valid: np.ndarray, T_volume_from_index: np.ndarray,
              T_model_from_volume: np.ndarray) -> int:
        """Running mean of ``values`` (where ``valid``) into ``sdf_mm``/``weight``, sampled at the
        model voxels that the valid voxels land near (backward, trilinear)."""
        src = np.argwhere(valid)[:, ::-1].astype(np.float64)                   # (N, 3) x, y, z index
        src_model = se3.apply(T_model_from_volume, se3.apply(T_volume_from_index, src))
        idx = np.round(self._index_xyz(src_model)).astype(np.int64)
        inside = np.all((idx >= 0) & (idx < np.asarray(self.shape)[::-1]), axis=1)
        zyx = idx[inside][:, ::-1]
        if not len(zyx):
            return 0
        # mark the model voxels near the landed ones (a coarser or rotated source leaves gaps), on
        # the bounding box of the hits only
        grow = int(np.ceil(np.linalg.norm(T_volume_from_index[:3, :3], axis=0).max() / self.spacing_mm))
        lo = np.maximum(zyx.min(axis=0) - grow, 0)
        hi = np.minimum(zyx.max(axis=0) + grow + 1, self.shape)
        hit = np.zeros(tuple(hi - lo), bool)
        hit[tuple((zyx - lo).T)] = True
        hit = ndimage.binary_dilation(hit, iterations=grow)
        zyx = (np.argwhere(hit) + lo).astype(np.float64)
        flat = np.ravel_multi_index(tuple(zyx.T.astype(np.int64)), self.shape)
        centres_model = self.origin_model_mm + zyx[:, ::-1] * self.spacing_mm
        T_index_from_model = np.linalg.inv(T_model_from_volume @ T_volume_from_index)   # scaled: not rigid
        at = se3.apply(T_index_from_model, centres_model)[:, ::-1].T                       # (3, N) z, y, x
        # one trilinear sample of the values with NaN where invalid: NaN when any corner is invalid
        v = ndimage.map_coordinates(np.where(valid, values, np.float32(np.nan)), at, order=1, cval=np.nan)
        ok = np.isfinite(v)
        flat, v = flat[ok], v[ok]
        w_new = np.minimum(self.weight.flat[flat] + 1.0, self.config.max_weight)
        self.sdf_mm.flat[flat] += (v - self.sdf_mm.flat[flat]) / w_new   # running mean; capped: a moving average
        self.weight.flat[flat] = w_new
        return int(len(flat))

    # --- alignment ---------------------------------------------------------------------------

    def residuals(self, points_model_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Model signed distance (mm) at (N, 3) model points and whether the model knows it there."""
        if self._known is None:   # the fused distance with NaN where nothing was fused
            self._known = np.where(self.weight > 0, self.sdf_mm, np.float32(np.nan))
        d = self._sample(self._known, self._index_xyz(points_model_mm), cval=np.nan)
        known = np.isfinite(d)
        return np.where(known, d, 0.0), known

    def _gradient(self, points_model_mm: np.ndarray) -> np.ndarray:
        """Central differences (half a voxel each way) of the fused distance at (N, 3) model points."""
        idx = self._index_xyz(points_model_mm)
        g = np.empty((len(idx), 3))
        for axis in range(3):
            step = np.zeros(3)
            step[axis] = 0.5
            g[:, axis] = (self._sample(self.sdf_mm, idx + step) - self._sample(self.sdf_mm, idx - step)) / self.spacing_mm
        return g

    def check(self, points_volume_mm: np.ndarray, T_model_from_volume: np.ndarray) -> VolumetricCheck:
        """Residual statistics of ``points_volume_mm`` placed with ``T_model_from_volume``."""
        d, known = self.residuals(se3.apply(T_model_from_volume, points_volume_mm))
        n = len(d)
        if n == 0 or not known.any():
            return VolumetricCheck(n, 0.0, 0.0, float("inf"), float("inf"))
        a = np.abs(d[known])
        return VolumetricCheck(n, float(known.mean()), float(np.mean(a < self.config.inlier_mm)),
                               float(np.median(a)), float(np.sqrt(np.mean(a ** 2))))

    def _normal_equations(self, q: np.ndarray, d: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(H, b) of the point-to-SDF residuals ``d`` (N,) at model points ``q`` (N, 3), scaled by
        ``sdf_sigma_mm``, Huber-weighted, averaged; rotation about ``centre``."""
        cfg = self.config
        g = self._gradient(q)
        J = np.concatenate([np.einsum("ni,nij->nj", g, -_skew(q - centre)), g], axis=1) / cfg.sdf_sigma_mm
        e = d / cfg.sdf_sigma_mm
        a = np.abs(e)
        huber = cfg.huber_mm / cfg.sdf_sigma_mm
        w = np.where(a <= huber, 1.0, huber / np.maximum(a, 1e-12)) / len(q)
        return (J * w[:, None]).T @ J, (J * w[:, None]).T @ e

    def align(self, observation: LabelObservation, T_model_from_volume_init: np.ndarray,
              iterations: int | None = None) -> tuple[np.ndarray, VolumetricCheck]:
        """Refine ``T_model_from_volume`` so that the label's boundary points (volume frame) land on the
        model's zero level: Gauss-Newton with Huber weights, rotation about the points' centroid.
        Returns the pose and its :class:`VolumetricCheck`."""
        cfg = self.config
        pts = _even_subsample(np.asarray(observation.points_volume_mm, float), cfg.max_points)
        T = np.asarray(T_model_from_volume_init, float).copy()
        for _ in range(cfg.iterations if iterations is None else iterations):
            q = se3.apply(T, pts)
            d, known = self.residuals(q)
            if known.sum() < 6:
                break
            centre = q[known].mean(axis=0)
            H, b = self._normal_equations(q[known], d[known], centre)
            xi = -np.linalg.solve(H + 1e-9 * np.trace(H) * np.eye(6), b)
            R = se3.from_rotvec_deg(np.degrees(xi[:3]))[:3, :3]
            T = se3.make_pose(R, centre + xi[3:] - R @ centre) @ T
            if np.linalg.norm(xi[:3]) < 1e-4 and np.linalg.norm(xi[3:]) < 1e-3:   # 0.006 deg, 1 um
                break
        return T, self.check(pts, T)


def volumetric_ok(check: VolumetricCheck, config: VolumetricConfig) -> tuple[bool, str]:
    """The residual gate of a volumetric alignment: enough points, overlap, inliers, median."""
    from echofusion.slam.loss import threshold_gate

    if check.points < config.min_points:
        return False, f"too few label boundary points ({check.points})"
    return threshold_gate(check.overlap, check.inlier_ratio, check.median_abs_mm, config.min_overlap,
                          config.min_inlier_ratio, config.max_median_mm, what="label ")


def _even_subsample(points: np.ndarray, n: int) -> np.ndarray:
    if len(points) <= n:
        return points
    return points[np.linspace(0, len(points) - 1, n).round().astype(int)]
