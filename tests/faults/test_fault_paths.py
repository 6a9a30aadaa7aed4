"""Paths in sequence.json stay inside the sequence folder, symbolic links included, and no command
writes outside its OUT (issue 13, item 2)."""

import json
import shutil

import pytest
from fault_helpers import one_line_error, run_cli

from echofusion.errors import InputError
from echofusion.io.sequence import read_sequence


def hostile(sequence, tmp_path, change):
    """A copy of ``sequence`` at tmp_path/a/b/seq whose sequence.json ``change(doc)`` edited."""
    seq = tmp_path / "a" / "b" / "seq"
    shutil.copytree(sequence, seq)
    doc = json.loads((seq / "sequence.json").read_text())
    change(doc)
    (seq / "sequence.json").write_text(json.dumps(doc))
    return seq


def outside_volume(sequence, tmp_path):
    """A real volume outside the sequence folder: tmp_path/elsewhere/x.nii.gz."""
    (tmp_path / "elsewhere").mkdir()
    target = tmp_path / "elsewhere" / "x.nii.gz"
    shutil.copyfile(sequence / "volumes" / "0000.nii.gz", target)
    return target


@pytest.mark.parametrize("how", ["absolute", "dotdot"])
def test_frame_volume_outside_is_refused(sequence, tmp_path, how):
    target = outside_volume(sequence, tmp_path)
    rel = str(target) if how == "absolute" else "../../../elsewhere/x.nii.gz"
    seq = hostile(sequence, tmp_path, lambda d: d["frames"][1].update(volume=rel))
    with pytest.raises(InputError, match="outside the sequence folder"):
        read_sequence(seq)
    for command in (["info", seq], ["run", seq, tmp_path / "out", "--segmenter", "oracle"],
                    ["convert", seq, tmp_path / "conv"]):
        rc, _, err = run_cli(*command)
        assert one_line_error(rc, err) and "outside the sequence folder" in err, (command, err)
    assert not (tmp_path / "out").exists() and not (tmp_path / "conv").exists()


def test_symbolic_link_out_of_the_folder_is_refused(sequence, tmp_path):
    target = outside_volume(sequence, tmp_path)
    seq = hostile(sequence, tmp_path, lambda d: None)
    (seq / "volumes" / "0002.nii.gz").unlink()
    (seq / "volumes" / "0002.nii.gz").symlink_to(target)
    with pytest.raises(InputError, match="outside the sequence folder"):
        read_sequence(seq)
    plain = tmp_path / "plain"
    plain.mkdir()
    (plain / "0.nii.gz").symlink_to(target)
    with pytest.raises(InputError, match="outside the sequence folder"):
        read_sequence(plain)


def test_groundtruth_outside_is_refused(sequence, tmp_path):
    seq = hostile(sequence, tmp_path, lambda d: d.update(groundtruth="/etc/passwd"))
    rc, _, err = run_cli("info", seq)
    assert one_line_error(rc, err) and "outside the sequence folder" in err, err


def test_surface_outside_is_refused(sequence, complete_run, tmp_path):
    seq = hostile(sequence, tmp_path, lambda d: d.update(target_surface="/etc/passwd"))
    with pytest.raises(InputError, match="outside the sequence folder"):
        read_sequence(seq).file("/etc/passwd")
    rc, _, err = run_cli("evaluate", seq, complete_run)
    assert one_line_error(rc, err) and "outside the sequence folder" in err, err


def test_convert_never_copies_from_or_writes_outside(sequence, tmp_path):
    (tmp_path / "outside").mkdir()
    (tmp_path / "outside" / "secret.txt").write_text("secret")
    seq = hostile(sequence, tmp_path, lambda d: d.update(notes="../../../outside/secret.txt"))
    out = tmp_path / "a" / "conv"
    rc, _, err = run_cli("convert", seq, out)
    assert one_line_error(rc, err) and "outside" in err, err
    assert sorted(p.name for p in (tmp_path / "outside").iterdir()) == ["secret.txt"]
    assert not out.exists()


def test_frame_key_with_dotdot_never_writes_outside(sequence, tmp_path):
    def change(doc):
        doc["frames"][0]["../../../../evil"] = doc["frames"][0]["volume"]

    seq = hostile(sequence, tmp_path, change)
    out = tmp_path / "a" / "conv"
    rc, _, err = run_cli("convert", seq, out)
    assert one_line_error(rc, err), err
    assert not out.exists()
    assert not [p for p in tmp_path.rglob("*evil*")]
