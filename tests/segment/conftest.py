"""Fixtures of the segmentation tests: a small random network with calibrated batch norms, and its weights file."""

import numpy as np
import pytest
import torch

from echofusion.segment.network import build_network
from echofusion.segment.weights import WeightsInfo, save_weights

from segment_synthetic import ellipsoid_frame


@pytest.fixture(scope="module")
def calibrated_net():
    """A random network whose batch-norm statistics were set on real-looking inputs (so its output
    varies over the volume rather than sitting at one value)."""
    torch.manual_seed(3)
    net = build_network()
    rng = np.random.default_rng(0)
    net.train()
    with torch.no_grad():
        for _ in range(3):
            image, _ = ellipsoid_frame(rng, 48)
            net(torch.from_numpy(image[None, None] / 255.0).float())
    return net.eval()


@pytest.fixture(scope="module")
def weights_file(calibrated_net, tmp_path_factory):
    return save_weights(tmp_path_factory.mktemp("w") / "net.safetensors", calibrated_net.state_dict(), WeightsInfo())
