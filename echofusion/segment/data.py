"""Training data for the tissue discriminator: sequences -> frames in memory -> augmented patches.

A data folder is either a dataset made by ``echofusion simulate-dataset`` (``dataset.json`` listing
sequence folders), a folder of sequence folders, or one sequence folder. Frames are held in memory
as (Z, Y, X) arrays on the training grid (isotropic ``spacing_mm``; volumes on another spacing are
resampled with SimpleITK: linear for the image, nearest neighbour for labels).

Frames are normalised as a whole (``segment/intensity.py``, the same call as at inference), then
cut into patches as the paper does: 64^3, centred with equal probability on a target and a
background voxel (MONAI ``RandCropByPosNegLabeld`` pos=1 neg=1), with the paper's noise and flips,
or with the domain augmentations of :func:`patch_transforms`.
"""

from __future__ import annotations

import dataclasses
import json
import warnings
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry.resample import resample_to_spacing
from echofusion.io.volume import Volume
from echofusion.segment.network import STRUCTURE_CLASS, Normalisation


@dataclasses.dataclass
class SequenceEntry:
    """One sequence of a data folder: ``name`` (unique), ``path`` and the ``split`` the dataset
    assigns (``train``/``val``/``test`` or None)."""

    name: str
    path: Path
    split: str | None = None
    seed: int | None = None


@dataclasses.dataclass
class FrameData:
    """One frame on the training grid: ``image`` (Z, Y, X) as read (uint8 grey), ``label`` the
    training label and ``full_label`` the full label (uint8 0/1, and 2 = internal structures when
    loaded with ``structures``; None when the sequence has none)."""

    sequence: str
    index: int
    image: np.ndarray
    label: np.ndarray
    full_label: np.ndarray | None
    spacing_mm: float


def find_sequences(data: str | Path) -> list[SequenceEntry]:
    """The sequences of a data folder (see the module docstring), sorted by name."""
    data = Path(data)
    if not data.is_dir():
        raise InputError(f"no such data folder: {data}")
    if (data / "sequence.json").is_file():
        return [SequenceEntry(data.name, data)]
    if (data / "dataset.json").is_file():
        entries = read_dataset(data / "dataset.json")
    else:
        entries = [SequenceEntry(p.name, p) for p in sorted(data.iterdir()) if (p / "sequence.json").is_file()]
        if not entries:
            raise InputError(f"{data} holds no dataset.json and no sequence folders")
    for e in entries:
        if not (e.path / "sequence.json").is_file():
            raise InputError(f"{e.path} is not a sequence folder (no sequence.json)")
        if e.seed is None:
            e.seed = _simulation_seed(e.path)
    return sorted(entries, key=lambda e: e.name)


def read_dataset(path: str | Path) -> list[SequenceEntry]:
    """The entries of a ``dataset.json`` (``echofusion simulate-dataset``), in file order; paths are
    relative to its folder and are not checked here."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise InputError(f"{path} is not a readable JSON file: {exc}") from None
    entries = []
    for item in doc.get("sequences", []) if isinstance(doc, dict) else []:
        if isinstance(item, str):
            item = {"path": item}
        if not isinstance(item, dict):
            raise InputError(f"{path}: a sequence entry is neither a path nor an object: {item!r}")
        rel = item.get("path") or item.get("folder") or item.get("name")
        if rel is None:
            raise InputError(f"{path}: a sequence entry has no 'path'")
        seed = item.get("seed")
        entries.append(SequenceEntry(str(item.get("name", rel)), path.parent / rel, item.get("split"),
                                     int(seed) if seed is not None else None))
    if not entries:
        raise InputError(f"{path} lists no sequences")
    return entries


def _simulation_seed(path: Path) -> int | None:
    """The simulator's seed recorded in a sequence's ``sequence.json`` (``simulation.seed``), if any."""
    try:
        sim = json.loads((path / "sequence.json").read_text()).get("simulation")
    except (OSError, ValueError, AttributeError):
        return None
    seed = sim.get("seed", sim.get("config", {}).get("seed")) if isinstance(sim, dict) else None
    return int(seed) if isinstance(seed, (int, float)) else None


def split_by_sequence(entries: list[SequenceEntry], val_fraction: float = 0.2, seed: int = 0
                      ) -> tuple[list[SequenceEntry], list[SequenceEntry]]:
    """Split sequences (never frames of one sequence) into train and validation.

    A dataset's own ``split`` (train/val) is kept; ``test`` sequences are left out of both. The
    others are shuffled with ``seed`` and ``val_fraction`` of them (at least one when there are two
    or more) go to validation.
    """
    if not 0.0 <= val_fraction < 1.0:
        raise InputError(f"val_fraction must be in [0, 1), got {val_fraction}")
    train = [e for e in entries if e.split == "train"]
    val = [e for e in entries if e.split in ("val", "validation")]
    free = [e for e in entries if e.split is None]
    if free:
        order = np.random.default_rng(seed).permutation(len(free))
        n_val = int(round(val_fraction * len(free)))
        if val_fraction > 0 and n_val == 0 and len(free) >= 2 and not val:
            n_val = 1
        val += [free[i] for i in order[:n_val]]
        train += [free[i] for i in order[n_val:]]
    if not train:
        raise InputError("no training sequences left after the train/validation split")
    return sorted(train, key=lambda e: e.name), sorted(val, key=lambda e: e.name)


def load_frames(entry: SequenceEntry, labels: str = "weak", spacing_mm: float | None = None,
                max_frames: int | None = None, need_full: bool = True, keep_full: bool = True,
                structures: bool = False) -> list[FrameData]:
    """Read the frames of one sequence. ``labels`` = ``weak`` (the sequence's ``weak_label``
    volumes) or ``full`` (its labels). ``spacing_mm`` None keeps the data's own grid.
    ``need_full``: a frame without a full label is an error; ``keep_full=False`` drops the full
    labels (training frames do not need them). ``structures``: the labels get class
    ``STRUCTURE_CLASS`` (2) where the frame's ``structure_label`` marks an internal structure inside
    the target (a sequence without them is an error)."""
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.oracle import STRUCTURE_KEY

    if labels not in ("weak", "full"):
        raise InputError(f"labels must be 'weak' or 'full', got {labels!r}")
    seq = read_sequence(entry.path)
    frames = []
    count = len(seq) if max_frames is None else min(len(seq), max_frames)
    for i in range(count):
        volume = seq.volume(i)
        full = seq.label(i) if (need_full or keep_full or labels == "full") else None
        train_label = full if labels == "full" else seq.extra_volume(i, "weak_label")
        if train_label is None:
            raise InputError(f"{entry.path}: frame {i} has no {'label' if labels == 'full' else 'weak_label'}")
        if need_full and full is None:
            raise InputError(f"{entry.path}: frame {i} has no full label (needed for validation)")
        spacing = float(volume.spacing_zyx_mm[0]) if spacing_mm is None else float(spacing_mm)
        if spacing_mm is None and not np.allclose(volume.spacing_zyx_mm, spacing):
            spacing = float(min(volume.spacing_zyx_mm))
        image = resample_to_spacing(volume, spacing).array
        lab = (resample_to_spacing(train_label, spacing, label=True).array > 0).astype(np.uint8)
        full_arr = None
        if full is not None and keep_full:
            full_arr = (resample_to_spacing(full, spacing, label=True).array > 0).astype(np.uint8)
        if structures:
            inner = seq.extra_volume(i, STRUCTURE_KEY)
            if inner is None:
                raise InputError(f"{entry.path}: frame {i} has no {STRUCTURE_KEY} (the network has a structure class)")
            inner = resample_to_spacing(inner, spacing, label=True).array > 0
            for array in (lab, full_arr):
                if array is not None:
                    array[inner & (array > 0)] = STRUCTURE_CLASS
        frames.append(FrameData(entry.name, i, image, lab, full_arr, spacing))
    return frames


AUGMENTATIONS = ("paper", "domain")


def patch_transforms(patch_size: int = 64, noise_std: float = 0.02, flip_prob: float = 0.5, pos: float = 1.0,
                     neg: float = 1.0, augment: bool = True, augmentation: str = "domain", structures: float = 0.0,
                     scale_range: float = 0.12, affine_prob: float = 0.3):
    """The MONAI dict transform that turns ``{"image": (1, Z, Y, X) float32 normalised, "label": (1, Z,
    Y, X)}`` into one training patch ``{"image": (1, P, P, P), "label": (1, P, P, P)}``.

    Patch centres: on a target voxel (any class > 0) with relative frequency ``pos``, on background
    with ``neg`` (``RandCropByPosNegLabeld``). ``structures`` > 0 (labels with the internal
    structures' class 2): centres drawn per class instead (``RandCropByLabelClassesd``, ratios
    ``neg`` : ``pos`` : ``structures`` for background, the target outside the structures and the
    structures); a class a frame lacks is left out of that frame's draw.

    ``augmentation="paper"``: additive Gaussian noise (sigma ``noise_std``) and flips on each axis.
    ``"domain"`` adds what other scanners and settings change: random rotation (up to 15 degrees)
    and scaling (up to ``scale_range``, 12 %; both on a share ``affine_prob`` of the patches), a
    coarser resolution (``RandSimulateLowResolutiond``), blur, contrast (gamma 0.7-1.5), intensity
    scale and shift, a smooth multiplicative bias field (depth gain), and noise of a random sigma up
    to ``2.5 * noise_std``."""
    from monai.transforms import (Compose, RandAdjustContrastd, RandAffined, RandBiasFieldd, RandCropByLabelClassesd,
                                  RandCropByPosNegLabeld,
                                  RandFlipd, RandGaussianNoised, RandGaussianSmoothd, RandScaleIntensityd,
                                  RandShiftIntensityd, RandSimulateLowResolutiond, SpatialPadd)

    if augmentation not in AUGMENTATIONS:
        raise InputError(f"unknown augmentation {augmentation!r} (choose {' or '.join(AUGMENTATIONS)})")
    keys = ["image", "label"]
    if structures > 0:
        crop = RandCropByLabelClassesd(keys=keys, label_key="label", spatial_size=(patch_size,) * 3,
                                       ratios=[neg, pos, structures], num_classes=STRUCTURE_CLASS + 1,
                                       num_samples=1, warn=False)
    else:
        crop = RandCropByPosNegLabeld(keys=keys, label_key="label", spatial_size=(patch_size,) * 3,
                                      pos=pos, neg=neg, num_samples=1)
    steps = [SpatialPadd(keys=keys, spatial_size=(patch_size,) * 3), crop]
    if augment and augmentation == "domain":
        steps += [
            RandAffined(keys=keys, prob=affine_prob, rotate_range=(0.26,) * 3, scale_range=(scale_range,) * 3,
                        mode=("bilinear", "nearest"), padding_mode="zeros"),
            RandSimulateLowResolutiond(keys="image", prob=0.15, zoom_range=(0.5, 1.0)),
            RandGaussianSmoothd(keys="image", prob=0.2, sigma_x=(0.4, 1.0), sigma_y=(0.4, 1.0), sigma_z=(0.4, 1.0)),
            RandAdjustContrastd(keys="image", prob=0.3, gamma=(0.7, 1.5)),
            RandScaleIntensityd(keys="image", prob=0.5, factors=0.25),
            RandShiftIntensityd(keys="image", prob=0.5, offsets=0.1),
            RandBiasFieldd(keys="image", prob=0.2, coeff_range=(0.0, 0.25)),
            RandGaussianNoised(keys="image", prob=1.0, mean=0.0, std=2.5 * noise_std, sample_std=True),
        ]
    elif augment:
        steps.append(RandGaussianNoised(keys="image", prob=1.0, mean=0.0, std=noise_std, sample_std=False))
    if augment:
        steps += [RandFlipd(keys=keys, prob=flip_prob, spatial_axis=a) for a in range(3)]
    return Compose(steps)


class PatchSampler:
    """Draws batches of augmented patches from frames in memory.

    Each patch: a frame drawn uniformly, then the paper's crop and augmentations. ``batch(n)``
    returns ``(images (n, 1, P, P, P) float32, labels (n, P, P, P) int64)`` torch tensors.
    """

    def __init__(self, frames: list[FrameData], seed: int = 0, normalisation: Normalisation | None = None,
                 **transform_kwargs):
        if not frames:
            raise InputError("no training frames")
        self.frames = frames
        self.normalisation = normalisation or Normalisation()
        self._inputs: dict[int, np.ndarray] = {}       # normalised frames, made on first use
        self.rng = np.random.default_rng(seed)
        self.transform = patch_transforms(**transform_kwargs)
        self.transform.set_random_state(seed=int(seed) % (2 ** 32))

    def network_input(self, k: int) -> np.ndarray:
        """(Z, Y, X) float32: frame ``k`` normalised as the network sees it (cached)."""
        if k not in self._inputs:
            self._inputs[k] = self.normalisation.apply(self.frames[k].image)
        return self._inputs[k]

    def sample(self) -> dict:
        k = int(self.rng.integers(len(self.frames)))
        f = self.frames[k]
        with warnings.catch_warnings():
            # Frames without the target have no foreground voxel: MONAI warns and crops on background.
            warnings.filterwarnings("ignore", message=".*unable to generate class balanced samples.*")
            out = self.transform({"image": self.network_input(k)[None], "label": f.label[None]})
        return out[0] if isinstance(out, list) else out

    def batch(self, n: int):
        import torch

        samples = [self.sample() for _ in range(n)]
        images = torch.stack([_plain(s["image"]).float() for s in samples])
        labels = torch.stack([_plain(s["label"])[0].long() for s in samples])
        return images, labels


def _plain(x):
    """A plain torch tensor from a MONAI MetaTensor or an array."""
    import torch

    if hasattr(x, "as_tensor"):
        return x.as_tensor()
    return torch.as_tensor(np.asarray(x))
