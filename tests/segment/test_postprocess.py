"""Post-processing kernels against SciPy's answers."""

import numpy as np
import pytest
from scipy import ndimage

from echofusion.segment.postprocess import dilate_cross


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_dilate_cross_is_scipys_binary_dilation(iterations):
    rng = np.random.default_rng(iterations)
    mask = rng.random((17, 23, 19)) > 0.97
    mask[0, 5, 5] = mask[-1, -1, -1] = True                     # touching the faces: outside is False
    ours = dilate_cross(mask, iterations)
    assert ours.dtype == bool and ours.sum() > mask.sum()
    assert np.array_equal(ours, ndimage.binary_dilation(mask, iterations=iterations))
