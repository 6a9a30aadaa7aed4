"""The source of ``echofusion run --follow DIR OUT``: the volumes a scanner exports into a folder,
each read once when complete (:class:`~echofusion.live.watch.FolderWatcher`), in order."""

from __future__ import annotations

import sys
from pathlib import Path

from echofusion.errors import InputError
from echofusion.io.volume import read_volume
from echofusion.live.session import LiveFrame
from echofusion.live.watch import FolderWatcher


class FolderSource:
    """Frames from the complete volume files of ``watcher``'s folder; frame k's time is
    ``k * frame_interval_s`` (as ``echofusion run`` gives a plain folder of volumes).
    ``on_read(frame_index, path)`` is called for each file read (e.g. to find its label)."""

    def __init__(self, watcher: FolderWatcher, frame_interval_s: float = 1.0, on_read=None):
        if not frame_interval_s > 0:
            raise InputError(f"the frame interval must be a positive number of seconds, got {frame_interval_s}")
        self.watcher, self.frame_interval_s, self.on_read = watcher, float(frame_interval_s), on_read
        self.read = 0
        self._reported = 0

    def next_frame(self) -> LiveFrame | None:
        for path in self.watcher.poll():
            try:
                volume = read_volume(path)
            except InputError as exc:          # not complete after all (a writer that paused): try again later
                self.watcher.failed(path, str(exc))
                break
            self.watcher.taken(path)
            if self.on_read is not None:
                self.on_read(self.read, path)
            frame = LiveFrame(volume, self.read * self.frame_interval_s, path.name)
            self.read += 1
            return frame
        for name, why in self.watcher.skipped[self._reported:]:
            print(f"live: warning: skipped {name}, unreadable and unchanged: {why}", file=sys.stderr)
        self._reported = len(self.watcher.skipped)
        return None

    def reply(self, frame, result, run) -> None:
        pass

    def close(self) -> None:
        pass


class LabelFolder:
    """The oracle segmenter of a followed folder: the label of a volume is the file of the same
    name in ``folder`` (uint8, 1 = target, the volume's grid). Give :meth:`expect` as the
    :class:`FolderSource`'s ``on_read``."""

    is_oracle = True        # the labels are given, not made: the run does not write them again

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise InputError(f"no such labels folder: {self.folder}")
        self._names: dict[int, str] = {}

    def expect(self, frame_index: int, path: Path) -> None:
        self._names[frame_index] = path.name

    def segment(self, volume, frame_index: int | None = None):
        from echofusion.segment.base import SegmentationResult

        name = self._names.get(frame_index)
        if name is None:
            raise InputError(f"frame {frame_index}: no volume file of that frame was read")
        label = read_volume(self.folder / name)
        if label.shape != volume.shape:
            raise InputError(f"{self.folder / name}: the label's grid {label.shape} is not the volume's {volume.shape}")
        return SegmentationResult.from_mask(label.array)
