"""The simulator's engine: a scene (fetus, mother, sector, motion) per seed, and its frames.

Speed: the fetus is rasterised once per sequence into a tissue grid in its own frame (limbs are
repainted only when they move); per frame the beam-space sample points are mapped through the
poses and the grid sampled with ``scipy.ndimage.map_coordinates`` (nearest), the mother's layers
are evaluated analytically, the image formed along the beams and scan-converted.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Iterator

import numpy as np
from scipy.spatial.transform import Rotation

from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.volume import Volume
from echofusion.simulate import labels as labels_mod
from echofusion.simulate.anatomy import Fetus, build_fetus
from echofusion.simulate.mother import Mother, build_mother
from echofusion.simulate.appearance import draw_depth_fraction, draw_imaging
from echofusion.simulate.config import GA_RANGE_WEEKS, PHANTOM_GA_WEEKS, ImagingConfig, SimulationConfig, draw_sector
from echofusion.simulate.imaging import (BeamGrid, iq_from_tissue, log_compress, make_beam_grid, scan_convert,
                                         volume_points)
from echofusion.simulate.imaging_psf import psf_grey
from echofusion.simulate.motion import Motion, breathing, fetal_motion, limb_motion, neck_motion, probe_sweep
from echofusion.simulate.shapes import Ellipsoid, Union, transform

VISIBLE_FRACTION = 0.02   # a frame shows the target when its label holds >= 2 % of the target's volume


@dataclasses.dataclass
class SimulatedFrame:
    """One simulated frame. ``volume``: uint8 grey (0 outside the sector); ``label``: uint8 target
    (1 = target) inside the sector; ``weak_label``: uint8 weak annotation; ``T_target_from_volume``
    4x4 (mm); ``envelope`` (Z, Y, X) float32 envelope before log compression (with
    ``keep_envelope``); ``tissue`` (Z, Y, X) uint8 tissue ids (with ``keep_tissue``);
    ``structure_label``: uint8, 1 = the target's internal structures
    (:func:`echofusion.simulate.labels.structure_mask`)."""

    index: int
    time_s: float
    volume: Volume
    label: Volume
    weak_label: Volume
    T_target_from_volume: np.ndarray
    target_visible: bool
    sector: SectorGeometry
    envelope: np.ndarray | None = None
    tissue: np.ndarray | None = None
    structure_label: Volume | None = None


@dataclasses.dataclass
class Scene:
    """Everything drawn from a seed: anatomy, mother, sector, beam grid, motion."""

    config: SimulationConfig
    gestational_age_weeks: float
    fetus: Fetus
    mother: Mother
    sector: SectorGeometry
    motion: Motion
    guess: object               # the annotator's convex guess of the target (fetus frame)
    target_radius_mm: float
    imaging: ImagingConfig      # the image formation of this sequence (drawn when randomised)


def _streams(seed: int) -> dict[str, np.random.Generator]:
    # new streams go at the end: the earlier ones stay the same for a seed
    names = ("anatomy", "sector", "placement", "probe", "fetus", "limbs", "breath", "speckle", "annot", "mother",
             "neck", "appearance")
    seqs = np.random.SeedSequence(int(seed)).spawn(len(names))
    return {n: np.random.default_rng(s) for n, s in zip(names, seqs)}


def _random_rotation_with_axis(rng, axis_world: np.ndarray, local_axis: np.ndarray) -> np.ndarray:
    """A rotation taking ``local_axis`` to ``axis_world``, with a random turn about it."""
    a = local_axis / np.linalg.norm(local_axis)
    b = axis_world / np.linalg.norm(axis_world)
    R_align, _ = Rotation.align_vectors([b], [a])
    spin = Rotation.from_rotvec(rng.uniform(-np.pi, np.pi) * b)
    return (spin * R_align).as_matrix()


def build_scene(cfg: SimulationConfig) -> Scene:
    """Draw the scene of ``cfg`` (deterministic in ``cfg.seed``)."""
    cfg.validate()
    rng = _streams(cfg.seed)
    phantom = cfg.preset == "phantom"
    if phantom:
        ga = PHANTOM_GA_WEEKS if cfg.gestational_age_weeks is None else float(cfg.gestational_age_weeks)
    else:
        ga = (float(rng["anatomy"].uniform(*GA_RANGE_WEEKS)) if cfg.gestational_age_weeks is None
              else float(cfg.gestational_age_weeks))
    fetus = build_fetus(rng["anatomy"], ga, whole_body_target=phantom, limb_variation=not phantom)
    sector = cfg.sector if cfg.sector is not None else draw_sector(cfg, rng["sector"])
    L = cfg.extent_mm
    b, _, _ = sector.axes()
    vol_centre = np.asarray(cfg.origin_xyz_mm()) + (cfg.size - 1) / 2.0 * cfg.spacing_mm    # (0, L/2, 0)
    # the target centre sits at 50-60 % of the volume's depth along the beam, on the orbit sphere
    randomised = cfg.appearance == "randomised"
    depth_fraction = draw_depth_fraction(rng["placement"], randomised)
    orbit_radius = float((vol_centre - np.asarray(sector.apex_mm)) @ b + (depth_fraction - 0.5) * L)
    # place the fetus in the world: target centre at the origin
    pr = rng["placement"]
    if phantom:
        heading = pr.uniform(0, 2 * np.pi)                 # the phantom lies flat, any heading
        body_dir = np.array([math.cos(heading), 0.0, math.sin(heading)])
        R = _random_rotation_with_axis(pr, -body_dir, np.array([0.0, 0.0, 1.0]))
        # turn about the body axis so the face looks up (-y) give or take 60 degrees
        face = R @ np.array([0.0, 1.0, 0.0])
        want = Rotation.from_rotvec(np.radians(pr.uniform(-60, 60)) * body_dir).apply([0.0, -1.0, 0.0])
        ang = math.atan2(np.cross(face, want) @ body_dir, face @ want)
        R = Rotation.from_rotvec(ang * body_dir).as_matrix() @ R
    else:
        # the body points away from the probe side, 25-65 degrees off straight down: side and face views
        alpha, beta = math.radians(pr.uniform(25, 65)), pr.uniform(0, 2 * np.pi)
        body_dir = np.array([math.sin(alpha) * math.cos(beta), math.cos(alpha), math.sin(alpha) * math.sin(beta)])
        R = _random_rotation_with_axis(pr, -body_dir, np.array([0.0, 0.0, 1.0]))
    T0 = se3.make_pose(R, -R @ fetus.target_centre_mm)
    mother = build_mother(rng["mother"], orbit_radius - 1.0, phantom)
    times = np.arange(cfg.frames) / cfg.volume_rate_hz
    absent = np.zeros(cfg.frames, bool)
    if cfg.absent_frames:
        start = int(rng["probe"].integers(1, max(cfg.frames - cfg.absent_frames, 1) + 1))
        absent[start:start + cfg.absent_frames] = True
        if absent.sum() < cfg.absent_frames:
            absent[-cfg.absent_frames:] = True
    # default sweep: 110-150 degrees, at most about 3 degrees a frame (short sequences sweep less)
    if cfg.sweep_deg is not None:
        sweep = float(cfg.sweep_deg)
    else:
        sweep = min(float(rng["probe"].uniform(110, 150)), (cfg.frames - 1) * float(rng["probe"].uniform(2.9, 3.8)))
    T_wv = probe_sweep(rng["probe"], cfg.frames, sector, np.zeros(3), orbit_radius, sweep, absent)
    T_wf = fetal_motion(rng["fetus"], cfg.frames, T0, fetus.target_centre_mm, static=phantom)
    rest = np.array([limb.rest_deg for limb in fetus.limbs])
    limbs = limb_motion(rng["limbs"], cfg.frames, rest, static=phantom)
    T_wm = breathing(rng["breath"], times, cfg.breathing and not phantom)
    T_wf = np.einsum("fij,fjk->fik", T_wm, T_wf)
    T_hb = neck_motion(rng["neck"], cfg.frames, fetus.neck_joint_mm, static=phantom)
    motion = Motion(T_world_from_volume=T_wv, T_world_from_fetus=T_wf, T_world_from_mother=T_wm,
                    limb_angles_deg=limbs, turned_away=absent, times_s=times, T_head_from_body=T_hb)
    ar = rng["annot"]
    guess = Union(tuple(Ellipsoid(tuple(np.asarray(e.centre) + ar.uniform(-3, 3, 3)),
                                  tuple(np.asarray(e.axes) * ar.uniform(0.92, 1.08, 3)), e.rotation)
                        for e in fetus.target_hull))
    lo, hi = fetus.target.bounds(0.0)
    radius = float(np.max(np.linalg.norm(np.stack([lo, hi]) - fetus.target_centre_mm, axis=1))) + 10.0
    imaging = draw_imaging(rng["appearance"], cfg.imaging) if randomised else cfg.imaging
    return Scene(config=cfg, gestational_age_weeks=ga, fetus=fetus, mother=mother, sector=sector,
                 motion=motion, guess=guess, target_radius_mm=radius, imaging=imaging)


def _grid_spacing(cfg: SimulationConfig) -> float:
    return float(np.clip(cfg.spacing_mm * 0.8, 0.6, 1.5))


def iter_frames(cfg: SimulationConfig) -> Iterator[SimulatedFrame]:
    """Simulate ``cfg``'s frames one at a time, in memory (the same content ``simulate_sequence`` writes)."""
    yield from frames_of_scene(build_scene(cfg))


def frames_of_scene(scene: Scene) -> Iterator[SimulatedFrame]:
    """The frames of a scene from :func:`build_scene`."""
    cfg = scene.config
    rng = _streams(cfg.seed)["speckle"]
    fetus, motion, sector = scene.fetus, scene.motion, scene.sector
    imaging = scene.imaging
    beams: BeamGrid = make_beam_grid(sector, (cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm(), imaging)
    pts_beam = beams.points_volume_mm.reshape(-1, 3)
    pts_vox = volume_points((cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm()).astype(np.float32)
    (head_grid_array, head_grid), (body_no_limbs, grid) = fetus.rasterise_parts(_grid_spacing(cfg))
    last_angles, fetal_grid, limb_cache = None, None, {}
    target_volume_vox = _target_volume_mm3(fetus) / cfg.spacing_mm ** 3
    b, _, v = sector.axes()
    depth_axis = 2 - int(np.flatnonzero(b)[0])           # array axis (Z, Y, X) of the beam
    slice_axis = 2 - int(np.flatnonzero(v)[0])
    reverse = bool(b.sum() < 0)
    annot_rng = _streams(cfg.seed)["annot"]
    vol_kw = dict(spacing_zyx_mm=(cfg.spacing_mm,) * 3, origin_xyz_mm=cfg.origin_xyz_mm())
    for i in range(cfg.frames):
        angles = motion.limb_angles_deg[i]
        if last_angles is None or not np.allclose(angles, last_angles):
            fetal_grid = fetus.with_limbs(body_no_limbs, grid, angles, limb_cache)
            last_angles = angles.copy()
        T_wv = motion.T_world_from_volume[i]
        T_fv = se3.invert(motion.T_world_from_fetus[i]) @ T_wv
        T_mv = se3.invert(motion.T_world_from_mother[i]) @ T_wv
        T_bv = se3.invert(motion.T_head_from_body[i]) @ T_fv                 # body from volume
        parts = [(T_fv, head_grid_array, head_grid), (T_bv, fetal_grid, grid)]
        tissue = _scene_tissue(pts_beam, parts, T_mv, scene.mother).reshape(beams.shape)
        env = None
        if cfg.style == "psf":
            tissue_zyx = _scene_tissue(pts_vox.reshape(-1, 3), parts, T_mv, scene.mother).reshape(pts_vox.shape[:3])
            grey = psf_grey(tissue_zyx, tissue, beams, cfg.spacing_mm, cfg.origin_xyz_mm(), imaging, rng)
        else:
            re, im = iq_from_tissue(tissue, beams, imaging, rng)
            env = np.hypot(scan_convert(re, beams, order=1), scan_convert(im, beams, order=1))
            grey = np.zeros(env.shape, np.uint8)
            grey[beams.inside] = np.rint(log_compress(env[beams.inside], imaging)).astype(np.uint8)
        truth = labels_mod.shape_mask(fetus.target, T_fv, pts_vox, cfg.spacing_mm, scene.target_radius_mm,
                                      fetus.target_centre_mm) & beams.inside
        structures = _structure_label(scene, truth, pts_vox, parts[0], T_mv)
        visible = bool(truth.sum() >= VISIBLE_FRACTION * target_volume_vox) and not motion.turned_away[i]
        if truth.any():
            def guess(k, T=T_fv):
                slab = np.take(pts_vox, [k], axis=slice_axis)
                return labels_mod.shape_mask(scene.guess, T, slab, cfg.spacing_mm, scene.target_radius_mm,
                                             fetus.target_centre_mm).squeeze(axis=slice_axis)

            n_slices = int(annot_rng.integers(6, 8))
            weak = labels_mod.weak_label(truth, guess, beams.inside, depth_axis, reverse, slice_axis, n_slices,
                                         cfg.spacing_mm)
        else:
            weak = np.zeros_like(truth)
        envelope = env if cfg.keep_envelope else None
        tissue_vol = (scan_convert(tissue.astype(np.float32), beams, order=0).astype(np.uint8)
                      if cfg.keep_tissue else None)
        yield SimulatedFrame(index=i, time_s=float(motion.times_s[i]), volume=Volume(grey, **vol_kw),
                             label=Volume(truth.astype(np.uint8), **vol_kw),
                             weak_label=Volume(weak.astype(np.uint8), **vol_kw),
                             structure_label=Volume(structures.astype(np.uint8), **vol_kw),
                             T_target_from_volume=T_fv, target_visible=visible, sector=sector,
                             envelope=envelope, tissue=tissue_vol)


def _structure_label(scene: Scene, truth: np.ndarray, pts_vox: np.ndarray, head_part, T_mother_from_volume) -> np.ndarray:
    """(Z, Y, X) bool: the internal structures among the ``truth`` voxels (``labels.structure_mask``);
    ``head_part`` = (T_fetus_from_volume, head tissue grid, Grid)."""
    T_fv = head_part[0]
    return labels_mod.structure_mask(truth, pts_vox, lambda p: _scene_tissue(p, [head_part], T_mother_from_volume,
                                                                             scene.mother),
                                     lambda p: scene.fetus.target.signed(transform(T_fv, p)))


def structure_labels_of_scene(scene: Scene) -> Iterator[tuple[int, Volume]]:
    """``(index, structure label)`` of each frame of a scene, without forming its image: the same
    labels :func:`frames_of_scene` gives, for sequences written before the simulator had them."""
    cfg = scene.config
    fetus, motion = scene.fetus, scene.motion
    beams = make_beam_grid(scene.sector, (cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm(), scene.imaging)
    pts_vox = volume_points((cfg.size,) * 3, cfg.spacing_mm, cfg.origin_xyz_mm()).astype(np.float32)
    (head_grid_array, head_grid), _ = fetus.rasterise_parts(_grid_spacing(cfg))
    for i in range(cfg.frames):
        T_wv = motion.T_world_from_volume[i]
        T_fv = se3.invert(motion.T_world_from_fetus[i]) @ T_wv
        T_mv = se3.invert(motion.T_world_from_mother[i]) @ T_wv
        truth = labels_mod.shape_mask(fetus.target, T_fv, pts_vox, cfg.spacing_mm, scene.target_radius_mm,
                                      fetus.target_centre_mm) & beams.inside
        structures = _structure_label(scene, truth, pts_vox, (T_fv, head_grid_array, head_grid), T_mv)
        yield i, Volume(structures.astype(np.uint8), spacing_zyx_mm=(cfg.spacing_mm,) * 3,
                        origin_xyz_mm=cfg.origin_xyz_mm())


def _scene_tissue(points_volume: np.ndarray, parts, T_mother_from_volume, mother: Mother) -> np.ndarray:
    """(N,) uint8 tissue ids at (N, 3) volume-frame points: the fetus's parts [(T_part_from_volume,
    tissue grid (Z, Y, X), Grid)] in order of priority where they are, the mother elsewhere."""
    points_t = np.ascontiguousarray(points_volume.T)           # (3, N): products with 3x3 matrices are fast
    out = np.zeros(points_t.shape[1], np.uint8)
    for T_part_from_volume, array, grid in parts:
        fet = _lookup_nearest(points_t, T_part_from_volume, array, grid)
        free = out == 0
        out[free] = fet[free]
    free = np.flatnonzero(out == 0)
    T = np.asarray(T_mother_from_volume, np.float32)
    p_m = T[:3, :3] @ points_t[:, free] + T[:3, 3:4]
    out[free] = mother.tissue(p_m.T)
    return out


def _lookup_nearest(points_t: np.ndarray, T_grid_frame_from_volume, array: np.ndarray, grid) -> np.ndarray:
    """(N,) values of ``array`` at its voxel nearest each of the (3, N) points (0 outside the grid)."""
    M = (grid.T_index_from_frame() @ T_grid_frame_from_volume).astype(np.float32)
    M[:3, 3] += 0.5                                            # nearest voxel = floor(index + 0.5)
    coords = M[:3, :3] @ points_t + M[:3, 3:4]                 # (3, N) grid indices (z, y, x)
    shape = array.shape
    valid = (coords[0] >= 0) & (coords[0] < shape[0])
    for k in (1, 2):
        valid &= (coords[k] >= 0) & (coords[k] < shape[k])
    sel = np.flatnonzero(valid)
    idx = coords[:, sel].astype(np.int32)                      # truncation = floor for coords >= 0
    out = np.zeros(points_t.shape[1], np.uint8)
    out[sel] = array.ravel()[(idx[0] * shape[1] + idx[1]) * shape[2] + idx[2]]
    return out


def _target_volume_mm3(fetus: Fetus, spacing: float = 2.0) -> float:
    lo, hi = fetus.target.bounds(0.0)
    axes = [np.arange(lo[k], hi[k] + spacing, spacing) for k in range(3)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3).astype(np.float32)
    return float((fetus.target.signed(g) <= 0).sum() * spacing ** 3)


def target_surface_mesh(cfg: SimulationConfig, spacing_mm: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """The true target surface: marching cubes of the analytic target at ``spacing_mm`` in the
    target (fetus) frame. Returns (vertices_mm (N, 3) float64, triangles (M, 3) int64)."""
    return target_surface_of_scene(build_scene(dataclasses.replace(cfg, frames=1, absent_frames=0)), spacing_mm)


def target_surface_of_scene(scene: Scene, spacing_mm: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """:func:`target_surface_mesh` of a built scene."""
    from skimage.measure import marching_cubes

    fetus = scene.fetus
    lo, hi = fetus.target.bounds(0.0)
    lo, hi = lo - 2 * spacing_mm, hi + 2 * spacing_mm
    axes = [np.arange(lo[k], hi[k] + spacing_mm, spacing_mm) for k in range(3)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).astype(np.float32)     # (X, Y, Z, 3)
    sdf = labels_mod.coarse_to_fine_signed(fetus.target.signed, g, spacing_mm)
    verts, faces, _, _ = marching_cubes(sdf, level=0.0, spacing=(spacing_mm,) * 3)
    return verts.astype(np.float64) + lo, faces.astype(np.int64)
