"""Baseline tracker: SimpleITK rigid registration of consecutive volumes, chained.

Each volume ``i`` is registered onto volume ``i - 1`` (Euler3DTransform, Mattes mutual
information, a multi-resolution pyramid, regular-step gradient descent); the pairwise poses are
chained into ``T_first_from_volume``. Because it registers the whole image (mother and fetus), it
drifts when the fetus moves relative to the mother: the benchmark shows by how much.
"""

from __future__ import annotations

import dataclasses
import sys
import time

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.sequence import Sequence
from echofusion.io.volume import Volume


@dataclasses.dataclass(frozen=True)
class RegistrationConfig:
    """Settings of the pairwise registration (voxels for shrink/smoothing, mm for steps)."""

    shrink_factors: tuple[int, ...] = (4, 2, 1)
    smoothing_sigmas_vox: tuple[float, ...] = (2.0, 1.0, 0.0)
    histogram_bins: int = 32
    sampling_fraction: float = 0.1
    iterations: int = 100
    learning_rate_mm: float = 2.0
    min_step_mm: float = 1e-3
    use_sector_mask: bool = True
    constant_velocity: bool = True  # start each pair from the previous pair's motion
    seed: int = 0


def _image(volume: Volume) -> sitk.Image:
    image = volume.to_sitk()
    return sitk.Cast(image, sitk.sitkFloat32)


def _mask(volume: Volume, sector: SectorGeometry | None) -> sitk.Image | None:
    if sector is None:
        return None
    from echofusion.compound.weights import sector_mask

    m = volume.with_array(sector_mask(volume, sector).astype(np.uint8)).to_sitk()
    return m if sitk.GetArrayViewFromImage(m).any() else None


def _euler_from_pose(T: np.ndarray, center_xyz: np.ndarray) -> sitk.Euler3DTransform:
    tr = sitk.Euler3DTransform()
    tr.SetCenter(center_xyz.tolist())
    tr.SetMatrix(np.asarray(T)[:3, :3].flatten().tolist())
    # x' = R (x - c) + c + t' must equal R x + t  ->  t' = t - c + R c
    tr.SetTranslation((np.asarray(T)[:3, 3] - center_xyz + T[:3, :3] @ center_xyz).tolist())
    return tr


def _pose_from_transform(tr: sitk.Euler3DTransform) -> np.ndarray:
    R = np.array(tr.GetMatrix()).reshape(3, 3)
    c = np.array(tr.GetCenter())
    t = np.array(tr.GetTranslation())
    return se3.make_pose(R, t + c - R @ c)


def register_pair(fixed: Volume, moving: Volume, T_moving_from_fixed_init: np.ndarray | None = None,
                  config: RegistrationConfig | None = None, fixed_mask: sitk.Image | None = None,
                  moving_mask: sitk.Image | None = None) -> np.ndarray:
    """Rigid registration of ``moving`` onto ``fixed``: returns ``T_fixed_from_moving`` (4x4, mm).

    ITK's registration transform maps fixed points to moving points (``T_moving_from_fixed``);
    the initial guess is given the same way (None: identity).
    """
    config = config or RegistrationConfig()
    if len(config.shrink_factors) != len(config.smoothing_sigmas_vox):
        raise InputError("shrink_factors and smoothing_sigmas_vox need one entry per level")
    f, m = _image(fixed), _image(moving)
    centre = np.array(f.TransformContinuousIndexToPhysicalPoint([(s - 1) / 2 for s in f.GetSize()]))
    init = np.eye(4) if T_moving_from_fixed_init is None else np.asarray(T_moving_from_fixed_init, float)
    reg = sitk.ImageRegistrationMethod()
    reg.SetMetricAsMattesMutualInformation(numberOfHistogramBins=config.histogram_bins)
    reg.SetMetricSamplingStrategy(reg.RANDOM)
    reg.SetMetricSamplingPercentage(config.sampling_fraction, config.seed)
    if fixed_mask is not None:
        reg.SetMetricFixedMask(fixed_mask)
    if moving_mask is not None:
        reg.SetMetricMovingMask(moving_mask)
    reg.SetInterpolator(sitk.sitkLinear)
    reg.SetOptimizerAsRegularStepGradientDescent(learningRate=config.learning_rate_mm, minStep=config.min_step_mm,
                                                 numberOfIterations=config.iterations,
                                                 gradientMagnitudeTolerance=1e-6)
    reg.SetOptimizerScalesFromPhysicalShift()
    reg.SetShrinkFactorsPerLevel(list(config.shrink_factors))
    reg.SetSmoothingSigmasPerLevel(list(config.smoothing_sigmas_vox))
    reg.SmoothingSigmasAreSpecifiedInPhysicalUnitsOff()
    transform = _euler_from_pose(init, centre)
    reg.SetInitialTransform(transform, inPlace=True)  # optimised in place
    try:
        reg.Execute(f, m)
    except RuntimeError as exc:
        raise InputError(f"SimpleITK registration failed: {str(exc).strip().splitlines()[-1][:200]}") from None
    return se3.invert(_pose_from_transform(transform))


def register_chain(sequence: Sequence, config: RegistrationConfig | None = None, frames: list[int] | None = None,
                   progress: bool = False) -> tuple[np.ndarray, np.ndarray, float]:
    """Register consecutive volumes of ``sequence`` and chain the poses.

    frames: positions in the sequence to use, in order (None: all). Returns ``(times_s (N,),
    T_first_from_volume (N, 4, 4), seconds_per_frame)`` where the first pose is the identity and
    ``seconds_per_frame`` is the mean wall time of one pairwise registration.
    """
    config = config or RegistrationConfig()
    positions = list(range(len(sequence))) if frames is None else list(frames)
    if not positions:
        raise InputError("register_chain needs at least one frame")
    sector = sequence.probe if config.use_sector_mask else None
    times = sequence.times_s[positions]
    poses = [np.eye(4)]
    prev = sequence.volume(positions[0])
    prev_mask = _mask(prev, sector)
    step = np.eye(4)  # T_moving_from_fixed of the last pair
    elapsed = 0.0
    for n, pos in enumerate(positions[1:], start=1):
        cur = sequence.volume(pos)
        cur_mask = _mask(cur, sector)
        start = time.perf_counter()
        T_prev_from_cur = register_pair(prev, cur, step if config.constant_velocity else None, config,
                                        prev_mask, cur_mask)
        elapsed += time.perf_counter() - start
        step = se3.invert(T_prev_from_cur)
        poses.append(poses[-1] @ T_prev_from_cur)
        prev, prev_mask = cur, cur_mask
        if progress:
            print(f"\rsitk baseline: {n + 1}/{len(positions)} frames, {n / elapsed:.2f} pairs/s",
                  end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    seconds = elapsed / (len(positions) - 1) if len(positions) > 1 else 0.0
    return times, np.stack(poses), seconds
