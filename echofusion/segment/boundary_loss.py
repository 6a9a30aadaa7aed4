"""A boundary loss for the internal structures' class (Kervadec et al., "Boundary loss for highly
unbalanced segmentation", MIDL 2019 / MedIA 2021).

The loss is the mean over voxels of the class's softmax probability times the signed distance
(in voxels) to the true class's boundary: negative inside, positive outside. A predicted voxel
``d`` voxels outside the true structure costs ``d``; probability inside it earns its depth. So a
boundary placed 3 voxels off costs about three times one placed 1 voxel off, which neither the
cross-entropy nor the Dice (both count voxels, not how far they are) tell apart.

Why not MONAI's ``HausdorffDTLoss``: it also takes distance transforms of the *predicted* masks
at every step (16 Euclidean distance transforms of 64^3 per batch of two 3-class patches); on
this project's 2-core CPU that measured 1.4 s per batch, about three times a whole training step.
The boundary loss needs only the labels' signed distances, one class, two transforms per patch
(``segment/interpolate.py``'s ``signed_distance``, SciPy's ``distance_transform_edt``).
"""

from __future__ import annotations

import numpy as np

from echofusion.segment.interpolate import signed_distance


def signed_distance_voxels(mask: np.ndarray, cap: float) -> np.ndarray:
    """Signed distance to the boundary of ``mask`` (any shape, bool), in voxels, float32, clipped
    to [-cap, cap]: ``-(depth - 0.5)`` inside (a voxel at the boundary: -0.5), ``distance - 0.5``
    outside (+0.5 next to it), as :func:`~echofusion.segment.interpolate.signed_distance` gives it.
    An empty mask is ``cap`` everywhere (nothing may be predicted), a full one ``-cap``."""
    mask = np.asarray(mask, dtype=bool)
    phi = np.full(mask.shape, cap, np.float32)
    if not mask.any():
        return phi
    # Voxels more than cap + 1 from the mask's bounding box are clipped at cap anyway: transform only
    # the box grown by that margin (the structures are small, so this is a fraction of the patch).
    margin = int(np.ceil(cap)) + 1
    box = tuple(slice(max(0, int(idx.min()) - margin), int(idx.max()) + margin + 1) for idx in np.nonzero(mask))
    phi[box] = np.clip(signed_distance(mask[box]), -cap, cap)
    return phi


class BoundaryLoss:
    """``loss(logits (B, K, Z, Y, X), labels (B, Z, Y, X) int64)``: the mean over the batch's voxels
    of ``softmax(logits)[:, class_index]`` times the signed distance of ``labels == class_index``
    (:func:`signed_distance_voxels`, per patch, clipped at ``cap`` voxels)."""

    def __init__(self, class_index: int, cap: float = 10.0):
        self.class_index = int(class_index)
        self.cap = float(cap)

    def __call__(self, logits, labels):
        import torch

        masks = (labels == self.class_index).detach().cpu().numpy()
        phi = np.stack([signed_distance_voxels(m, self.cap) for m in masks])
        probability = torch.softmax(logits, dim=1)[:, self.class_index]
        return (probability * torch.from_numpy(phi).to(probability.device)).mean()
