"""A tiny synthetic training set: sequences of noisy volumes with a bright ellipsoid (the 'head')."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echofusion.io.sequence import SequenceWriter
from echofusion.io.volume import Volume
from echofusion.segment.interpolate import weak_label_from_full


def ellipsoid_frame(rng, n=48, absent=False, structures=False):
    """(image uint8, label uint8) of an n^3 volume: speckle-like noise, a bright ellipsoid shell with
    a darker inside, or only noise when ``absent``; with ``structures`` also the uint8 label of a dark
    off-centre 'ventricle' inside it (a third array)."""
    z, y, x = np.mgrid[:n, :n, :n].astype(np.float32)
    c = rng.uniform(0.4 * n, 0.6 * n, 3)
    r = rng.uniform(0.18 * n, 0.28 * n, 3)
    q = ((z - c[0]) / r[0]) ** 2 + ((y - c[1]) / r[1]) ** 2 + ((x - c[2]) / r[2]) ** 2
    label = (q <= 1.0) & (not absent)
    grey = 40 + 25 * rng.standard_normal((n, n, n))
    if not absent:
        grey = np.where(label, 150, grey)
        grey = np.where((q > 0.8) & (q <= 1.0), 230, grey)
    inner = (((z - c[0] - 0.3 * r[0]) / (0.3 * r[0])) ** 2 + ((y - c[1]) / (0.5 * r[1])) ** 2
             + ((x - c[2]) / (0.25 * r[2])) ** 2 <= 1.0) & label
    if not absent:
        grey = np.where(inner, 60, grey)
        grey = grey + 20 * rng.standard_normal((n, n, n))
    image = np.clip(grey, 0, 255).astype(np.uint8)
    if structures:
        return image, label.astype(np.uint8), inner.astype(np.uint8)
    return image, label.astype(np.uint8)


def write_synthetic_dataset(root: Path, sequences=3, frames=3, n=48, seed=0, absent_every=3, spacing=1.0,
                            structures=False) -> Path:
    """``root`` with ``sequences`` sequence folders (full and weak labels, and with ``structures`` the
    ``structure_label`` of each frame), isotropic ``spacing`` mm."""
    rng = np.random.default_rng(seed)
    root.mkdir(parents=True, exist_ok=True)
    for s in range(sequences):
        with SequenceWriter(root / f"seq_{s:02d}", target="fetal-head") as w:
            for i in range(frames):
                absent = absent_every and (i % absent_every == absent_every - 1)
                image, label, *inner = ellipsoid_frame(rng, n, absent, structures)
                weak = weak_label_from_full(label, 5).astype(np.uint8) if label.any() else label
                sp = (spacing,) * 3
                extra = {"weak_label": Volume(weak, spacing_zyx_mm=sp)}
                if structures:
                    extra["structure_label"] = Volume(inner[0], spacing_zyx_mm=sp)
                w.add_frame(Volume(image, spacing_zyx_mm=sp), i * 0.1, label=Volume(label, spacing_zyx_mm=sp),
                            extra_volumes=extra,
                            extra={"target_visible": bool(label.any())})
    return root
