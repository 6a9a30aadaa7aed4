"""Sampling kernels of the volumetric alignment (echofusion.slam.grid) against SciPy's."""

import numpy as np
from scipy import ndimage

from echofusion.geometry import se3
from echofusion.slam.grid import resample_linear, trilinear, trilinear_with_steps


def _field(shape=(20, 24, 28), nan_fraction=0.05, seed=0):
    rng = np.random.default_rng(seed)
    f = rng.normal(size=shape).astype(np.float32)
    f[rng.random(shape) < nan_fraction] = np.nan
    return f


def test_trilinear_matches_map_coordinates_and_propagates_unknown_corners():
    f = _field()
    rng = np.random.default_rng(1)
    index_xyz = rng.uniform(-1.0, [28.5, 24.5, 20.5], size=(4000, 3))
    ours = trilinear(f, index_xyz)
    scipy = ndimage.map_coordinates(f, index_xyz[:, ::-1].T, order=1, mode="constant", cval=np.nan)
    inside = np.all((index_xyz >= 0) & (index_xyz <= [27, 23, 19]), axis=1)
    both = np.isfinite(ours) & np.isfinite(scipy)
    assert np.array_equal(np.isfinite(ours[inside]), np.isfinite(scipy[inside]))
    assert both.sum() > 1500 and np.max(np.abs(ours[both] - scipy[both])) < 1e-5
    assert not np.isfinite(ours[~inside]).any()          # a cell not wholly inside the grid is unknown


def test_trilinear_is_unknown_outside_and_on_degenerate_grids():
    assert np.isnan(trilinear(np.ones((1, 5, 5), np.float32), np.array([[1.0, 1.0, 0.0]]))).all()
    assert np.isnan(trilinear(np.ones((4, 4, 4), np.float32), np.array([[np.nan, 1.0, 1.0], [1.0, 1e300, 1.0]]))).all()
    assert trilinear(np.ones((4, 4, 4), np.float32), np.array([[1.5, 2.0, 0.25]]))[0] == 1.0


def test_resample_linear_matches_scipy_affine_transform():
    """A rotated, shifted index map onto a box of a target grid; NaN (unknown) source voxels and
    samples outside the source are NaN. (No sample lands exactly on a source voxel plane here:
    there SimpleITK ignores a NaN corner of weight 0, SciPy does not.)"""
    f = _field(shape=(30, 30, 30), nan_fraction=0.02)
    R = se3.from_rotvec_deg((7.0, -4.0, 11.0))[:3, :3]
    T_source_from_target = se3.make_pose(R, (1.5, -2.0, 0.7))
    lo_xyz, shape_zyx = np.array([3, 1, 2]), (26, 28, 25)
    ours = resample_linear(f, T_source_from_target, lo_xyz, shape_zyx)
    # scipy in z, y, x order: target voxel (k, j, i) -> source index A @ (x, y, z) + t
    P = np.eye(3)[::-1]
    A = P @ T_source_from_target[:3, :3] @ P
    offset = A @ lo_xyz[::-1] + P @ T_source_from_target[:3, 3]
    scipy = ndimage.affine_transform(f, A, offset, output_shape=shape_zyx, order=1, cval=np.nan, prefilter=False)
    assert np.array_equal(np.isfinite(ours), np.isfinite(scipy))
    both = np.isfinite(ours)
    assert both.sum() > 5000 and np.max(np.abs(ours[both] - scipy[both])) < 1e-4


def test_trilinear_with_steps_on_degenerate_grids_and_bad_indices():
    """The value is :func:`trilinear` of the field; a grid with a side under 2 or a NaN / infinite
    index gives an unknown value and zero steps."""
    field = np.stack([_field(shape=(6, 7, 8))] + [np.ones((6, 7, 8), np.float32)] * 3)
    index = np.array([[np.nan, 2.0, 2.0], [2.0, np.inf, 2.0], [3.3, 2.7, 1.6]])
    value, steps = trilinear_with_steps(field, index)
    assert np.array_equal(value, trilinear(field[0], index), equal_nan=True)
    assert np.isnan(value[:2]).all() and not steps[:2].any() and (steps[2] == 1.0).all()
    value, steps = trilinear_with_steps(np.ones((4, 1, 5, 5), np.float32), np.array([[1.0, 1.0, 0.0]]))
    assert np.isnan(value).all() and steps.shape == (1, 3) and not steps.any()
