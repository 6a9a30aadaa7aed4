"""A training output folder's checkpoint (``checkpoint.safetensors`` + ``checkpoint.json``: the
network, the optimizer's state and the step, no pickle) and its snapshots (``snapshots/``: the
weights of every validation, ``echofusion train --snapshots``)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import torch

from echofusion.errors import InputError
from echofusion.io.atomic import write_text
from echofusion.segment.weights import load_tensors, save_tensors


CHECKPOINT_WEIGHTS, CHECKPOINT_META = "checkpoint.safetensors", "checkpoint.json"   # in a training output folder


def optimizer_to_tensors(optimizer) -> tuple[dict, dict]:
    """An optimizer's state as (tensors for safetensors, JSON-able rest)."""
    state = optimizer.state_dict()
    tensors, scalars = {}, {}
    for idx, per_param in state["state"].items():
        for key, value in per_param.items():
            if hasattr(value, "shape"):
                tensors[f"optim.{idx}.{key}"] = value
            else:
                scalars[f"{idx}.{key}"] = value
    return tensors, {"param_groups": state["param_groups"], "scalars": scalars}


def optimizer_from_tensors(optimizer, tensors: dict, rest: dict) -> None:
    state: dict[int, dict[str, Any]] = {}
    for name, value in tensors.items():
        if name.startswith("optim."):
            _, idx, key = name.split(".", 2)
            state.setdefault(int(idx), {})[key] = value
    for name, value in rest.get("scalars", {}).items():
        idx, key = name.split(".", 1)
        state.setdefault(int(idx), {})[key] = value
    optimizer.load_state_dict({"state": state, "param_groups": rest["param_groups"]})


def save_checkpoint(out: Path, net, optimizer, meta: dict) -> None:
    tensors = {f"model.{k}": v for k, v in net.state_dict().items()}
    opt_tensors, opt_rest = optimizer_to_tensors(optimizer)
    tensors.update(opt_tensors)
    save_tensors(out / CHECKPOINT_WEIGHTS, tensors)
    write_text(out / CHECKPOINT_META, json.dumps({**meta, "optimizer": opt_rest}, indent=1))


SNAPSHOTS = "snapshots"


def snapshot_path(out: str | Path, step: int) -> Path:
    """The weights file of the validation at ``step`` in training output ``out`` (``snapshots=True``)."""
    return Path(out) / SNAPSHOTS / f"step_{step:06d}.safetensors"


def checkpoint_model_tensors(tensors: dict) -> dict:
    """The network's state dict inside a checkpoint's tensors (their ``model.`` entries)."""
    return {k[len("model."):]: v for k, v in tensors.items() if k.startswith("model.")}


def load_checkpoint(out: Path, net, optimizer) -> dict:
    meta_path = out / CHECKPOINT_META
    if not meta_path.is_file():
        raise InputError(f"nothing to resume: {meta_path} does not exist")
    meta = json.loads(meta_path.read_text())
    tensors = load_tensors(out / CHECKPOINT_WEIGHTS)
    net.load_state_dict(checkpoint_model_tensors(tensors))
    optimizer_from_tensors(optimizer, tensors, meta["optimizer"])
    return meta


def weights_digest(state_dict: dict) -> str:
    """SHA-256 of a state dict's tensors (names, dtypes, shapes and bytes, in name order): equal on
    every rank of a data-parallel run whose ranks hold the same weights."""
    h = hashlib.sha256()
    for name in sorted(state_dict):
        t = state_dict[name].detach().cpu().contiguous()
        h.update(f"{name}:{t.dtype}:{tuple(t.shape)}".encode())
        h.update(t.reshape(-1).view(torch.uint8).numpy().tobytes())
    return h.hexdigest()
