"""Open3D's console messages are silenced by the adapter (issue 12): its "[Open3D INFO/WARNING]"
lines went to stdout (coloured, ignoring --quiet), about 90 per 40-frame run. Each check runs in a
fresh process, since Open3D's verbosity is process-wide and written by C++ straight to fd 1."""

import subprocess
import sys

RENDER = """
import numpy as np
from tests.slam.analytic import intrinsics, orbit_pose, render_depth, sphere_mesh
from echofusion.slam.config import TSDFConfig
from echofusion.slam.engine import TSDFEngine
import open3d as o3d
K = intrinsics(64, 64)
engine = TSDFEngine(K, 64, 64, TSDFConfig(voxel_size_mm=1.0))   # imports Open3D through the adapter
if {loud}:
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Debug)
T = orbit_pose(0, 0, 100.0)
engine.integrate(render_depth(sphere_mesh(30.0), K, 64, 64, T), T)
engine.render(T)
print("done")
"""


def run(code: str) -> str:
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def test_the_adapter_silences_open3d_and_the_check_would_see_it():
    loud = run(RENDER.format(loud=True))
    assert "[Open3D" in loud          # a first ray cast reallocates Open3D's range map and says so
    quiet = run(RENDER.format(loud=False))
    assert quiet.strip() == "done"


def test_a_run_prints_no_open3d_line(tmp_path):
    code = f"""
import sys
from echofusion.simulate import SimulationConfig, simulate_sequence
from echofusion.cli.main import main
simulate_sequence(SimulationConfig(preset="fetal-head", frames=4, seed=3, size=48, spacing_mm=2.0), {str(tmp_path / 'seq')!r},
                  progress=False)
open({str(tmp_path / 'c.toml')!r}, "w").write("image_size_px = 64\\nreport = false\\n[compound]\\nspacing_mm = 2.0\\n")
sys.exit(main(["run", {str(tmp_path / 'seq')!r}, {str(tmp_path / 'run')!r}, "--segmenter", "oracle", "--config",
               {str(tmp_path / 'c.toml')!r}]))
"""
    out = run(code)
    assert "Open3D" not in out
    assert out.strip().startswith("4 frames, 4 localised")
