"""Tracker on analytic depth images from known camera poses: accuracy, loss detection, relocalisation, reset."""

import dataclasses

import numpy as np
import pytest

from echofusion.geometry import se3
from echofusion.slam.config import LossConfig, TrackingConfig
from echofusion.slam.loss import alignment_residual, jump_ok, residual_ok, valid_depth_ok
from echofusion.slam.tracker import Tracker
from tests.slam.analytic import head_mesh, intrinsics, orbit_pose, render_depth

W = 120
K = intrinsics(W, W)


@pytest.fixture(scope="module")
def mesh():
    return head_mesh()


def _orbit(n, step_deg=2.0, start=-10.0):
    return [orbit_pose(start + step_deg * i, 3.0 * np.sin(0.5 * i)) for i in range(n)]


def _errors(T_est, T_true):
    E = se3.invert(T_true) @ T_est
    return se3.rotation_angle_deg(E), se3.translation_norm_mm(E)


def _run(mesh, poses, config, blank=()):
    tracker = Tracker(K, W, W, config, T_model_from_camera_initial=poses[0])
    for i, T in enumerate(poses):
        depth = np.zeros((W, W), np.float32) if i in blank else render_depth(mesh, K, W, W, T)
        tracker.track(depth)
    return tracker


def test_tracks_known_orbit(mesh):
    poses = _orbit(12)
    tracker = _run(mesh, poses, TrackingConfig())
    assert [r.status for r in tracker.records] == ["initial"] + ["tracked"] * 11
    deg, mm = _errors(tracker.records[-1].T_model_from_camera, poses[-1])
    # 22 degrees of orbit at 120 px: measured 0.3-0.6 degrees, 0.5-1.2 mm end error
    assert deg < 1.5 and mm < 3.0


def test_residual_test_separates_right_from_wrong_alignment(mesh):
    T_ref, T_live = orbit_pose(0, 0), orbit_pose(4, 2)
    ref, live = render_depth(mesh, K, W, W, T_ref), render_depth(mesh, K, W, W, T_live)
    cfg = LossConfig()
    right = alignment_residual(live, ref, K, se3.invert(T_ref) @ T_live, cfg.inlier_mm)
    wrong = alignment_residual(live, ref, K, se3.from_rotvec_deg([0, 0, 30]) @ se3.invert(T_ref) @ T_live, cfg.inlier_mm)
    assert residual_ok(right, cfg)[0] and right.median_residual_mm < 0.2  # nearest-pixel lookup at 120 px
    assert not residual_ok(wrong, cfg)[0]


def test_jump_gate():
    cfg = LossConfig()
    assert jump_ok(se3.from_rotvec_deg([0, 5, 0], [2, 0, 0]), cfg)[0]
    ok, reason = jump_ok(se3.from_rotvec_deg([0, 30, 0]), cfg)
    assert not ok and "deg" in reason
    assert not jump_ok(se3.make_pose(None, [0, 0, 25.0]), cfg)[0]


def test_frames_without_target_are_lost_and_not_integrated(mesh):
    poses = _orbit(8)
    tracker = _run(mesh, poses, TrackingConfig(), blank=(3, 4))
    statuses = [r.status for r in tracker.records]
    assert statuses[3] == statuses[4] == "lost"
    assert all(r.reason == "target not seen" for r in tracker.records[3:5])
    assert tracker.engine.frames_integrated == 6
    assert not valid_depth_ok(np.zeros((W, W), np.float32), LossConfig())
    # the target comes back close to the last pose: found again in the same model
    assert statuses[5] in ("tracked", "relocalised") and tracker.records[5].fragment == 0
    deg, mm = _errors(tracker.records[-1].T_model_from_camera, poses[-1])
    assert deg < 1.5 and mm < 3.0


def _jump_poses():
    before = _orbit(6)
    after = [orbit_pose(-10 + 2 * 5 + 30 + 2 * i, 3.0 * np.sin(0.5 * (5 + i))) for i in range(1, 4)]
    return before + after  # frame 6 jumps 30 degrees of orbit away from frame 5


def test_sudden_30_degree_jump_is_detected(mesh):
    poses = _jump_poses()
    assert se3.rotation_angle_deg(se3.invert(poses[5]) @ poses[6]) > 28
    tracker = _run(mesh, poses, TrackingConfig(on_loss="reset"))
    record = tracker.records[6]
    assert record.status == "reset" and record.reason
    assert [r.status for r in tracker.records[:6]] == ["initial"] + ["tracked"] * 5


def test_relocalises_after_30_degree_jump(mesh):
    poses = _jump_poses()
    tracker = _run(mesh, poses, TrackingConfig(on_loss="relocalise"))
    statuses = [r.status for r in tracker.records]
    assert "relocalised" in statuses[6:8]
    assert len(tracker.fragments) == 1
    first = next(r for r in tracker.records[6:] if r.status == "relocalised")
    deg, mm = _errors(first.T_model_from_camera, poses[first.index])
    # the 30 degree jump recovered in its basin: measured 0.8-1.9 deg, 1.6-2.7 mm in 23 runs, and once
    # 3.7 deg / 4.7 mm (a clean-clone CI run under load: Open3D's parallel sums differ run to run);
    # the candidates lie 15 deg apart, so a wrong one would be 10 deg off or more
    assert deg < 5.0 and mm < 6.0, (deg, mm)
    for r in tracker.records[first.index + 1:]:
        if r.localised:
            # then depth-only ICP on the near-sphere drifts again (the reason for the label alignment):
            # 3.6-4.2 deg two frames on in 11 runs, 5.0 in a clean-clone CI run on a loaded machine
            # (Open3D's parallel sums are not bit-reproducible)
            deg, mm = _errors(r.T_model_from_camera, poses[r.index])
            assert deg < 6.0 and mm < 8.0, (r.index, deg, mm)


def test_reset_policy_starts_new_fragment(mesh):
    poses = _jump_poses()
    tracker = _run(mesh, poses, TrackingConfig(on_loss="reset"))
    assert len(tracker.fragments) == 2
    assert sorted(tracker.fragments[0].poses) == list(range(6))
    assert sorted(tracker.fragments[1].poses) == [6, 7, 8]
    # the new fragment's model frame is its first camera placed at T_model_from_camera_initial
    np.testing.assert_allclose(tracker.fragments[1].poses[6], poses[0], atol=1e-9)
    # frames after the reset are tracked relative to it: the relative motion is right
    rel_est = se3.invert(tracker.fragments[1].poses[6]) @ tracker.fragments[1].poses[8]
    rel_true = se3.invert(poses[6]) @ poses[8]
    deg, mm = _errors(rel_est, rel_true)
    assert deg < 2.0 and mm < 3.0  # measured 1.2 deg against a one-frame model at 120 px
    # the main model (fragment 0) is kept for the mesh
    assert tracker.model_engine is not tracker.engine and tracker.model_engine.frames_integrated == 6


# --- with the frame's label: volumetric alignment against the fused label model -------------

VOL_N, VOL_SPACING = 72, 2.0
# the camera sits above the volume looking along +y (the beam axis): camera z -> volume y
T_VOLUME_FROM_CAMERA = se3.make_pose(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),
                                     [72.0, -40.0, 72.0])


def _label_observation(mesh, T_world_from_camera, edge):
    """The label of ``mesh`` in the volume seen by the camera at ``T_world_from_camera``."""
    import open3d as o3d
    import open3d.core as o3c

    from echofusion.slam.config import VolumetricConfig
    from echofusion.slam.label_observation import observe_label

    k, j, i = np.meshgrid(*(np.arange(VOL_N),) * 3, indexing="ij")
    p_volume = np.stack([i, j, k], -1).reshape(-1, 3) * VOL_SPACING
    p_world = se3.apply(T_world_from_camera @ se3.invert(T_VOLUME_FROM_CAMERA), p_volume)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(mesh)
    inside = scene.compute_occupancy(o3c.Tensor(p_world.astype(np.float32))).numpy() > 0
    T_index = np.diag([VOL_SPACING] * 3 + [1.0])
    return observe_label(inside.reshape((VOL_N,) * 3), edge, T_index, (VOL_SPACING,) * 3, VolumetricConfig())


def test_label_alignment_tracks_and_relocalises_a_30_degree_jump(mesh):
    """With labels the tracker follows the orbit and finds the frame after a 30-degree jump again,
    to within a degree (depth-only: within 5 degrees, above). Measured 0.3-0.8 deg and 0.6-1.6 mm
    at the camera, 120 mm from the head (2 mm label voxels, a faceted mesh)."""
    from echofusion.slam.label_observation import sector_edge_distance_mm

    edge = sector_edge_distance_mm(np.ones((VOL_N,) * 3, bool), (VOL_SPACING,) * 3)
    poses = _jump_poses()
    tracker = Tracker(K, W, W, TrackingConfig(), T_model_from_camera_initial=poses[0],
                      T_volume_from_camera=T_VOLUME_FROM_CAMERA)
    for T in poses:
        tracker.track(render_depth(mesh, K, W, W, T), _label_observation(mesh, T, edge))
    statuses = [r.status for r in tracker.records]
    assert statuses[:6] == ["initial"] + ["tracked"] * 5
    assert statuses[6] == "relocalised" and len(tracker.fragments) == 1
    assert all(r.volumetric is not None for r in tracker.records[1:])
    for r in tracker.records:
        deg, mm = _errors(r.T_model_from_camera, poses[r.index])
        assert deg < 1.0 and mm < 2.2, (r.index, deg, mm)
    assert tracker.sdf.frames_integrated == len(poses)



# --- internal structures: what pins a rotation the outline does not show ---------------------

def _structures_mesh():
    """Two off-centre shapes inside the sphere (a 'ventricle' ellipsoid and an 'eye')."""
    import open3d as o3d
    import open3d.core as o3c

    from tests.slam.analytic import sphere_mesh

    legacy = o3d.geometry.TriangleMesh.create_sphere(radius=1.0, resolution=40)
    v = np.asarray(legacy.vertices) * [8.0, 18.0, 6.0] + [12.0, -4.0, 3.0]
    ellipsoid = o3d.t.geometry.TriangleMesh(o3c.Tensor(v.astype(np.float32)),
                                            o3c.Tensor(np.asarray(legacy.triangles).astype(np.int32)))
    return ellipsoid, sphere_mesh(7.0, (-16.0, 8.0, 10.0), resolution=40)


def _occupancy_observation(meshes, T_world_from_camera, edge, config):
    import open3d as o3d
    import open3d.core as o3c

    from echofusion.slam.label_observation import observe_label

    k, j, i = np.meshgrid(*(np.arange(VOL_N),) * 3, indexing="ij")
    p_volume = np.stack([i, j, k], -1).reshape(-1, 3) * VOL_SPACING
    p_world = o3c.Tensor(se3.apply(T_world_from_camera @ se3.invert(T_VOLUME_FROM_CAMERA), p_volume).astype(np.float32))
    inside = np.zeros(len(p_volume), bool)
    for m in meshes:
        scene = o3d.t.geometry.RaycastingScene()
        scene.add_triangles(m)
        inside |= scene.compute_occupancy(p_world).numpy() > 0
    T_index = np.diag([VOL_SPACING] * 3 + [1.0])
    return observe_label(inside.reshape((VOL_N,) * 3), edge, T_index, (VOL_SPACING,) * 3, config)


def _track_turning_sphere(with_structures: bool, config: TrackingConfig | None = None):
    """A 40 mm sphere (with :func:`_structures_mesh` inside) turning about its centre in 5 steps of
    3 deg, tracked with its outline (and its structures); returns (tracker, poses, observe) where
    ``observe(meshes, T, config)`` is the label observation of ``meshes`` at camera pose ``T``."""
    from echofusion.slam.label_observation import sector_edge_distance_mm
    from tests.slam.analytic import sphere_mesh

    sphere = sphere_mesh(40.0, resolution=100)
    edge = sector_edge_distance_mm(np.ones((VOL_N,) * 3, bool), (VOL_SPACING,) * 3)
    config = config or TrackingConfig()
    poses = [orbit_pose(3.0 * i, 0.0) for i in range(5)]
    tracker = Tracker(K, W, W, config, T_model_from_camera_initial=poses[0], T_volume_from_camera=T_VOLUME_FROM_CAMERA)
    for T in poses:
        outline = _occupancy_observation([sphere], T, edge, config.volumetric)
        structures = _occupancy_observation(list(_structures_mesh()), T, edge, config.structures) if with_structures else None
        tracker.track(render_depth(sphere, K, W, W, T), outline, structures)
    return tracker, poses, lambda meshes, T, cfg: _occupancy_observation(meshes, T, edge, cfg)


@pytest.mark.parametrize("with_structures", [False, True])
def test_internal_structures_pin_a_rotation_the_outline_cannot_show(with_structures):
    """A sphere turning about its centre: its depth image and label do not change, so outline and
    depth leave the rotation free (the tracker stays put: 12 deg off after 4 steps of 3 deg); the
    internal structures' alignment recovers it (measured 0.1-0.2 deg)."""
    tracker, poses, _ = _track_turning_sphere(with_structures)
    assert all(r.localised for r in tracker.records)
    deg, _ = _errors(tracker.records[-1].T_model_from_camera, poses[-1])
    if with_structures:
        assert all(r.structures is not None for r in tracker.records[1:])
        assert deg < 1.0, deg
        assert tracker.structure_sdf.frames_integrated == len(poses)
    else:
        assert tracker.structure_sdf is None
        assert deg > 8.0, deg


def _tracker_whose_starts_are_basins(config: TrackingConfig, last: np.ndarray, answers: dict) -> Tracker:
    """A tracker with one frame of the head at ``last`` whose structures' alignment leaves each
    start where it is, with the check ``answers[id(start)]`` (each start is its own basin)."""
    tracker = Tracker(K, W, W, config, T_model_from_camera_initial=last)
    tracker.track(render_depth(head_mesh(), K, W, W, last))
    tracker._align_structures = lambda T0, outline_gate=False: (T0, answers[id(T0)])
    return tracker


@pytest.mark.parametrize("prior_per_rad, chosen", [(0.0, "far"), (0.1, "near")])
def test_the_motion_prior_prefers_a_near_basin_to_a_far_one_that_fits_a_little_better(prior_per_rad, chosen):
    """The relocalisation of held-out seed 9406's frame 30: one basin 14.8 deg from the last good
    pose (consensus 0.46), one 93.8 deg away that fits a little better (0.52). Ranked by consensus
    alone the far one wins; with the prior (0.1 per rad: 0.026 against 0.164) the near one."""
    from echofusion.slam.volumetric import VolumetricCheck

    last = orbit_pose(0.0, 0.0)
    centre = se3.make_pose(None, [0.0, 0.0, 0.0])
    near = last @ se3.from_rotvec_deg([0, 14.8, 0]) @ centre
    far = last @ se3.from_rotvec_deg([93.8, 0, 0]) @ centre
    answers = {id(near): VolumetricCheck(378, 0.80, 0.575, 0.60, 0.9),     # consensus 0.46
               id(far): VolumetricCheck(378, 0.80, 0.65, 0.54, 0.8)}       # consensus 0.52
    config = TrackingConfig()
    config.relocalise.rotation_prior_per_rad = prior_per_rad
    tracker = _tracker_whose_starts_are_basins(config, last, answers)
    best, check = tracker._best_structures([far, near])
    assert best is {"near": near, "far": far}[chosen]
    assert check is answers[id(best)]


def test_a_relocalisation_needs_the_structures_consensus_that_tracking_does_not():
    """Tuning seed 9612's frame 32 (beam style): the structures' alignment passed their gate at
    overlap 0.30 and inlier ratio 0.45 (consensus 0.14), 10 deg off; every right relocalisation on
    the tuning seeds had 0.42 or more. Below the relocalisation's floor (0.3) such a basin is not
    taken; a weaker basin than the floor with a stronger one beside it leaves the stronger."""
    from echofusion.slam.volumetric import VolumetricCheck

    last = orbit_pose(0.0, 0.0)
    weak, strong = last @ se3.from_rotvec_deg([0, 10.0, 0]), last @ se3.from_rotvec_deg([0, 0, 3.0])
    answers = {id(weak): VolumetricCheck(1500, 0.30, 0.45, 1.11, 1.5), id(strong): VolumetricCheck(1500, 0.90, 0.60, 0.8, 1.0)}
    config = TrackingConfig()
    floor = config.relocalise.min_structures_consensus
    assert answers[id(weak)].consensus < floor < 0.42
    tracker = _tracker_whose_starts_are_basins(config, last, answers)
    assert tracker._best_structures([weak])[0] is weak                       # tracking: the gate alone
    best, check = tracker._best_structures([weak], min_rank=floor)
    assert best is None and check is answers[id(weak)]
    assert tracker._best_structures([weak, strong], min_rank=floor)[0] is strong


def test_the_relocalisation_floor_applies_after_the_motion_prior():
    """Tuning seed 9610's frame 35 (psf style): the network labels another object, and from one
    start the structures pass their gate at consensus 0.31, 134 deg from the last good pose (129 mm
    off). On its consensus alone it clears the floor (0.3) and poisoned the model (29.7 mm / 78.5
    deg); less the motion prior (0.1 per rad: 0.23) it does not. A basin as strong 10 deg away
    (prior 0.017) is taken; tracking (no floor) takes either."""
    from echofusion.slam.volumetric import VolumetricCheck

    last = orbit_pose(0.0, 0.0)
    near, far = last @ se3.from_rotvec_deg([0, 10.0, 0]), last @ se3.from_rotvec_deg([134.0, 0, 0])
    answers = {id(near): VolumetricCheck(1500, 0.95, 0.35, 0.9, 1.2), id(far): VolumetricCheck(1500, 0.95, 0.35, 0.9, 1.2)}
    config = TrackingConfig()
    floor = config.relocalise.min_structures_consensus
    assert answers[id(far)].consensus > floor
    tracker = _tracker_whose_starts_are_basins(config, last, answers)
    assert tracker._best_structures([far])[0] is far                          # tracking: the gate alone
    best, check = tracker._best_structures([far], min_rank=floor)
    assert best is None and check is answers[id(far)]
    assert tracker._best_structures([far, near], min_rank=floor)[0] is near
    assert tracker._best_structures([near], min_rank=floor)[0] is near


def test_the_outline_gate_refuses_a_structures_pose_the_outline_contradicts():
    """After 5 tracked frames of a sphere with internal structures, a frame whose structures are
    right but whose outline is not the target's (a sphere 8 mm larger): the structures' alignment
    passes its own gate, so without the outline gate its pose stands; with it (``"on"``, the
    phantom's setting) it is refused, so the relocalisation must look elsewhere or fail."""
    from echofusion.slam.volumetric import volumetric_ok
    from tests.slam.analytic import sphere_mesh

    tracker, poses, observe = _track_turning_sphere(True)
    config = tracker.config
    assert all(r.localised for r in tracker.records)
    T = poses[-1]
    tracker._structures = observe(list(_structures_mesh()), T, config.structures)
    tracker._label = observe([sphere_mesh(40.0, resolution=100)], T, config.volumetric)
    right, _ = tracker._best_structures([T], outline_gate=True)
    assert right is not None and _errors(right, T)[0] < 1.0            # outline and structures agree: passes
    tracker._label = observe([sphere_mesh(48.0, resolution=100)], T, config.volumetric)
    ungated, scheck = tracker._best_structures([T], outline_gate=False)
    assert ungated is not None and volumetric_ok(scheck, config.structures)[0]
    outline = tracker.sdf.check(tracker._label.points_volume_mm, tracker._model_from_volume(ungated))
    assert not volumetric_ok(outline, config.volumetric)[0]            # the outline contradicts it
    gated, _ = tracker._best_structures([T], outline_gate=True)
    assert gated is None


@pytest.mark.parametrize("unpinned, status", [("lose", "lost"), ("search", "relocalised"), ("auto", "lost")])
def test_a_frame_whose_structures_fit_nowhere_is_lost_not_placed_by_its_outline(unpinned, status):
    """After 5 tracked frames of a sphere with internal structures, a frame (the same pose) whose
    structures are another shape (one 12 mm ball): they fit the structures' model from no start.
    Its outline, a sphere, fits at any rotation, so placing the frame by it would guess the
    rotation: with ``unpinned`` ``"lose"`` (the fetal head's) the frame is lost and nothing of it is
    fused; with ``"search"`` the outline relocalises it."""
    from echofusion.slam.volumetric import volumetric_ok
    from tests.slam.analytic import sphere_mesh

    tracker, poses, observe = _track_turning_sphere(True)
    tracker.config.relocalise.unpinned = unpinned
    T = poses[-1]
    fused = tracker.sdf.frames_integrated, tracker.structure_sdf.frames_integrated
    sphere = sphere_mesh(40.0, resolution=100)
    record = tracker.track(render_depth(sphere, K, W, W, T), observe([sphere], T, tracker.config.volumetric),
                           observe([sphere_mesh(12.0, (0.0, 14.0, -10.0), resolution=40)], T, tracker.config.structures))
    assert record.status == status, record.reason
    if status == "lost":
        assert "internal structures not found" in record.reason
        assert record.structures is not None and not volumetric_ok(record.structures, tracker.config.structures)[0]
        assert (tracker.sdf.frames_integrated, tracker.structure_sdf.frames_integrated) == fused
    else:
        assert record.structures is None and record.volumetric is not None     # the outline decided
        assert tracker.structure_sdf.frames_integrated == fused[1]             # its structures are not fused


def test_the_target_decides_the_outline_gate_and_the_unpinned_frames():
    """``auto`` becomes ``on`` / ``search`` for the phantom (its outline fixes its pose) and ``off``
    / ``lose`` for the fetal head; a setting given stays; an unknown target leaves ``auto`` (read
    as off / lose)."""
    from echofusion.pipeline.config import PipelineConfig, for_target

    def decided(config, target):
        relocalise = for_target(config, target).tracking.relocalise
        return relocalise.outline_gate, relocalise.unpinned

    assert decided(PipelineConfig(), "phantom") == ("on", "search")
    assert decided(PipelineConfig(), "fetal-head") == ("off", "lose")
    assert decided(PipelineConfig(), None) == ("auto", "auto")
    given = PipelineConfig()
    given.tracking.relocalise.outline_gate = "off"
    given.tracking.relocalise.unpinned = "lose"
    assert decided(given, "phantom") == ("off", "lose")
    given.tracking.relocalise.outline_gate = "auto"
    assert decided(given, "phantom") == ("on", "lose")
    config = PipelineConfig()
    for_target(config, "phantom")
    assert (config.tracking.relocalise.outline_gate, config.tracking.relocalise.unpinned) == ("auto", "auto")  # copies


def test_the_target_decides_the_structures_weight_in_the_joint_alignment():
    """``structures.joint_weight`` ``auto``: the outline's own weight (1) for the phantom, whose
    outline fixes its pose, four times it for the fetal head, whose near-sphere leaves the rotation
    to the structures (and for a Tracker given no target); a number given stays."""
    from echofusion.pipeline.config import PipelineConfig, for_target

    def weight(config, target):
        return for_target(config, target).tracking.structures.joint_weight

    assert PipelineConfig().tracking.structures.joint_weight == "auto"
    assert weight(PipelineConfig(), "phantom") == 1.0 == PipelineConfig().tracking.volumetric.joint_weight
    assert weight(PipelineConfig(), "fetal-head") == 4.0
    assert weight(PipelineConfig(), None) == "auto"
    assert Tracker(K, W, W, PipelineConfig().tracking).config.structures.joint_weight == 4.0
    given = PipelineConfig()
    given.tracking.structures.joint_weight = 2.5
    assert weight(given, "phantom") == 2.5 and Tracker(K, W, W, given.tracking).config.structures.joint_weight == 2.5


def test_the_target_decides_the_outlines_huber_delta():
    """``volumetric.huber_mm`` ``auto`` (the outline's default in a TrackingConfig): 0.5 mm for the
    phantom, whose outline fixes its pose, 1 mm for the fetal head and a Tracker given no target; the
    structures keep their own 1 mm, a number given stays, and an undecided ``auto`` is refused where
    the residuals are weighed."""
    from echofusion.errors import ConfigError
    from echofusion.pipeline.config import PipelineConfig, for_target
    from echofusion.slam.config import VolumetricConfig
    from echofusion.slam.volumetric import SDFModel

    def huber(config, target):
        tracking = for_target(config, target).tracking
        return tracking.volumetric.huber_mm, tracking.structures.huber_mm

    assert PipelineConfig().tracking.volumetric.huber_mm == "auto"
    assert huber(PipelineConfig(), "phantom") == (0.5, 1.0)
    assert huber(PipelineConfig(), "fetal-head") == (1.0, 1.0)
    assert Tracker(K, W, W, PipelineConfig().tracking).config.volumetric.huber_mm == 1.0
    given = PipelineConfig()
    given.tracking.volumetric.huber_mm = 0.8
    assert huber(given, "phantom") == (0.8, 1.0)
    model = SDFModel(np.zeros(3), (4, 4, 4), VolumetricConfig(huber_mm="auto"))
    with pytest.raises(ConfigError, match="huber_mm 'auto'"):
        model._normal_equations(np.ones((8, 3)), np.ones(8), np.ones((8, 3)), np.zeros(3))


def test_constant_velocity_predictions_stay_rigid_over_a_long_sequence():
    """Tracked frames often start from the constant-velocity prediction ``P1 P0^-1 P1``, and
    ``se3.invert`` transposes: without orthonormalising, the rounding error of the rotation grew
    about 2.4x per frame (measured 2e-15 -> 2e-7 over 40 frames of an oracle run, over the
    compounder's 1e-4 in a 40-frame benchmark run). 80 predictions of a 2 deg / 0.5 mm step
    stay rigid and follow the motion."""
    step = se3.from_rotvec_deg([0.0, 2.0, 1.0], [0.5, 0.0, -0.2])
    tracker = Tracker(K, W, W, TrackingConfig())
    tracker.fragments.append(type("F", (), {"poses": {0: np.eye(4), 1: step}})())
    for k in range(2, 82):
        tracker.fragments[-1].poses[k] = tracker._predicted()
    last = tracker.fragments[-1].poses[81]
    assert np.abs(last[:3, :3].T @ last[:3, :3] - np.eye(3)).max() < 1e-12
    assert np.allclose(last, np.linalg.matrix_power(step, 81), atol=1e-6)


def test_refine_puts_a_frame_knocked_off_its_pose_back_against_the_final_models():
    """After tracking, one frame's pose is turned 3 deg about the sphere's centre (where its outline
    cannot show it): :meth:`Tracker.refine` aligns every frame again against the final models and
    the structures bring that one back to within half a degree of the truth (the others stay within
    one), replacing its pose in the fragment and its record; a second call has nothing left to do,
    and with ``refine`` off nothing is kept for it."""
    tracker, poses, _ = _track_turning_sphere(True, dataclasses.replace(TrackingConfig(), refine_first=False))
    knocked = se3.from_rotvec_deg([0.0, 0.0, 3.0]) @ tracker.fragments[0].poses[2]
    tracker.fragments[0].poses[2] = knocked
    assert _errors(knocked, poses[2])[0] > 2.5
    refined = tracker.refine()
    assert sorted(refined) == list(range(1, len(poses)))       # the first frame defines the model frame
    assert _errors(refined[2], poses[2])[0] < 0.5
    for index, T in refined.items():
        assert _errors(T, poses[index])[0] < 1.0, index
        assert tracker.fragments[0].poses[index] is T and tracker.records[index].T_model_from_camera is T
    assert tracker.refine() == {}

    quiet, _, _ = _track_turning_sphere(True, dataclasses.replace(TrackingConfig(), refine=False))
    assert all(r.localised for r in quiet.records) and quiet.refine() == {}


def test_refine_first_re_bases_the_model_frame_onto_the_first_frames_refined_pose():
    """With ``refine_first`` (the default) the first frame is aligned too. Its kept points are
    turned by D (2.5 deg about the sphere's centre, 0.4 mm), as a first label placed badly would be:
    its refined pose in the fused frame is then near D^-1, and the model frame is re-based onto it.
    The first frame keeps its initial pose, every other frame moves by ``T_model_from_fused`` (near
    D), which the mesh takes too (measured: D within 0.03 deg / 0.01 mm, the other frames within
    0.04 deg / 0.08 mm of their tracked poses moved by it); with its points left as they are the
    model frame moves by 0.03 deg / 0.01 mm."""
    from scipy.spatial import cKDTree

    from echofusion.slam.refine import AlignmentPoints

    tracker, poses, _ = _track_turning_sphere(True)
    first = tracker.fragments[0].poses[0].copy()
    tracked = {i: T.copy() for i, T in tracker.fragments[0].poses.items()}
    assert sorted(tracker._kept) == list(range(len(poses)))
    D = se3.from_rotvec_deg([0.0, 0.0, 2.5], [0.4, 0.0, 0.0])   # about the sphere's centre, the model origin
    A = tracker._model_from_volume(first)
    D_volume = se3.invert(A) @ D @ A         # the points' move, in the volume frame: they fit at D^-1 A
    tracker._kept[0] = tuple(AlignmentPoints(se3.apply(D_volume, p.points_volume_mm).astype(np.float32), p.weights)
                             for p in tracker._kept[0])
    fused_vertices, _ = tracker.model_engine.extract_mesh()
    refined = tracker.refine()
    assert sorted(refined) == list(range(1, len(poses)))
    np.testing.assert_array_equal(tracker.fragments[0].poses[0], first)
    deg, mm = _errors(tracker.T_model_from_fused, D)
    assert deg < 0.2 and mm < 0.2, (deg, mm)
    for index, T in refined.items():
        assert max(_errors(T, tracker.T_model_from_fused @ tracked[index])) < 0.2, index
        assert tracker.fragments[0].poses[index] is T and tracker.records[index].T_model_from_camera is T
    vertices, _ = tracker.main_mesh()       # the same surface (Open3D's extraction orders it freely)
    back = se3.apply(se3.invert(tracker.T_model_from_fused), vertices)
    assert len(back) == len(fused_vertices) > 1000
    assert cKDTree(fused_vertices).query(back)[0].max() < 1e-6

    still, _, _ = _track_turning_sphere(True)
    still.refine()
    deg, mm = _errors(still.T_model_from_fused, np.eye(4))
    assert deg < 0.1 and mm < 0.1, (deg, mm)
