"""The 4D freehand fetal-ultrasound simulator: anatomy, motion, image formation, ground truth.

    from echofusion.simulate import SimulationConfig, simulate_sequence, iter_frames
    cfg = SimulationConfig(preset="fetal-head", frames=40, seed=0)
    simulate_sequence(cfg, "seq")          # a sequence folder with labels and ground truth
    for frame in iter_frames(cfg): ...     # the same frames, in memory
"""

from echofusion.simulate.config import ImagingConfig, SimulationConfig
from echofusion.simulate.sequence import simulate_sequence
from echofusion.simulate.simulator import SimulatedFrame, build_scene, iter_frames, target_surface_mesh

__all__ = ["ImagingConfig", "SimulationConfig", "SimulatedFrame", "build_scene", "iter_frames",
           "simulate_sequence", "target_surface_mesh"]
