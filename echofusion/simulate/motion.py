"""Motion: the freehand probe sweep, the fetus's own movements, limb kicks and maternal breathing.

All poses are 4x4 ``T_dst_from_src`` (mm). Frames: ``world`` (the mother, static apart from
breathing), ``volume`` (the probe's volume), ``fetus`` (= the target frame).

The probe's apex moves on a sphere around the target's centre (the orbit) so that the target stays
at a similar depth, while its direction sweeps ``sweep_deg`` along a curved path over the abdomen in
steps of a few degrees with a few faster moves; aim errors and the probe's roll about its beam vary
smoothly. Absent frames turn the probe away so the target leaves the sector.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.spatial.transform import Rotation

from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry


@dataclasses.dataclass
class Motion:
    """Per-frame poses: ``T_world_from_volume`` (F, 4, 4), ``T_world_from_fetus`` (F, 4, 4, breathing
    included), ``T_world_from_mother`` (F, 4, 4, breathing), ``limb_angles_deg`` (F, n_limbs, 2),
    ``turned_away`` (F,) bool, ``times_s`` (F,), ``T_head_from_body`` (F, 4, 4) the head's turn on the
    neck (the fetus frame is the head's; the body's frame differs from it by this turn)."""

    T_world_from_volume: np.ndarray
    T_world_from_fetus: np.ndarray
    T_world_from_mother: np.ndarray
    limb_angles_deg: np.ndarray
    turned_away: np.ndarray
    times_s: np.ndarray
    T_head_from_body: np.ndarray | None = None    # (F, 4, 4): the head turning on the neck (None: rigid)


def _smooth_walk(rng: np.random.Generator, n: int, dims: int, scale: float, smooth: float = 4.0) -> np.ndarray:
    """(n, dims) smooth random walk with roughly ``scale`` amplitude."""
    from scipy.ndimage import gaussian_filter1d

    steps = rng.normal(size=(n + 8, dims))
    walk = np.cumsum(steps, axis=0)
    walk = gaussian_filter1d(walk, smooth, axis=0, mode="nearest")[4:4 + n]
    walk -= walk.mean(axis=0)
    peak = np.abs(walk).max() if n > 1 else 1.0
    return walk / max(peak, 1e-9) * scale


def probe_progress(rng: np.random.Generator, frames: int) -> np.ndarray:
    """(frames,) monotone sweep parameter in [0, 1]: steps of similar size with a few faster moves."""
    if frames == 1:
        return np.zeros(1)
    steps = rng.gamma(4.0, 1.0, size=frames - 1)
    fast = rng.choice(frames - 1, size=max(1, (frames - 1) // 12), replace=False)
    steps[fast] *= rng.uniform(2.5, 3.5, size=len(fast))
    s = np.concatenate([[0.0], np.cumsum(steps)])
    return s / s[-1]


def _frame_from_beam(beam_world: np.ndarray, roll_ref: np.ndarray, roll_deg: float, sector: SectorGeometry):
    """Rotation R_world_from_volume that takes the sector's beam axis b to ``beam_world`` and its
    azimuth axis u to ``roll_ref`` (made orthogonal) turned by ``roll_deg`` about the beam."""
    b, u, v = sector.axes()
    bw = beam_world / np.linalg.norm(beam_world)
    uw = roll_ref - (roll_ref @ bw) * bw
    uw /= np.linalg.norm(uw)
    uw = Rotation.from_rotvec(np.radians(roll_deg) * bw).apply(uw)
    vw = np.cross(bw, uw)
    if np.dot(np.cross(b, u), v) < 0:
        vw = -vw
    # R maps b -> bw, u -> uw, v -> vw
    return np.stack([bw, uw, vw], axis=1) @ np.stack([b, u, v], axis=1).T


def probe_sweep(rng: np.random.Generator, frames: int, sector: SectorGeometry, orbit_centre_world: np.ndarray,
                orbit_radius_mm: float, sweep_deg: float, absent: np.ndarray) -> np.ndarray:
    """(F, 4, 4) T_world_from_volume of a freehand sweep whose apex lies on the orbit sphere.

    The sweep's direction path starts ``sweep_deg / 2`` to one side of the anterior pole (-y world)
    and ends as far on the other, bending sideways on the way."""
    s = probe_progress(rng, frames)
    heading = rng.uniform(0, 2 * np.pi)
    e1 = np.array([np.cos(heading), 0.0, np.sin(heading)])      # sweep direction (tangent at the pole)
    e2 = np.cross(e1, [0.0, -1.0, 0.0])
    half = np.radians(sweep_deg) / 2
    bend = np.radians(rng.uniform(10, 25)) * rng.choice([-1, 1])
    angle = -half + 2 * half * s
    side = bend * np.sin(np.pi * s) + np.radians(_smooth_walk(rng, frames, 1, 3.0)[:, 0])
    aim = np.radians(_smooth_walk(rng, frames, 2, rng.uniform(3.0, 7.0)))
    roll = _smooth_walk(rng, frames, 1, rng.uniform(10, 30))[:, 0] + rng.uniform(-180, 180)
    press = _smooth_walk(rng, frames, 1, 3.0)[:, 0]
    b, _, _ = sector.axes()
    apex_vol = np.asarray(sector.apex_mm, float)
    out = np.empty((frames, 4, 4))
    for i in range(frames):
        pole = np.array([0.0, -1.0, 0.0])
        n = Rotation.from_rotvec(angle[i] * e2).apply(pole)
        n = Rotation.from_rotvec(side[i] * e1).apply(n)
        beam = -n
        beam = Rotation.from_rotvec(aim[i, 0] * e1 + aim[i, 1] * e2).apply(beam)
        apex = orbit_centre_world + (orbit_radius_mm + press[i]) * n
        if absent[i]:
            away = np.radians(rng.uniform(70, 85))
            axis = np.cross(beam, e2 if abs(beam @ e2) < 0.9 else e1)
            beam = Rotation.from_rotvec(away * axis / np.linalg.norm(axis)).apply(beam)
        R = _frame_from_beam(beam, np.cross(e2, beam) if abs(beam @ e2) < 0.99 else e1, roll[i], sector)
        out[i] = se3.make_pose(R, apex - R @ apex_vol)
    return out


def fetal_motion(rng: np.random.Generator, frames: int, T_world_from_fetus0: np.ndarray, centre_fetus: np.ndarray,
                 static: bool) -> np.ndarray:
    """(F, 4, 4) T_world_from_fetus: slow drift plus one to three sudden movements (rotations about the
    target centre of 8-20 degrees with 3-8 mm shifts over one or two frames). ``static``: no motion."""
    out = np.repeat(T_world_from_fetus0[None], frames, axis=0)
    if static or frames == 1:
        return out
    rot = _smooth_walk(rng, frames, 3, rng.uniform(3.0, 7.0), smooth=6.0)      # degrees
    shift = _smooth_walk(rng, frames, 3, rng.uniform(2.0, 4.0), smooth=6.0)    # mm
    rot -= rot[0]
    shift -= shift[0]
    n_jumps = int(rng.integers(1, 4)) if frames >= 8 else 0
    for _ in range(n_jumps):
        k = int(rng.integers(2, frames))
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        amount = rng.uniform(8, 20)
        dur = int(rng.integers(1, 3))
        ramp = np.clip((np.arange(frames) - k + 1) / dur, 0, 1)
        rot += ramp[:, None] * axis * amount
        d = rng.normal(size=3)
        shift += ramp[:, None] * d / np.linalg.norm(d) * rng.uniform(3, 8)
    for i in range(frames):
        M = se3.from_rotvec_deg(rot[i])
        about = se3.make_pose(None, centre_fetus) @ M @ se3.make_pose(None, -centre_fetus)
        out[i] = se3.make_pose(None, shift[i]) @ T_world_from_fetus0 @ about
    return out


def limb_motion(rng: np.random.Generator, frames: int, rest_deg: np.ndarray, static: bool) -> np.ndarray:
    """(F, n_limbs, 2) joint angles (deg): rest posture, slow wiggles and one or two kicks (a limb
    extends by 30-60 degrees over two frames and returns over three)."""
    angles = np.repeat(np.asarray(rest_deg, float)[None], frames, axis=0)
    if static or frames < 4:
        return angles
    n = angles.shape[1]
    for _ in range(int(rng.integers(1, 3))):
        limb = int(rng.integers(0, n))
        k = int(rng.integers(1, frames - 1))
        amp = rng.uniform(30, 60)
        profile = np.interp(np.arange(frames), [k - 1, k + 1, k + 4], [0, 1, 0], left=0, right=0)
        angles[:, limb, 0] -= amp * profile
        angles[:, limb, 1] -= 0.8 * amp * profile
    return angles


def breathing(rng: np.random.Generator, times_s: np.ndarray, enabled: bool) -> np.ndarray:
    """(F, 4, 4) T_world_from_mother: a periodic shift (2-4 mm cranio-caudal, 1-2 mm antero-posterior,
    period 3-5 s) of the mother and everything in her, relative to the probe."""
    out = np.repeat(np.eye(4)[None], len(times_s), axis=0)
    if not enabled:
        return out
    period = rng.uniform(3.0, 5.0)
    phase = rng.uniform(0, 2 * np.pi)
    amp = np.array([0.0, rng.uniform(1.0, 2.0), rng.uniform(2.0, 4.0)])
    wave = np.sin(2 * np.pi * times_s / period + phase) - np.sin(phase)
    out[:, :3, 3] = wave[:, None] * amp
    return out


def neck_motion(rng: np.random.Generator, frames: int, joint_mm: np.ndarray, static: bool) -> np.ndarray:
    """(F, 4, 4) T_head_from_body: the head turning on the neck about ``joint_mm`` (fetus frame) by a
    slow wander of a few degrees plus zero to two quicker turns of 8-15 degrees over two frames."""
    out = np.repeat(np.eye(4)[None], frames, axis=0)
    if static or frames < 2:
        return out
    rot = _smooth_walk(rng, frames, 3, rng.uniform(2.0, 5.0), smooth=5.0)
    rot -= rot[0]
    for _ in range(int(rng.integers(0, 3)) if frames >= 8 else 0):
        k = int(rng.integers(2, frames))
        axis = rng.normal(size=3) * np.array([0.6, 0.6, 1.0])      # mostly turning about the body axis
        ramp = np.clip((np.arange(frames) - k + 1) / 2.0, 0, 1)
        rot += ramp[:, None] * axis / np.linalg.norm(axis) * rng.uniform(8, 15)
    about = se3.make_pose(None, joint_mm)
    back = se3.make_pose(None, -np.asarray(joint_mm, float))
    for i in range(frames):
        out[i] = about @ se3.from_rotvec_deg(rot[i]) @ back
    return out
