"""Values never checked before: config values against their declared types and ranges (one
place: echofusion.config.check), size options with memory estimates, NaN and bad JSON shapes;
each one line and exit status 2, nothing written (issue 13, items 3, 5, 7, 10)."""

import json

import numpy as np
import pytest
from fault_helpers import one_line_error, run_cli

from echofusion.cli.main import main
from echofusion.config import check, overlay
from echofusion.errors import ConfigError, ResourceError
from echofusion.pipeline import PipelineConfig
from echofusion.resources import GIB, require_memory, run_memory_bytes, train_memory_bytes


@pytest.mark.parametrize("toml, key", [
    ('[tracking.tsdf]\nvoxel_size_mm = "abc"\n', "voxel_size_mm"),
    ('[tracking.icp]\niterations = "abc"\n', "iterations"),
    ("[tracking.icp]\niterations = [10, -1]\n", "iterations"),
    ("[tracking.volumetric]\nspacing_mm = 0\n", "spacing_mm"),
    ("[compound]\nspacing_mm = 0\n", "spacing_mm"),
    ("[compound]\nmargin_mm = nan\n", "margin_mm"),
    ('sector = "sideways"\n', "sector"),
    ("image_size_px = 8\n", "image_size_px"),
])
def test_bad_config_value_fails_before_any_output(sequence, tmp_path, capsys, toml, key):
    config = tmp_path / "bad.toml"
    config.write_text(toml)
    out = tmp_path / "out"
    assert main(["run", str(sequence), str(out), "--segmenter", "oracle", "--config", str(config)]) == 2
    err = capsys.readouterr().err
    assert key in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_config_file_with_a_list_at_the_top(sequence, tmp_path):
    config = tmp_path / "list.json"
    config.write_text("[1, 2]")
    rc, _, err = run_cli("run", sequence, tmp_path / "out", "--config", config)
    assert one_line_error(rc, err) and "top" in err, err


def test_check_is_the_one_place():
    """Types and ranges come from the dataclass declarations; a config built in code is checked too."""
    config = PipelineConfig()
    check(config)
    config.tracking.icp.iterations = (10, "x")
    with pytest.raises(ConfigError, match="tracking.icp.iterations"):
        check(config)
    with pytest.raises(ConfigError, match="learning_rate"):
        from echofusion.segment.train import TrainConfig

        overlay(TrainConfig(), {"learning_rate": float("nan")})


def test_train_lr_nan_and_patch_size(tmp_path):
    rc, _, err = run_cli("train", tmp_path / "nodata", tmp_path / "out", "--lr", "nan")
    assert one_line_error(rc, err) and "learning_rate" in err, err
    rc, _, err = run_cli("train", tmp_path / "nodata", tmp_path / "out", "--patch-size", "1000")
    assert one_line_error(rc, err) and "patch_size" in err, err
    assert not (tmp_path / "out").exists()


def test_run_image_size_out_of_range(sequence, tmp_path):
    rc, _, err = run_cli("run", sequence, tmp_path / "out", "--image-size", "100000", "--segmenter", "oracle")
    assert one_line_error(rc, err) and "image_size_px" in err and "4096" in err, err
    assert not (tmp_path / "out").exists()


def test_memory_estimates_refuse_what_does_not_fit():
    with pytest.raises(ResourceError, match=r"would need about 2\.5 GiB of memory, 1\.0 GiB are available"):
        require_memory(run_memory_bytes(4096), "image_size_px = 4096", available_bytes=GIB)
    require_memory(run_memory_bytes(480), "image_size_px = 480", available_bytes=GIB)
    # the U-Net's activations grow with the cube of the patch edge
    base = train_memory_bytes(0, 2, (16, 32, 64, 128))
    assert train_memory_bytes(128, 2, (16, 32, 64, 128)) - base == pytest.approx(
        8 * (train_memory_bytes(64, 2, (16, 32, 64, 128)) - base))
    with pytest.raises(ResourceError, match="patch_size 512"):
        require_memory(train_memory_bytes(512, 2, (16, 32, 64, 128)), "patch_size 512", available_bytes=64 * GIB)


def test_weights_json_with_bad_values(tmp_path):
    import shutil

    from echofusion.segment.weights import shipped_weights

    src = shipped_weights("fetal-head")
    for key, value in (("spacing_mm", "abc"), ("channels", "abc")):
        w = tmp_path / key / "w.safetensors"
        w.parent.mkdir()
        shutil.copyfile(src, w)
        doc = json.loads(src.with_suffix(".json").read_text())
        if key == "channels":
            doc["network"]["channels"] = value
        else:
            doc[key] = value
        w.with_suffix(".json").write_text(json.dumps(doc))
        vol = tmp_path / "v.nii.gz"
        from echofusion.io.volume import Volume, write_volume

        write_volume(Volume(np.zeros((16, 16, 16), np.uint8)), vol)
        rc, _, err = run_cli("segment", vol, tmp_path / key / "label.nii.gz", "--weights", w)
        assert one_line_error(rc, err) and key in err, err


def test_sequence_json_nested_deeply(tmp_path):
    seq = tmp_path / "deep"
    seq.mkdir()
    (seq / "sequence.json").write_text('{"format": "echofusion-sequence", "frames": ' + "[" * 100_000
                                       + "]" * 100_000 + "}")
    rc, _, err = run_cli("info", seq)
    assert one_line_error(rc, err) and "nested too deeply" in err, err


def test_nan_time_is_refused(sequence, tmp_path):
    import shutil

    seq = tmp_path / "seq"
    shutil.copytree(sequence, seq)
    doc = json.loads((seq / "sequence.json").read_text())
    doc["frames"][2]["time_s"] = float("nan")
    (seq / "sequence.json").write_text(json.dumps(doc))
    rc, _, err = run_cli("run", seq, tmp_path / "out", "--segmenter", "oracle")
    assert one_line_error(rc, err) and "time_s" in err, err
    assert not (tmp_path / "out").exists()


def test_compound_margin_nan(sequence, tmp_path):
    rc, _, err = run_cli("compound", sequence, tmp_path / "c.nii.gz", "--poses", sequence / "groundtruth.tum",
                         "--margin-mm", "nan")
    assert one_line_error(rc, err) and "margin_mm" in err, err
    assert not (tmp_path / "c.nii.gz").exists()
