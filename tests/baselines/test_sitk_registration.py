"""The SimpleITK baseline recovers a known small rigid offset, pairwise and chained."""

import numpy as np
import SimpleITK as sitk
from scipy import ndimage

from echofusion.baselines.sitk_registration import register_chain, register_pair
from echofusion.geometry import se3
from echofusion.io.sequence import Frame, Sequence
from echofusion.io.volume import Volume

N = 56


def textured(seed=0):
    """A smooth random texture with a few bright blobs, (Z, Y, X) float32, 1 mm, centred origin."""
    rng = np.random.default_rng(seed)
    a = ndimage.gaussian_filter(rng.normal(size=(N, N, N)), 2.5)
    z, y, x = np.mgrid[:N, :N, :N]
    for _ in range(6):
        c = rng.uniform(12, N - 12, 3)
        a += 0.15 * np.exp(-((z - c[0]) ** 2 + (y - c[1]) ** 2 + (x - c[2]) ** 2) / 30.0)
    a = (a - a.min()) / (a.max() - a.min()) * 255
    return Volume(a.astype(np.float32), (1, 1, 1), (-(N - 1) / 2,) * 3)


def moved(volume: Volume, T_fixed_from_moving: np.ndarray) -> Volume:
    """The view of ``volume``'s content from a frame placed by ``T_fixed_from_moving``."""
    tr = sitk.AffineTransform(3)
    tr.SetMatrix(T_fixed_from_moving[:3, :3].flatten().tolist())
    tr.SetTranslation(T_fixed_from_moving[:3, 3].tolist())
    img = volume.to_sitk()
    out = sitk.Resample(img, img, tr, sitk.sitkLinear, 0.0)
    return Volume.from_sitk(out)


def pose_error(T, T_true):
    E = se3.invert(T_true) @ T
    return se3.translation_norm_mm(E), se3.rotation_angle_deg(E)


def test_register_pair_recovers_known_offset():
    fixed = textured()
    T_true = se3.from_rotvec_deg([2.0, -3.0, 1.5], [1.8, -1.2, 0.9])
    T = register_pair(fixed, moved(fixed, T_true))
    mm, deg = pose_error(T, T_true)
    assert mm < 1.0 and deg < 1.0


def test_register_chain_composes_pairwise_poses():
    base = textured(1)
    steps = [se3.from_rotvec_deg([0, 2.0, 0], [1.0, 0, 0]), se3.from_rotvec_deg([1.5, 0, 0], [0, 0.8, -0.5])]
    truth = [np.eye(4), steps[0], steps[0] @ steps[1]]  # T_first_from_volume
    volumes = [moved(base, T) for T in truth]
    seq = Sequence(frames=[Frame(index=i, time_s=0.5 * i) for i in range(3)], _in_memory=volumes)
    times, poses, seconds = register_chain(seq)
    assert times.tolist() == [0.0, 0.5, 1.0]
    assert poses.shape == (3, 4, 4) and np.allclose(poses[0], np.eye(4))
    for T, T_true in zip(poses[1:], truth[1:]):
        mm, deg = pose_error(T, T_true)
        assert mm < 1.0 and deg < 1.0
    assert seconds > 0
