"""Explicit geometry on the command line: --sector FILE.json and --beam-axis on run, compound and
probe-geometry; '--beam-axis -z' as the help writes it; error messages name options that exist."""

import json
import re

import numpy as np
import pytest

from echofusion.cli.main import build_parser, main
from echofusion.geometry.sector import SectorGeometry
from echofusion.probe.sector_detect import EXPLICIT_HINT, choose_sector
from echofusion.io.sector_file import read_sector_file
from echofusion.io.volume import write_volume
from sector_helpers import fill_sector, sector_grid

TRUTH = SectorGeometry(apex_mm=(0.0, 0.0, 20.0), beam_axis="-z", azimuth_fov_deg=65.0, elevation_fov_deg=45.0,
                       radius_min_mm=22.0, radius_max_mm=200.0)


@pytest.fixture
def volume_file(tmp_path, rng):
    path = tmp_path / "v.nii.gz"
    write_volume(fill_sector(sector_grid(56, 1.0, "-z"), TRUTH, rng), path)
    return path


def _options(command: str) -> set[str]:
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    return {s for action in sub.choices[command]._actions for s in action.option_strings}


def test_options_named_in_messages_exist():
    named = set(re.findall(r"--[a-z-]+", EXPLICIT_HINT))
    assert named == {"--beam-axis", "--sector"}
    for command in ("run", "compound", "probe-geometry"):
        assert named <= _options(command), command
    for command in ("run", "compound", "info"):   # the unset-time-unit warning's option
        assert "--frame-interval-s" in _options(command), command


def test_beam_axis_minus_z_as_the_help_writes_it(volume_file, capsys):
    assert main(["probe-geometry", str(volume_file), "--beam-axis", "-z", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["beam_axis"] == "-z" and out["source"] == "detected"
    np.testing.assert_allclose(out["apex_mm"], TRUTH.apex_mm, atol=1.0)
    assert main(["probe-geometry", str(volume_file), "--beam-axis", "0.05,0,-1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["beam_axis"] == "-z"
    assert main(["probe-geometry", str(volume_file), "--beam-axis", "+x"]) == 2   # no fan along +x
    assert "--beam-axis" in capsys.readouterr().err


def test_sector_file_round_trip_through_probe_geometry(volume_file, tmp_path, capsys):
    assert main(["probe-geometry", str(volume_file), "--json"]) == 0
    (tmp_path / "s.json").write_text(capsys.readouterr().out)
    sector = read_sector_file(tmp_path / "s.json")
    np.testing.assert_allclose(sector.apex_mm, TRUTH.apex_mm, atol=1.0)
    # given explicitly: no detection, the same geometry reported with its overlap with the data
    assert main(["probe-geometry", str(volume_file), "--sector", str(tmp_path / "s.json"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["source"] == str(tmp_path / "s.json") and out["overlap"] > 0.95
    np.testing.assert_allclose(out["apex_mm"], sector.apex_mm)
    # a bare probe entry (sequence.json style) is a sector file too
    (tmp_path / "probe.json").write_text(json.dumps(TRUTH.to_json()))
    assert read_sector_file(tmp_path / "probe.json") == TRUTH


@pytest.mark.parametrize("command", ["run", "compound", "probe-geometry"])
def test_bad_sector_and_beam_axis_name_the_option(command, volume_file, tmp_path, capsys):
    tail = {"run": [str(tmp_path / "out")], "compound": [str(tmp_path / "c.nii.gz"), "--poses", str(tmp_path / "p.tum")],
            "probe-geometry": []}[command]
    (tmp_path / "p.tum").write_text("0 0 0 0 0 0 0 1\n")
    assert main([command, str(volume_file), *tail, "--sector", str(tmp_path / "missing.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--sector" in err and "missing.json" in err
    assert main([command, str(volume_file), *tail, "--beam-axis", "sideways"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--beam-axis" in err


def test_choose_sector_policies(tmp_path, volume_file):
    from echofusion.io.volume import read_volume

    (tmp_path / "s.json").write_text(json.dumps({"sector": TRUTH.to_json(), "camera": {}}))
    given = SectorGeometry(apex_mm=(1.0, 2.0, 3.0))
    volume = read_volume(volume_file)
    assert choose_sector("auto", given, lambda i: volume, 1) is given
    assert choose_sector(str(tmp_path / "s.json"), given, lambda i: volume, 1) == TRUTH
    found = choose_sector("detect", given, lambda i: volume, 1, "-z")
    np.testing.assert_allclose(found.apex_mm, TRUTH.apex_mm, atol=1.0)


def test_run_config_takes_a_sector_file(tmp_path):
    from echofusion.io.sequence import Frame, Sequence
    from echofusion.pipeline import Pipeline, PipelineConfig

    (tmp_path / "s.json").write_text(json.dumps(TRUTH.to_json()))
    seq = Sequence(frames=[Frame(0, 0.0, "never-read.nii.gz")], probe=SectorGeometry())
    segmenter = object()   # not used: no frame is processed
    file_config = PipelineConfig(sector=str(tmp_path / "s.json"), image_size_px=32)
    assert Pipeline(file_config, segmenter).geometry.sector == TRUTH
    assert Pipeline.for_sequence(seq, file_config, segmenter).geometry.sector == TRUTH
    # the sequence's probe entry when present, read without a volume
    assert Pipeline.for_sequence(seq, PipelineConfig(image_size_px=32), segmenter).geometry.sector == SectorGeometry()
    assert Pipeline(PipelineConfig(image_size_px=32), segmenter).geometry is None   # detected from the volumes
