"""The tissue discriminator: MONAI's residual 3D U-Net configured as the paper describes.

Feature maps [16, 32, 64, 128], down-sampling by strided convolution (strides 2, 2, 2), skip
connections by concatenation, every convolution augmented by a residual unit of two convolutions,
batch normalisation, ReLU (not MONAI's default PReLU), zero padding, two output classes
(channel 0 = background, channel 1 = target). With ``out_channels = 3`` a third class, channel 2
(:data:`STRUCTURE_CLASS`), marks the target's internal structures (the simulator's
``structure_label``); the target is then channels 1 and 2 together. Input (B, 1, Z, Y, X) float32,
intensities normalised as :class:`Normalisation` says; output (B, C, Z, Y, X) logits. Spatial sizes
must be multiples of :attr:`NetworkConfig.size_multiple` (8 for the paper's network).

``context_levels`` > 0 adds a context branch beside the U-Net's bottom layer
(:class:`echofusion.segment.context_unet.ContextUNet`): the bottom's input is down-sampled
``context_levels`` more times (MONAI residual units of stride 2), passed through one more residual
unit, projected to the bottom's channels by a 1x1x1 convolution and up-sampled back (trilinear),
then added to the bottom's output. The paper's network sees 91 voxels around each voxel; one
context level lets every voxel of a 128^3 volume see all of it (a fetal head is 74-104 mm across).
The projection starts at zero, so weights trained without the branch load into it
(:func:`echofusion.segment.context_unet.missing_context_keys`) and give the same output until it
is trained.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.config import Limit, between, overlay
from echofusion.errors import ConfigError
from echofusion.segment.intensity import Normalisation  # noqa: F401  (part of the weights' description)


STRUCTURE_CLASS = 2     # the output channel of the target's internal structures (out_channels = 3)


@dataclasses.dataclass
class NetworkConfig:
    """Architecture of the residual 3D U-Net (paper defaults)."""

    channels: tuple[int, ...] = (16, 32, 64, 128)
    strides: tuple[int, ...] = (2, 2, 2)
    num_res_units: int = 2
    kernel_size: int = 3
    up_kernel_size: int = 3
    act: str = "RELU"
    norm: str = "BATCH"
    in_channels: int = 1
    out_channels: int = 2
    dropout: float = 0.0
    context_levels: int = 0             # extra down-sampling levels of the context branch (0: none, the paper)

    LIMITS = {"channels": between(1, 4096), "strides": between(1, 8), "num_res_units": between(0, 16),
              "kernel_size": between(1, 15), "up_kernel_size": between(1, 15), "in_channels": between(1, 64),
              "out_channels": between(1, 64), "dropout": Limit(0.0, 1.0), "context_levels": between(0, 4)}

    @property
    def has_structures(self) -> bool:
        """The network also segments the target's internal structures (channel ``STRUCTURE_CLASS``)."""
        return self.out_channels > STRUCTURE_CLASS

    @property
    def size_multiple(self) -> int:
        """Spatial sizes the network takes without cropping: a multiple of the total stride."""
        return int(np.prod(self.strides)) * 2 ** self.context_levels

    def to_json(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in dataclasses.asdict(self).items()}

    @classmethod
    def from_json(cls, d: dict, where: str = "network") -> "NetworkConfig":
        """From a JSON object; values are checked against the declared types and limits (ConfigError)."""
        known = {f.name for f in dataclasses.fields(cls)}
        return overlay(cls(), {k: v for k, v in d.items() if k in known} if isinstance(d, dict) else d, where)


def build_network(config: NetworkConfig | None = None):
    """A ``monai.networks.nets.UNet`` (torch module; its subclass ``ContextUNet``) built from ``config``.

    MONAI's convolutions pad with zeros (``padding_mode='zeros'``), which is the paper's zero padding.
    """
    config = config or NetworkConfig()
    if config.context_levels and config.num_res_units < 1:
        raise ConfigError("network.context_levels needs residual units (num_res_units >= 1)")
    from echofusion.segment.context_unet import ContextUNet

    return ContextUNet(spatial_dims=3, in_channels=config.in_channels, out_channels=config.out_channels,
                       channels=tuple(config.channels), strides=tuple(config.strides),
                       kernel_size=config.kernel_size, up_kernel_size=config.up_kernel_size,
                       num_res_units=config.num_res_units, act=config.act, norm=config.norm,
                       dropout=config.dropout, context_levels=config.context_levels)


def receptive_field_voxels(net, size: int) -> int:
    """Extent along x (voxels) of a random (1, 1, size, size, size) input that reaches the central
    output voxel of ``net`` (its channel 1), measured by one backward pass. ``size``: a multiple of
    the network's :attr:`NetworkConfig.size_multiple`, large enough not to clip the field."""
    import torch

    x = torch.randn(1, 1, size, size, size, generator=torch.Generator().manual_seed(0), requires_grad=True)
    net(x)[0, 1, size // 2, size // 2, size // 2].backward()
    reach = np.nonzero(x.grad[0, 0].abs().sum(dim=(0, 1)).numpy() > 0)[0]
    return int(reach.max() - reach.min() + 1)


def count_parameters(module) -> int:
    return int(sum(p.numel() for p in module.parameters()))
