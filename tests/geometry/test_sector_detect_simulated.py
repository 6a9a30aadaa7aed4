"""Sector detection on frames of the project's simulator (its sector is the ground truth)."""

import json

import numpy as np
import pytest

from echofusion.probe.sector_detect import detect_sector, estimate_sequence_sector
from echofusion.simulate import SimulationConfig, iter_frames, simulate_sequence
from sector_helpers import assert_sector_close

APEX_TOL_MM = 1.0
FOV_TOL_DEG = 1.0


@pytest.mark.parametrize("probe, size, seed", [("curvilinear", 96, 0), ("curvilinear", 96, 1)])
def test_simulated_curvilinear_frames(probe, size, seed):
    cfg = SimulationConfig(preset="phantom", frames=1, seed=seed, size=size, probe=probe, breathing=False)
    frame = next(iter(iter_frames(cfg)))
    assert frame.sector.azimuth_offset_mm > 10.0   # the two fans really have different apexes
    assert_sector_close(detect_sector(frame.volume), frame.sector)


def test_simulated_sequence_folder_through_the_cli(tmp_path, capsys):
    from echofusion.cli.main import main
    from echofusion.io.sequence import read_sequence

    cfg = SimulationConfig(preset="phantom", frames=2, seed=3, size=64, probe="pyramid", breathing=False)
    seq_dir = simulate_sequence(cfg, tmp_path / "seq", progress=False)
    seq = read_sequence(seq_dir)
    truth = seq.probe
    assert_sector_close(estimate_sequence_sector(seq.volume(i) for i in range(len(seq))), truth)
    assert main(["probe-geometry", str(seq_dir), "--json", "--frames", "2"]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(out["apex_mm"], truth.apex_mm, atol=APEX_TOL_MM)
    assert out["azimuth_fov_deg"] == pytest.approx(truth.azimuth_fov_deg, abs=FOV_TOL_DEG)
    assert out["camera"]["view_angle_deg"] == pytest.approx(max(truth.azimuth_fov_deg, truth.elevation_fov_deg),
                                                            abs=FOV_TOL_DEG)
