import numpy as np
import pytest

from echofusion.io.volume import Volume


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


@pytest.fixture
def oblique_volume(rng):
    """A small float32 volume with anisotropic spacing and a non-identity (rotated) direction."""
    from scipy.spatial.transform import Rotation

    direction = Rotation.from_euler("xyz", [10, -20, 30], degrees=True).as_matrix()
    return Volume(rng.random((6, 7, 8), dtype=np.float32), spacing_zyx_mm=(1.5, 0.8, 0.6),
                  origin_xyz_mm=(-3.0, 4.0, 12.5), direction=direction)
