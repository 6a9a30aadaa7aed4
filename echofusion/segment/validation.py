"""Validation during training: whole-volume predictions of held-back frames against their full labels.

The mask scored is the one inference delivers: ``probability >= 0.5`` after the target's
post-processing (``segment/postprocess.py``; ``"none"`` scores the raw threshold). So the foreground
on frames without the target, which gates the kept weights (``TrainConfig.max_empty_foreground``),
is the figure ``benchmarks/generalisation.py`` reports, not the raw network's (a few scattered
voxels that the post-processing removes would otherwise fail every validation). The raw figure is
returned beside it.
"""

from __future__ import annotations

import numpy as np

from echofusion.segment.accuracy import dice
from echofusion.segment.inference import TorchRunner, pad_to_multiple
from echofusion.segment.network import STRUCTURE_CLASS, Normalisation
from echofusion.segment.postprocess import clean_mask
from echofusion.segment.probability import STRUCTURE_CHANNEL, TARGET_CHANNEL, ProbabilityNet


def evaluate_frames(net, frames, normalisation: Normalisation, device, size_multiple: int,
                    postprocess: str = "none") -> dict:
    """Score ``net`` (logits (B, C, Z, Y, X)) on ``frames`` (``segment.data.FrameData``: image and
    labels (Z, Y, X) on an isotropic grid of ``spacing_mm``). Inputs are normalised and zero-padded
    to ``size_multiple`` (the network's total stride, ``NetworkConfig.size_multiple``); the mask is
    post-processed with ``postprocess`` (a ``postprocess.MODES`` entry).

    Returns ``dice_mean``/``dice_std`` over frames showing the target, ``empty_foreground_fraction``
    (mean over frames without it; ``raw_empty_foreground_fraction`` before the post-processing),
    ``structure_dice_mean`` (None without the structures' class) and the frame counts."""
    was_training = net.training
    runner = TorchRunner(ProbabilityNet(net), str(device))
    dices, empty_fg, raw_empty_fg, structure_dices = [], [], [], []
    for f in frames:
        truth = f.full_label if f.full_label is not None else f.label
        x, crop = pad_to_multiple(normalisation.apply(f.image), size_multiple)
        probs = runner(x[None, None])
        raw = probs[TARGET_CHANNEL][crop] >= 0.5
        mask = clean_mask(raw, postprocess, (f.spacing_mm,) * 3)
        if truth.any():
            dices.append(dice(mask, truth > 0))
        else:
            empty_fg.append(float(mask.mean()))
            raw_empty_fg.append(float(raw.mean()))
        if len(probs) > STRUCTURE_CHANNEL and (truth == STRUCTURE_CLASS).any():
            inner = (probs[STRUCTURE_CHANNEL][crop] >= 0.5) & mask
            structure_dices.append(dice(inner, truth == STRUCTURE_CLASS))
    net.train(was_training)
    return {"dice_mean": float(np.mean(dices)) if dices else float("nan"),
            "dice_std": float(np.std(dices)) if dices else float("nan"),
            "frames": len(dices), "empty_frames": len(empty_fg),
            "empty_foreground_fraction": float(np.mean(empty_fg)) if empty_fg else 0.0,
            "raw_empty_foreground_fraction": float(np.mean(raw_empty_fg)) if raw_empty_fg else 0.0,
            "structure_dice_mean": float(np.mean(structure_dices)) if structure_dices else None}


def validation_score(val: dict) -> float:
    """What the kept weights maximise: the target's mean Dice, or with internal structures the mean
    of the target's and the structures' Dice (the structures pin the tracking's rotation down)."""
    if val.get("structure_dice_mean") is None:
        return val["dice_mean"]
    return 0.5 * (val["dice_mean"] + val["structure_dice_mean"])
