"""FolderWatcher: which files of a folder are complete volumes, in which order (a fake clock: no sleeping)."""

import os

import pytest

from echofusion.errors import InputError
from echofusion.live.watch import FolderWatcher, is_volume_name, natural_key


class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def names(paths):
    return [p.name for p in paths]


def test_temporary_names_are_not_volumes():
    for name in ("0001.nii.gz", "a.nrrd", "x.mha", "FRAME.NII"):
        assert is_volume_name(name), name
    for name in (".0001.nii.gz", "0001.nii.gz.part", "0001.nii.gz.tmp", "0001.nii.gz~", "0001.nii.gz.partial",
                 "STOP", "notes.txt", "0001.nii.gz.crdownload"):
        assert not is_volume_name(name), name
    assert sorted(["f10.nii", "f2.nii", "f1.nii"], key=natural_key) == ["f1.nii", "f2.nii", "f10.nii"]


def test_a_file_is_handed_out_once_after_it_settled(tmp_path):
    clock = Clock()
    w = FolderWatcher(tmp_path, settle_s=0.5, clock=clock)
    (tmp_path / "f2.nii").write_bytes(b"x" * 10)
    (tmp_path / "f10.nii").write_bytes(b"x" * 10)
    (tmp_path / ".f3.nii.part").write_bytes(b"x")      # a writer's temporary name: never
    assert w.poll() == []                                # first sight: not settled yet
    clock.t = 0.4
    assert w.poll() == []
    clock.t = 0.6
    ready = w.poll()
    assert names(ready) == ["f2.nii", "f10.nii"]         # natural order
    for p in ready:
        w.taken(p)
    clock.t = 5.0
    assert w.poll() == []                                # each once
    os.rename(tmp_path / ".f3.nii.part", tmp_path / "f3.nii")   # write-then-rename: a new final name
    assert w.poll() == []
    clock.t = 5.6
    assert names(w.poll()) == ["f3.nii"]


def test_a_growing_file_holds_back_the_later_ones(tmp_path):
    clock = Clock()
    w = FolderWatcher(tmp_path, settle_s=0.5, clock=clock)
    slow = tmp_path / "0001.nii"
    slow.write_bytes(b"x" * 10)
    (tmp_path / "0002.nii").write_bytes(b"y" * 10)
    assert w.poll() == []
    clock.t = 0.3
    with open(slow, "ab") as f:                          # still being written
        f.write(b"x" * 10)
    clock.t = 0.7
    assert w.poll() == []                                # 0001 changed: not settled, and 0002 waits behind it
    clock.t = 1.3
    assert names(w.poll()) == ["0001.nii", "0002.nii"]


def test_an_unreadable_file_is_retried_when_it_changes_and_skipped_when_it_does_not(tmp_path):
    clock = Clock()
    w = FolderWatcher(tmp_path, settle_s=0.5, give_up_s=10, clock=clock)
    bad = tmp_path / "0001.nii"
    bad.write_bytes(b"half")
    (tmp_path / "0002.nii").write_bytes(b"fine")
    w.poll()
    clock.t = 1.0
    assert names(w.poll())[0] == "0001.nii"
    w.failed(bad, "truncated")
    clock.t = 2.0
    assert w.poll() == []                                # unchanged and unreadable: waits, 0002 behind it
    bad.write_bytes(b"half and the rest")                # the writer went on: read it again once settled
    assert w.poll() == []
    clock.t = 2.6
    assert names(w.poll())[0] == "0001.nii"
    w.failed(bad, "still broken")
    clock.t = 20.0                                       # unchanged for give_up_s: skipped, 0002 goes on
    assert names(w.poll()) == ["0002.nii"]
    assert w.skipped == [("0001.nii", "still broken")]


def test_time_order_and_bad_arguments(tmp_path):
    clock = Clock()
    for name, mtime in (("b.nii", 100), ("a.nii", 200)):
        (tmp_path / name).write_bytes(b"x")
        os.utime(tmp_path / name, (mtime, mtime))
    w = FolderWatcher(tmp_path, settle_s=0, order="time", clock=clock)
    w.poll()
    assert names(w.poll()) == ["b.nii", "a.nii"]
    with pytest.raises(InputError):
        FolderWatcher(tmp_path / "missing")
    with pytest.raises(InputError):
        FolderWatcher(tmp_path, order="size")
