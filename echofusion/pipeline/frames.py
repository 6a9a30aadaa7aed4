"""What the pipeline keeps of each frame until :meth:`Pipeline.finish`: a way to read the volume
again for the compounding, and the network's label for ``segmentations/``.

Compounding happens once, at the end, around the fused surface (its grid is only known then), so
it needs the localised frames' volumes again. Volumes are kept in memory up to ``keep_volumes_mb``
(a 40-frame sequence of 128^3 uint8 volumes: 80 MB); beyond that a frame of a sequence is read
again from the sequence, a volume given to ``process`` with a ``source`` callback (e.g. re-reading
the scanner's exported file) through it, and any other is saved as ``.npy`` into a temporary spill
folder, so memory stays bounded on a long live scan.

Labels are written as they come into the spill folder (``NNNN.nii.gz``, lightly compressed), and
moved into the run folder by :meth:`FrameStore.move_labels`.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Callable

import numpy as np

from echofusion.io.volume import Volume, write_volume

LABEL_SUFFIX = ".nii.gz"


class FrameStore:
    """Volumes to read again and labels to keep, per frame number (0-based, in order given)."""

    def __init__(self, keep_volumes_mb: int = 1024, work_dir: str | Path | None = None):
        self.budget_bytes = int(keep_volumes_mb) * 2**20
        self.work_dir = str(work_dir) if work_dir else None
        self._sources: dict[int, Callable[[], Volume]] = {}
        self._kept: dict[int, Volume] = {}
        self._kept_bytes = 0
        self._labels: dict[int, Path] = {}
        self._spill: Path | None = None

    def _folder(self) -> Path:
        if self._spill is None:
            self._spill = Path(tempfile.mkdtemp(prefix=".echofusion-frames-", dir=self.work_dir))
        return self._spill

    def keep(self, number: int, volume: Volume, source: Callable[[], Volume] | None) -> None:
        """Remember how to get frame ``number``'s volume again: in memory while the budget lasts
        (no second read or decompression at the end), then through ``source``, else spilled."""
        if self._kept_bytes + volume.array.nbytes <= self.budget_bytes:
            self._kept[number] = volume
            self._kept_bytes += volume.array.nbytes
        elif source is not None:
            self._sources[number] = source
        else:
            path = self._folder() / f"{number:06d}.npy"
            np.save(path, volume.array)
            grid = (volume.spacing_zyx_mm, volume.origin_xyz_mm, volume.direction)
            self._sources[number] = lambda p=path, g=grid: Volume(np.load(p), *g)

    def volume(self, number: int) -> Volume:
        """Frame ``number``'s volume, again."""
        if number in self._kept:
            return self._kept[number]
        return self._sources[number]()

    def reader(self, number: int) -> Callable[[], Volume]:
        return lambda: self.volume(number)

    def write_label(self, number: int, mask: np.ndarray, volume: Volume) -> None:
        """Frame ``number``'s label (uint8, the volume's grid) into the spill folder."""
        path = self._folder() / f"label_{number:06d}{LABEL_SUFFIX}"
        write_volume(volume.with_array((np.asarray(mask) > 0).astype(np.uint8)), path)
        self._labels[number] = path

    def move_labels(self, destination: Callable[[int], Path]) -> None:
        """Move every label written into ``destination(number)`` (the run folder's ``segmentations/``)."""
        for number, path in sorted(self._labels.items()):
            target = destination(number)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(path, target)

    def close(self) -> None:
        """Forget everything; remove the spill folder."""
        self._sources.clear()
        self._kept.clear()
        self._kept_bytes = 0
        self._labels.clear()
        if self._spill is not None:
            shutil.rmtree(self._spill, ignore_errors=True)
            self._spill = None
