"""Write a simulated sequence to disk in the shared ``echofusion-sequence`` format."""

from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path

from echofusion.io.mesh import write_mesh
from echofusion.io.sequence import SequenceWriter
from echofusion.simulate.config import SimulationConfig
from echofusion.simulate.simulator import build_scene, frames_of_scene, target_surface_of_scene


def simulate_sequence(cfg: SimulationConfig, out: str | Path, overwrite: bool = False, progress: bool = True,
                      trajectory_units: str = "mm") -> Path:
    """Simulate ``cfg`` and write the sequence folder ``out`` (atomically: it appears when complete).

    Writes ``sequence.json`` (``probe`` = the sector, per-frame ``weak_label`` and ``target_visible``,
    ``target_surface`` and ``simulation``), ``volumes/``, ``labels/``, ``weak_labels/``, ``structure_labels/`` (the target's internal structures),
    ``groundtruth.tum`` (T_target_from_volume of the frames whose target is visible) and
    ``target_surface.ply`` (the true target surface, target frame, mm). Returns ``out``.
    """
    cfg.validate()
    out = Path(out)
    scene = build_scene(cfg)
    meta = {"simulation": {"config": cfg.to_json(), "seed": int(cfg.seed),
                           "gestational_age_weeks": round(scene.gestational_age_weeks, 3),
                           "bpd_mm": round(scene.fetus.bpd_mm, 3), "ofd_mm": round(scene.fetus.ofd_mm, 3),
                           "style": cfg.style, "imaging": dataclasses.asdict(scene.imaging)}}
    started = time.perf_counter()
    with SequenceWriter(out, target=cfg.preset, probe=scene.sector, meta=meta, overwrite=overwrite,
                        trajectory_units=trajectory_units) as writer:
        for frame in frames_of_scene(scene):
            writer.add_frame(frame.volume, frame.time_s, label=frame.label,
                             T_target_from_volume=frame.T_target_from_volume if frame.target_visible else None,
                             extra_volumes={"weak_label": frame.weak_label, "structure_label": frame.structure_label},
                             extra={"target_visible": bool(frame.target_visible)})
            if progress:
                done = frame.index + 1
                rate = done / max(time.perf_counter() - started, 1e-9)
                print(f"\rsimulate: frame {done}/{cfg.frames} ({rate:.2f} frames/s)", end="", file=sys.stderr,
                      flush=True)
        vertices, triangles = target_surface_of_scene(scene)
        writer.add_file("target_surface.ply", lambda p: write_mesh(p, vertices, triangles), key="target_surface")
    if progress:
        print(file=sys.stderr)
    return out
