"""The 4D freehand fetal-ultrasound simulator: anatomy, motion, image formation, ground truth.

    from echofusion.simulate import SimulationConfig, simulate_sequence, iter_frames
    cfg = SimulationConfig(preset="fetal-head", frames=40, seed=0)
    simulate_sequence(cfg, "seq")          # a sequence folder with labels and ground truth
    for frame in iter_frames(cfg): ...     # the same frames, in memory

Frames (all mm): ``world`` (the mother: uterus centre at the origin, the probe side towards -y),
``target`` = the fetus frame (origin at the head centre, x left, y anterior, z cranial; the head
turns on the neck relative to the body), ``volume`` (the volume grid of DESIGN.md: x = z = 0 the
centre line, y = 0 the top face, beams along +y from an apex at y < 0). Each frame's ground truth
is ``T_target_from_volume``.

Modules: ``config`` (settings), ``tissues`` (acoustic properties), ``shapes`` (implicit shapes and
painting), ``anatomy`` (the fetus by gestational age), ``mother`` (abdominal wall, uterus, fluid,
placenta), ``motion`` (probe sweep, fetal, neck and limb motion, breathing), ``imaging`` (beam-space
echo model and scan conversion), ``labels`` (target and weak labels), ``simulator`` (scene and
frames), ``sequence`` (writing the sequence folder).
"""

from echofusion.simulate.config import ImagingConfig, SimulationConfig
from echofusion.simulate.sequence import simulate_sequence
from echofusion.simulate.simulator import SimulatedFrame, build_scene, iter_frames, target_surface_mesh

__all__ = ["ImagingConfig", "SimulationConfig", "SimulatedFrame", "build_scene", "iter_frames",
           "simulate_sequence", "target_surface_mesh"]
