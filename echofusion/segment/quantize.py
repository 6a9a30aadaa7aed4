"""The INT8 tissue discriminator: post-training quantization with NNCF, and finding its IR again.

:func:`quantize_weights` converts :class:`~echofusion.segment.probability.ProbabilityNet` (the
network with its softmax; output (K, Z, Y, X) probabilities), its transposed convolutions rewritten
as convolutions and voxel shuffles so that they are quantized too (``segment/voxel_shuffle.py``),
to OpenVINO with a dynamic input (1, 1, -1, -1, -1), calibrates NNCF's post-training
quantization on frames of a sequence or dataset folder, prepared exactly as at inference
(:func:`~echofusion.segment.inference.prepare_input`), and writes beside the weights
``<stem>.int8.xml`` / ``<stem>.int8.bin`` (OpenVINO IR, weights not compressed to fp16) and
``<stem>.int8.json``: the sha256 of the .safetensors it was made from, the calibration frames, the
nncf and openvino versions and the date. The record is written last and
removed first, so an IR whose writing was cut off has no record and is never taken.

:func:`find_int8_model` reads the IR (``openvino.Core().read_model``: XML and raw tensors, nothing
unpickled) when its record names the sha256 of the weights. The model keeps its dynamic shape:
:class:`~echofusion.segment.inference.OpenVINORunner` reshapes and compiles it per input shape.
"""

from __future__ import annotations

import contextlib
import datetime
import json
import os
import sys
from pathlib import Path

import numpy as np

from echofusion.errors import InputError, MissingDependencyError, OutputError, WeightsError
from echofusion.io.atomic import partial_path, write_text
from echofusion.segment.weights import file_sha256, git_commit, load_network, weights_file

FORMAT = "echofusion-unet-int8"


def int8_paths(stem: str | Path) -> tuple[Path, Path, Path]:
    """``(xml, bin, json)`` of the INT8 IR for ``stem`` (a weights file ``x.safetensors`` or a stem
    ``x``): ``x.int8.xml``, ``x.int8.bin``, ``x.int8.json`` beside it."""
    stem = Path(stem)
    if stem.suffix == ".safetensors":
        stem = stem.with_suffix("")
    return tuple(stem.with_name(f"{stem.name}.int8{ext}") for ext in (".xml", ".bin", ".json"))


def find_int8_model(weights: str | Path, required: bool = False):
    """The INT8 ``openvino.Model`` beside the .safetensors file ``weights`` when its record says it
    was made from these bytes (sha256); else None, or with ``required`` a :class:`WeightsError`
    saying what is missing or stale and the command that makes it."""
    from echofusion.segment.inference import openvino_module

    xml, bin_, record = int8_paths(weights)
    redo = f"(make it with: echofusion quantize {weights} DATA)"
    if not (xml.is_file() and bin_.is_file() and record.is_file()):
        if required:
            raise WeightsError(f"no INT8 model beside {weights}: {xml.name}, {bin_.name} and {record.name} needed {redo}")
        return None
    try:
        recorded = json.loads(record.read_text()).get("weights_sha256")
    except (OSError, ValueError, UnicodeDecodeError, AttributeError) as exc:
        raise WeightsError(f"{record} is not a readable INT8 record: {exc}") from None
    if recorded != file_sha256(weights):
        if required:
            raise WeightsError(f"the INT8 model {xml.name} was made from other weights than {Path(weights).name} "
                               f"(sha256 differs) {redo}")
        return None
    ov = openvino_module()
    try:
        return ov.Core().read_model(str(xml), str(bin_))
    except RuntimeError as exc:
        raise WeightsError(f"{xml} is not a readable OpenVINO IR: {str(exc).strip().splitlines()[0][:200]}") from None


def calibration_frames(data: str | Path, frames: int) -> list[tuple[str, Path, int]]:
    """``frames`` frames spread evenly over every frame of the sequences in ``data`` (a sequence
    folder, a folder of them or a dataset folder with ``dataset.json``), as ``(sequence name,
    sequence folder, frame index)`` in sequence-name order."""
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.data import find_sequences

    if frames < 1:
        raise InputError(f"--frames must be at least 1, got {frames}")
    every = [(e.name, e.path, i) for e in find_sequences(data) for i in range(len(read_sequence(e.path).frames))]
    if not every:
        raise InputError(f"{data} holds no frames")
    picks = np.unique(np.linspace(0, len(every) - 1, min(frames, len(every))).round().astype(int))
    return [every[k] for k in picks]


def _nncf():
    try:
        import nncf
    except ImportError:
        raise MissingDependencyError("quantization needs nncf: pip install 'echofusion[quantize]'") from None
    return nncf


def quantize_weights(weights: str | Path, data: str | Path, frames: int = 24, out: str | Path | None = None,
                     progress: bool = True) -> Path:
    """Write the INT8 IR of ``weights`` (a .safetensors file or a training folder) calibrated on
    ``frames`` frames of ``data`` (see :func:`calibration_frames`), as ``<out>.int8.xml/.bin/.json``
    (``out`` a stem; default: the weights' own). Returns the .xml path."""
    from echofusion.io.sequence import read_sequence
    from echofusion.io.volume import Volume
    from echofusion.segment.inference import openvino_module, prepare_input

    def say(message: str) -> None:
        if progress:
            print(f"quantize: {message}", file=sys.stderr, flush=True)

    nncf, ov = _nncf(), openvino_module()
    path = weights_file(weights)
    net, info = load_network(path)
    picks = calibration_frames(data, frames)
    inputs, sequences = [], {}
    for n, (name, folder, index) in enumerate(picks, 1):
        seq = sequences.setdefault(folder, read_sequence(folder))
        volume: Volume = seq.volume(index)
        inputs.append(prepare_input(volume, info)[0])
        say(f"calibration frame {n}/{len(picks)}: {name} #{index} {volume.shape}")
    say(f"calibrating NNCF post-training INT8 quantization on {len(inputs)} frames")
    quantized = quantized_model(net, info, inputs)
    xml, bin_, record = int8_paths(out if out is not None else path)
    doc = {"format": FORMAT, "version": 1, "weights": path.name, "weights_sha256": file_sha256(path),
           "calibration": {"data": str(Path(data).resolve()), "frames_asked": frames,
                           "frames": [{"sequence": name, "index": index} for name, _, index in picks],
                           "method": "nncf.quantize, preset mixed, subset_size = frames",
                           "graph": "transposed convolutions as convolutions and voxel shuffles"},
           "nncf": nncf.__version__, "openvino": ov.__version__, "git_commit": git_commit(),
           "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
    _save_ir(ov, quantized, xml, bin_, record, doc, inputs[0])
    say(f"wrote {xml} ({(xml.stat().st_size + bin_.stat().st_size) / 2**20:.2f} MB with {bin_.name}) and {record.name}")
    return xml


def quantized_model(net, info, inputs: list[np.ndarray], voxel_shuffle: bool = True):
    """The INT8 ``openvino.Model`` of ``net`` (the network :func:`load_network` gives, with its
    ``info``) calibrated by NNCF on ``inputs`` ((1, 1, Z, Y, X) float32 arrays as ``prepare_input``
    makes them). ``voxel_shuffle``: its transposed convolutions rewritten as convolutions and voxel
    shuffles first (``segment/voxel_shuffle.py``; OpenVINO runs transposed ones in f32); False keeps
    them, as ``benchmarks/segment.py``'s baseline. NNCF's ``mixed`` preset (activations asymmetric):
    with the rewritten layers quantized too, the structures' masks stay as close to f32 as the
    transposed graph's with the default preset (Dice to f32 0.964 against the default preset's 0.952
    on the fetal head's tuning frames, 0.960 against 0.937 on the phantom's; docs/segmentation.md)."""
    from echofusion.segment.inference import convert_to_openvino
    from echofusion.segment.probability import ProbabilityNet
    from echofusion.segment.voxel_shuffle import with_voxel_shuffle

    nncf = _nncf()
    module = ProbabilityNet(net, info.network.out_channels)
    model = convert_to_openvino(with_voxel_shuffle(module) if voxel_shuffle else module)
    with contextlib.redirect_stdout(sys.stderr):        # NNCF's progress bars: stderr, like ours
        return nncf.quantize(model, nncf.Dataset(inputs), subset_size=len(inputs), preset=nncf.QuantizationPreset.MIXED)


def _save_ir(ov, model, xml: Path, bin_: Path, record: Path, doc: dict, example: np.ndarray) -> None:
    """Write ``model`` as ``xml``/``bin_`` and ``doc`` as ``record``: the IR under temporary names,
    read back and run on ``example`` ((1, 1, Z, Y, X) float32) there, the old record removed, the IR
    renamed into place, the record written last."""
    tmp_xml = partial_path(xml)
    tmp_bin = tmp_xml.with_suffix(".bin")
    try:
        try:
            xml.parent.mkdir(parents=True, exist_ok=True)
            ov.save_model(model, str(tmp_xml), compress_to_fp16=False)
            check = ov.Core().read_model(str(tmp_xml), str(tmp_bin))
            check.reshape({check.input(0): ov.PartialShape(list(example.shape))})
            out = np.asarray(ov.Core().compile_model(check, "CPU")(example)[0])
        except (OSError, RuntimeError) as exc:
            raise OutputError(f"cannot write {xml}: {str(exc).strip().splitlines()[0][:200]}") from None
        if out.shape[2:] != example.shape[2:] or not np.isfinite(out).all():
            raise OutputError(f"cannot write {xml}: the written IR does not give finite probabilities")
        try:
            record.unlink(missing_ok=True)
            os.replace(tmp_bin, bin_)
            os.replace(tmp_xml, xml)
        except OSError as exc:
            raise OutputError(f"cannot write {xml}: {exc.strerror or exc}") from None
        write_text(record, json.dumps(doc, indent=1) + "\n")
    finally:
        for leftover in (tmp_xml, tmp_bin):
            leftover.unlink(missing_ok=True)
