"""Post-processing kernels against SciPy's answers."""

import numpy as np
import pytest
from scipy import ndimage

from echofusion.segment.postprocess import dilate_cross, erode_cross, fill_holes


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_dilate_cross_is_scipys_binary_dilation(iterations):
    rng = np.random.default_rng(iterations)
    mask = rng.random((17, 23, 19)) > 0.97
    mask[0, 5, 5] = mask[-1, -1, -1] = True                     # touching the faces: outside is False
    ours = dilate_cross(mask, iterations)
    assert ours.dtype == bool and ours.sum() > mask.sum()
    assert np.array_equal(ours, ndimage.binary_dilation(mask, iterations=iterations))


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_erode_cross_is_scipys_binary_erosion(iterations):
    rng = np.random.default_rng(10 + iterations)
    mask = ndimage.binary_dilation(rng.random((17, 23, 19)) > 0.9, iterations=2)
    mask[:, :, 0] = True                                        # a full face erodes: outside is False
    ours = erode_cross(mask, iterations)
    assert ours.dtype == bool and 0 < ours.sum() < mask.sum()
    assert np.array_equal(ours, ndimage.binary_erosion(mask, iterations=iterations))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fill_holes_is_scipys_binary_fill_holes(seed):
    rng = np.random.default_rng(seed)
    mask = rng.random((21, 18, 25)) > 0.45 + 0.1 * seed                  # many holes and face-touching cavities
    shell = np.zeros((21, 18, 25), bool)
    shell[3:15, 3:14, 3:20] = True
    shell[5:13, 5:12, 5:18] = False                                      # one large closed cavity
    for m in (mask, shell, mask | shell):
        expected = ndimage.binary_fill_holes(m)
        assert np.array_equal(fill_holes(m), expected)
    assert fill_holes(shell).sum() == shell[3:15, 3:14, 3:20].size
    assert not fill_holes(np.zeros((4, 4, 4), bool)).any() and fill_holes(np.ones((4, 4, 4), bool)).all()
