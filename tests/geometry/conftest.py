"""Fixtures of the probe-geometry tests: synthetic sector volumes of known geometry."""

import numpy as np
import pytest

from sector_helpers import fill_sector, sector_grid
from echofusion.geometry.sector import SectorGeometry


@pytest.fixture
def make_sector_volume():
    def make(sector: SectorGeometry, n: int = 64, spacing_mm: float = 1.0, blob_mm: float = 0.0, seed: int = 0):
        grid = sector_grid(n, spacing_mm, sector.beam_axis)
        return fill_sector(grid, sector, np.random.default_rng(seed), blob_mm)
    return make
