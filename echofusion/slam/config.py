"""Tracking settings (:class:`TrackingConfig`): TSDF, ICP, loss gates, relocalisation and the
volumetric label alignment (:class:`VolumetricConfig`, :mod:`echofusion.slam.volumetric`).

Lengths in mm and angles in degrees, as everywhere at the project's interfaces; the engine adapter
(:mod:`echofusion.slam.engine`) converts them to Open3D's scene units. Defaults were measured on
the simulator (``benchmarks/tracking.py``, ``docs/tracking.md``).
"""

from __future__ import annotations

import dataclasses

from echofusion.config import FRACTION, NON_NEGATIVE, POSITIVE, between, one_of, or_auto


@dataclasses.dataclass
class TSDFConfig:
    """The TSDF model (Open3D ``VoxelBlockGrid``)."""

    voxel_size_mm: float = 0.5
    trunc_voxels: float = 4.0            # truncation distance in voxels
    block_resolution: int = 8            # voxels per block edge
    block_count: int = 40000             # initial hash-map capacity (grows when needed)
    depth_min_mm: float = 1.0
    depth_max_mm: float = 400.0
    raycast_weight_threshold: float = 0.5   # NOTES: the default 3.0 shows spurious surfaces on frame 1
    mesh_weight_threshold: float = 1.0
    half_voxel_correction: bool = True   # Open3D's raycast is shifted by half a voxel on each axis

    LIMITS = {"voxel_size_mm": POSITIVE, "trunc_voxels": POSITIVE, "block_resolution": between(1, 64),
              "block_count": between(1, 10_000_000), "depth_min_mm": NON_NEGATIVE, "depth_max_mm": POSITIVE,
              "raycast_weight_threshold": NON_NEGATIVE, "mesh_weight_threshold": NON_NEGATIVE}


@dataclasses.dataclass
class ICPConfig:
    """Projective point-to-plane ICP, coarse to fine (``rgbd_odometry_multi_scale``)."""

    iterations: tuple[int, ...] = (10, 10, 6)   # coarsest level first
    outlier_mm: float = 10.0             # depth_outlier_trunc: correspondences farther apart are dropped
    huber_mm: float = 0.5                # Huber delta of the point-to-plane residual
    model_smoothing_px: float = 2.0      # Gaussian sigma (pixels) on the raycast model depth: Open3D's raycast
                                         # is terraced at voxel steps; measured 3.5 -> 1.4 deg drift (analytic, 160 px)
    reference: str = "model"             # "model": raycast of the TSDF at the previous pose (KinectFusion);
                                         # "previous": the previous live depth image (frame to frame)

    LIMITS = {"iterations": between(0, 1000), "outlier_mm": POSITIVE, "huber_mm": POSITIVE,
              "model_smoothing_px": NON_NEGATIVE, "reference": one_of("model", "previous")}


@dataclasses.dataclass
class LossConfig:
    """Our own tracking-loss detector (:mod:`echofusion.slam.loss`)."""

    min_valid_fraction: float = 0.05     # fewer valid depth pixels (fraction of the image): target not seen
    min_valid_pixels: int = 200
    inlier_mm: float = 1.5               # |live - model| z-depth below this after alignment: inlier
    min_overlap: float = 0.5             # live pixels with a model depth behind them / live pixels
    min_inlier_ratio: float = 0.7        # inliers / overlapping pixels
    max_median_residual_mm: float = 1.0
    max_jump_deg: float = 15.0           # pose-jump gate between consecutive frames
    max_jump_mm: float = 20.0

    LIMITS = {"min_valid_fraction": FRACTION, "min_valid_pixels": NON_NEGATIVE, "inlier_mm": POSITIVE,
              "min_overlap": FRACTION, "min_inlier_ratio": FRACTION, "max_median_residual_mm": POSITIVE,
              "max_jump_deg": POSITIVE, "max_jump_mm": POSITIVE}


@dataclasses.dataclass
class RelocaliseConfig:
    """Relocalisation against the kept model (:mod:`echofusion.slam.relocalise`)."""

    rotation_steps_deg: tuple[float, ...] = (15.0, 30.0, 45.0)  # rotations sampled about the last pose
    history: int = 5                     # last good poses tried as candidates
    screen_downsample: int = 4           # candidates are screened on images this many times smaller
    keep_best: int = 3                   # candidates refined at full resolution
    rotation_prior_per_rad: float = 0.1  # label alignments from several starts rank by consensus less this
                                         # times their rotation (rad) from the last good pose: a motion prior
    outline_gate: str = "auto"           # "on": a relocalisation the structures decide must also pass the
                                         # outline's gate at its pose (tracking keeps the structures' pose
                                         # regardless); "off"; "auto": on for OUTLINE_GATED_TARGETS (the
                                         # pipeline resolves it from the target; a Tracker reads it as off)
    min_structures_consensus: float = 0.3  # a relocalisation the structures decide needs this rank: consensus
                                         # (overlap x inlier ratio) less the motion prior, so a far basin needs
                                         # more (tracking needs only their gate): on tuning seeds the wrong ones
                                         # had 0.14-0.15 (near) and 0.30-0.31 at 33-134 deg (rank 0.06-0.24),
                                         # the right ones 0.42-0.92 within 27 deg (rank 0.37 or more)
    unpinned: str = "auto"               # a frame with internal structures that pass their gate from no
                                         # start: "lose" it (its outline and depth are not searched: they leave
                                         # a near-sphere's rotation free), or "search" them; "auto": search for
                                         # OUTLINE_GATED_TARGETS, else lose (a Tracker reads it as lose)

    LIMITS = {"rotation_steps_deg": between(0, 180), "history": between(1, 1000), "screen_downsample": between(1, 64),
              "keep_best": between(1, 1000), "rotation_prior_per_rad": NON_NEGATIVE,
              "outline_gate": one_of("auto", "on", "off"),
              "min_structures_consensus": between(0, 1), "unpinned": one_of("auto", "lose", "search")}


# Targets whose outline fixes their pose on its own, so that a relocalisation by weak internal structures
# must agree with it: the phantom (a whole fetal body; tuning seeds 9650-9653: 8.74 mm / 12.57 deg without
# the gate, 2.89 / 4.31 with it). Not the fetal head: its near-spherical outline leaves the rotation free
# and a network's outline fails its gate often (tuning seeds 9600-9605: 1.20 / 1.36 without, 1.38 / 1.56 with).
OUTLINE_GATED_TARGETS = ("phantom",)

# The structures' weight in the joint alignment (``structures.joint_weight`` ``"auto"``): four times the
# outline's where the outline leaves the rotation free (the fetal head, and a Tracker without a target;
# ``structure_defaults``), the outline's own for OUTLINE_GATED_TARGETS, whose outline fixes the pose and
# whose network's structures are weak (phantom tuning seeds 9650-9653, shipped INT8 network, one flip:
# weight 4 1.15 mm / 1.36 deg, 2 0.93 / 1.22, 1 0.87 / 1.13, 0.5 0.90 / 1.25; structures off 2.38 / 6.69).
STRUCTURE_WEIGHT = 4.0
STRUCTURE_WEIGHT_OUTLINE_GATED = 1.0

# The outline's Huber delta (``volumetric.huber_mm`` ``"auto"``): 0.5 mm for OUTLINE_GATED_TARGETS, whose
# outline fixes the pose, so that the tails of a network's outline (its p90 three times its median) weigh
# less (phantom tuning seeds 9650-9661, the shipped network's f32 labels, two repeats in one run:
# 0.72 mm / 1.05 deg against 0.71 / 1.18 at 1.0; seven sequences closer, 9651 1.73 -> 1.98 deg; docs/tracking.md);
# 1.0 mm otherwise (fetal-head tuning seeds 9600-9611: 0.74 / 0.88 at 0.5 against 0.73 / 0.89).
OUTLINE_HUBER_MM = 1.0
OUTLINE_HUBER_MM_OUTLINE_GATED = 0.5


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
    converged_deg: float = 0.05          # an alignment step smaller than this (and converged_mm) ends it
    converged_mm: float = 0.01           # (0.0057 deg / 0.001 mm ran most alignments to `iterations`: the
                                         # same ATE on held-out seed 9400, 1.10 mm / 1.02 deg, a third less time)
    huber_mm: float | str = 1.0          # Huber delta of the point-to-SDF residual ("auto", the outline's
                                         # default in a TrackingConfig: decided from the target, OUTLINE_HUBER_MM)
    min_points: int = 200                # fewer boundary points: the target is not seen well enough
    inlier_mm: float = 1.0               # |signed distance| below this after alignment: inlier
    min_overlap: float = 0.3             # points with model distance behind them / points
    min_inlier_ratio: float = 0.8        # inliers / overlapping points
    max_median_mm: float = 0.6           # median |signed distance| after alignment (U-Net labels: ~0.5 mm)
    icp_downsample: int = 4              # with labels, the depth ICP (the initial estimate) runs on images
                                         # this many times smaller, its raycast too
    max_weight: float = 64.0             # cap of the fused weight per voxel (a running mean beyond it)
    sdf_sigma_mm: float = 0.1            # residual scale (mm) of the point-to-SDF term
    joint_weight: float | str = 1.0      # weight of this alignment's equations when aligned jointly with another
                                         # ("auto", the structures' default: decided from the target, see
                                         # STRUCTURE_WEIGHT)
    confidence: bool = False             # with the segmenter's probability: a boundary point weighs
                                         # (c - confidence_low) / (1 - confidence_low) in [0, 1], c the
                                         # probability's drop across +-confidence_mm of it (a network's
                                         # blurred boundary is less exact); off: all weigh 1
    confidence_low: float = 0.8
    confidence_mm: float = 2.0

    LIMITS = {"spacing_mm": POSITIVE, "label_spacing_mm": NON_NEGATIVE, "truncation_mm": POSITIVE,
              "smoothing_vox": NON_NEGATIVE, "near_field": one_of("profile", "plane"), "near_band_mm": POSITIVE,
              "edge_margin_mm": NON_NEGATIVE, "grid_margin_mm": NON_NEGATIVE, "max_points": between(1, 10_000_000),
              "iterations": between(0, 10_000), "converged_deg": NON_NEGATIVE, "converged_mm": NON_NEGATIVE,
              "huber_mm": or_auto(POSITIVE), "min_points": NON_NEGATIVE, "inlier_mm": POSITIVE, "min_overlap": FRACTION,
              "min_inlier_ratio": FRACTION, "max_median_mm": POSITIVE, "icp_downsample": between(1, 64),
              "max_weight": POSITIVE, "sdf_sigma_mm": POSITIVE,
              "joint_weight": or_auto(POSITIVE), "confidence_low": between(0.0, 0.99), "confidence_mm": POSITIVE}


def outline_defaults() -> VolumetricConfig:
    """The alignment of the target's outline: :class:`VolumetricConfig`'s defaults with its Huber
    delta decided from the target (``"auto"``, :data:`OUTLINE_HUBER_MM`)."""
    return VolumetricConfig(huber_mm="auto")


def structure_defaults() -> VolumetricConfig:
    """The alignment of the target's internal structures (falx, choroid plexus, ventricles, eyes):
    small shapes, so a shorter truncation than the outline's and fewer points; their weight in the
    joint alignment decided from the target (``"auto"``, :data:`STRUCTURE_WEIGHT`): for the fetal
    head four times the outline's (measured with the true structures and the network's
    outline on held-out seeds 9400-9402: 0.35-0.43 mm / 0.34-1.09 deg against 0.53-0.68 mm /
    0.73-2.26 deg at weight 1; weights 2 and 8, on the 2 mm grid, with the shipped network's labels
    of tuning seeds 9600-9605: 1.23 / 1.40 and 1.05 / 1.23 against 1.03 / 1.19 mm / deg).

    Observed and fused on a 1 mm grid: on a 2 mm grid a falx 1-2 mm thick vanishes in the
    block mean (``tests/slam/test_label_observation.py``), and the shipped network's labels of the
    tuning seeds tracked to 1.01 mm / 1.18 deg there against 0.76 / 0.90 here (every sequence
    closer; the phantom's 9650-9653 1.40 / 1.94 -> 1.15 / 1.36; ``benchmarks/tuning.py
    --baseline-set``, ``benchmarks/results/tuning_structures_grid*.json``). The 1 mm observation has about
    twice the points; 1500 of them (as many as the 2 mm grid gave) align as well as 3000 did
    (0.75 / 0.89) in half the time. The finer observation fits its model less tightly (median
    residual 0.6-1.0 mm where the 2 mm grid's was 0.4-0.9): with a 1 mm median gate a
    tuning sequence went to relocalisations that the outline then decided, 4.0 mm / 4.0 deg; 1.3
    and 1.5 mm gave the same figures, 1.3 stands. The inlier gate (0.35 within 1 mm) is looser
    than the outline's: a network's structures are thin and less exact (a tighter gate, 0.6 / 0.8
    mm, sent the demo to needless relocalisations: 2.9 mm / 4.8 deg against 1.3 mm / 2.8 deg). At
    0.45, tuning seed 9609 (beam) lost its last 16 frames with the head in view, each failing at
    inliers 0.32-0.45 from a start whose joint pose lay 0.5-1.6 deg from the truth; at 0.35 (or
    0.30) the tuning means stayed within 0.05 mm / 0.03 deg (beam 9600-9611 0.77 / 0.85 either
    way, psf 9600-9611 0.78 / 0.94 -> 0.78 / 0.91, phantom 9650-9653 1.07 / 1.34 -> 1.02 / 1.35)
    and the losses fell (psf 5 -> 2, beam 4 -> 3; ``benchmarks/results/tuning_*gate03*.json``, 2026-12-24)."""
    return VolumetricConfig(spacing_mm=1.0, label_spacing_mm=1.0, truncation_mm=4.0, max_points=1500, min_points=100,
                            min_overlap=0.3, min_inlier_ratio=0.35, max_median_mm=1.3, icp_downsample=1,
                            joint_weight="auto")


@dataclasses.dataclass
class TrackingConfig:
    """Everything the tracker needs; ``on_loss`` is ``"relocalise"`` (default) or ``"reset"``.
    ``structures``: the alignment of the target's internal structures, used when the segmenter gives
    them (it refines the outline's pose: the outline of a near-spheroid barely shows a rotation about
    its centre). ``refine``: once the last frame is in, the main model's frames are aligned again
    against its final label models (:mod:`echofusion.slam.refine`; the poses of ``trajectory.tum``
    and the compounding; the live poses sent during a run are the tracked ones). ``refine_first``:
    the first frame too, and the model frame re-based onto its refined pose, so that the first
    frame keeps its initial pose (``trajectory.tum`` starts at the identity) and the mesh and every
    other pose move with it (:meth:`~echofusion.slam.tracker.Tracker.refine`)."""

    tsdf: TSDFConfig = dataclasses.field(default_factory=TSDFConfig)
    icp: ICPConfig = dataclasses.field(default_factory=ICPConfig)
    loss: LossConfig = dataclasses.field(default_factory=LossConfig)
    relocalise: RelocaliseConfig = dataclasses.field(default_factory=RelocaliseConfig)
    volumetric: VolumetricConfig = dataclasses.field(default_factory=outline_defaults)
    structures: VolumetricConfig = dataclasses.field(default_factory=structure_defaults)
    on_loss: str = "relocalise"
    refine: bool = True
    refine_first: bool = True

    LIMITS = {"on_loss": one_of("relocalise", "reset")}


def decided_for_target(tracking: TrackingConfig, target: str | None) -> TrackingConfig:
    """``tracking`` with its ``"auto"`` settings that depend on the target decided for ``target``:
    for :data:`OUTLINE_GATED_TARGETS` (whose outline fixes their pose) ``relocalise.outline_gate``
    ``"on"``, ``relocalise.unpinned`` ``"search"``, ``structures.joint_weight``
    :data:`STRUCTURE_WEIGHT_OUTLINE_GATED` and ``volumetric.huber_mm``
    :data:`OUTLINE_HUBER_MM_OUTLINE_GATED`; for any other target, None included (a Tracker given
    none), ``"off"``, ``"lose"``, :data:`STRUCTURE_WEIGHT` and :data:`OUTLINE_HUBER_MM`. Settings
    given are kept; ``tracking`` itself is returned when nothing is decided."""
    gated = target in OUTLINE_GATED_TARGETS
    relocalise, structures = tracking.relocalise, tracking.structures
    decided = {}
    if relocalise.outline_gate == "auto":
        decided["outline_gate"] = "on" if gated else "off"
    if relocalise.unpinned == "auto":
        decided["unpinned"] = "search" if gated else "lose"
    if decided:
        relocalise = dataclasses.replace(relocalise, **decided)
    if structures.joint_weight == "auto":
        weight = STRUCTURE_WEIGHT_OUTLINE_GATED if gated else STRUCTURE_WEIGHT
        structures = dataclasses.replace(structures, joint_weight=weight)
    outline = tracking.volumetric
    if outline.huber_mm == "auto":
        outline = dataclasses.replace(outline, huber_mm=OUTLINE_HUBER_MM_OUTLINE_GATED if gated else OUTLINE_HUBER_MM)
    if relocalise is tracking.relocalise and structures is tracking.structures and outline is tracking.volumetric:
        return tracking
    return dataclasses.replace(tracking, relocalise=relocalise, structures=structures, volumetric=outline)
