"""The structures' boundary loss and structure-centred patches: known answers on analytic masks."""

import numpy as np
import pytest
import torch
from scipy.ndimage import distance_transform_edt

from echofusion.errors import InputError
from echofusion.segment.boundary_loss import BoundaryLoss, signed_distance_voxels
from echofusion.segment.data import patch_transforms
from echofusion.segment.network import NetworkConfig
from echofusion.segment.train import TrainConfig, make_loss, train


def test_signed_distance_of_a_half_space_is_the_offset_from_its_face():
    mask = np.zeros((40, 8, 8), bool)
    mask[:20] = True                                      # the face lies between z = 19 and z = 20
    phi = signed_distance_voxels(mask, cap=6.0)
    expected = np.clip(np.arange(40) - 19.5, -6.0, 6.0)   # -0.5 at z = 19, +0.5 at z = 20
    np.testing.assert_allclose(phi[:, 4, 4], expected, atol=1e-6)
    assert phi.dtype == np.float32 and phi.shape == mask.shape


def test_signed_distance_equals_the_whole_volume_transform_though_only_a_box_is_transformed():
    mask = np.zeros((64, 64, 64), bool)
    mask[25:35, 20:40, 25:31] = True
    mask[5:8, 50:60, 3:9] = True
    whole = np.clip(np.where(mask, 0.5 - distance_transform_edt(mask), distance_transform_edt(~mask) - 0.5), -10, 10)
    np.testing.assert_allclose(signed_distance_voxels(mask, 10.0), whole, atol=1e-5)
    assert np.all(signed_distance_voxels(np.zeros((4, 4, 4), bool), 3.0) == 3.0)
    assert np.all(signed_distance_voxels(np.ones((4, 4, 4), bool), 3.0) == -3.0)


def _logits(classes):
    return 20.0 * torch.nn.functional.one_hot(classes, 3).permute(0, 4, 1, 2, 3).float() - 10.0


def test_a_structure_placed_further_off_costs_more():
    """Cross-entropy and Dice count misplaced voxels; the boundary loss also weighs how far off
    they are: the same structure shifted by 3 voxels costs more than shifted by 1, which costs more
    than the exact one."""
    labels = torch.zeros(1, 32, 32, 32, dtype=torch.long)
    labels[:, 4:28, 4:28, 4:28] = 1
    labels[:, 12:18, 10:22, 10:22] = 2

    def shifted(dz):
        out = labels.clone()
        out[labels == 2] = 1
        out[:, 12 + dz:18 + dz, 10:22, 10:22] = 2
        return out

    loss = BoundaryLoss(class_index=2, cap=10.0)
    exact, one, three = (float(loss(_logits(c), labels)) for c in (labels, shifted(1), shifted(3)))
    assert exact < one < three
    # the difference is the distances of the misplaced voxels: shifting a 6-voxel slab by 1 moves
    # one layer out (at +0.5) and takes one layer in (at -0.5, now lost): +1 per voxel of a layer
    layer = 12 * 12 / labels.numel()
    assert one - exact == pytest.approx(layer * 1.0, rel=1e-3)
    # three layers misplaced cost more than three times one (a voxel count's answer): the ones
    # further off weigh more (here 7.8 times)
    assert three - exact > 5 * (one - exact)


def test_the_boundary_term_is_added_to_dice_ce_with_its_weight_and_needs_its_prerequisites():
    labels = torch.zeros(2, 16, 16, 16, dtype=torch.long)
    labels[:, 2:14, 2:14, 2:14] = 1
    labels[:, 6:10, 6:10, 6:10] = 2
    logits = torch.randn(2, 3, 16, 16, 16, generator=torch.Generator().manual_seed(0))
    net = NetworkConfig(out_channels=3)
    plain = make_loss(TrainConfig(loss="dice_ce", network=net), "cpu")(logits, labels)
    with_boundary = make_loss(TrainConfig(loss="dice_ce", boundary_weight=2.0, network=net), "cpu")(logits, labels)
    assert float(with_boundary - plain) == pytest.approx(2.0 * float(BoundaryLoss(2)(logits, labels)), rel=1e-5)
    with pytest.raises(InputError, match="boundary_weight needs loss"):
        train("unused", "unused", TrainConfig(loss="ce", boundary_weight=1.0, network=net))
    with pytest.raises(InputError, match="structure_patches needs a network"):
        train("unused", "unused", TrainConfig(structure_patches=1.0))


def test_the_target_boundary_loss_weighs_the_whole_head_by_how_far_its_outline_is_off():
    """The region of classes 1 and 2 (the head with its structures): its probability is the sum of
    theirs, so relabelling the structures inside the head changes nothing, while the head's outline
    moved outwards by 1 or 3 voxels costs more the further it is."""
    labels = torch.zeros(1, 32, 32, 32, dtype=torch.long)
    labels[:, 8:24, 8:24, 8:24] = 1
    labels[:, 14:18, 14:18, 14:18] = 2
    loss = BoundaryLoss(class_index=(1, 2), cap=10.0)
    no_structures = labels.clone()
    no_structures[labels == 2] = 1
    exact = float(loss(_logits(labels), labels))
    assert float(loss(_logits(no_structures), labels)) == pytest.approx(exact, abs=1e-6)

    def grown(k):
        out = labels.clone()
        out[:, 8 - k:24 + k, 8 - k:24 + k, 8 - k:24 + k] = 1
        out[labels == 2] = 2
        return out

    one, three = float(loss(_logits(grown(1)), labels)), float(loss(_logits(grown(3)), labels))
    assert exact < one < three
    # each added voxel costs its distance outside the true head: +0.5 on the faces, more on the
    # edges and corners (sqrt(2) - 0.5, sqrt(3) - 0.5)
    phi = signed_distance_voxels(labels[0].numpy() > 0, 10.0)
    for k, cost in ((1, one), (3, three)):
        added = (grown(k)[0] > 0).numpy() & (labels[0] == 0).numpy()
        assert cost - exact == pytest.approx(float(phi[added].sum()) / labels.numel(), rel=1e-3)
    assert three - exact > 6 * (one - exact)                  # three layers, the outer ones further off


def test_the_target_boundary_term_is_added_with_its_weight_for_two_and_three_classes():
    for classes in (2, 3):
        labels = torch.zeros(2, 16, 16, 16, dtype=torch.long)
        labels[:, 2:14, 2:14, 2:14] = 1
        if classes == 3:
            labels[:, 6:10, 6:10, 6:10] = 2
        logits = torch.randn(2, classes, 16, 16, 16, generator=torch.Generator().manual_seed(1))
        net = NetworkConfig(out_channels=classes)
        plain = make_loss(TrainConfig(loss="dice_ce", network=net), "cpu")(logits, labels)
        both = make_loss(TrainConfig(loss="dice_ce", target_boundary_weight=0.5, network=net), "cpu")(logits, labels)
        expected = 0.5 * float(BoundaryLoss(tuple(range(1, classes)))(logits, labels))
        assert float(both - plain) == pytest.approx(expected, rel=1e-5)
    with pytest.raises(InputError, match="target_boundary_weight needs loss"):
        train("unused", "unused", TrainConfig(loss="ce", target_boundary_weight=1.0))


def test_structure_patches_centre_a_third_of_the_patches_on_a_small_structure():
    """Ratios 1 : 1 : 1 for background, target and structures: about a third of the patch centres
    fall on the structures (0.2% of the volume), against a few percent with positive/negative
    centres only."""
    n, p = 48, 9
    label = np.zeros((1, n, n, n), np.uint8)
    label[0, 8:40, 8:40, 8:40] = 1
    label[0, 22:26, 22:26, 22:26] = 2                     # 64 of the target's 32768 voxels
    image = np.zeros((1, n, n, n), np.float32)

    def centre_classes(structures):
        t = patch_transforms(p, augment=False, structures=structures)
        t.set_random_state(0)
        return np.array([int(t({"image": image, "label": label})[0]["label"][0, p // 2, p // 2, p // 2])
                         for _ in range(300)])

    by_class = centre_classes(1.0)
    assert np.mean(by_class == 2) == pytest.approx(1 / 3, abs=0.08)
    assert np.mean(by_class == 0) == pytest.approx(1 / 3, abs=0.08)
    assert np.mean(centre_classes(0.0) == 2) < 0.05
