"""Shared inputs of the fault tests: a small simulated sequence and one complete run of it."""

import shutil

import pytest

from echofusion.cli.main import main


@pytest.fixture(scope="session")
def sequence(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = tmp_path_factory.mktemp("faults") / "seq"
    simulate_sequence(SimulationConfig(preset="fetal-head", frames=6, seed=3, size=48, spacing_mm=2.0), out,
                      progress=False)
    return out


@pytest.fixture(scope="session")
def small_config(tmp_path_factory):
    path = tmp_path_factory.mktemp("config") / "small.toml"
    path.write_text("image_size_px = 64\nreport = false\n[compound]\nspacing_mm = 2.0\n")
    return path


@pytest.fixture(scope="session")
def complete_run(sequence, small_config, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "done"
    assert main(["run", str(sequence), str(out), "--segmenter", "oracle", "--config", str(small_config),
                 "--quiet"]) == 0
    return out


@pytest.fixture
def run_copy(complete_run, tmp_path):
    """A complete run the test may change."""
    out = tmp_path / "done"
    shutil.copytree(complete_run, out)
    return out
