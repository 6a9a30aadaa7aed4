"""Frame-to-model tracking with fragments: ICP against the TSDF, loss detection, relocalise or reset.

One call of :meth:`Tracker.track` per depth image (z-depth mm, the volume's virtual camera). The
tracker estimates ``T_model_from_camera``; the model frame of a fragment is the frame of the
camera pose it was started with (``T_model_from_camera_initial``, e.g. the camera's
``T_volume_from_camera`` so that the model frame is the first volume's frame).

With the frame's label (:class:`~echofusion.slam.label_observation.LabelObservation`) and the camera's
``T_volume_from_camera``, the ICP estimate is refined by aligning the label against a fused signed-
distance model of the target (:mod:`echofusion.slam.volumetric`), the loss gates judge that
alignment, and relocalisation searches with it; without a label the tracker is the paper's
depth-only KinectFusion.

Statuses (``fragments.json``): ``initial`` (first frame of fragment 0), ``tracked``,
``relocalised`` (found again in the kept model), ``lost`` (not localised, not integrated) and
``reset`` (first frame of a new fragment, ``on_loss="reset"``).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from echofusion.errors import ConfigError
from echofusion.geometry import se3
from echofusion.slam.config import TrackingConfig, decided_for_target
from echofusion.slam.engine import OdometryFailed, TSDFEngine, downsample_depth, scaled_intrinsics
from echofusion.slam.loss import AlignmentCheck, alignment_residual, jump_ok, residual_ok, valid_depth_ok
from echofusion.slam.refine import AlignmentPoints, refine_poses
from echofusion.slam.relocalise import candidate_poses, relocalise
from echofusion.slam.label_observation import LabelObservation
from echofusion.slam.volumetric import SDFModel, VolumetricCheck, align_jointly, volumetric_ok

LOCALISED = ("initial", "tracked", "relocalised", "reset")


@dataclasses.dataclass
class FrameRecord:
    """What the tracker decided for one frame. ``T_model_from_camera`` is None when lost."""

    index: int
    status: str
    fragment: int | None
    T_model_from_camera: np.ndarray | None
    reason: str = ""
    check: AlignmentCheck | None = None
    volumetric: VolumetricCheck | None = None
    structures: VolumetricCheck | None = None

    @property
    def localised(self) -> bool:
        return self.status in LOCALISED


@dataclasses.dataclass
class Fragment:
    """One model: its id, the frames localised in it (index -> ``T_model_from_camera``)."""

    id: int
    poses: dict[int, np.ndarray] = dataclasses.field(default_factory=dict)

    @property
    def first(self) -> int:
        return min(self.poses)

    @property
    def last(self) -> int:
        return max(self.poses)


def smooth_depth(depth_mm: np.ndarray, sigma_px: float) -> np.ndarray:
    """Gaussian smoothing of a (H, W) depth image over its valid pixels only (normalised
    convolution); pixels without depth stay 0 and no depth leaks across the silhouette."""
    if sigma_px <= 0:
        return depth_mm
    from scipy import ndimage

    valid = (depth_mm > 0).astype(np.float32)
    num = ndimage.gaussian_filter(depth_mm * valid, sigma_px)
    den = ndimage.gaussian_filter(valid, sigma_px)
    out = np.zeros_like(depth_mm, dtype=np.float32)
    keep = (depth_mm > 0) & (den > 1e-3)
    out[keep] = num[keep] / den[keep]
    return out


class Tracker:
    """KinectFusion-style tracker over (H, W) depth images with intrinsics ``K``.

    ``timings`` holds the seconds of the last frame's stages (raycast, track, integrate, relocalise).
    """

    def __init__(self, K: np.ndarray, width_px: int, height_px: int, config: TrackingConfig | None = None,
                 T_model_from_camera_initial: np.ndarray | None = None, T_volume_from_camera: np.ndarray | None = None):
        self.config = decided_for_target(config or TrackingConfig(), None)   # an "auto" left: the fetal head's
        if self.config.on_loss not in ("relocalise", "reset"):
            raise ConfigError(f"on_loss must be 'relocalise' or 'reset', got '{self.config.on_loss}'")
        if self.config.icp.reference not in ("model", "previous"):
            raise ConfigError(f"icp.reference must be 'model' or 'previous', got '{self.config.icp.reference}'")
        self.K = np.asarray(K, np.float64)
        self.width_px, self.height_px = int(width_px), int(height_px)
        self.T_initial = np.eye(4) if T_model_from_camera_initial is None else np.asarray(T_model_from_camera_initial, float)
        self.engine = TSDFEngine(self.K, self.width_px, self.height_px, self.config.tsdf, self.config.icp)
        self.main_engine: TSDFEngine | None = None     # fragment 0's model once another fragment starts
        self.fragments: list[Fragment] = []
        self.records: list[FrameRecord] = []
        self.timings: dict[str, float] = {}
        self._previous_depth: np.ndarray | None = None
        self._tracking = False                            # was the previous frame localised?
        # volumetric label alignment (needs the camera's place in the volume)
        self.T_volume_from_camera = None if T_volume_from_camera is None else np.asarray(T_volume_from_camera, float)
        self.sdf: SDFModel | None = None                  # the current fragment's label model
        self._label: LabelObservation | None = None       # this frame's label, when it is used
        self.structure_sdf: SDFModel | None = None        # ... and of the target's internal structures
        self._structures: LabelObservation | None = None
        # fragment 0's frames fused with their label and seen with structures (what :meth:`refine`
        # aligns again; its first only with ``refine_first``); dropped with fragment 0's label models
        # when another fragment starts
        self._kept: dict[int, tuple[AlignmentPoints, AlignmentPoints]] = {}
        # where the frame fragment 0's models were fused in lies in its model frame: the identity
        # until :meth:`refine` re-bases the model frame onto the first frame's refined pose
        self.T_model_from_fused = np.eye(4)

    # --- public ----------------------------------------------------------------------------

    @property
    def model_engine(self) -> TSDFEngine:
        """The engine of fragment 0 (the main model: mesh.ply, trajectory.tum), in the frame its
        frames were fused in (:attr:`T_model_from_fused` from the model frame)."""
        return self.main_engine if self.main_engine is not None else self.engine

    def main_mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """The main model's surface in the model frame (the frame of fragment 0's poses, re-based by
        :meth:`refine`): ``(vertices_mm (N, 3) float64, triangles (M, 3) int64)``."""
        vertices, triangles = self.model_engine.extract_mesh()
        if not np.array_equal(self.T_model_from_fused, np.eye(4)):
            vertices = se3.apply(self.T_model_from_fused, vertices)
        return vertices, triangles

    def good_poses(self) -> list[np.ndarray]:
        """``T_model_from_camera`` of the current fragment's localised frames, oldest first."""
        if not self.fragments:
            return []
        poses = self.fragments[-1].poses
        return [poses[i] for i in sorted(poses)]

    def track(self, depth_mm: np.ndarray, label: LabelObservation | None = None,
              structures: LabelObservation | None = None) -> FrameRecord:
        """Localise and fuse one (H, W) z-depth image (mm, 0 = none) and, when given (and
        ``volumetric.enabled``), the frame's label observation (its volume frame) and that of the
        target's internal structures (``structures.enabled``)."""
        depth = np.ascontiguousarray(np.asarray(depth_mm, np.float32))
        if depth.shape != (self.height_px, self.width_px):
            raise ValueError(f"depth image {depth.shape} does not match the camera {(self.height_px, self.width_px)}")
        self.timings = {"raycast": 0.0, "track": 0.0, "integrate": 0.0, "relocalise": 0.0, "volumetric": 0.0}
        use = (label is not None and not label.empty and self.config.volumetric.enabled
               and self.T_volume_from_camera is not None)
        self._label = label if use else None
        self._structures = (structures if use and structures is not None and not structures.empty
                            and self.config.structures.enabled else None)
        index = len(self.records)
        if not valid_depth_ok(depth, self.config.loss):
            record = FrameRecord(index, "lost", None, None, "target not seen")
        elif not self.fragments:
            record = self._start_fragment(index, depth, "initial")
        elif self._tracking:
            record = self._track_frame(index, depth)
        else:
            record = self._recover(index, depth, "")
        self._tracking = record.localised
        if record.localised:
            self._previous_depth = depth
        self.records.append(record)
        return record

    def refine(self) -> dict[int, np.ndarray]:
        """Once the last frame is in (``config.refine``): every frame of fragment 0 whose label was
        fused, and which had structures, aligned again against the final label models
        (:func:`~echofusion.slam.refine.refine_poses`); where its structures pass their gate there,
        its pose in ``fragments[0]`` and its record are replaced. With ``refine_first`` the first
        frame is aligned too: its volume frame is the model frame, so when it moves the model frame
        is re-based onto its refined pose (:attr:`T_model_from_fused`, which :meth:`main_mesh`
        applies): the first frame keeps its initial pose (``trajectory.tum``'s identity) and every
        other pose of fragment 0 moves with the model frame. Returns {frame: new
        ``T_model_from_camera``} of the frames that moved (empty when off, or when a second fragment
        has replaced fragment 0's label models, as the reset policy does). Call it once: the frames
        kept for it are released."""
        kept, self._kept = self._kept, {}
        if not kept:
            return {}
        poses = self.fragments[0].poses
        first = self.fragments[0].first
        refined = {index: se3.orthonormalised(T_model_from_volume @ self.T_volume_from_camera)
                   for index, T_model_from_volume in refine_poses(
                       self.sdf, self.structure_sdf, kept, {i: self._model_from_volume(poses[i]) for i in kept},
                       self.config.structures).items()}
        moved = {index: T for index, T in refined.items() if index != first}
        if first in refined:
            # the first frame's refined pose in the fused frame, mapped back onto its initial one
            self.T_model_from_fused = se3.orthonormalised(poses[first] @ se3.invert(refined[first]))
            moved = {index: se3.orthonormalised(self.T_model_from_fused @ moved.get(index, T))
                     for index, T in poses.items() if index != first}
        for index, T in moved.items():
            poses[index] = T
            self.records[index] = dataclasses.replace(self.records[index], T_model_from_camera=T)
        return moved

    # --- steps -----------------------------------------------------------------------------

    def _integrate(self, depth: np.ndarray, T: np.ndarray) -> None:
        t = time.perf_counter()
        self.engine.integrate(depth, T)
        self.timings["integrate"] += time.perf_counter() - t
        if self._label is not None:
            t = time.perf_counter()
            T_mv = self._model_from_volume(T)
            if self.sdf is None:
                self.sdf = SDFModel.around(self._label, self._label.sdf_mm.shape, T_mv, self.config.volumetric)
            self.sdf.integrate(self._label, T_mv)
            if self._structures is not None:
                if self.structure_sdf is None:
                    self.structure_sdf = SDFModel.around(self._structures, self._structures.sdf_mm.shape, T_mv,
                                                         self.config.structures)
                self.structure_sdf.integrate(self._structures, T_mv)
            self.timings["volumetric"] += time.perf_counter() - t

    def _accept(self, index: int, depth: np.ndarray, T: np.ndarray, status: str, reason: str = "",
                check: AlignmentCheck | None = None, volumetric: VolumetricCheck | None = None,
                structures: VolumetricCheck | None = None) -> FrameRecord:
        """Fuse the frame at ``T`` (``T_model_from_camera``) into the current fragment and record it.
        The structures are fused only where their own alignment placed them (or in a new model);
        for :meth:`refine`, fragment 0's frames with a label fused keep their points and those of
        their structures, fused or not (a frame the outline placed may fit the final structures); its
        first only with ``refine_first`` (its volume frame is the model frame)."""
        if (self.config.refine and len(self.fragments) == 1
                and (self.config.refine_first or self.fragments[0].poses)
                and self._label is not None and self._structures is not None):
            self._kept[index] = (AlignmentPoints.of(self._label, self.config.volumetric.max_points),
                                 AlignmentPoints.of(self._structures, self.config.structures.max_points))
        if structures is None and self.structure_sdf is not None:
            self._structures = None
        T = se3.orthonormalised(T)         # rounding in composed poses would grow frame by frame
        self._integrate(depth, T)
        self.fragments[-1].poses[index] = T
        return FrameRecord(index, status, self.fragments[-1].id, T, reason, check, volumetric, structures)

    # --- volumetric label alignment ----------------------------------------------------------

    @property
    def _label_alignment(self) -> bool:
        """This frame has a label and the fragment a label model to align it against."""
        return self._label is not None and self.sdf is not None

    @property
    def _structure_alignment(self) -> bool:
        """This frame has internal structures and the fragment their model to align them against."""
        return self._structures is not None and self.structure_sdf is not None

    @property
    def _unpinned_lost(self) -> bool:
        """The structures can be aligned, and a frame whose structures fit from no start is lost
        (``relocalise.unpinned``; ``"auto"`` reads as lose)."""
        return self._structure_alignment and self.config.relocalise.unpinned != "search"

    def _model_from_volume(self, T_model_from_camera: np.ndarray) -> np.ndarray:
        return T_model_from_camera @ se3.invert(self.T_volume_from_camera)

    def _align_label(self, T_model_from_camera_init: np.ndarray) -> tuple[np.ndarray, VolumetricCheck, bool, str]:
        """Refine a camera pose by aligning this frame's label against the fragment's label model
        (the caller times it: tracking or relocalisation)."""
        T_mv, check = self.sdf.align(self._label, self._model_from_volume(T_model_from_camera_init))
        ok, reason = volumetric_ok(check, self.config.volumetric)
        return T_mv @ self.T_volume_from_camera, check, ok, reason

    def _align_structures(self, T_model_from_camera_init: np.ndarray,
                          outline_gate: bool = False) -> tuple[np.ndarray | None, VolumetricCheck | None]:
        """Refine a camera pose by aligning this frame's outline and internal structures together
        against their models (:func:`~echofusion.slam.volumetric.align_jointly`); the pose (None when
        the structures fail their gate, or with ``outline_gate`` the outline its own) and the
        structures' check (None without structures)."""
        if not self._structure_alignment:
            return None, None
        T_mv, (outline, check) = align_jointly([(self.sdf, self._label), (self.structure_sdf, self._structures)],
                                               self._model_from_volume(T_model_from_camera_init))
        ok, _ = volumetric_ok(check, self.config.structures)
        if ok and outline_gate:
            ok, _ = volumetric_ok(outline, self.config.volumetric)
        return (T_mv @ self.T_volume_from_camera if ok else None), check

    def _rank(self, T_model_from_camera: np.ndarray, check: VolumetricCheck) -> tuple[float, float]:
        """The rank of an alignment among those from other starts (:meth:`VolumetricCheck.rank`):
        its consensus less the motion prior, ``rotation_prior_per_rad`` times its rotation (rad)
        from the last good pose (a fetus turns little between volumes; a near-sphere's outline and
        a few structures can fit about as well far away)."""
        D = se3.invert(self.good_poses()[-1]) @ T_model_from_camera
        return check.rank(self.config.relocalise.rotation_prior_per_rad * np.radians(se3.rotation_angle_deg(D)))

    def _best_structures(self, starts: list[np.ndarray], outline_gate: bool = False,
                         min_rank: float = 0.0) -> tuple[np.ndarray | None, VolumetricCheck | None]:
        """:meth:`_align_structures` from each start; the passing pose that ranks first
        (:meth:`_rank`: the most points on the model within the inlier distance, less the motion
        prior), else None and the last check. With ``min_rank`` (0: none) a pose must also rank at least
        that high: the floor applies after the prior, so that a basin far from the last good pose
        needs more consensus than a near one. A start within
        ``SAME_START_MM`` / ``_DEG`` of a pose already found is skipped: it lies in that pose's
        basin and would end there."""
        best, best_check, best_rank, last = None, None, None, None
        found = []
        for T0 in starts:
            if any(_close(T0, T) for T in found):
                continue
            T, check = self._align_structures(T0, outline_gate)
            last = check
            if T is None:
                continue
            found.append(T)
            rank = self._rank(T, check)
            if min_rank and rank[0] < min_rank:     # its basin is known, and too weak for how far it is
                continue
            if best_rank is None or rank > best_rank:
                best, best_check, best_rank = T, check, rank
        return best, (best_check if best is not None else last)

    def _predicted(self) -> np.ndarray:
        """Constant-velocity prediction of the next ``T_model_from_camera`` in the current fragment."""
        poses = self.good_poses()
        if len(poses) < 2:
            return poses[-1]
        return se3.orthonormalised(poses[-1] @ se3.invert(poses[-2]) @ poses[-1])

    def _track_label(self, index: int, depth: np.ndarray, T_previous: np.ndarray, T_init: np.ndarray,
                     check: AlignmentCheck | None) -> FrameRecord:
        t = time.perf_counter()
        # from the depth ICP's estimate and from the motion's prediction (the ICP of a near-sphere can turn freely)
        T_structures, scheck = self._best_structures([T_init, self._predicted()])
        if T_structures is not None and jump_ok(se3.invert(T_previous) @ T_structures, self.config.loss)[0]:
            # the structures pin the rotation the outline leaves free: their pose stands (the outline's
            # residuals at it are recorded)
            vcheck = self.sdf.check(self._label.points_volume_mm, self._model_from_volume(T_structures))
            self.timings["volumetric"] += time.perf_counter() - t
            return self._accept(index, depth, T_structures, "tracked", check=check, volumetric=vcheck,
                                structures=scheck)
        T, vcheck, ok, reason = self._align_label(T_init)
        self.timings["volumetric"] += time.perf_counter() - t
        if scheck is not None:
            # the structures did not follow (a jump, or a label that is not the target's): search for
            # them rather than trust the outline, which slides along the near-sphere
            _, why = volumetric_ok(scheck, self.config.structures)
            return self._recover(index, depth, f"structures: {why or 'pose jump'}", check)
        if ok:
            ok, reason = jump_ok(se3.invert(T_previous) @ T, self.config.loss)
        if not ok and check is not None:
            # the label refinement was refused (e.g. a network's label that misses the far side): the
            # depth ICP estimate stands when it passes the paper's tests; the label is not fused
            depth_ok, _ = residual_ok(check, self.config.loss)
            if depth_ok and jump_ok(se3.invert(T_previous) @ T_init, self.config.loss)[0]:
                self._label = None
                return self._accept(index, depth, T_init, "tracked", f"depth only: {reason}", check, vcheck)
        if not ok:
            return self._recover(index, depth, reason, check)
        return self._accept(index, depth, T, "tracked", check=check, volumetric=vcheck)

    def _relocalise_label(self) -> tuple[np.ndarray | None, VolumetricCheck | None, bool]:
        """Search the pose of this frame's label in the fragment's label model from the candidates
        of :func:`~echofusion.slam.relocalise.candidate_poses`, each refined by the internal
        structures when there are any (:meth:`_best_structures`, with ``relocalise.min_structures_consensus``:
        a relocalisation is a global decision); the passing one that ranks first
        (:meth:`_rank`; the structures' when one passes their gate, else the
        outline's), else None; and whether the structures decided. With ``relocalise.unpinned``
        ``"lose"``, structures that pass from no start decide that nothing is found (None, their
        check, True)."""
        good = self.good_poses()
        centre = se3.apply(self._model_from_volume(good[-1]), self._label.points_volume_mm).mean(axis=0)
        starts = [self._predicted()] + candidate_poses(good, centre, self.config.relocalise)
        relocalise = self.config.relocalise
        best_structures, best_structures_check = self._best_structures(starts, relocalise.outline_gate == "on",
                                                                       relocalise.min_structures_consensus)
        if best_structures is not None:       # the structures decide: the outline alone is not searched
            return best_structures, best_structures_check, True
        if self._unpinned_lost:
            return None, best_structures_check, True
        best, best_check, best_rank = None, None, None
        for T0 in starts:
            T, check, ok, _ = self._align_label(T0)
            rank = self._rank(T, check) if ok else None
            if ok and (best_rank is None or rank > best_rank):
                best, best_check, best_rank = T, check, rank
        return best, best_check, False

    def _start_fragment(self, index: int, depth: np.ndarray, status: str) -> FrameRecord:
        if self.fragments:
            if self.main_engine is None:
                self.main_engine = self.engine
                self.engine = TSDFEngine(self.K, self.width_px, self.height_px, self.config.tsdf, self.config.icp)
            else:
                self.engine.reset()
            self.sdf = None                                # a new fragment starts a new label model
            self.structure_sdf = None
            self._kept = {}                                # ... and fragment 0's frames cannot be refined
        self.fragments.append(Fragment(len(self.fragments)))
        return self._accept(index, depth, self.T_initial.copy(), status)

    def _track_frame(self, index: int, depth: np.ndarray) -> FrameRecord:
        cfg = self.config
        T_previous = self.good_poses()[-1]
        t = time.perf_counter()
        # with the label refinement to follow, ICP only gives the initial estimate: smaller images do
        f = max(1, int(cfg.volumetric.icp_downsample)) if self._label_alignment else 1
        K, live = (self.K, depth) if f == 1 else (scaled_intrinsics(self.K, f), downsample_depth(depth, f))
        if cfg.icp.reference == "model":
            h, w = live.shape
            reference = smooth_depth(self.engine.render(T_previous, K, w, h), cfg.icp.model_smoothing_px / f)
        else:
            reference = self._previous_depth if f == 1 else downsample_depth(self._previous_depth, f)
        self.timings["raycast"] += time.perf_counter() - t
        t = time.perf_counter()
        try:
            odo = self.engine.odometry(live, reference, K=K)
        except OdometryFailed as exc:
            self.timings["track"] += time.perf_counter() - t
            if self._label_alignment:
                return self._track_label(index, depth, T_previous, self._predicted(), None)
            return self._recover(index, depth, f"ICP failed: {exc}")
        check = alignment_residual(live, reference, K, odo.T_reference_from_live, cfg.loss.inlier_mm)
        self.timings["track"] += time.perf_counter() - t
        if self._label_alignment:
            return self._track_label(index, depth, T_previous, T_previous @ odo.T_reference_from_live, check)
        ok, reason = residual_ok(check, cfg.loss)
        if ok:
            ok, reason = jump_ok(odo.T_reference_from_live, cfg.loss)
        if not ok:
            return self._recover(index, depth, reason, check)
        T = T_previous @ odo.T_reference_from_live
        return self._accept(index, depth, T, "tracked", check=check)

    def _recover(self, index: int, depth: np.ndarray, reason: str, check: AlignmentCheck | None = None) -> FrameRecord:
        """After a failed alignment (or while lost): reset or relocalise."""
        if self.config.on_loss == "reset":
            record = self._start_fragment(index, depth, "reset")
            record.reason = reason or "lost before"
            return record
        t = time.perf_counter()
        if self._label_alignment and self.good_poses():
            T, vcheck, by_structures = self._relocalise_label()
            self.timings["relocalise"] += time.perf_counter() - t
            if T is not None:
                return self._accept(index, depth, T, "relocalised", reason, check,
                                    None if by_structures else vcheck, vcheck if by_structures else None)
            if by_structures:      # unpinned: the outline and the depth would leave the rotation free
                return FrameRecord(index, "lost", None, None, f"{reason or 'lost before'}; internal structures not found",
                                   check, structures=vcheck)
            self._label = None     # not found with the label: try the depth model, without fusing the label
            self._structures = None
            t = time.perf_counter()
        found = relocalise(self.engine, depth, self.good_poses(), self.config.loss, self.config.relocalise)
        self.timings["relocalise"] += time.perf_counter() - t
        if found.T_model_from_camera is None:
            return FrameRecord(index, "lost", None, None, reason or "not relocalised", found.check or check)
        return self._accept(index, depth, found.T_model_from_camera, "relocalised", reason, found.check)


SAME_START_MM, SAME_START_DEG = 0.5, 0.5     # _best_structures: a start this close to a found pose is not tried


def _close(T_a: np.ndarray, T_b: np.ndarray) -> bool:
    """Two 4x4 poses within SAME_START_MM and SAME_START_DEG of each other."""
    D = se3.invert(T_a) @ T_b
    return float(np.linalg.norm(D[:3, 3])) <= SAME_START_MM and se3.rotation_angle_deg(D) <= SAME_START_DEG
