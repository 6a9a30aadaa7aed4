"""Transposed convolutions as ordinary convolutions and a voxel shuffle, for the INT8 model.

MONAI's U-Net up-samples with ``ConvTranspose3d`` (kernel 3, stride 2, padding 1, output padding
1). OpenVINO's CPU plugin quantizes ordinary convolutions but runs transposed ones in f32
(``brgconv_avx2_f32`` on this machine's AVX2 CPU), and there they are the slowest layers: 89 of the
212 ms of the INT8 forward pass of a 128^3 volume, 60 ms of it the last one, which writes only 3
channels at the full resolution (OpenVINO's per-layer counters, ``PERF_COUNT``).

A transposed convolution of stride ``s`` is ``s**3`` ordinary convolutions of the input, one per
parity class of the output voxels (the sub-pixel form of Shi et al., CVPR 2016, in 3D): output voxel
``o = s*m + r`` on an axis receives input voxel ``i = m + d`` through kernel tap
``k = r + p - s*d``. :class:`VoxelShuffleConvTranspose` holds those ``s**3`` small kernels as one
convolution of ``s**3 * C_out`` channels over the input (kernel size: the number of offsets ``d``,
2 for kernel 3 / stride 2) and interleaves its channels into the ``s``-times finer grid (a reshape
and a transpose: OpenVINO runs it on INT8 data). The answer is the transposed convolution's to
float rounding, so the weights need no retraining.

:func:`with_voxel_shuffle` returns a copy of a module with every such layer replaced;
``segment/quantize.py`` converts that copy. The f32 OpenVINO model keeps the transposed
convolutions: its shuffles move 4-byte values, and it measured slower in this form (183 against
163 ms per 128^3 forward pass, one run on the 2-core AMD EPYC VM, 2026-12-24), where the INT8
model gains 1.2-1.5x depending on the CPU (``benchmarks/segment.py``, docs/segmentation.md).
"""

from __future__ import annotations

import copy

import torch
import torch.nn.functional as F


def _axis_taps(kernel: int, stride: int, padding: int) -> tuple[int, int, list[list[tuple[int, int]]]]:
    """For one axis: ``(d_min, d_max, taps)``, where ``taps[r]`` lists the ``(d, k)`` pairs by which
    output residue ``r`` (``o = stride*m + r``) reads input ``m + d`` through kernel tap ``k``."""
    taps = [[(d, r + padding - stride * d) for d in range(-kernel, kernel + 1)
             if 0 <= r + padding - stride * d < kernel] for r in range(stride)]
    offsets = [d for residue in taps for d, _ in residue]
    return min(offsets), max(offsets), taps


def supported(layer: torch.nn.Module) -> bool:
    """Whether ``layer`` is a ``ConvTranspose3d`` this module can rewrite: one group, no dilation,
    the same stride, kernel, padding and output padding on every axis, and an output exactly
    ``stride`` times the input (``kernel + output_padding == 2 * padding + stride``, MONAI's
    up-sampling)."""
    if not isinstance(layer, torch.nn.ConvTranspose3d) or layer.groups != 1 or set(layer.dilation) != {1}:
        return False
    params = (layer.kernel_size, layer.stride, layer.padding, layer.output_padding)
    if any(len(set(p)) != 1 for p in params):
        return False
    k, s, p, op = (int(v[0]) for v in params)
    return k + op == 2 * p + s


class VoxelShuffleConvTranspose(torch.nn.Module):
    """The ``ConvTranspose3d`` ``layer`` (see :func:`supported`) as one ``Conv3d`` to
    ``stride**3 * C_out`` channels and a voxel shuffle. Input (B, C_in, Z, Y, X), output
    (B, C_out, s*Z, s*Y, s*X), equal to ``layer``'s to float rounding."""

    def __init__(self, layer: torch.nn.ConvTranspose3d):
        super().__init__()
        if not supported(layer):
            raise ValueError(f"cannot rewrite {layer} as a voxel shuffle")
        k, s, p = int(layer.kernel_size[0]), int(layer.stride[0]), int(layer.padding[0])
        d_min, d_max, taps = _axis_taps(k, s, p)
        size = d_max - d_min + 1
        w = layer.weight.detach()                          # (C_in, C_out, k, k, k)
        c_in, c_out = int(w.shape[0]), int(w.shape[1])
        kernel = torch.zeros((s, s, s, c_out, c_in, size, size, size), dtype=w.dtype)
        for rz in range(s):
            for ry in range(s):
                for rx in range(s):
                    for dz, kz in taps[rz]:
                        for dy, ky in taps[ry]:
                            for dx, kx in taps[rx]:
                                kernel[rz, ry, rx, :, :, dz - d_min, dy - d_min, dx - d_min] = w[:, :, kz, ky, kx].T
        self.stride, self.out_channels = s, c_out
        self.pad = (-d_min, d_max) * 3                     # F.pad's (X lo, X hi, Y lo, Y hi, Z lo, Z hi)
        self.conv = torch.nn.Conv3d(c_in, s ** 3 * c_out, size, bias=layer.bias is not None)
        with torch.no_grad():
            self.conv.weight.copy_(kernel.reshape(s ** 3 * c_out, c_in, size, size, size))
            if layer.bias is not None:
                self.conv.bias.copy_(layer.bias.detach().repeat(s ** 3))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, _, z, y, x_ = x.shape
        s, c = self.stride, self.out_channels
        out = self.conv(F.pad(x, self.pad))                # (B, s*s*s*C, Z, Y, X), channels (rz, ry, rx, c)
        out = out.reshape(b, s, s, s, c, z, y, x_).permute(0, 4, 5, 1, 6, 2, 7, 3)
        return out.reshape(b, c, s * z, s * y, s * x_)


def with_voxel_shuffle(module: torch.nn.Module) -> torch.nn.Module:
    """A deep copy of ``module`` with every supported ``ConvTranspose3d`` replaced by its
    :class:`VoxelShuffleConvTranspose` (the others stay as they are); ``module`` is not changed."""
    out = copy.deepcopy(module)
    _replace(out)
    return out.train(module.training)                  # the new layers in the original's mode too


def _replace(module: torch.nn.Module) -> None:
    for name, child in module.named_children():
        if supported(child):
            setattr(module, name, VoxelShuffleConvTranspose(child))
        else:
            _replace(child)
