"""A boundary loss for one region of classes (Kervadec et al., "Boundary loss for highly unbalanced
segmentation", MIDL 2019 / MedIA 2021): the internal structures' class, or the whole target (the
head with its structures, whose outline the tracker aligns).

The loss is the mean over voxels of the region's softmax probability (the sum over its classes)
times the signed distance (in voxels) to the true region's boundary: negative inside, positive
outside. A predicted voxel ``d`` voxels outside the true region costs ``d``; probability inside it
earns its depth. So a boundary placed 3 voxels off costs about three times one placed 1 voxel off,
which neither the cross-entropy nor the Dice (both count voxels, not how far they are) tell apart.

Why not MONAI's ``HausdorffDTLoss``: it also takes distance transforms of the *predicted* masks
at every step (16 Euclidean distance transforms of 64^3 per batch of two 3-class patches); on
this project's 2-core CPU that measured 1.4 s per batch, about three times a whole training step.
The boundary loss needs only the labels' signed distances, one region, two transforms per patch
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
    of the region's probability (``softmax(logits)`` summed over ``class_index``: one class index or
    a tuple of them) times the signed distance of the true region (``labels`` in ``class_index``;
    :func:`signed_distance_voxels`, per patch, clipped at ``cap`` voxels)."""

    def __init__(self, class_index: int | tuple[int, ...], cap: float = 10.0):
        indices = (class_index,) if np.isscalar(class_index) else tuple(class_index)
        self.class_indices = tuple(int(k) for k in indices)
        self.cap = float(cap)

    def __call__(self, logits, labels):
        import torch

        masks = torch.isin(labels, torch.tensor(self.class_indices, device=labels.device)).detach().cpu().numpy()
        phi = np.stack([signed_distance_voxels(m, self.cap) for m in masks])
        probability = torch.softmax(logits, dim=1)[:, list(self.class_indices)].sum(dim=1)
        return (probability * torch.from_numpy(phi).to(probability.device)).mean()
