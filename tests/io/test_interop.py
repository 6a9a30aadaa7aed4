"""Files for 3D Slicer, ITK and PLUS read back with SimpleITK, pynrrd, slicerio and our PLUS reader
with the same geometry and poses."""

import json
from pathlib import Path
import xml.etree.ElementTree as ET

import nrrd
import numpy as np
import pytest
import SimpleITK as sitk
import slicerio
from scipy.spatial.transform import Rotation

from echofusion.cli.main import main
from echofusion.geometry import se3
from echofusion.io.interop import write_interop_files
from echofusion.io.mesh import write_mesh
from echofusion.io.plus import plus_frames_of_volumes, read_plus_sequence, write_plus_sequence
from echofusion.io.sequence import SequenceWriter, read_sequence
from echofusion.io.slicer import (read_itk_transform, read_seg_nrrd, read_transform_sequence, ras_from_lps,
                                  write_itk_transform, write_seg_nrrd, write_transform_sequence)
from echofusion.io.trajectory import write_tum
from echofusion.io.volume import Volume, write_volume

GRID = dict(spacing_zyx_mm=(1.5, 0.8, 0.6), origin_xyz_mm=(-3.0, 4.0, 12.5),
            direction=Rotation.from_euler("xyz", [10, -20, 30], degrees=True).as_matrix())


def _poses(rng, n):
    return [se3.from_rotvec_deg(rng.normal(0, 20, 3), rng.normal(0, 10, 3)) for _ in range(n)]


@pytest.mark.parametrize("suffix", [".tfm", ".h5"])
def test_itk_transform_places_the_child_in_the_parent_frame(tmp_path, rng, suffix):
    T = _poses(rng, 1)[0]  # T_model_from_volume
    write_itk_transform(tmp_path / f"t{suffix}", T)
    np.testing.assert_allclose(read_itk_transform(tmp_path / f"t{suffix}"), T, atol=1e-9)
    # ITK's resampling convention: the file maps parent (model) points to child (volume) points
    tx = sitk.ReadTransform(str(tmp_path / f"t{suffix}"))
    q = rng.normal(0, 30, 3)
    np.testing.assert_allclose(tx.TransformPoint(tuple(q)), (se3.invert(T) @ [*q, 1])[:3], atol=1e-9)


def test_itk_transform_resamples_a_volume_into_the_model_frame(tmp_path, rng):
    """A bright voxel of a volume lands, through sitk.Resample with the .tfm, at T_model_from_volume @ p."""
    volume = Volume(np.zeros((12, 14, 16), np.float32), **GRID)
    volume.array[6, 7, 8] = 1.0
    T = _poses(rng, 1)[0]
    write_itk_transform(tmp_path / "t.tfm", T)
    p_model = (T @ [*volume.physical_points(np.array([[8, 7, 6]]))[0], 1])[:3]
    reference = sitk.Image(41, 41, 41, sitk.sitkFloat32)
    reference.SetSpacing((0.5, 0.5, 0.5))
    reference.SetOrigin(tuple(p_model - 10.0))
    out = sitk.GetArrayFromImage(sitk.Resample(volume.to_sitk(), reference, sitk.ReadTransform(str(tmp_path / "t.tfm")),
                                               sitk.sitkLinear, 0.0))
    peak = np.array(np.unravel_index(np.argmax(out), out.shape))[::-1]  # (x, y, z) index
    np.testing.assert_allclose(reference.TransformContinuousIndexToPhysicalPoint(peak.astype(float).tolist()),
                               p_model, atol=0.5)


def test_transform_sequence_holds_ras_to_parent_matrices(tmp_path, rng):
    poses = _poses(rng, 4)
    write_transform_sequence(tmp_path / "VolumeToModel.seq.mha", [0.0, 0.1, 0.25, 0.4], poses)
    times, back = read_transform_sequence(tmp_path / "VolumeToModel.seq.mha")
    np.testing.assert_allclose(times, [0.0, 0.1, 0.25, 0.4])
    np.testing.assert_allclose(back, poses, atol=1e-8)
    text = (tmp_path / "VolumeToModel.seq.mha").read_text()
    assert "DimSize = 0 0 4" in text and text.rstrip().endswith("ElementDataFile = LOCAL")
    line = next(l for l in text.splitlines() if l.startswith("Seq_Frame0002_VolumeToModelTransform ="))
    ras = np.array(line.split("=")[1].split(), float).reshape(4, 4)
    np.testing.assert_allclose(ras, ras_from_lps(poses[2]), atol=1e-8)
    assert ras[0, 3] == pytest.approx(-poses[2][0, 3]) and ras[2, 3] == pytest.approx(poses[2][2, 3])


def test_seg_nrrd_reads_back_with_slicerio(tmp_path, rng):
    label = Volume((rng.random((6, 7, 8)) > 0.7).astype(np.uint8), **GRID)
    write_seg_nrrd(tmp_path / "s.seg.nrrd", label, name="fetal-head")
    seg = slicerio.read_segmentation(str(tmp_path / "s.seg.nrrd"))
    assert slicerio.segment_names(seg) == ["fetal-head"]
    np.testing.assert_allclose(seg["ijkToLPS"], label.T_volume_from_index(), atol=1e-6)
    np.testing.assert_array_equal(slicerio.segment_mask(seg, "fetal-head"), label.array.transpose(2, 1, 0) > 0)
    back = read_seg_nrrd(tmp_path / "s.seg.nrrd", "fetal-head")
    np.testing.assert_array_equal(back.array, label.array)
    assert back.same_grid(label, atol=1e-6)


@pytest.mark.parametrize("name", ["f.igs.mha", "f.igs.nrrd"])
def test_plus_sequence_reads_back_in_place(tmp_path, rng, name):
    """Every slice of every volume, read by our PLUS reader, has each pixel where the volume's
    voxel lies in the model frame (T_model_from_volume @ voxel position)."""
    volumes = [Volume((rng.random((4, 5, 6)) * 255).astype(np.uint8), **GRID) for _ in range(3)]
    poses, times = _poses(rng, 3), [0.0, 0.5, 1.0]
    frames, T_ref_from_image, frame_times = plus_frames_of_volumes(volumes, poses, times)
    assert frames.shape == (12, 5, 6)
    write_plus_sequence(tmp_path / name, frames, T_ref_from_image, frame_times)
    plus = read_plus_sequence(tmp_path / name, None)
    assert len(plus.volumes) == 12 and plus.orthogonality_error < 1e-6
    np.testing.assert_allclose(plus.times_s, np.repeat(times, 4))
    for k, thin in enumerate(plus.volumes):
        v, z = divmod(k, 4)
        np.testing.assert_array_equal(thin.array[0], volumes[v].array[z])
        idx = np.array([[0, 0, 0], [5, 4, 0], [2, 3, 0]], float)
        expected = (np.c_[volumes[v].physical_points(idx + [0, 0, z]), np.ones(3)] @ poses[v].T)[:, :3]
        np.testing.assert_allclose(thin.physical_points(idx), expected, atol=1e-6)


def _sequence(tmp_path, rng, n=3):
    out = tmp_path / "seq"
    with SequenceWriter(out, target="fetal-head") as w:
        for i in range(n):
            vol = Volume((rng.random((4, 5, 6)) * 255).astype(np.uint8), **GRID)
            w.add_frame(vol, 0.5 * i, label=vol.with_array((vol.array > 128).astype(np.uint8)),
                        T_target_from_volume=np.eye(4))
        w.add_file("target_surface.ply", lambda p: write_mesh(p, np.eye(3), [[0, 1, 2]]), key="target_surface")
    return out


def test_export_writes_every_file_and_they_agree(tmp_path, rng, capsys):
    seq_dir = _sequence(tmp_path, rng)
    run = tmp_path / "run"
    poses = _poses(rng, 3)
    write_tum(run / "trajectory.tum", [0.0, 1.0], [poses[0], poses[2]])  # frame 1 was not localised
    write_mesh(run / "mesh.ply", np.eye(3), [[0, 1, 2]])
    seq = read_sequence(seq_dir)
    for i in range(3):  # the network's labels of the run
        write_volume(seq.volume(i).with_array((seq.volume(i).array > 200).astype(np.uint8)),
                     run / "segmentations" / f"{i:04d}.nii.gz")
    T_target_from_model = _poses(rng, 1)[0]
    (run / "evaluation.json").write_text(json.dumps({"T_target_from_model": T_target_from_model.tolist()}))
    _seal(run, range(3))
    assert main(["export", str(run), str(seq_dir), str(tmp_path / "x")]) == 0
    x = tmp_path / "x"
    names = sorted(str(p.relative_to(x)) for p in x.rglob("*") if p.is_file())
    assert names == ["plus/VolumeReconstructor.xml", "plus/frames.igs.mha", "slicer/TargetToModel.tfm",
                     "slicer/VolumeToModel.seq.mha", "slicer/labels.seq.nrrd", "slicer/load_in_slicer.py",
                     "slicer/mesh.ply", "slicer/scene.mrml", "slicer/segmentations.seq.nrrd", "slicer/target_surface.ply",
                     "slicer/transforms/VolumeToModel_0000.tfm",
                     "slicer/transforms/VolumeToModel_0002.tfm", "slicer/volumes.seq.nrrd"]
    np.testing.assert_allclose(read_itk_transform(x / "slicer/transforms/VolumeToModel_0002.tfm"), poses[2], atol=1e-6)
    np.testing.assert_allclose(read_itk_transform(x / "slicer/TargetToModel.tfm"),
                               np.linalg.inv(T_target_from_model), atol=1e-6)
    times, back = read_transform_sequence(x / "slicer/VolumeToModel.seq.mha")
    np.testing.assert_allclose(times, [0.0, 1.0])
    np.testing.assert_allclose(back, [poses[0], poses[2]], atol=1e-6)
    assert nrrd.read_header(str(x / "slicer/labels.seq.nrrd"))["DataNodeClassName"] == "vtkMRMLLabelMapVolumeNode"
    assert len(read_sequence(x / "slicer/volumes.seq.nrrd")) == 3
    segs = read_sequence(x / "slicer/segmentations.seq.nrrd")
    np.testing.assert_array_equal(segs.volume(2).array, (seq.volume(2).array > 200).astype(np.uint8))
    plus = read_plus_sequence(x / "plus/frames.igs.mha", None)
    assert len(plus.volumes) == 2 * 4  # the localised frames' slices
    rec = ET.parse(x / "plus/VolumeReconstructor.xml").getroot().find("VolumeReconstruction")
    assert rec.get("ReferenceCoordinateFrame") == "Reference" and rec.get("ImageCoordinateFrame") == "Image"
    assert rec.get("OutputSpacing") == "0.6 0.6 0.6" and rec.get("ClipRectangleSize") == "6 5"
    compile((x / "slicer/load_in_slicer.py").read_text(), "load_in_slicer.py", "exec")
    _check_scene(x / "slicer" / "scene.mrml")


def _check_scene(path):
    """Every node reference resolves, every storage node names a file beside the scene that our
    readers read, and the true surface sits under the TargetToModel transform."""
    root = ET.parse(path).getroot()
    assert root.tag == "MRML"
    ids = {node.get("id"): node for node in root}
    for node in root:
        for key, value in node.attrib.items():
            if key.endswith("NodeRef") and key != "colorNodeRef":
                assert value in ids, (node.get("id"), key, value)
        for reference in filter(None, node.get("references", "").split(";")):
            assert reference.split(":")[1] in ids
        if node.tag.endswith("Storage"):
            assert (path.parent / node.get("fileName")).is_file(), node.get("fileName")
    models = {n.get("name"): n for n in root.iter("Model")}
    assert set(models) == {"mesh", "target_surface"} and "transformNodeRef" not in models["mesh"].attrib
    parent = ids[models["target_surface"].get("transformNodeRef")]
    assert parent.tag == "LinearTransform" and parent.get("name") == "TargetToModel"
    assert ids[parent.get("storageNodeRef")].get("fileName") == "TargetToModel.tfm"
    assert all(ids[m.get("storageNodeRef")].get("coordinateSystem") == "LPS" for m in models.values())


def test_export_without_localised_frames_is_one_clear_error(tmp_path, rng, capsys):
    seq_dir = _sequence(tmp_path, rng)
    write_tum(tmp_path / "run" / "trajectory.tum", [], [])
    write_mesh(tmp_path / "run" / "mesh.ply", np.eye(3), [[0, 1, 2]])
    _seal(tmp_path / "run", range(3))
    assert main(["export", str(tmp_path / "run"), str(seq_dir), str(tmp_path / "x")]) == 2
    assert "no localised frame" in capsys.readouterr().err


def test_export_refuses_an_incomplete_run(tmp_path, rng, capsys):
    seq_dir = _sequence(tmp_path, rng)
    write_tum(tmp_path / "run" / "trajectory.tum", [0.0], [np.eye(4)])
    assert main(["export", str(tmp_path / "run"), str(seq_dir), str(tmp_path / "x")]) == 2
    assert "not a complete run" in capsys.readouterr().err


def _seal(run, frames):
    """Complete a hand-built run folder as ``echofusion run`` does (fragments, metrics, record last)."""
    from echofusion.io.run_folder import RunFolder, seal

    run = Path(run)
    (run / "fragments.json").write_text(json.dumps({"policy": "relocalise", "frames": []}))
    (run / "metrics.json").write_text(json.dumps({"frames": len(list(frames))}))
    seal(RunFolder(run), list(frames))


def test_interop_refuses_frames_outside_the_sequence(tmp_path, rng):
    seq = read_sequence(_sequence(tmp_path, rng))
    with pytest.raises(Exception, match="does not have"):
        write_interop_files(tmp_path / "x", seq, {5: np.eye(4)})


def test_plus_export_compounds_back_to_the_scene(tmp_path, rng):
    """The PLUS files, compounded by ``echofusion compound --plus-config`` (the same inputs PLUS's
    VolumeReconstructor takes), give back a field that every frame saw at its pose: f(p_model)."""
    def field(p):  # intensity at model-frame points (N, 3), mm
        return 100.0 + 60.0 * np.sin(p[:, 0] / 6.0) * np.cos(p[:, 1] / 7.0) + 0.5 * p[:, 2]

    out = tmp_path / "seq"
    poses = [se3.from_rotvec_deg(rng.normal(0, 8, 3), rng.normal(0, 2, 3)) for _ in range(3)]
    grid = dict(spacing_zyx_mm=(1.0, 1.0, 1.0), origin_xyz_mm=(-10.0, -10.0, -10.0))
    with SequenceWriter(out) as w:
        for i, T in enumerate(poses):
            vol = Volume(np.zeros((20, 20, 20), np.float32), **grid)
            idx = np.stack(np.meshgrid(*[np.arange(20)] * 3, indexing="ij"), -1).reshape(-1, 3)[:, ::-1]  # (x, y, z)
            p_model = (np.c_[vol.physical_points(idx), np.ones(len(idx))] @ T.T)[:, :3]
            vol.array[idx[:, 2], idx[:, 1], idx[:, 0]] = field(p_model)
            w.add_frame(vol, 0.5 * i)
    write_interop_files(tmp_path / "x", read_sequence(out), dict(enumerate(poses)))
    assert main(["compound", str(tmp_path / "x/plus/frames.igs.mha"), str(tmp_path / "c.nii.gz"),
                 "--plus-config", str(tmp_path / "x/plus/VolumeReconstructor.xml")]) == 0
    from echofusion.io.volume import read_volume

    comp = read_volume(tmp_path / "c.nii.gz")
    idx = np.stack(np.meshgrid(*[np.arange(n) for n in comp.shape[::-1]], indexing="ij"), -1).reshape(-1, 3)
    values = comp.array[idx[:, 2], idx[:, 1], idx[:, 0]]
    inside = values > 0
    assert inside.sum() > 0.8 * 20 ** 3  # about one volume's worth of voxels (plus a margin around)
    truth = field(comp.physical_points(idx[inside]))
    error = np.abs(values[inside] - truth)
    assert np.median(error) < 0.5 and np.percentile(error, 90) < 1.5  # of a 240-wide range (measured 0.20, 0.64)
