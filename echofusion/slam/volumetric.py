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

from echofusion.errors import ConfigError
from echofusion.geometry import se3
from echofusion.slam.config import VolumetricConfig
from echofusion.slam.grid import resample_linear, trilinear, trilinear_with_steps
from echofusion.slam.label_observation import LabelObservation


@dataclasses.dataclass
class VolumetricCheck:
    """Residuals of an alignment: ``points`` used, ``overlap`` (fraction with model distance),
    ``inlier_ratio`` (|d| < inlier_mm among those), ``median_abs_mm`` and ``rms_mm``."""

    points: int
    overlap: float
    inlier_ratio: float
    median_abs_mm: float
    rms_mm: float

    @property
    def consensus(self) -> float:
        """The fraction of all the observation's points that land where the model has a distance
        and lie within ``inlier_mm`` of its surface (``overlap * inlier_ratio``): the score that
        ranks alignments from different starts. The median residual alone would prefer a pose
        that keeps only a well-fitting part of the points on the model (it is taken over the
        overlap only)."""
        return self.overlap * self.inlier_ratio

    def rank(self, penalty: float = 0.0) -> tuple[float, float]:
        """The key that orders alignments (larger first): :attr:`consensus` less ``penalty`` (a
        motion prior's cost of the pose, in consensus units), then the smaller median residual."""
        return self.consensus - penalty, -self.median_abs_mm

    def beats(self, other: "VolumetricCheck | None") -> bool:
        """Whether this alignment ranks above ``other`` (None: any does) without a prior: the larger
        :attr:`consensus`, the smaller median residual on a tie."""
        return other is None or self.rank() > other.rank()


class SDFModel:
    """Fused truncated signed distance of the target on an axis-aligned grid in the model frame.

    ``origin_model_mm`` (3,) x, y, z of voxel (0, 0, 0); ``shape`` (Z, Y, X); isotropic
    ``spacing_mm``. ``sdf_mm`` (Z, Y, X) float32 the weighted mean, ``weight`` its weights (0:
    nothing fused there). :meth:`integrate` adds a frame, :meth:`align` finds ``T_model_from_volume``.
    """

    def __init__(self, origin_model_mm: np.ndarray, shape_zyx: tuple[int, int, int], config: VolumetricConfig):
        self.config = config
        self.spacing_mm = float(config.spacing_mm)
        self.origin_model_mm = np.asarray(origin_model_mm, float)
        self.shape = tuple(int(s) for s in shape_zyx)
        self.sdf_mm = np.zeros(self.shape, np.float32)     # weighted mean
        self.weight = np.zeros(self.shape, np.float32)
        self.frames_integrated = 0
        # what the alignment samples (grid.trilinear_with_steps gathers all four at once), (4, Z, Y, X):
        # [0] sdf_mm, NaN where nothing was fused; [1], [2], [3] the differences of sdf_mm to the
        # next voxel along x, y, z (0 at the last voxel along each); kept by _refresh
        self._field = np.zeros((4,) + self.shape, np.float32)
        self._field[0] = np.nan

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

    def _T_model_from_index(self) -> np.ndarray:
        T = np.diag([self.spacing_mm, self.spacing_mm, self.spacing_mm, 1.0])
        T[:3, 3] = self.origin_model_mm
        return T

    # --- fusion ------------------------------------------------------------------------------

    def integrate(self, observation: LabelObservation, T_model_from_volume: np.ndarray) -> int:
        """Fuse ``observation`` placed with ``T_model_from_volume``; returns the voxels updated."""
        if observation.empty:
            return 0
        n = self._fuse(observation.sdf_mm, observation.valid, observation.T_volume_from_index, T_model_from_volume)
        self.frames_integrated += 1
        return n

    def _fuse(self, values: np.ndarray, valid: np.ndarray, T_volume_from_index: np.ndarray,
              T_model_from_volume: np.ndarray) -> int:
        """Running mean of ``values`` (where ``valid``) into ``sdf_mm``/``weight``: the values sampled
        backwards (trilinear) at the model voxels of the box that the valid voxels land in; a sample
        with an invalid corner is not fused."""
        if not valid.any():
            return 0
        T_model_index_from_source_index = np.linalg.inv(self._T_model_from_index()) @ T_model_from_volume @ T_volume_from_index
        # the model box: the landing place of the valid voxels' bounding box
        spans = [np.flatnonzero(valid.any(axis=a)) for a in ((0, 1), (0, 2), (1, 2))]                # x, y, z
        lo_src, hi_src = [int(span[0]) for span in spans], [int(span[-1]) for span in spans]
        corners = np.array([[x, y, z] for x in (lo_src[0], hi_src[0]) for y in (lo_src[1], hi_src[1])
                            for z in (lo_src[2], hi_src[2])], float)
        landed = se3.apply(T_model_index_from_source_index, corners)
        lo = np.maximum(np.floor(landed.min(axis=0)).astype(int), 0)                                  # x, y, z
        hi = np.minimum(np.ceil(landed.max(axis=0)).astype(int) + 1, np.asarray(self.shape)[::-1])
        if np.any(hi <= lo):
            return 0
        marked = np.where(valid, values, np.float32(np.nan))
        v = resample_linear(marked, np.linalg.inv(T_model_index_from_source_index), lo, tuple((hi - lo)[::-1]))
        ok = np.isfinite(v)
        box = tuple(slice(a, b) for a, b in zip(lo[::-1], hi[::-1]))
        sdf, weight = self.sdf_mm[box], self.weight[box]          # views
        w_new = np.minimum(weight[ok] + 1.0, self.config.max_weight)
        sdf[ok] += (v[ok] - sdf[ok]) / w_new                    # running mean; capped: a moving average
        weight[ok] = w_new
        self._refresh(lo[::-1], hi[::-1])
        return int(ok.sum())

    def _refresh(self, lo_zyx, hi_zyx) -> None:
        """Bring ``_field`` up to date after ``sdf_mm`` / ``weight`` changed in the (Z, Y, X) voxel box
        [lo, hi) (sequences of 3 ints): the known distance there, and the neighbour differences that
        involve its voxels (along each axis from one voxel before the box). Each channel's sub-box is
        contiguous in x, as cheap as separate arrays: 5.7 ms for a 110^3 box where the four separate
        arrays took 5.9, on this machine's 2 cores (interleaving the four per voxel, (Z, Y, X, 4),
        made it twice as slow, 18 against 10 ms in a run on a random field, for a gather 12 us faster
        per 1500 points)."""
        box = tuple(slice(a, b) for a, b in zip(lo_zyx, hi_zyx))
        self._field[(0,) + box] = np.where(self.weight[box] > 0, self.sdf_mm[box], np.float32(np.nan))
        for channel, axis in zip((1, 2, 3), (2, 1, 0)):
            a, b = np.array(lo_zyx), np.array(hi_zyx)
            a[axis], b[axis] = max(a[axis] - 1, 0), min(b[axis], self.shape[axis] - 1)
            if np.any(b <= a):
                continue
            region = tuple(slice(u, v) for u, v in zip(a, b))
            ahead = tuple(slice(u + (k == axis), v + (k == axis)) for k, (u, v) in enumerate(zip(a, b)))
            self._field[(channel,) + region] = self.sdf_mm[ahead] - self.sdf_mm[region]

    # --- alignment ---------------------------------------------------------------------------

    def sample(self, points_model_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """At (N, 3) model points: the fused signed distance (mm; 0 where unknown), whether the
        model knows it there (all 8 cell corners fused), and its gradient (N, 3) x, y, z per mm:
        central differences of the interpolated distance half a voxel each way (smoother than the
        interpolant's own gradient, which left a test pose 0.29 deg off instead of 0.21 deg); 0 within
        half a voxel of the grid's faces (the grid has a 25 mm margin)."""
        # f(p + e/2) - f(p - e/2) of the trilinear f is the trilinear interpolant of the neighbour
        # differences half a voxel back along e: sampled with the distance, in one gather
        d, steps = trilinear_with_steps(self._field, self._index_xyz(points_model_mm))
        known = np.isfinite(d)
        return np.where(known, d, 0.0), known, steps / self.spacing_mm

    def residuals(self, points_model_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Model signed distance (mm) at (N, 3) model points and whether the model knows it there."""
        d = trilinear(self._field[0], self._index_xyz(points_model_mm))
        known = np.isfinite(d)
        return np.where(known, d, 0.0), known

    def check(self, points_volume_mm: np.ndarray, T_model_from_volume: np.ndarray) -> VolumetricCheck:
        """Residual statistics of ``points_volume_mm`` placed with ``T_model_from_volume``."""
        d, known = self.residuals(se3.apply(T_model_from_volume, points_volume_mm))
        n = len(d)
        if n == 0 or not known.any():
            return VolumetricCheck(n, 0.0, 0.0, float("inf"), float("inf"))
        a = np.abs(d[known])
        return VolumetricCheck(n, float(known.mean()), float(np.mean(a < self.config.inlier_mm)),
                               float(np.median(a)), float(np.sqrt(np.mean(a ** 2))))

    def _normal_equations(self, q: np.ndarray, d: np.ndarray, g: np.ndarray, centre: np.ndarray,
                          weights: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(H, b) of the point-to-SDF residuals ``d`` (N,) with gradients ``g`` (N, 3) at model
        points ``q`` (N, 3), scaled by ``sdf_sigma_mm``, Huber-weighted and weighted by the points'
        ``weights`` (N,) when given, averaged; rotation about ``centre`` (d(d)/d(omega) = (q - centre) x g)."""
        cfg = self.config
        J = _jacobian(q - centre, g) / cfg.sdf_sigma_mm
        e = d / cfg.sdf_sigma_mm
        a = np.abs(e)
        if cfg.huber_mm == "auto":
            raise ConfigError("huber_mm 'auto' is decided from the target before aligning "
                              "(slam.config.decided_for_target)")
        huber = cfg.huber_mm / cfg.sdf_sigma_mm
        w = np.where(a <= huber, 1.0, huber / np.maximum(a, 1e-12))
        if weights is None:
            w /= len(q)
        else:
            w *= weights / max(float(weights.sum()), 1e-12)
        Jw = J * w[:, None]
        return Jw.T @ J, Jw.T @ e

    def align(self, observation: LabelObservation, T_model_from_volume_init: np.ndarray,
              iterations: int | None = None) -> tuple[np.ndarray, VolumetricCheck]:
        """Refine ``T_model_from_volume`` so that the label's boundary points (volume frame) land on the
        model's zero level: Gauss-Newton with Huber weights, rotation about the points' centroid.
        Returns the pose and its :class:`VolumetricCheck`."""
        T, checks = align_jointly([(self, observation)], T_model_from_volume_init, iterations)
        return T, checks[0]


def align_jointly(pairs: list[tuple[SDFModel, LabelObservation]], T_model_from_volume_init: np.ndarray,
                  iterations: int | None = None) -> tuple[np.ndarray, list[VolumetricCheck]]:
    """One ``T_model_from_volume`` for several (model, observation) pairs (e.g. the target's outline
    and its internal structures; an observation is read for its ``points_volume_mm`` and
    ``weights`` only, so a :class:`~echofusion.slam.refine.AlignmentPoints` does as well): the sum
    of each pair's averaged normal equations times its model's ``config.joint_weight``, so that a pair counts by its weight however many points it has,
    and a direction one pair leaves free (a rotation about a near-sphere's centre) is set by another. Rotation about the first pair's points'
    centroid; iterations and convergence from the first pair's config. Returns the pose and each
    pair's :class:`VolumetricCheck`. Two pairs (the structures' 151^3 model at 1 mm and the
    outline's 76^3 at 2 mm, 1500 points each) for 20 iterations: 25 ms per call on this machine's
    2 cores, 45 ms when each sample took four trilinear gathers (``benchmarks/volumetric.py``)."""
    cfg = pairs[0][0].config
    for model, _ in pairs:
        if model.config.joint_weight == "auto":
            raise ConfigError("joint_weight 'auto' is decided from the target before aligning "
                              "(slam.config.decided_for_target)")
    chosen = [even_subsample(len(obs.points_volume_mm), model.config.max_points) for model, obs in pairs]
    points = [np.asarray(obs.points_volume_mm, float)[k] for (_, obs), k in zip(pairs, chosen)]
    weights = [None if obs.weights is None else np.asarray(obs.weights, float)[k] for (_, obs), k in zip(pairs, chosen)]
    T = np.asarray(T_model_from_volume_init, float).copy()
    for _ in range(cfg.iterations if iterations is None else iterations):
        H, b, centre = np.zeros((6, 6)), np.zeros(6), None
        for (model, _), pts, wts in zip(pairs, points, weights):
            q = se3.apply(T, pts)
            d, known, g = model.sample(q)
            if known.sum() < 6 or (wts is not None and wts[known].sum() < 6.0):    # too few (weighed) points
                continue
            q, d, g = q[known], d[known], g[known]
            centre = q.mean(axis=0) if centre is None else centre
            H_k, b_k = model._normal_equations(q, d, g, centre, None if wts is None else wts[known])
            H, b = H + model.config.joint_weight * H_k, b + model.config.joint_weight * b_k
        if centre is None:
            break
        xi = -np.linalg.solve(H + 1e-9 * np.trace(H) * np.eye(6), b)
        R = se3.from_rotvec_deg(np.degrees(xi[:3]))[:3, :3]
        T = se3.make_pose(R, centre + xi[3:] - R @ centre) @ T
        if np.degrees(np.linalg.norm(xi[:3])) < cfg.converged_deg and np.linalg.norm(xi[3:]) < cfg.converged_mm:
            break
    return T, [model.check(pts, T) for (model, _), pts in zip(pairs, points)]


def volumetric_ok(check: VolumetricCheck, config: VolumetricConfig) -> tuple[bool, str]:
    """The residual gate of a volumetric alignment: enough points, overlap, inliers, median."""
    from echofusion.slam.loss import threshold_gate

    if check.points < config.min_points:
        return False, f"too few label boundary points ({check.points})"
    return threshold_gate(check.overlap, check.inlier_ratio, check.median_abs_mm, config.min_overlap,
                          config.min_inlier_ratio, config.max_median_mm, what="label ")


def _jacobian(r: np.ndarray, g: np.ndarray) -> np.ndarray:
    """(N, 6): ``r x g`` (the rotation's columns) and ``g`` of (N, 3) lever arms ``r`` and gradients
    ``g``; the cross product written out (np.cross's arithmetic, without its axis handling)."""
    J = np.empty((len(r), 6))
    J[:, 0] = r[:, 1] * g[:, 2] - r[:, 2] * g[:, 1]
    J[:, 1] = r[:, 2] * g[:, 0] - r[:, 0] * g[:, 2]
    J[:, 2] = r[:, 0] * g[:, 1] - r[:, 1] * g[:, 0]
    J[:, 3:] = g
    return J


def even_subsample(count: int, n: int) -> np.ndarray:
    """Indices of at most ``n`` of ``count`` points, evenly spread over their order."""
    if count <= n:
        return np.arange(count)
    return np.linspace(0, count - 1, n).round().astype(int)
