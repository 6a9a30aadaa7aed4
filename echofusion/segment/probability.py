"""The network's output as probabilities, computed inside the network (torch, or OpenVINO's graph).

:class:`ProbabilityNet` wraps the U-Net: softmax over the classes, then (B, K, Z, Y, X) float32
probabilities with channel 0 the target's (every class but the background: 1 - p(background)) and,
for a network with internal structures (``out_channels = 3``), channel 1 theirs (p(structures)).
Converted with the network, OpenVINO computes the softmax in its threads: on a 128^3 volume the
same sums in NumPy took about 100 ms of a 330 ms segmentation (measured, ``docs/performance.md``).
"""

from __future__ import annotations

import torch

from echofusion.segment.network import STRUCTURE_CLASS

TARGET_CHANNEL, STRUCTURE_CHANNEL = 0, 1     # the channels of ProbabilityNet's output


class ProbabilityNet(torch.nn.Module):
    """``net`` (logits (B, C, Z, Y, X), channel 0 the background) followed by the probabilities of
    the module docstring; ``classes``: C (None: ``net.out_channels``, as MONAI's networks have it);
    C = 2 gives one channel, C = 3 two."""

    def __init__(self, net: torch.nn.Module, classes: int | None = None):
        super().__init__()
        self.net = net
        self.structures = (classes if classes is not None else int(net.out_channels)) > STRUCTURE_CLASS

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        p = torch.softmax(self.net(x).float(), dim=1)
        target = 1.0 - p[:, :1]
        if not self.structures:
            return target
        return torch.cat([target, p[:, STRUCTURE_CLASS:STRUCTURE_CLASS + 1]], dim=1)
