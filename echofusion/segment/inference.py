"""Whole-volume inference of the tissue discriminator: torch, or OpenVINO as the fast CPU path.

A volume is normalised (``segment/intensity.py``), resampled to the spacing the network was
trained at (when it differs), zero-padded to a multiple of 8 on each axis, run through the network
in one piece (:class:`~echofusion.segment.probability.ProbabilityNet`: the softmax inside the
network), and the target's probability (and the structures') is cropped and resampled back to the
input grid. The mask is ``probability >= threshold`` after the
post-processing (``segment/postprocess.py``; by default its largest connected component: the
target is one object, and small false detections near the probe would otherwise be the first
surface the virtual camera sees); the probability is set to 0 outside the kept mask's 2-voxel
neighbourhood, so a depth renderer thresholding the probability sees the same surface.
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
from echofusion.segment.postprocess import restrict_probability
from echofusion.segment.probability import STRUCTURE_CHANNEL, TARGET_CHANNEL, ProbabilityNet
from echofusion.segment.weights import WeightsInfo, load_network, shipped_weights

BACKENDS = ("auto", "torch", "openvino")


def pad_to_multiple(array: np.ndarray, multiple: int = 8) -> tuple[np.ndarray, tuple[slice, ...]]:
    """Zero-pad a (Z, Y, X) array at the high end of each axis to a multiple of ``multiple``.
    Returns the padded array and the slices that crop it back."""
    pads = [(0, (-n) % multiple) for n in array.shape]
    crop = tuple(slice(0, n) for n in array.shape)
    if not any(p for _, p in pads):
        return array, crop
    return np.pad(array, pads), crop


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
    """The same network converted with ``openvino.convert_model`` and compiled for the CPU with an
    explicit f32 inference precision (OpenVINO would otherwise pick bf16 on CPUs that have it).
    One compiled model is cached per input shape."""

    name = "openvino"

    def __init__(self, net, threads: int | None = None):
        try:
            import openvino as ov
        except ImportError:
            raise MissingDependencyError("the OpenVINO backend needs openvino: pip install 'echofusion[fast]' "
                                         "(or pip install openvino)") from None
        import torch

        self.ov = ov
        self.core = ov.Core()
        net = net.cpu().eval()
        with torch.no_grad():
            self.model = ov.convert_model(net, example_input=torch.zeros(1, 1, 32, 32, 32),
                                          input=[(1, 1, -1, -1, -1)])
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


def make_runner(net, backend: str = "auto", device: str = "cpu", threads: int | None = None):
    """A runner for ``backend``: ``torch``, ``openvino``, or ``auto`` (OpenVINO on CPU when
    installed, else torch; torch on CUDA). ``threads``: OpenVINO's inference threads (None: all
    cores; torch's are the process-wide ``torch.set_num_threads``)."""
    if backend not in BACKENDS:
        raise InputError(f"unknown backend {backend!r} (choose from {', '.join(BACKENDS)})")
    if backend == "torch" or (backend == "auto" and device != "cpu"):
        return TorchRunner(net, device)
    if backend == "auto":
        try:
            return OpenVINORunner(net, threads)
        except MissingDependencyError:
            return TorchRunner(net, device)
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
    postprocess: str = "largest"       # segment/postprocess.py: none, largest, clean
    is_oracle = False                  # a network's labels (not a dataclass field)

    @property
    def backend(self) -> str:
        return self.runner.name

    def probability(self, volume: Volume) -> np.ndarray:
        """(Z, Y, X) float32 foreground probability on ``volume``'s grid."""
        return self._probabilities(volume)[0]

    def _probabilities(self, volume: Volume) -> tuple[np.ndarray, np.ndarray | None]:
        """The target's probability and, for a network with structures, theirs (both (Z, Y, X)
        float32 on ``volume``'s grid; None without structures)."""
        from echofusion.geometry.resample import resample_onto, resample_to_spacing

        if volume.array.ndim != 3:
            raise InputError(f"expected a 3D volume, got shape {volume.array.shape}")
        spacing = self.info.spacing_mm
        # normalise on the input grid (the outside constant is still exact there), then resample
        work = resample_to_spacing(volume.with_array(self.info.normalisation.apply(volume.array)), spacing)
        x = work.array
        padded, crop = pad_to_multiple(x, self.info.network.size_multiple)
        out = self.runner(padded[None, None])          # ProbabilityNet: (K, Z, Y, X) probabilities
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
            prob, mask = restrict_probability(prob, self.threshold, self.postprocess)
        else:
            mask = (prob >= self.threshold).astype(np.uint8)
        structures = None
        if structure_prob is not None:
            structures = ((structure_prob >= 0.5) & (mask > 0)).astype(np.uint8)
        return SegmentationResult(probability=prob, mask=mask, structures=structures)


def load_segmenter(weights: str | Path | None = None, backend: str = "auto", target: str = "fetal-head",
                   device: str = "cpu", threshold: float = 0.5, postprocess: str = "largest",
                   threads: int | None = None) -> UNetSegmenter:
    """Load a :class:`UNetSegmenter` from ``weights`` (a .safetensors file with its JSON beside it,
    or a training output folder holding ``model.safetensors``); None = the weights shipped in
    ``echofusion/weights/`` for ``target`` (``fetal-head`` or ``phantom``). ``postprocess``: one of
    ``POSTPROCESS_MODES`` (see the module docstring). ``threads``: see :func:`make_runner`."""
    if postprocess not in POSTPROCESS_MODES:
        raise InputError(f"unknown post-processing {postprocess!r} (choose {', '.join(POSTPROCESS_MODES)})")
    if weights is None:
        path = shipped_weights(target)
    else:
        path = Path(weights)
        if path.is_dir():
            path = path / "model.safetensors"
        if not path.is_file():
            raise WeightsError(f"no such weights file: {path}")
    net, info = load_network(path)
    if os.environ.get("ECHOFUSION_BACKEND") and backend == "auto":
        backend = os.environ["ECHOFUSION_BACKEND"]
    return UNetSegmenter(runner=make_runner(ProbabilityNet(net, info.network.out_channels), backend, device, threads), info=info, threshold=threshold,
                         postprocess=postprocess)
