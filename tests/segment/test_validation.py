"""Validation during training scores the mask inference delivers: thresholded, then post-processed."""

import numpy as np
import pytest
import torch

from echofusion.segment.data import FrameData
from echofusion.segment.network import Normalisation
from echofusion.segment.validation import evaluate_frames, validation_score


class BrightIsTarget(torch.nn.Module):
    """Logits (1, 2, Z, Y, X): the target where the input exceeds 0.5 (p = 0.9999 there), else background."""

    out_channels = 2

    def forward(self, x):
        return torch.cat([torch.zeros_like(x), 20.0 * (x - 0.5)], dim=1)


def _frame(image, label):
    return FrameData(sequence="s", index=0, image=image, label=label, full_label=label, spacing_mm=1.0)


def test_the_foreground_on_a_frame_without_the_target_is_counted_after_the_post_processing():
    """An empty frame with a 6^3 and a 3^3 bright cube: raw, both count; ``largest`` keeps the 6^3
    one; the frame with the target is scored by Dice against its label, after the same processing."""
    n = 32
    empty = np.zeros((n, n, n), np.float32)
    empty[4:10, 4:10, 4:10] = 1.0
    empty[20:23, 20:23, 20:23] = 1.0
    head = np.zeros((n, n, n), np.float32)
    head[8:20, 8:20, 8:20] = 1.0
    head[26:28, 26:28, 26:28] = 1.0                     # a false 2^3 blob beside the 12^3 target
    label = np.zeros((n, n, n), np.uint8)
    label[8:20, 8:20, 8:20] = 1
    frames = [_frame(empty, np.zeros((n, n, n), np.uint8)), _frame(head, label)]
    norm = Normalisation(kind="linear", scale=1.0)
    net = BrightIsTarget()
    raw = evaluate_frames(net, frames, norm, "cpu", 8, "none")
    kept = evaluate_frames(net, frames, norm, "cpu", 8, "largest")
    assert raw["empty_foreground_fraction"] == pytest.approx((216 + 27) / n ** 3)
    assert kept["empty_foreground_fraction"] == pytest.approx(216 / n ** 3)
    assert kept["raw_empty_foreground_fraction"] == pytest.approx((216 + 27) / n ** 3)
    assert raw["dice_mean"] == pytest.approx(2 * 1728 / (1728 + 8 + 1728))
    assert kept["dice_mean"] == pytest.approx(1.0)
    assert (kept["frames"], kept["empty_frames"], kept["structure_dice_mean"]) == (1, 1, None)
    assert validation_score(kept) == kept["dice_mean"]


def test_the_score_with_structures_is_the_mean_of_the_two_dice():
    assert validation_score({"dice_mean": 0.9, "structure_dice_mean": 0.5}) == pytest.approx(0.7)
