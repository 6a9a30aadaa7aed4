"""The U-Net with a context branch beside its bottom layer (``NetworkConfig.context_levels``).

The branch (see :mod:`echofusion.segment.network`): the bottom layer's input down-sampled
``context_levels`` more times by MONAI residual units of stride 2, one more residual unit, a 1x1x1
projection to the bottom's output channels that starts at zero, and a trilinear up-sampling back to
the bottom's grid, added to the bottom's output. Built from MONAI's own layers
(``UNet._get_down_layer``), so it has the network's kernel size, activation and normalisation.
"""

from __future__ import annotations

import torch.nn as nn
from monai.networks.nets import UNet


class _BottomWithContext(nn.Module):
    """MONAI's bottom residual unit (its ``conv`` and ``residual`` kept under the same names, so the
    state-dict keys are those of the network without context) plus the context branch's output."""

    def __init__(self, unit: nn.Module, context: nn.Module):
        super().__init__()
        self.conv, self.residual, self.context = unit.conv, unit.residual, context

    def forward(self, x):
        return self.conv(x) + self.residual(x) + self.context(x)


class ContextUNet(UNet):
    """``monai.networks.nets.UNet`` with the context branch of ``context_levels`` levels beside its
    bottom layer (module docstring); with 0 it is MONAI's UNet unchanged."""

    def __init__(self, *args, context_levels: int = 0, **kwargs):
        self.__dict__["context_levels"] = int(context_levels)     # read by _get_bottom_layer during UNet.__init__
        super().__init__(*args, **kwargs)

    def _get_bottom_layer(self, in_channels: int, out_channels: int) -> nn.Module:
        unit = super()._get_bottom_layer(in_channels, out_channels)
        if not self.context_levels:
            return unit
        layers, channels = [], in_channels
        for _ in range(self.context_levels):
            layers.append(self._get_down_layer(channels, out_channels, 2, False))
            channels = out_channels
        layers.append(self._get_down_layer(out_channels, out_channels, 1, False))
        projection = nn.Conv3d(out_channels, out_channels, kernel_size=1)
        nn.init.zeros_(projection.weight)
        nn.init.zeros_(projection.bias)
        layers += [projection, nn.Upsample(scale_factor=2 ** self.context_levels, mode="trilinear", align_corners=False)]
        return _BottomWithContext(unit, nn.Sequential(*layers))


def is_context_key(name: str) -> bool:
    """Whether the state-dict key or parameter name ``name`` belongs to the context branch."""
    return ".context." in name


def missing_context_keys(missing: list[str]) -> list[str]:
    """Of the state-dict keys ``missing`` when loading weights without a context branch, those that
    are not the branch's (``load_state_dict(strict=False)``): they must be none."""
    return [k for k in missing if not is_context_key(k)]
