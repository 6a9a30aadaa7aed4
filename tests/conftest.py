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


def shared_data_dir():
    """``shared/data`` beside the repository (as laid out for sessions and CI), or $ECHOFUSION_SHARED_DATA."""
    import os
    from pathlib import Path

    env = os.environ.get("ECHOFUSION_SHARED_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture
def real_data():
    """The small real recordings in shared/data/real (skips when the checkout has no shared/ beside it)."""
    path = shared_data_dir() / "real"
    if not path.is_dir():
        pytest.skip(f"real data not found at {path} (set ECHOFUSION_SHARED_DATA)")
    return path
