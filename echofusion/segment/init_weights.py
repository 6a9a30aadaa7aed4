"""Starting a training run from other weights (``TrainConfig.init_weights``, ``train --init``).

The weights may come from shipped-format files or another run's checkpoint. Two changes of
architecture are allowed, both starting as the same function as the weights loaded:
- growing a 2-class network to one with the internal structures' class (:func:`grow_output`);
- adding a context branch (``NetworkConfig.context_levels``), whose output starts at zero.
"""

from __future__ import annotations

import json
from pathlib import Path

from echofusion.errors import InputError
from echofusion.segment.checkpoint import CHECKPOINT_META, CHECKPOINT_WEIGHTS, checkpoint_model_tensors
from echofusion.segment.context_unet import missing_context_keys
from echofusion.segment.network import NetworkConfig, Normalisation
from echofusion.segment.weights import WeightsInfo, load_network, load_tensors


def load_init(net, network: NetworkConfig, init_weights: str | Path):
    """Copy the weights ``init_weights`` into ``net``, built from ``network`` (the architectures
    must match, up to what :func:`grow_output` and a zero context branch add): shipped-format
    weights (``.safetensors`` + JSON) or another run's ``checkpoint.safetensors`` (its last state).
    Returns the :class:`~echofusion.segment.weights.WeightsInfo` (for a checkpoint: its network and
    spacing)."""
    path = Path(init_weights)
    if path.name == CHECKPOINT_WEIGHTS and (path.parent / CHECKPOINT_META).is_file():
        recipe = json.loads((path.parent / CHECKPOINT_META).read_text()).get("config", {})
        info = WeightsInfo(network=NetworkConfig.from_json(recipe.get("network", {})), spacing_mm=recipe.get("spacing_mm"),
                           normalisation=Normalisation(), target=recipe.get("target") or "target", training={})
        state = checkpoint_model_tensors(load_tensors(path))
    else:
        init, info = load_network(path)
        state = init.state_dict()
    init_net, new_net = info.network.to_json(), network.to_json()
    adds_context = info.network.context_levels == 0 and network.context_levels > 0
    if adds_context:                    # the branch starts at zero: the same function until it is trained
        init_net["context_levels"] = new_net["context_levels"]
    grows = (info.network.out_channels == 2 and network.has_structures
             and {**init_net, "out_channels": 0} == {**new_net, "out_channels": 0})
    if init_net != new_net and not grows:
        raise InputError(f"--init {init_weights}: its network {init_net} is not the one being trained {new_net}")
    if grows:
        state = grow_output(state, net.state_dict())
    missing = net.load_state_dict(state, strict=not adds_context).missing_keys
    if adds_context and (missing_context_keys(missing) or not missing):
        raise InputError(f"--init {init_weights}: weights without a context branch should miss exactly the "
                         f"branch's tensors, not {missing_context_keys(missing)[:3]}")
    return info


def grow_output(state: dict, target: dict) -> dict:
    """A 2-class network's weights for one with more output classes, such that the old classes'
    logits are unchanged and each new class starts as a copy of the target class (channel 1). The
    tensors that differ in shape are the last layers': where one axis differs it is an output axis
    (a bias, a transposed convolution's (in, out, ...) weight): the new channels copy channel 1;
    where two differ (a convolution's (out, in, ...) weight) the new output channels copy output
    channel 1 and the new input channels get weight 0."""
    grown = {}
    for key, value in state.items():
        want = target[key]
        if tuple(value.shape) == tuple(want.shape):
            grown[key] = value
            continue
        axes = [a for a, (n, m) in enumerate(zip(value.shape, want.shape)) if n != m]
        new = want.clone().zero_()
        old = tuple(slice(0, n) for n in value.shape)
        new[old] = value
        out_axis = axes[0]
        for extra in range(value.shape[out_axis], want.shape[out_axis]):
            dst = list(old)
            dst[out_axis] = extra
            src = list(old)
            src[out_axis] = 1
            new[tuple(dst)] = value[tuple(src)]
        grown[key] = new
    return grown
