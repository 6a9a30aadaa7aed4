"""Training of the tissue discriminator with the paper's recipe (``echofusion train DATA OUT``).

Defaults (:class:`TrainConfig`): 64^3 patches centred with equal probability on target and
background voxels, cross-entropy, Adam lr 1e-3 with L2 regularisation (weight decay), additive
Gaussian noise sigma 0.02 and random flips on each axis; train/validation split by sequence; weak
labels for training, full labels for validation (Dice of whole-volume predictions).

OUT receives ``model.safetensors`` + ``model.json`` (the weights with the best validation Dice, in
the shipped format; with ``snapshots=True`` also every validation's weights in ``OUT/snapshots/``),
``checkpoint.safetensors`` + ``checkpoint.json`` (last state: model, optimizer,
step; ``resume=True`` continues from it) and ``train_log.jsonl`` (one JSON record per log/validation).
Runs on the CPU by default, CUDA when present (``device="auto"``), and data-parallel under
``torchrun`` when ``WORLD_SIZE`` > 1 (rank 0 validates and writes).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from echofusion.config import FRACTION, NON_NEGATIVE, POSITIVE, Limit, between, check, one_of, to_dict
from echofusion.errors import InputError
from echofusion.segment.boundary_loss import BoundaryLoss
from echofusion.segment.checkpoint import (CHECKPOINT_META, load_checkpoint,
                                           save_checkpoint, snapshot_path, weights_digest)
from echofusion.segment.init_weights import load_init
from echofusion.segment.network import STRUCTURE_CLASS, NetworkConfig, Normalisation
from echofusion.segment.postprocess import MODES as POSTPROCESS_MODES
from echofusion.segment.postprocess import default_for
from echofusion.segment.validation import evaluate_frames, validation_score


@dataclasses.dataclass
class TrainConfig:
    """The training recipe (paper defaults) and the run's budget."""

    patch_size: int = 64
    batch_size: int = 2
    learning_rate: float = 1e-3
    lr_schedule: str = "constant"       # "constant" (the paper) or "cosine": decay to min_lr_fraction * lr
    min_lr_fraction: float = 0.05       # over the run's budget (max_steps or max_minutes, whichever ends first)
    context_lr_factor: float = 1.0      # the context branch's learning rate (network.context_levels) as a multiple
                                        # of the schedule's: it starts from zero when fine-tuning older weights
    init_weights: str | None = None     # start from these weights (.safetensors + JSON) instead of random ones
    weight_decay: float = 1e-5          # the paper's L2 regularisation (its value is not given)
    noise_std: float = 0.02
    flip_prob: float = 0.5
    scale_range: float = 0.12           # "domain" augmentation: scaling by up to this fraction per axis ...
    affine_prob: float = 0.3            # ... with random rotation, on this fraction of the patches
    pos: float = 1.0                    # relative frequency of patch centres on target voxels
    neg: float = 1.0                    # ... and on background voxels
    labels: str = "weak"                # "weak" or "full" training labels; validation always on full
    val_fraction: float = 0.2
    max_steps: int = 20000
    max_minutes: float | None = None
    val_every: int = 250
    max_empty_foreground: float = 0.01  # a validation whose frames without the target show more predicted
                                        # foreground (fraction of the volume) is not kept as the best weights
    val_postprocess: str | None = None  # the validation masks' post-processing (postprocess.MODES; None: the
                                        # target's own, as inference applies it; "none": the raw threshold)
    snapshots: bool = False             # also write every validation's weights as OUT/snapshots/step_NNNNNN.*
                                        # (to choose the kept weights by another measure, e.g. held-out tracking)
    log_every: int = 20
    checkpoint_every: int = 100
    seed: int = 0
    spacing_mm: float | None = None     # None: the data's own (isotropic) spacing
    device: str = "auto"                # "auto" (CUDA when present), "cpu", "cuda"
    max_frames_per_sequence: int | None = None
    target: str | None = None           # None: the sequences' own target name
    normalisation: str = "percentile"   # "percentile" (any encoding, segment/intensity.py) or "linear" (grey / 255)
    augmentation: str = "domain"        # "paper" (noise + flips) or "domain" (MONAI intensity + spatial, data.py)
    structure_weight: float = 2.0       # cross-entropy weight of the internal-structure class (network.out_channels 3)
    loss: str = "ce"                    # "ce" (the paper's cross-entropy) or "dice_ce" (MONAI's DiceCELoss: the
                                        # weighted cross-entropy plus a soft Dice over the foreground classes)
    dice_weight: float = 1.0            # the Dice term's weight in "dice_ce"
    boundary_weight: float = 0.0        # "dice_ce" plus this times the structures' boundary loss (Kervadec:
                                        # probability times signed distance to the true boundary, boundary_loss.py)
    target_boundary_weight: float = 0.0  # "dice_ce" plus this times the whole target's boundary loss (the head
                                        # with its structures: its outline, which the tracker aligns)
    structure_patches: float = 0.0      # relative frequency of patch centres on internal-structure voxels
                                        # (3 classes; 0: centres on target/background only, by pos and neg)
    network: NetworkConfig = dataclasses.field(default_factory=NetworkConfig)

    LIMITS = {"patch_size": between(8, 512), "batch_size": between(1, 4096), "learning_rate": Limit(0.0, 10.0, True),
              "lr_schedule": one_of("constant", "cosine"), "min_lr_fraction": FRACTION, "weight_decay": NON_NEGATIVE,
              "context_lr_factor": Limit(0.0, 1000.0, True), "scale_range": Limit(0.0, 0.9), "affine_prob": FRACTION,
              "noise_std": NON_NEGATIVE, "flip_prob": FRACTION, "pos": NON_NEGATIVE, "neg": NON_NEGATIVE,
              "labels": one_of("weak", "full"), "val_fraction": FRACTION, "max_steps": between(1, 10**9),
              "max_minutes": POSITIVE, "val_every": between(1, 10**9), "max_empty_foreground": Limit(high=1.0),
              "val_postprocess": one_of(*POSTPROCESS_MODES),
              "log_every": between(1, 10**9), "checkpoint_every": between(1, 10**9), "seed": NON_NEGATIVE,
              "spacing_mm": POSITIVE, "max_frames_per_sequence": between(1, 10**9),
              "normalisation": one_of("percentile", "linear"), "augmentation": one_of("domain", "paper"),
              "structure_weight": POSITIVE, "loss": one_of("ce", "dice_ce"), "dice_weight": NON_NEGATIVE,
              "boundary_weight": NON_NEGATIVE, "target_boundary_weight": NON_NEGATIVE,
              "structure_patches": NON_NEGATIVE}


def make_loss(config: TrainConfig, device):
    """The training loss over (B, K, Z, Y, X) logits and (B, Z, Y, X) int64 class labels.

    ``ce``: cross-entropy, the internal structures' class weighted by ``structure_weight`` (they
    are a few percent of the target). A class weight moves the network's decision towards that
    class: its masks grow (at weight 10, precision 0.15-0.23 against recall 0.53-0.71 on held-out
    frames). ``dice_ce``: MONAI's ``DiceCELoss``, the same weighted cross-entropy plus
    ``dice_weight`` times a soft Dice of the softmax over the foreground classes, summed over the
    batch (``batch=True``: a patch without structures does not count as a perfect or a failed
    one); the Dice term penalises false and missed voxels alike, whatever the class's size. With
    ``dice_ce``, ``boundary_weight`` and ``target_boundary_weight`` add the boundary losses of the
    structures and of the whole target (``segment/boundary_loss.py``)."""
    import torch

    weights = ([1.0, 1.0] + [config.structure_weight] * (config.network.out_channels - 2))[:config.network.out_channels]
    weight = torch.tensor(weights, dtype=torch.float32, device=device)
    if config.loss == "ce":
        return torch.nn.CrossEntropyLoss(weight=weight)
    from monai.losses import DiceCELoss

    dice_ce = DiceCELoss(include_background=False, to_onehot_y=True, softmax=True, batch=True, weight=weight,
                         lambda_dice=config.dice_weight, lambda_ce=1.0)
    target = tuple(range(1, config.network.out_channels))          # the head with its structures
    boundaries = [(w, BoundaryLoss(region)) for w, region in ((config.boundary_weight, STRUCTURE_CLASS),
                                                              (config.target_boundary_weight, target)) if w]
    return lambda logits, labels: (dice_ce(logits, labels[:, None])
                                   + sum(w * boundary(logits, labels) for w, boundary in boundaries))


def parameter_groups(net, config: TrainConfig) -> list[dict]:
    """The optimizer's parameter groups: the context branch's tensors
    (:func:`~echofusion.segment.context_unet.is_context_key`) apart, at ``context_lr_factor`` times
    the schedule's rate (the key ``lr_factor``)."""
    from echofusion.segment.context_unet import is_context_key

    named = list(net.named_parameters())
    context = [p for name, p in named if is_context_key(name)]
    rest = [p for name, p in named if not is_context_key(name)]
    groups = [{"params": rest, "lr_factor": 1.0}]
    if context:
        groups.append({"params": context, "lr_factor": float(config.context_lr_factor)})
    return groups


def learning_rate_at(config: TrainConfig, step: int, minutes: float) -> float:
    """Learning rate after ``step`` steps and ``minutes`` of training: constant, or a cosine from
    ``learning_rate`` down to ``min_lr_fraction * learning_rate`` over the run's budget (the fraction
    done is the larger of steps / max_steps and minutes / max_minutes)."""
    if config.lr_schedule == "constant":
        return config.learning_rate
    done = step / max(1, config.max_steps)
    if config.max_minutes:
        done = max(done, minutes / config.max_minutes)
    done = min(1.0, max(0.0, done))
    low = config.min_lr_fraction * config.learning_rate
    return low + 0.5 * (config.learning_rate - low) * (1.0 + math.cos(math.pi * done))


def _check_config(config: TrainConfig) -> None:
    if config.labels not in ("weak", "full"):
        raise InputError(f"labels must be 'weak' or 'full', got {config.labels!r}")
    if config.normalisation not in ("percentile", "linear"):
        raise InputError(f"normalisation must be 'percentile' or 'linear', got {config.normalisation!r}")
    if config.augmentation not in ("domain", "paper"):
        raise InputError(f"augmentation must be 'domain' or 'paper', got {config.augmentation!r}")
    if config.lr_schedule not in ("constant", "cosine"):
        raise InputError(f"lr_schedule must be 'constant' or 'cosine', got {config.lr_schedule!r}")
    if not 0.0 <= config.min_lr_fraction <= 1.0:
        raise InputError(f"min_lr_fraction must be in [0, 1], got {config.min_lr_fraction}")
    if config.learning_rate <= 0 or config.batch_size < 1 or config.max_steps < 1:
        raise InputError("learning_rate, batch_size and max_steps must be positive")
    if config.boundary_weight and config.network.out_channels < 3:
        raise InputError("boundary_weight needs a network with the internal structures' class (out_channels = 3)")
    for name in ("boundary_weight", "target_boundary_weight"):
        if getattr(config, name) and config.loss != "dice_ce":
            raise InputError(f"{name} needs loss = \"dice_ce\", got loss = {config.loss!r}")
    if config.structure_patches and config.network.out_channels < 3:
        raise InputError("structure_patches needs a network with the internal structures' class (out_channels = 3)")


# ---------------------------------------------------------------- the loop

def _check_memory(config: TrainConfig) -> None:
    """Refuse a patch size and batch that would not fit (before any data is loaded)."""
    from echofusion.resources import require_memory, train_memory_bytes

    if config.patch_size % config.network.size_multiple:
        raise InputError(f"patch_size must be a multiple of {config.network.size_multiple}, got {config.patch_size}")
    require_memory(train_memory_bytes(config.patch_size, config.batch_size, config.network.channels),
                   f"patch_size {config.patch_size} with batch_size {config.batch_size}")


def _select_device(name: str):
    import torch

    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    if name.startswith("cuda") and not torch.cuda.is_available():
        raise InputError("--device cuda asked for, but torch sees no CUDA device")
    if name not in ("cpu", "cuda") and not name.startswith("cuda:"):
        raise InputError(f"unknown device {name!r} (auto, cpu or cuda)")
    return torch.device(name)


def _log(record: dict, out: Path | None, progress: bool) -> None:
    if out is not None:
        with open(out / "train_log.jsonl", "a") as f:
            f.write(json.dumps(record) + "\n")
    if progress:
        parts = [f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in record.items() if k != "event"]
        print(f"train[{record.get('event')}]: " + ", ".join(parts), file=sys.stderr, flush=True)


def train(data: str | Path, out: str | Path, config: TrainConfig | None = None, resume: bool = False,
          progress: bool = True) -> dict:
    """Train on the data folder ``data`` into ``out``; returns a summary dict (steps, best validation
    Dice, seconds, ...). See the module docstring for what ``out`` receives."""
    import torch

    from echofusion.segment.data import PatchSampler, find_sequences, load_frames, split_by_sequence
    from echofusion.segment.network import build_network
    from echofusion.segment.weights import WeightsInfo, git_commit, save_weights

    config = config or TrainConfig()
    _check_config(config)
    check(config, "train config")
    _check_memory(config)
    out = Path(out)
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    device = _select_device(config.device)
    if world > 1:
        import torch.distributed as dist

        local = int(os.environ.get("LOCAL_RANK", "0"))
        if device.type == "cuda":
            device = torch.device(f"cuda:{local}")
            torch.cuda.set_device(device)
        dist.init_process_group(backend="nccl" if device.type == "cuda" else "gloo")
    main_rank = rank == 0
    if main_rank:
        if not resume and (out / CHECKPOINT_META).exists():
            raise InputError(f"{out} holds a checkpoint already: pass --resume to continue it, or choose another OUT")

    entries = find_sequences(data)
    train_entries, val_entries = split_by_sequence(entries, config.val_fraction, config.seed)
    t_load = time.perf_counter()
    structures = config.network.has_structures
    train_frames = [f for e in train_entries
                    for f in load_frames(e, config.labels, config.spacing_mm, config.max_frames_per_sequence,
                                         need_full=False, keep_full=False, structures=structures)]
    val_frames = [f for e in val_entries
                  for f in load_frames(e, "full", config.spacing_mm, config.max_frames_per_sequence,
                                       structures=structures)]
    spacing = train_frames[0].spacing_mm
    spacings = sorted({round(f.spacing_mm, 4) for f in train_frames + val_frames})
    if len(spacings) > 1:
        raise InputError(f"the data mixes voxel spacings {spacings} mm: pass --spacing to resample every frame "
                         "to one spacing")
    if progress and main_rank:
        print(f"train: {len(train_entries)} training sequences ({len(train_frames)} frames), {len(val_entries)} "
              f"validation sequences ({len(val_frames)} frames), spacing {spacing:g} mm, device {device}, "
              f"loaded in {time.perf_counter() - t_load:.1f} s", file=sys.stderr, flush=True)

    torch.manual_seed(config.seed)
    net = build_network(config.network).to(device)
    optimizer = torch.optim.Adam(parameter_groups(net, config), lr=config.learning_rate, weight_decay=config.weight_decay)
    normalisation = Normalisation(kind=config.normalisation)
    step, best, history_seconds = 0, -1.0, 0.0
    init_info = None
    if config.init_weights and not resume:
        init_info = load_init(net, config.network, config.init_weights)
        if init_info.spacing_mm and abs(init_info.spacing_mm - spacing) > 1e-3:
            raise InputError(f"--init {config.init_weights} was trained at {init_info.spacing_mm:g} mm, the data "
                             f"is at {spacing:g} mm: pass --spacing {init_info.spacing_mm:g}")
    if resume:
        meta = load_checkpoint(out, net, optimizer)
        step, best, history_seconds = int(meta["step"]), float(meta["best_val_dice"]), float(meta.get("seconds", 0.0))
        if progress and main_rank:
            print(f"train: resumed at step {step} (best validation Dice {best:.4f})", file=sys.stderr, flush=True)
    if main_rank:
        out.mkdir(parents=True, exist_ok=True)   # only once data and weights loaded: a failed start leaves no OUT
    model = net
    if world > 1:
        from torch.nn.parallel import DistributedDataParallel

        if device.type == "cuda":
            net = torch.nn.SyncBatchNorm.convert_sync_batchnorm(net)
        model = DistributedDataParallel(net, device_ids=[device.index] if device.type == "cuda" else None)

    # A fresh random stream per (seed, rank, resume step) so that a resumed run draws new patches.
    sampler = PatchSampler(train_frames, seed=config.seed * 1000003 + rank * 7919 + step,
                           patch_size=config.patch_size, normalisation=normalisation, noise_std=config.noise_std,
                           flip_prob=config.flip_prob, pos=config.pos, neg=config.neg,
                           augmentation=config.augmentation, structures=config.structure_patches,
                           scale_range=config.scale_range, affine_prob=config.affine_prob)
    loss_fn = make_loss(config, device)
    info_training = {
        "data": Path(data).resolve().name, "labels": config.labels,
        "train_sequences": [e.name for e in train_entries], "val_sequences": [e.name for e in val_entries],
        "seeds": sorted({e.seed for e in train_entries + val_entries if e.seed is not None}),
        "recipe": to_dict(config), "git_commit": git_commit(),
    }
    if config.init_weights:
        info_training["init_weights"] = Path(config.init_weights).name
    target = config.target or _sequence_target(train_entries[0].path)

    def save_best(val: dict, path: Path | None = None) -> None:
        info = WeightsInfo(network=config.network, spacing_mm=spacing, normalisation=normalisation, target=target,
                           training={**info_training, "step": step, "validation": val})
        save_weights(path or out / "model.safetensors", net.state_dict(), info)

    val_postprocess = config.val_postprocess or default_for(target)

    def validate() -> dict:
        return evaluate_frames(net, val_frames, normalisation, device, config.network.size_multiple, val_postprocess)

    def checkpoint() -> None:
        save_checkpoint(out, net, optimizer, {"step": step, "best_val_dice": best,
                                              "seconds": history_seconds + time.perf_counter() - t0,
                                              "config": to_dict(config)})

    t0 = time.perf_counter()
    t_window, patches_window, losses = time.perf_counter(), 0, []
    # max_minutes bounds the whole run, a resumed one included
    deadline = None if config.max_minutes is None else t0 + 60.0 * config.max_minutes - history_seconds
    first_loss = last_loss = None
    net.train()
    while step < config.max_steps and (deadline is None or time.perf_counter() < deadline):
        images, labels = sampler.batch(config.batch_size)
        images, labels = images.to(device), labels.to(device)
        lr = learning_rate_at(config, step, (history_seconds + time.perf_counter() - t0) / 60.0)
        for group in optimizer.param_groups:
            group["lr"] = lr * group.get("lr_factor", 1.0)
        optimizer.zero_grad(set_to_none=True)
        loss = loss_fn(model(images), labels)
        loss.backward()
        optimizer.step()
        step += 1
        value = float(loss.detach())
        losses.append(value)
        patches_window += config.batch_size * world
        if not math.isfinite(value):
            raise InputError(f"the training loss became {value} at step {step}; lower the learning rate")
        if step % config.log_every == 0 and main_rank:
            now = time.perf_counter()
            mean = float(np.mean(losses))
            first_loss = mean if first_loss is None else first_loss
            last_loss = mean
            _log({"event": "step", "step": step, "loss": mean, "patches_per_s": patches_window / (now - t_window), "lr": lr,
                  "minutes": (history_seconds + now - t0) / 60.0}, out, progress)
            t_window, patches_window, losses = now, 0, []
        if main_rank and val_frames and step % config.val_every == 0:
            val = validate()
            score = validation_score(val)
            improved = score > best and val["empty_foreground_fraction"] <= config.max_empty_foreground
            if improved:
                best = score
                save_best(val)
            if config.snapshots:
                snapshot = snapshot_path(out, step)
                snapshot.parent.mkdir(exist_ok=True)
                save_best(val, snapshot)
            _log({"event": "val", "step": step, "val_dice": val["dice_mean"], "val_dice_std": val["dice_std"],
                  "empty_fg": val["empty_foreground_fraction"], "raw_empty_fg": val["raw_empty_foreground_fraction"],
                  "best": best,
                  **({"structure_dice": val["structure_dice_mean"]} if val["structure_dice_mean"] is not None else {})},
                 out, progress)
        if main_rank and step % config.checkpoint_every == 0:
            checkpoint()
    if world > 1:
        _average_buffers(net, world)
    if main_rank:
        if losses:
            last_loss = float(np.mean(losses))
            first_loss = last_loss if first_loss is None else first_loss
        val = validate() if val_frames else None
        keep = val is not None and validation_score(val) > best and \
            val["empty_foreground_fraction"] <= config.max_empty_foreground
        if val is None or keep or not (out / "model.safetensors").exists():
            best = validation_score(val) if val else best
            save_best(val or {})
        checkpoint()
        _log({"event": "end", "step": step, "val_dice": val["dice_mean"] if val else float("nan"), "best": best},
             out, progress)
    if world > 1:
        import torch.distributed as dist

        dist.destroy_process_group()
    return {"steps": step, "best_val_dice": best, "first_loss": first_loss, "last_loss": last_loss,
            "seconds": time.perf_counter() - t0, "train_frames": len(train_frames), "val_frames": len(val_frames),
            "rank": rank, "world_size": world, "weights_sha256": weights_digest(net.state_dict())}


def _average_buffers(net, world: int) -> None:
    """Average the floating-point buffers (batch-norm running statistics) over the ranks. DDP
    broadcasts rank 0's buffers before each forward pass, so after the last one each rank holds
    statistics of its own patches; averaged, every rank holds the same weights, the ones rank 0
    writes, with statistics of all ranks' patches."""
    import torch.distributed as dist

    for buffer in net.buffers():
        if buffer.is_floating_point():
            dist.all_reduce(buffer.data, op=dist.ReduceOp.SUM)
            buffer.data /= world


def _sequence_target(path: Path) -> str:
    try:
        return str(json.loads((path / "sequence.json").read_text()).get("target", "target"))
    except (OSError, ValueError):
        return "target"
