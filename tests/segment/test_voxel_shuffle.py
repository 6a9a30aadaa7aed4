"""Transposed convolutions rewritten as convolutions and voxel shuffles (``segment/voxel_shuffle.py``):
the same answer as the layer itself, only where the rewrite applies, and on a whole U-Net."""

import numpy as np
import pytest
import torch

from echofusion.segment.network import NetworkConfig, build_network
from echofusion.segment.probability import ProbabilityNet
from echofusion.segment.voxel_shuffle import VoxelShuffleConvTranspose, supported, with_voxel_shuffle


@pytest.mark.parametrize("kernel, stride, padding, output_padding", [
    (3, 2, 1, 1),        # MONAI's up-sampling (up_kernel_size 3, stride 2)
    (2, 2, 0, 0),
    (4, 2, 1, 0),
    (5, 2, 2, 1),
    (3, 3, 0, 0),
    (3, 1, 1, 0),        # stride 1: an ordinary convolution with the kernel flipped
])
@pytest.mark.parametrize("bias", [True, False])
def test_the_rewritten_layer_gives_the_transposed_convolutions_answer(kernel, stride, padding, output_padding, bias):
    torch.manual_seed(kernel * 10 + stride)
    layer = torch.nn.ConvTranspose3d(5, 4, kernel, stride=stride, padding=padding,
                                     output_padding=output_padding, bias=bias)
    x = torch.randn(2, 5, 6, 7, 5)                 # unequal sides: the axes are not mixed up
    with torch.no_grad():
        expected = layer(x)
        got = VoxelShuffleConvTranspose(layer)(x)
    assert got.shape == expected.shape == (2, 4, 6 * stride, 7 * stride, 5 * stride)
    assert float((got - expected).abs().max()) < 1e-5 * float(expected.abs().max())


def test_layers_whose_output_is_not_stride_times_the_input_are_left_alone():
    assert supported(torch.nn.ConvTranspose3d(2, 2, 3, stride=2, padding=1, output_padding=1))
    assert not supported(torch.nn.ConvTranspose3d(2, 2, 3, stride=2, padding=1))          # 2n - 1 voxels
    assert not supported(torch.nn.ConvTranspose3d(2, 2, 3, stride=2, padding=1, output_padding=1, groups=2))
    assert not supported(torch.nn.ConvTranspose3d(2, 2, (3, 3, 1), stride=2, padding=(1, 1, 0), output_padding=1))
    assert not supported(torch.nn.Conv3d(2, 2, 3))
    with pytest.raises(ValueError):
        VoxelShuffleConvTranspose(torch.nn.ConvTranspose3d(2, 2, 3, stride=2, padding=1))


def test_a_whole_unet_gives_the_same_probabilities_and_stays_untouched():
    torch.manual_seed(0)
    net = ProbabilityNet(build_network(NetworkConfig(channels=(4, 8, 16), strides=(2, 2), out_channels=3))).eval()
    for module in net.modules():                   # batch-norm statistics that are not the identity
        if isinstance(module, torch.nn.BatchNorm3d):
            module.running_mean.uniform_(-0.2, 0.2)
            module.running_var.uniform_(0.5, 2.0)
    rewritten = with_voxel_shuffle(net)
    transposed = [m for m in net.modules() if isinstance(m, torch.nn.ConvTranspose3d)]
    assert len(transposed) == 2                    # the original keeps its layers
    assert not any(isinstance(m, torch.nn.ConvTranspose3d) for m in rewritten.modules())
    assert sum(isinstance(m, VoxelShuffleConvTranspose) for m in rewritten.modules()) == 2
    assert not rewritten.training
    x = torch.from_numpy(np.random.default_rng(1).random((1, 1, 24, 16, 32), dtype=np.float32))
    with torch.no_grad():
        expected, got = net(x), rewritten(x)
    assert got.shape == expected.shape == (1, 2, 24, 16, 32)       # the head's and the structures' probability
    assert float((got - expected).abs().max()) < 1e-5
