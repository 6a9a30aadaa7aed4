"""Compounding: US volumes + poses -> one volume in the model frame.

Every volume is resampled into one grid in the model frame with its pose ``T_model_from_volume``
(SimpleITK ``Resample``) and the resampled values are combined: ``mean``, ``max`` and ``latest``
(the PLUS toolkit's compounding modes) or ``weighted`` (a mean that down-weights voxels deep in the
beam, behind bright reflectors and near the sector edge).
"""

from echofusion.compound.config import CompoundConfig
from echofusion.compound.grid import grid_around, grid_for_volumes
from echofusion.compound.compounder import Compounder, compound_volumes
from echofusion.compound.weights import quality_weights, sector_mask
from echofusion.compound.sources import FrameSource, compound_frames, trajectory_frames

__all__ = ["CompoundConfig", "Compounder", "compound_volumes", "grid_around", "grid_for_volumes",
           "quality_weights", "sector_mask", "FrameSource", "compound_frames", "trajectory_frames"]
