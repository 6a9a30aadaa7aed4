"""The INT8 OpenVINO model (``echofusion quantize``, ``segment/quantize.py``): close to f32 on held-out
frames of other shapes (the shipped models too), taken by ``auto`` only when made from these very weights, and the command's
bad inputs."""

import json
import shutil

import numpy as np
import pytest

from echofusion.cli.main import main
from echofusion.errors import InputError, WeightsError
from echofusion.io.volume import Volume
from echofusion.segment.inference import load_segmenter
from echofusion.segment.quantize import find_int8_model, int8_paths
from echofusion.segment.weights import SHIPPED_DIR, WeightsInfo, file_sha256, save_weights
from echofusion.simulate import SimulationConfig, iter_frames

from segment_synthetic import ellipsoid_frame, write_synthetic_dataset


def _dice(a, b):
    a, b = a > 0, b > 0
    return 2 * (a & b).sum() / max(1, a.sum() + b.sum())


@pytest.fixture(scope="module")
def int8_weights(weights_file, tmp_path_factory):
    """``weights_file`` with its INT8 IR beside it, made by the command from 4 frames of a 40^3 sequence."""
    data = write_synthetic_dataset(tmp_path_factory.mktemp("calibration"), sequences=1, frames=4, n=40)
    assert main(["quantize", str(weights_file), str(data / "seq_00"), "--frames", "4"]) == 0
    return weights_file


def test_int8_model_is_close_to_f32_on_held_out_frames_of_other_shapes(int8_weights):
    xml, bin_, record = int8_paths(int8_weights)
    assert xml.name == "net.int8.xml" and xml.is_file() and bin_.is_file()
    doc = json.loads(record.read_text())
    assert doc["weights_sha256"] == file_sha256(int8_weights) and doc["weights"] == "net.safetensors"
    assert [f["index"] for f in doc["calibration"]["frames"]] == [0, 1, 2, 3]
    assert doc["nncf"] and doc["openvino"] and doc["created"]
    # the transposed convolutions reach OpenVINO as (quantized) convolutions: segment/voxel_shuffle.py
    ops = [op for op in find_int8_model(int8_weights).get_ops()]
    assert not [op for op in ops if op.get_type_name() == "ConvolutionBackpropData"]
    assert sum(op.get_type_name() == "Convolution" for op in ops) > 0
    assert "voxel shuffles" in doc["calibration"]["graph"]
    assert not list(int8_weights.parent.glob(".*partial*"))
    f32 = load_segmenter(int8_weights, precision="f32")
    int8 = load_segmenter(int8_weights, precision="int8")
    assert (f32.backend, int8.backend) == ("openvino", "openvino-int8")
    rng = np.random.default_rng(7)
    for n in (40, 48, 57):                         # 48 and 57 (padded to 64): shapes not calibrated on
        image, _ = ellipsoid_frame(rng, n)
        p32, p8 = f32.probability(Volume(image)), int8.probability(Volume(image))
        assert p8.shape == image.shape and p32.std() > 1e-3
        # the random net's probability varies little over the volume (std 0.015), so its INT8 error is
        # judged against that spread (the shipped networks' masks: below)
        assert np.corrcoef(p32.ravel(), p8.ravel())[0, 1] > 0.9      # measured 0.956-0.963
        assert np.abs(p32 - p8).max() < 0.1       # measured 0.031-0.037
        assert not np.array_equal(p32, p8)         # really the other model


def test_auto_takes_int8_only_when_made_from_these_weights(int8_weights, calibrated_net, tmp_path, monkeypatch):
    for path in [int8_weights, int8_weights.with_suffix(".json"), *int8_paths(int8_weights)]:
        shutil.copy(path, tmp_path / path.name)
    weights = tmp_path / int8_weights.name
    assert load_segmenter(weights).backend == "openvino-int8"
    assert load_segmenter(weights, backend="torch").backend == "torch"
    monkeypatch.setenv("ECHOFUSION_PRECISION", "f32")
    assert load_segmenter(weights).backend == "openvino"
    monkeypatch.delenv("ECHOFUSION_PRECISION")
    with pytest.raises(InputError, match="OpenVINO"):
        load_segmenter(weights, backend="torch", precision="int8")
    # other weights under the same name: the IR is stale
    state = {k: v.clone() for k, v in calibrated_net.state_dict().items()}
    first = next(k for k, v in state.items() if v.is_floating_point())
    state[first] += 0.01
    save_weights(weights, state, WeightsInfo())
    assert load_segmenter(weights).backend == "openvino"
    with pytest.raises(WeightsError, match="sha256"):
        load_segmenter(weights, precision="int8")
    assert find_int8_model(weights) is None
    # a record that is missing (as after an interrupted write): never taken
    shutil.copy(int8_weights, weights)
    assert load_segmenter(weights, precision="int8").backend == "openvino-int8"
    int8_paths(weights)[2].unlink()
    assert load_segmenter(weights).backend == "openvino"
    with pytest.raises(WeightsError, match="no INT8 model"):
        load_segmenter(weights, precision="int8")


def test_the_shipped_fetal_head_int8_model_matches_its_weights():
    weights = SHIPPED_DIR / "fetal-head.safetensors"
    assert find_int8_model(weights, required=True) is not None
    xml, bin_, record = int8_paths(weights)
    assert xml.stat().st_size + bin_.stat().st_size < 2**20
    calibration = json.loads(record.read_text())["calibration"]
    assert calibration["data"] and len(calibration["frames"]) == calibration["frames_asked"]     # recorded frames
    assert load_segmenter(target="fetal-head").backend == "openvino-int8"


@pytest.mark.parametrize("target", ["fetal-head", "phantom"])
def test_the_shipped_int8_models_label_like_their_f32_weights(target):
    # a randomised frame of the target's preset, seed and size used by no training or calibration set
    frame = next(iter_frames(SimulationConfig(seed=3, preset=target, appearance="randomised", frames=1, size=96)))
    f32 = load_segmenter(target=target, precision="f32").segment(frame.volume)
    int8 = load_segmenter(target=target, precision="int8").segment(frame.volume)
    assert f32.mask.mean() > 0.1                   # the target is in view (25% / 13% of the volume)
    assert _dice(f32.mask, int8.mask) > 0.98       # measured 0.990 / 0.991
    assert _dice(f32.structures, int8.structures) > 0.9      # measured 0.982 / 0.975


def test_quantize_cli_bad_inputs_exit_2_with_one_line(calibrated_net, tmp_path, capsys, monkeypatch):
    weights_file = save_weights(tmp_path / "w.safetensors", calibrated_net.state_dict(), WeightsInfo())
    data = write_synthetic_dataset(tmp_path / "d", sequences=1, frames=1, n=32)
    (tmp_path / "empty").mkdir()
    cases = [([str(tmp_path / "none.safetensors"), str(data)], "no such weights"),
             ([str(weights_file), str(tmp_path / "nowhere")], "no such data folder"),
             ([str(weights_file), str(tmp_path / "empty")], "no sequence folders"),
             ([str(weights_file), str(data), "--frames", "0"], "--frames")]
    volume = str(data / "seq_00")
    segment_cases = [(["--precision", "int8"], "no INT8 model"),
                     (["--precision", "int8", "--backend", "torch"], "OpenVINO")]
    for argv, message in [(["quantize", *a], m) for a, m in cases] + [
            (["segment", volume, str(tmp_path / "out"), "--weights", str(weights_file), *a], m)
            for a, m in segment_cases]:
        capsys.readouterr()
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
    monkeypatch.setitem(__import__("sys").modules, "nncf", None)     # nncf not installed
    assert main(["quantize", str(weights_file), str(data)]) == 2
    assert "pip install 'echofusion[quantize]'" in capsys.readouterr().err
    assert not list(weights_file.parent.glob("*.int8.*"))
