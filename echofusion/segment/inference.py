"""Whole-volume inference of the tissue discriminator: torch, or OpenVINO as the fast CPU path.

A volume is normalised (``segment/intensity.py``), resampled to the spacing the network was
trained at (when it differs), zero-padded to a multiple of 8 on each axis, run through the network
in one piece (:class:`~echofusion.segment.probability.ProbabilityNet`: the softmax inside the
network), and the target's probability (and the structures') is cropped and resampled back to the
input grid. With test-time flips (``flips``, default 1) the network also sees the input mirrored
and its mirrored-back outputs are averaged (:func:`flip_averaged`). The mask is ``probability >= threshold`` after the
post-processing (``segment/postprocess.py``; by default the weights' target's own: ``clean``, an
opening, the largest connected component, holes filled, since the target is one object and small
false detections near the probe would otherwise be the first surface the virtual camera sees; for
the fetal head ``ball``, which also opens away what the network joins to the head through a neck;
for the phantom ``parts``, which keeps its head and body when the mask comes in two pieces);
the probability is set to 0 outside the kept mask's 2-voxel
neighbourhood, so a depth renderer thresholding the probability sees the same surface.

Precision (OpenVINO only): ``f32``, or ``int8``, the quantized IR that ``echofusion quantize``
writes beside the weights (``segment/quantize.py``); ``auto`` takes the IR when it is there and
was made from these very weights (the sha256 it records), else f32.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np

from echofusion.errors import InputError, MissingDependencyError, WeightsError
from echofusion.io.volume import Volume
from echofusion.segment.base import SegmentationResult
from echofusion.segment.postprocess import MODES as POSTPROCESS_MODES
from echofusion.segment.postprocess import default_for, restrict_probability
from echofusion.segment.probability import STRUCTURE_CHANNEL, TARGET_CHANNEL, ProbabilityNet
from echofusion.segment.weights import WeightsInfo, load_network, weights_file

BACKENDS = ("auto", "torch", "openvino")
PRECISIONS = ("auto", "f32", "int8")
# Test-time flips: the network's outputs on mirrored inputs, mirrored back and averaged. Level n
# mirrors every combination of the first n axes of (X, Y, Z): 2**n forward passes. The training
# flips every axis (segment/data.py), so each mirrored input is one the network was trained on.
TTA_AXES = (2, 1, 0)          # X, Y, Z as axes of (Z, Y, X)
TTA_LEVELS = (0, 1, 2, 3)
DEFAULT_FLIPS = 1             # docs/segmentation.md, test-time flips: what each level buys and costs


def flip_sets(level: int) -> list[tuple[int, ...]]:
    """The mirrorings of test-time augmentation ``level`` (0-3) as tuples of (Z, Y, X) axes; the
    first is () (the input itself)."""
    if level not in TTA_LEVELS:
        raise InputError(f"test-time flips must be one of {TTA_LEVELS}, got {level!r}")
    axes = TTA_AXES[:level]
    return [tuple(a for bit, a in enumerate(axes) if mask >> bit & 1) for mask in range(2 ** level)]


def flip_averaged(runner, x: np.ndarray, level: int) -> np.ndarray:
    """The mean of ``runner``'s (K, Z, Y, X) outputs over the mirrorings of ``level`` of the input
    x (1, 1, Z, Y, X), each mirrored back onto x's grid."""
    total = None
    sets = flip_sets(level)
    for axes in sets:
        if not axes:
            out = np.asarray(runner(x), np.float32)
        else:
            xf = np.ascontiguousarray(np.flip(x, tuple(a + 2 for a in axes)))
            out = np.flip(np.asarray(runner(xf), np.float32), tuple(a + 1 for a in axes))
        total = out.copy() if total is None else np.add(total, out, out=total)
    return total / len(sets) if len(sets) > 1 else total


def pad_to_multiple(array: np.ndarray, multiple: int = 8) -> tuple[np.ndarray, tuple[slice, ...]]:
    """Zero-pad a (Z, Y, X) array at the high end of each axis to a multiple of ``multiple``.
    Returns the padded array and the slices that crop it back."""
    pads = [(0, (-n) % multiple) for n in array.shape]
    crop = tuple(slice(0, n) for n in array.shape)
    if not any(p for _, p in pads):
        return array, crop
    return np.pad(array, pads), crop


def prepare_input(volume: Volume, info: WeightsInfo) -> tuple[np.ndarray, tuple[slice, ...], Volume]:
    """The network's input for ``volume``: normalised (on the input grid, where the outside constant
    is still exact), resampled to the weights' ``spacing_mm`` when it differs, zero-padded to the
    network's size multiple. Returns ``(x, crop, work)``: x (1, 1, Z, Y, X) float32, the slices
    that crop the padding off, and the unpadded volume on the network's grid."""
    from echofusion.geometry.resample import resample_to_spacing

    if volume.array.ndim != 3:
        raise InputError(f"expected a 3D volume, got shape {volume.array.shape}")
    work = resample_to_spacing(volume.with_array(info.normalisation.apply(volume.array)), info.spacing_mm)
    padded, crop = pad_to_multiple(work.array, info.network.size_multiple)
    return np.ascontiguousarray(padded[None, None], np.float32), crop, work


def openvino_module():
    """The ``openvino`` module, or :class:`MissingDependencyError` saying how to install it."""
    try:
        import openvino
    except ImportError:
        raise MissingDependencyError("the OpenVINO backend needs openvino: pip install 'echofusion[fast]' "
                                     "(or pip install openvino)") from None
    return openvino


def convert_to_openvino(net):
    """``net`` (a torch module taking (1, 1, Z, Y, X) float32) as an ``openvino.Model`` with a
    dynamic input shape (1, 1, -1, -1, -1)."""
    import torch

    ov = openvino_module()
    with torch.no_grad():
        return ov.convert_model(net.cpu().eval(), example_input=torch.zeros(1, 1, 32, 32, 32),
                                input=[(1, 1, -1, -1, -1)])


class TorchRunner:
    """Runs the torch module on (1, 1, Z, Y, X) float32 arrays; returns its first output, (K, Z, Y, X)
    (for :class:`~echofusion.segment.probability.ProbabilityNet`: the probabilities)."""

    name = "torch"

    def __init__(self, net, device: str = "cpu"):
        import torch

        self.torch = torch
        self.device = torch.device(device)
        self.net = net.to(self.device).eval()

    def __call__(self, x: np.ndarray) -> np.ndarray:
        with self.torch.inference_mode():
            out = self.net(self.torch.from_numpy(x).to(self.device))
        return out[0].float().cpu().numpy()


class OpenVINORunner:
    """The network converted with ``openvino.convert_model`` (or ``model``: an ``openvino.Model``
    read from an IR, e.g. the INT8 one) and compiled for the CPU with an explicit f32 inference
    precision (OpenVINO would otherwise pick bf16 on CPUs that have it; an INT8 model's quantized
    layers stay INT8). One compiled model is cached per input shape. ``name``: "openvino", or
    "openvino-int8" for the quantized model."""

    def __init__(self, net=None, threads: int | None = None, model=None, name: str = "openvino"):
        self.ov = openvino_module()
        self.core = self.ov.Core()
        self.model = model if model is not None else convert_to_openvino(net)
        self.name = name
        self.config = {"INFERENCE_PRECISION_HINT": "f32", "PERFORMANCE_HINT": "LATENCY"}
        if threads:
            self.config["INFERENCE_NUM_THREADS"] = int(threads)
        self._compiled: dict[tuple, object] = {}

    def _compiled_for(self, shape: tuple):
        if shape not in self._compiled:
            model = self.model.clone()
            model.reshape({model.input(0): self.ov.PartialShape(list(shape))})
            self._compiled[shape] = self.core.compile_model(model, "CPU", self.config)
        return self._compiled[shape]

    def __call__(self, x: np.ndarray) -> np.ndarray:
        compiled = self._compiled_for(tuple(x.shape))
        result = compiled(np.ascontiguousarray(x))
        return np.asarray(result[compiled.output(0)])[0]


def make_runner(net, backend: str = "auto", device: str = "cpu", threads: int | None = None,
                precision: str = "auto", weights: str | Path | None = None):
    """A runner for ``backend``: ``torch``, ``openvino``, or ``auto`` (OpenVINO on CPU when
    installed, else torch; torch on CUDA). ``threads``: OpenVINO's inference threads (None: all
    cores; torch's are the process-wide ``torch.set_num_threads``). ``precision``: ``f32``,
    ``int8`` (OpenVINO only: the IR beside ``weights``, the .safetensors file ``net`` came from) or
    ``auto`` (int8 when that IR was made from these weights, else f32)."""
    if backend not in BACKENDS:
        raise InputError(f"unknown backend {backend!r} (choose from {', '.join(BACKENDS)})")
    if precision not in PRECISIONS:
        raise InputError(f"unknown precision {precision!r} (choose from {', '.join(PRECISIONS)})")
    if backend == "torch" or (backend == "auto" and device != "cpu"):
        if precision == "int8":
            raise InputError("precision int8 is OpenVINO's (the quantized IR): use the openvino backend on the CPU")
        return TorchRunner(net, device)
    if backend == "auto" and precision != "int8":
        try:
            openvino_module()
        except MissingDependencyError:
            return TorchRunner(net, device)
    if precision != "f32":
        from echofusion.segment.quantize import find_int8_model

        if weights is None:
            if precision == "int8":
                raise WeightsError("precision int8 needs the weights file its IR was made from")
        else:
            model = find_int8_model(weights, required=precision == "int8")
            if model is not None:
                return OpenVINORunner(threads=threads, model=model, name="openvino-int8")
    return OpenVINORunner(net, threads)


@dataclasses.dataclass
class UNetSegmenter:
    """The tissue discriminator as a :class:`~echofusion.segment.base.Segmenter`.

    ``segment(volume)`` returns the foreground probability (Z, Y, X) float32 and mask (Z, Y, X) uint8
    on the input volume's grid.
    """

    runner: object
    info: WeightsInfo
    threshold: float = 0.5
    postprocess: str | None = None     # segment/postprocess.py: none, largest, clean, parts, ball; None: the
                                       # weights' target's own (postprocess.default_for)
    flips: int = DEFAULT_FLIPS         # test-time flips (TTA_LEVELS): 2**flips forward passes
    is_oracle = False                  # a network's labels (not a dataclass field)

    def __post_init__(self):
        if self.postprocess is None:
            self.postprocess = default_for(self.info.target)

    @property
    def backend(self) -> str:
        return self.runner.name

    def probability(self, volume: Volume) -> np.ndarray:
        """(Z, Y, X) float32 foreground probability on ``volume``'s grid."""
        return self._probabilities(volume)[0]

    def _probabilities(self, volume: Volume) -> tuple[np.ndarray, np.ndarray | None]:
        """The target's probability and, for a network with structures, theirs (both (Z, Y, X)
        float32 on ``volume``'s grid; None without structures)."""
        from echofusion.geometry.resample import resample_onto

        x, crop, work = prepare_input(volume, self.info)
        out = flip_averaged(self.runner, x, self.flips)  # ProbabilityNet: (K, Z, Y, X) probabilities
        probs = [np.ascontiguousarray(out[k][crop], np.float32) for k in range(len(out))]
        if work.array.shape != volume.array.shape or not np.allclose(work.spacing_zyx_mm, volume.spacing_zyx_mm):
            probs = [resample_onto(p, work, volume, "linear").astype(np.float32) for p in probs]
        for p in probs:
            np.clip(p, 0.0, 1.0, out=p)                  # float32 rounding of 1 - p(background)
        return probs[TARGET_CHANNEL], (probs[STRUCTURE_CHANNEL] if len(probs) > 1 else None)

    @property
    def gives_structures(self) -> bool:
        """Whether :meth:`segment` returns the target's internal structures."""
        return self.info.network.has_structures

    def segment(self, volume: Volume, frame_index: int | None = None) -> SegmentationResult:
        prob, structure_prob = self._probabilities(volume)
        if self.postprocess != "none":
            prob, mask = restrict_probability(prob, self.threshold, self.postprocess, volume.spacing_zyx_mm)
        else:
            mask = (prob >= self.threshold).astype(np.uint8)
        structures = None
        if structure_prob is not None:
            structures = ((structure_prob >= 0.5) & (mask > 0)).astype(np.uint8)
        return SegmentationResult(probability=prob, mask=mask, structures=structures,
                                  structure_probability=structure_prob)


def load_segmenter(weights: str | Path | None = None, backend: str = "auto", target: str = "fetal-head",
                   device: str = "cpu", threshold: float = 0.5, postprocess: str | None = None,
                   threads: int | None = None, precision: str = "auto", flips: int | None = None) -> UNetSegmenter:
    """Load a :class:`UNetSegmenter` from ``weights`` (a .safetensors file with its JSON beside it,
    or a training output folder holding ``model.safetensors``); None = the weights shipped in
    ``echofusion/weights/`` for ``target`` (``fetal-head`` or ``phantom``). ``postprocess``: one of
    ``POSTPROCESS_MODES`` (see the module docstring); None: the one for the weights' target
    (``postprocess.default_for``). ``threads``, ``precision``: see
    :func:`make_runner`. ``flips``: test-time flips (:func:`flip_sets`; 0 = none, each level doubles
    the forward passes; None: ``DEFAULT_FLIPS``). ``ECHOFUSION_BACKEND`` and ``ECHOFUSION_PRECISION`` replace an ``auto``
    backend and precision."""
    if postprocess is not None and postprocess not in POSTPROCESS_MODES:
        raise InputError(f"unknown post-processing {postprocess!r} (choose {', '.join(POSTPROCESS_MODES)})")
    flips = DEFAULT_FLIPS if flips is None else flips
    flip_sets(flips)                                     # validates the level
    path = weights_file(weights, target)
    net, info = load_network(path)
    if os.environ.get("ECHOFUSION_BACKEND") and backend == "auto":
        backend = os.environ["ECHOFUSION_BACKEND"]
    if os.environ.get("ECHOFUSION_PRECISION") and precision == "auto":
        precision = os.environ["ECHOFUSION_PRECISION"]
    runner = make_runner(ProbabilityNet(net, info.network.out_channels), backend, device, threads, precision, path)
    return UNetSegmenter(runner=runner, info=info, threshold=threshold, postprocess=postprocess, flips=flips)
