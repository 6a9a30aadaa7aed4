"""The residual 3D U-Net is the paper's: feature maps, residual units, ReLU, BN, strided convs,
concatenation skips, zero padding, two classes; weights load from safetensors only."""

import json
import pickle

import numpy as np
import pytest
import torch
from torch import nn

from echofusion.errors import WeightsError
from echofusion.segment.network import (NetworkConfig, Normalisation, build_network, count_parameters,
                                        receptive_field_voxels)
from echofusion.segment.weights import WeightsInfo, load_network, load_tensors, save_weights


@pytest.fixture(scope="module")
def net():
    torch.manual_seed(0)
    return build_network()


def _modules(net, kind):
    return [m for m in net.modules() if isinstance(m, kind)]


def test_encoder_feature_maps_and_strided_downsampling(net):
    convs = _modules(net, nn.Conv3d)
    # The first conv of each encoder level: out channels 16, 32, 64 with stride 2; the bottom 128 at stride 1.
    strided = [c for c in convs if c.stride == (2, 2, 2) and c.kernel_size == (3, 3, 3)]
    assert sorted({c.out_channels for c in strided}) == [16, 32, 64]
    assert max(c.out_channels for c in convs) == 128
    assert not _modules(net, nn.MaxPool3d) and not _modules(net, nn.AvgPool3d)   # down-sampling by stride only
    # 3D kernels everywhere, zero padding ('zeros') everywhere
    for c in convs + _modules(net, nn.ConvTranspose3d):
        assert len(c.kernel_size) == 3
        assert c.padding_mode == "zeros"


def test_residual_units_of_two_convolutions(net):
    from monai.networks.blocks import ResidualUnit

    units = _modules(net, ResidualUnit)
    encoder = [u for u in units if len(list(u.conv.children())) == 2]
    assert len(encoder) == 4                                  # 3 down levels + bottom, each 2 convs
    for u in encoder:
        assert isinstance(u.residual, nn.Conv3d)              # projection shortcut (channels/stride change)
    # A residual unit's output is its conv path plus its shortcut
    u = encoder[1].eval()
    x = torch.randn(1, u.conv[0].conv.in_channels, 8, 8, 8)
    with torch.no_grad():
        assert torch.allclose(u(x), u.conv(x) + u.residual(x), atol=1e-6)


def test_relu_not_prelu_and_batch_norm(net):
    assert _modules(net, nn.ReLU)
    assert not _modules(net, nn.PReLU)
    assert len(_modules(net, nn.BatchNorm3d)) >= 10
    assert not _modules(net, nn.InstanceNorm3d)


def test_concatenation_skips_and_two_classes(net):
    from monai.networks.layers import SkipConnection

    skips = _modules(net, SkipConnection)
    assert len(skips) == 3 and all(s.mode == "cat" for s in skips)
    # The decoder's transposed convs take the concatenated channels (e.g. 128 + 64 = 192)
    ins = sorted(c.in_channels for c in _modules(net, nn.ConvTranspose3d))
    assert ins == [32, 64, 192]
    net.eval()
    with torch.no_grad():
        out = net(torch.zeros(1, 1, 32, 40, 48))
    assert out.shape == (1, 2, 32, 40, 48)


def test_parameter_count(net):
    assert count_parameters(net) == pytest.approx(1.19e6, rel=0.01)


def test_config_round_trip():
    c = NetworkConfig()
    assert NetworkConfig.from_json(json.loads(json.dumps(c.to_json()))) == c
    n = Normalisation()
    assert np.allclose(n.apply(np.array([0, 255], np.uint8)), [0.0, 1.0])


def test_safetensors_round_trip_gives_identical_output(tmp_path, net):
    info = WeightsInfo(spacing_mm=1.0, training={"seeds": [1, 2]})
    path = save_weights(tmp_path / "w.safetensors", net.state_dict(), info)
    assert (tmp_path / "w.json").is_file()
    loaded, info2 = load_network(path)
    assert info2.training["seeds"] == [1, 2] and info2.network == NetworkConfig()
    x = torch.randn(1, 1, 16, 16, 16)
    net.eval()
    with torch.no_grad():
        assert torch.allclose(net(x), loaded(x), atol=1e-6)


def test_pickle_files_are_refused(tmp_path, net):
    bad = tmp_path / "evil.safetensors"
    torch.save(net.state_dict(), bad)                # torch.save: a zip of pickles
    with pytest.raises(WeightsError, match="pickle"):
        load_tensors(bad)
    raw = tmp_path / "raw.safetensors"
    raw.write_bytes(pickle.dumps({"a": 1}, protocol=4))
    with pytest.raises(WeightsError, match="pickle"):
        load_tensors(raw)
    junk = tmp_path / "junk.safetensors"
    junk.write_bytes(b"not a tensor file at all")
    with pytest.raises(WeightsError):
        load_tensors(junk)


def test_mismatched_weights_are_refused(tmp_path):
    small = build_network(NetworkConfig(channels=(8, 16, 32, 64)))
    path = save_weights(tmp_path / "s.safetensors", small.state_dict(), WeightsInfo())   # config says 16..128
    with pytest.raises(WeightsError, match="does not match"):
        load_network(path)


def test_the_context_branch_starts_as_the_network_without_it_and_sees_the_whole_volume():
    """``context_levels = 1``: weights without the branch load into it (only the branch's tensors
    missing) and give the same output; the total stride doubles; once its projection is not zero, an
    output voxel depends on input beyond the paper's 91-voxel receptive field."""
    from echofusion.segment.context_unet import missing_context_keys

    torch.manual_seed(0)
    plain = build_network(NetworkConfig(channels=(4, 8, 16, 32), out_channels=3)).eval()
    config = NetworkConfig(channels=(4, 8, 16, 32), out_channels=3, context_levels=1)
    assert config.size_multiple == 16 and NetworkConfig.from_json(config.to_json()) == config
    context = build_network(config).eval()
    missing = context.load_state_dict(plain.state_dict(), strict=False).missing_keys
    assert missing and not missing_context_keys(missing)
    x = torch.randn(1, 1, 32, 32, 32)
    with torch.no_grad():
        assert torch.equal(plain(x), context(x))

    for p in context.parameters():                              # a trained projection is not zero
        if p.dim() == 5 and p.shape[2:] == (1, 1, 1) and p.shape[0] == p.shape[1] == 32:
            nn.init.normal_(p)
    assert receptive_field_voxels(plain, 128) == 91 and receptive_field_voxels(context, 128) == 128
    with pytest.raises(Exception, match="residual units"):
        build_network(NetworkConfig(channels=(4, 8, 16, 32), num_res_units=0, context_levels=1))
