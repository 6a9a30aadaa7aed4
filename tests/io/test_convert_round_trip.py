"""``echofusion convert`` between every pair of sequence forms loses nothing: volumes (values,
dtype, grid), times, labels, weak labels (absent where absent), ground truth, probe geometry,
target, per-frame keys, metadata and the true surface file."""

import itertools

import nrrd
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from echofusion.cli.main import main
from echofusion.geometry import se3
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.sequence import SequenceWriter, read_sequence
from echofusion.io.trajectory import read_tum
from echofusion.io.volume import Volume, write_volume

FORMS = ["folder", "s.seq.nrrd", "s.nrrd", "s.nii.gz", "s.nii", "s.mha"]
PROBE = SectorGeometry(apex_mm=(0.0, -25.0, 1.0), azimuth_fov_deg=75.0, elevation_fov_deg=65.0)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """A sequence folder holding every kind of content: 4 frames on an oblique grid, labels,
    weak labels in frames 0 and 2 only, ground truth in frames 0, 1, 3, probe, target, metadata,
    a per-frame flag and a true-surface file."""
    rng = np.random.default_rng(7)
    root = tmp_path_factory.mktemp("ref")
    grid = dict(spacing_zyx_mm=(1.5, 0.8, 0.6), origin_xyz_mm=(-3.0, 4.0, 12.5),
                direction=Rotation.from_euler("xyz", [10, -20, 30], degrees=True).as_matrix())
    out = root / "seq"
    with SequenceWriter(out, target="fetal-head", probe=PROBE, meta={"simulation": {"seed": 3, "preset": "x"}}) as w:
        for i in range(4):
            vol = Volume(rng.random((5, 6, 7), dtype=np.float32) * 200, **grid)
            label = vol.with_array((vol.array > 100).astype(np.uint8))
            weak = {"weak_label": label.with_array((vol.array > 150).astype(np.uint8))} if i % 2 == 0 else {}
            T = se3.from_rotvec_deg(rng.normal(0, 20, 3), rng.normal(0, 10, 3)) if i != 2 else None
            w.add_frame(vol, time_s=0.25 * i, label=label, T_target_from_volume=T, extra_volumes=weak,
                        extra={"target_visible": i != 2})
        w.add_file("target_surface.ply", lambda p: p.write_bytes(b"ply\nnot parsed here\n"), key="target_surface")
    return out


def _convert(src, dst, *extra):
    assert main(["convert", str(src), str(dst), *extra]) == 0


def assert_same_sequence(a, b):
    assert len(a) == len(b)
    np.testing.assert_allclose(b.times_s, a.times_s, atol=1e-9)
    assert b.target == a.target and b.probe == a.probe
    assert [f.index for f in b.frames] == [f.index for f in a.frames]
    assert [f.extra.get("target_visible") for f in b.frames] == [f.extra.get("target_visible") for f in a.frames]
    assert sorted(b.groundtruth) == sorted(a.groundtruth)
    for k in a.groundtruth:
        np.testing.assert_allclose(b.groundtruth[k], a.groundtruth[k], atol=1e-6)
    assert b.meta["simulation"] == a.meta["simulation"]
    assert b.file(b.meta["target_surface"]).read_bytes() == a.file(a.meta["target_surface"]).read_bytes()
    for i in range(len(a)):
        pairs = [(a.volume(i), b.volume(i)), (a.label(i), b.label(i)),
                 (a.extra_volume(i, "weak_label"), b.extra_volume(i, "weak_label"))]
        for va, vb in pairs:
            if va is None:
                assert vb is None
                continue
            assert vb.array.dtype == va.array.dtype
            np.testing.assert_array_equal(vb.array, va.array)
            assert vb.same_grid(va, atol=1e-4)


@pytest.mark.parametrize("first,second", list(itertools.product(FORMS, FORMS)))
def test_convert_every_pair_is_lossless(tmp_path, reference, first, second):
    a = tmp_path / ("a" if first == "folder" else "a_" + first)
    b = tmp_path / ("b" if second == "folder" else "b_" + second)
    _convert(reference, a)
    _convert(a, b)
    assert_same_sequence(read_sequence(reference), read_sequence(b))


@pytest.mark.parametrize("form", FORMS)
def test_plain_folder_converts_to_every_form(tmp_path, reference, form):
    plain = tmp_path / "plain"
    plain.mkdir()
    ref = read_sequence(reference)
    for i in range(len(ref)):
        write_volume(ref.volume(i), plain / f"{i:03d}.nrrd")
    out = tmp_path / ("o" if form == "folder" else form)
    _convert(plain, out)
    back = read_sequence(out)
    assert len(back) == len(ref) and back.frame_volume_keys() == [] and not back.groundtruth
    for i in range(len(ref)):
        np.testing.assert_array_equal(back.volume(i).array, ref.volume(i).array)
        assert back.volume(i).same_grid(ref.volume(i), atol=1e-4)


def test_companions_are_named_after_the_file_and_slicer_reads_them_as_label_maps(tmp_path, reference):
    _convert(reference, tmp_path / "s.seq.nrrd")
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["s.groundtruth.tum", "s.label.seq.nrrd", "s.seq.nrrd", "s.sequence.json",
                     "s.target_surface.ply", "s.weak_label.seq.nrrd"]
    volumes = nrrd.read_header(str(tmp_path / "s.seq.nrrd"))
    labels = nrrd.read_header(str(tmp_path / "s.label.seq.nrrd"))
    assert volumes["DataNodeClassName"] == "vtkMRMLScalarVolumeNode"
    assert labels["DataNodeClassName"] == "vtkMRMLLabelMapVolumeNode"
    assert labels["type"] in ("uint8", "unsigned char")
    times, _ = read_tum(tmp_path / "s.groundtruth.tum")
    np.testing.assert_allclose(times, [0.0, 0.25, 0.75])


def test_volumes_only_warns_naming_what_is_left_out(tmp_path, reference, capsys):
    _convert(reference, tmp_path / "s.nii.gz", "--volumes-only")
    err = capsys.readouterr().err
    assert "warning" in err and "one time step" in err
    for word in ("labels", "weak labels", "ground truth (3 poses)", "probe geometry", "'fetal-head'",
                 "target_surface", "target_visible", "simulation"):
        assert word in err, word
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.nii.gz"]
    assert len(read_sequence(tmp_path / "s.nii.gz")) == 4


def test_convert_refuses_existing_companions(tmp_path, reference, capsys):
    (tmp_path / "s.label.seq.nrrd").write_text("someone else's")
    assert main(["convert", str(reference), str(tmp_path / "s.seq.nrrd")]) == 2
    assert "s.label.seq.nrrd" in capsys.readouterr().err
    assert not (tmp_path / "s.seq.nrrd").exists()


def test_a_sidecar_naming_a_missing_companion_is_one_clear_error(tmp_path, reference, capsys):
    _convert(reference, tmp_path / "s.mha")
    (tmp_path / "s.label.mha").unlink()
    assert main(["info", str(tmp_path / "s.mha")]) == 2
    assert "s.label.mha" in capsys.readouterr().err


def test_ground_truth_in_metres_for_evo_reads_back_in_mm(tmp_path, reference):
    _convert(reference, tmp_path / "m", "--trajectory-units", "m")
    text = (tmp_path / "m" / "groundtruth.tum").read_text()
    assert text.startswith("#") and "translation unit: m" in text.splitlines()[0]
    assert_same_sequence(read_sequence(reference), read_sequence(tmp_path / "m"))
    ref = read_sequence(reference)
    t0 = float(text.splitlines()[1].split()[1])
    assert t0 == pytest.approx(ref.groundtruth[0][0, 3] / 1000.0, abs=1e-9)
