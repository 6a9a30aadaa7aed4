import json

import numpy as np
import pytest
import SimpleITK as sitk

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.formats4d import read_4d, write_4d
from echofusion.io.sequence import SequenceWriter, read_sequence, write_sequence
from echofusion.io.volume import Volume


def _frames(rng, n=3):
    grid = dict(spacing_zyx_mm=(1.0, 0.5, 0.5), origin_xyz_mm=(-4.0, 0.0, -4.0))
    vols = [Volume((rng.random((5, 6, 7)) * 255).astype(np.uint8), **grid) for _ in range(n)]
    labels = [Volume((v.array > 128).astype(np.uint8), **grid) for v in vols]
    poses = [se3.from_rotvec_deg(rng.normal(0, 20, 3), rng.normal(0, 10, 3)) for _ in range(n)]
    return vols, labels, poses


def _write(tmp_path, rng, n=3, visible=None):
    vols, labels, poses = _frames(rng, n)
    probe = SectorGeometry(apex_mm=(0.0, -25.0, 0.0), azimuth_fov_deg=75.0, elevation_fov_deg=65.0)
    out = tmp_path / "seq"
    with SequenceWriter(out, target="fetal-head", probe=probe, meta={"simulation": {"seed": 3}}) as w:
        for i in range(n):
            seen = visible is None or visible[i]
            w.add_frame(vols[i], time_s=0.1 * i, label=labels[i], T_target_from_volume=poses[i] if seen else None,
                        extra_volumes={"weak_label": labels[i]}, extra={"target_visible": seen})
    return out, vols, labels, poses, probe


def test_sequence_folder_round_trip(tmp_path, rng):
    out, vols, labels, poses, probe = _write(tmp_path, rng, visible=[True, False, True])
    seq = read_sequence(out)
    assert len(seq) == 3 and seq.target == "fetal-head"
    np.testing.assert_allclose(seq.times_s, [0.0, 0.1, 0.2])
    for i in range(3):
        np.testing.assert_array_equal(seq.volume(i).array, vols[i].array)
        np.testing.assert_array_equal(seq.label(i).array, labels[i].array)
        np.testing.assert_array_equal(seq.extra_volume(i, "weak_label").array, labels[i].array)
        assert seq.volume(i).same_grid(vols[i])
    assert sorted(seq.groundtruth) == [0, 2]
    np.testing.assert_allclose(seq.groundtruth_pose(2), poses[2], atol=1e-6)
    assert seq.groundtruth_pose(1) is None
    assert seq.probe == probe
    assert seq.meta["simulation"] == {"seed": 3}
    assert seq.frames[1].extra["target_visible"] is False
    # the shared format: keys of DESIGN.md, TUM lines with 8 numbers
    doc = json.loads((out / "sequence.json").read_text())
    assert doc["format"] == "echofusion-sequence" and doc["version"] == 1
    assert doc["frames"][0]["volume"] == "volumes/0000.nii.gz" and doc["frames"][0]["label"] == "labels/0000.nii.gz"
    assert set(doc["probe"]) >= {"apex_mm", "beam_axis", "azimuth_fov_deg", "elevation_fov_deg"}
    lines = (out / "groundtruth.tum").read_text().split("\n")
    assert len([l for l in lines if l]) == 2 and all(len(l.split()) == 8 for l in lines if l)
    # volumes load with plain SimpleITK
    assert sitk.ReadImage(str(out / "volumes" / "0001.nii.gz")).GetSize() == (7, 6, 5)


def test_writer_leaves_nothing_on_error(tmp_path, rng):
    vols, _, _ = _frames(rng, 1)
    with pytest.raises(RuntimeError):
        with SequenceWriter(tmp_path / "seq") as w:
            w.add_frame(vols[0], 0.0)
            raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_writer_refuses_empty_and_existing(tmp_path, rng):
    with pytest.raises(InputError, match="empty"):
        with SequenceWriter(tmp_path / "seq"):
            pass
    (tmp_path / "seq").mkdir()
    with pytest.raises(InputError, match="exists"):
        SequenceWriter(tmp_path / "seq")


def test_plain_folder_sorted_by_name(tmp_path, rng):
    vols, _, _ = _frames(rng, 3)
    folder = tmp_path / "plain"
    folder.mkdir()
    for name, v in zip(["b.nrrd", "a.nii.gz", "c.mha"], vols):
        sitk.WriteImage(v.to_sitk(), str(folder / name))
    (folder / "notes.txt").write_text("not a volume")
    seq = read_sequence(folder)
    assert len(seq) == 3
    np.testing.assert_array_equal(seq.volume(0).array, vols[1].array)  # a.nii.gz first
    np.testing.assert_array_equal(seq.volume(2).array, vols[2].array)


@pytest.mark.parametrize("name", ["seq.nii.gz", "seq.seq.nrrd", "seq.mha"])
def test_4d_round_trip(tmp_path, rng, oblique_volume, name):
    vols = [oblique_volume.with_array(oblique_volume.array * k) for k in range(1, 5)]
    times = [0.0, 0.25, 0.5, 0.75]
    write_4d(vols, times, tmp_path / name)
    back, back_times = read_4d(tmp_path / name)
    assert len(back) == 4
    np.testing.assert_allclose(back_times, times, atol=1e-6)
    for a, b in zip(vols, back):
        np.testing.assert_allclose(b.array, a.array, rtol=1e-6)
        assert b.same_grid(a, atol=1e-4)
    seq = read_sequence(tmp_path / name)
    assert len(seq) == 4 and seq.volume(3).same_grid(vols[3], atol=1e-4)


def test_seq_nrrd_is_slicer_layout(tmp_path, oblique_volume):
    import nrrd

    write_4d([oblique_volume] * 3, [0.0, 1.0, 2.5], tmp_path / "s.seq.nrrd")
    header = nrrd.read_header(str(tmp_path / "s.seq.nrrd"))
    assert list(header["kinds"]) == ["domain", "domain", "domain", "list"]
    assert list(header["sizes"]) == [8, 7, 6, 3]
    assert header["axis 3 index values"].split() == ["0", "1", "2.5"]
    assert header["DataNodeClassName"] == "vtkMRMLScalarVolumeNode"
    # Slicer's vtkITKImageSequenceReader takes the index name and unit from the list axis's
    # standard `labels` and `units` entries, and the index type from `axis 3 index type`
    assert list(header["labels"]) == ["", "", "", "time"] and list(header["units"]) == ["", "", "", "s"]
    assert header["axis 3 index type"] == "numeric"
    assert not any("quantity" in key for key in header)


def test_old_slicer_layout_list_axis_first(tmp_path, oblique_volume):
    import nrrd

    data = np.stack([oblique_volume.array.transpose(2, 1, 0) * k for k in (1, 2)], axis=0)  # (T, I, J, K)
    directions = (oblique_volume.direction * np.array(oblique_volume.spacing_xyz_mm)[None, :]).T
    header = {"space": "left-posterior-superior", "kinds": ["list", "domain", "domain", "domain"],
              "space directions": np.vstack([np.full((1, 3), np.nan), directions]),
              "space origin": np.array(oblique_volume.origin_xyz_mm), "axis 0 index values": "3 4"}
    nrrd.write(str(tmp_path / "old.seq.nrrd"), data, header, index_order="F")
    vols, times = read_4d(tmp_path / "old.seq.nrrd")
    np.testing.assert_allclose(times, [3.0, 4.0])
    np.testing.assert_allclose(vols[1].array, oblique_volume.array * 2, rtol=1e-6)
    assert vols[0].same_grid(oblique_volume, atol=1e-5)


def test_4d_requires_one_grid(tmp_path, rng):
    a = Volume(np.zeros((4, 4, 4), np.uint8))
    b = Volume(np.zeros((4, 4, 5), np.uint8))
    with pytest.raises(InputError, match="grid"):
        write_4d([a, b], [0, 1], tmp_path / "x.nii.gz")


def test_folder_to_4d_and_back(tmp_path, rng):
    out, vols, *_ = _write(tmp_path, rng)
    seq = read_sequence(out)
    write_4d([seq.volume(i) for i in range(len(seq))], seq.times_s, tmp_path / "s.seq.nrrd")
    write_sequence(read_sequence(tmp_path / "s.seq.nrrd"), tmp_path / "again")
    again = read_sequence(tmp_path / "again")
    np.testing.assert_allclose(again.times_s, seq.times_s, atol=1e-6)
    np.testing.assert_array_equal(again.volume(2).array, vols[2].array)


@pytest.mark.parametrize("case", ["missing", "empty_folder", "no_frames", "bad_json", "missing_volume", "bad_gt_time"])
def test_bad_sequences(tmp_path, rng, case):
    path = tmp_path / "seq"
    if case == "empty_folder":
        path.mkdir()
    elif case == "no_frames":
        path.mkdir()
        (path / "sequence.json").write_text(json.dumps({"format": "echofusion-sequence", "version": 1, "frames": []}))
    elif case == "bad_json":
        path.mkdir()
        (path / "sequence.json").write_text("{not json")
    elif case in ("missing_volume", "bad_gt_time"):
        path, *_ = _write(tmp_path, rng)
        if case == "missing_volume":
            (path / "volumes" / "0001.nii.gz").unlink()
        else:
            (path / "groundtruth.tum").write_text("9.5 0 0 0 0 0 0 1\n")
    with pytest.raises(InputError):
        read_sequence(path)


def test_write_sequence_keeps_weak_labels_extras_and_files(tmp_path, rng):
    out, vols, labels, poses, probe = _write(tmp_path, rng, visible=[True, False, True])
    (out / "surface.ply").write_text("ply placeholder")
    doc = json.loads((out / "sequence.json").read_text())
    doc["target_surface"] = "surface.ply"
    (out / "sequence.json").write_text(json.dumps(doc))
    write_sequence(read_sequence(out), tmp_path / "copy")
    copy = read_sequence(tmp_path / "copy")
    np.testing.assert_array_equal(copy.extra_volume(2, "weak_label").array, labels[2].array)
    assert copy.frames[1].extra["target_visible"] is False
    assert copy.file(copy.meta["target_surface"]).read_text() == "ply placeholder"
    assert sorted(copy.groundtruth) == [0, 2] and copy.probe == probe


@pytest.mark.parametrize("change", [{"version": "1a"}, {"frames": [{"volume": "volumes/0000.nii.gz", "time_s": "zero"}]},
                                    {"probe": {"apex_mm": 5}}, {"frames": ["not an object"]}])
def test_malformed_sequence_json_is_an_input_error(tmp_path, rng, change):
    out, *_ = _write(tmp_path, rng)
    doc = json.loads((out / "sequence.json").read_text())
    doc.update(change)
    (out / "sequence.json").write_text(json.dumps(doc))
    with pytest.raises(InputError):
        read_sequence(out)


def test_4d_nifti_keeps_start_time_and_refuses_uneven_times(tmp_path, oblique_volume):
    write_4d([oblique_volume] * 3, [5.0, 5.5, 6.0], tmp_path / "s.nii.gz")
    _, times = read_4d(tmp_path / "s.nii.gz")
    np.testing.assert_allclose(times, [5.0, 5.5, 6.0], atol=1e-6)
    with pytest.raises(InputError, match="unevenly"):
        write_4d([oblique_volume] * 3, [0.0, 0.5, 2.0], tmp_path / "u.nii.gz")
    write_4d([oblique_volume] * 3, [0.0, 0.5, 2.0], tmp_path / "u.seq.nrrd")  # per-frame times are fine there
    np.testing.assert_allclose(read_4d(tmp_path / "u.seq.nrrd")[1], [0.0, 0.5, 2.0])


def test_nrrd_without_space_directions(tmp_path):
    import nrrd

    nrrd.write(str(tmp_path / "x.nrrd"), np.zeros((3, 4, 5, 2), np.uint8), {"kinds": ["domain", "domain", "domain", "list"]})
    with pytest.raises(InputError, match="space directions"):
        read_4d(tmp_path / "x.nrrd")
