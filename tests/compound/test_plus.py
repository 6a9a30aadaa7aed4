"""PLUS tracked sequences: transforms composed as PLUS does, and compounding against PLUS's output."""

import numpy as np
import pytest
import SimpleITK as sitk

from echofusion.compound import CompoundConfig, Compounder
from echofusion.errors import InputError
from echofusion.evaluate.similarity import ncc
from echofusion.geometry import se3
from echofusion.io.plus import read_plus_config, read_plus_sequence
from echofusion.io.volume import read_volume

CONFIG_XML = """<PlusConfiguration version="2.1">
  <CoordinateDefinitions>
    <Transform From="Image" To="Probe" Matrix="{m}" />
  </CoordinateDefinitions>
  <VolumeReconstruction OutputSpacing="0.5 0.5 0.5" CompoundingMode="MEAN" Interpolation="LINEAR"
    ClipRectangleOrigin="0 0" ClipRectangleSize="12 10" />
</PlusConfiguration>
"""


def _flat(T):
    return " ".join(f"{v:.10g}" for v in np.asarray(T).ravel())


def write_igs(path, frames, probe_poses, reference_poses, statuses=None):
    image = sitk.GetImageFromArray(np.stack(frames))  # (frames, rows, columns)
    for k, (P, R) in enumerate(zip(probe_poses, reference_poses)):
        image.SetMetaData(f"Seq_Frame{k:04d}_ProbeToTrackerTransform", _flat(P))
        image.SetMetaData(f"Seq_Frame{k:04d}_ProbeToTrackerTransformStatus", (statuses or ["OK"] * len(frames))[k])
        image.SetMetaData(f"Seq_Frame{k:04d}_ReferenceToTrackerTransform", _flat(R))
        image.SetMetaData(f"Seq_Frame{k:04d}_ReferenceToTrackerTransformStatus", "OK")
        image.SetMetaData(f"Seq_Frame{k:04d}_Timestamp", f"{10 + 0.1 * k:.3f}")
    sitk.WriteImage(image, str(path))


def test_frames_land_where_plus_puts_them(tmp_path):
    rng = np.random.default_rng(0)
    image_to_probe = se3.from_rotvec_deg([0, 0, 90], [5.0, 1.0, -2.0]) @ np.diag([0.2, 0.3, 0.25, 1.0])
    (tmp_path / "c.xml").write_text(CONFIG_XML.format(m=_flat(image_to_probe)))
    probes = [se3.from_rotvec_deg(rng.normal(0, 20, 3), rng.normal(0, 30, 3)) for _ in range(3)]
    refs = [se3.from_rotvec_deg(rng.normal(0, 20, 3), rng.normal(0, 30, 3)) for _ in range(3)]
    frames = [rng.integers(0, 255, (10, 12), dtype=np.uint8) for _ in range(3)]
    write_igs(tmp_path / "s.igs.mha", frames, probes, refs, statuses=["OK", "INVALID", "OK"])
    config = read_plus_config(tmp_path / "c.xml")
    assert config.output_spacing_mm == (0.5, 0.5, 0.5) and config.compounding_mode == "MEAN"
    seq = read_plus_sequence(tmp_path / "s.igs.mha", config.T_probe_from_image, slab_thickness_mm=0.5)
    assert seq.frame_numbers == [0, 2]  # the frame with an invalid probe transform is dropped
    np.testing.assert_allclose(seq.times_s, [10.0, 10.2])
    assert seq.orthogonality_error < 1e-9
    for vol, T, k in zip(seq.volumes, seq.T_reference_from_volume, seq.frame_numbers):
        np.testing.assert_array_equal(vol.array[0], frames[k])
        pixel = np.array([7.0, 4.0, 0.0, 1.0])  # column 7, row 4
        expected = (np.linalg.inv(refs[k]) @ probes[k] @ image_to_probe @ pixel)[:3]
        got = se3.apply(T, vol.physical_points(np.array([[7.0, 4.0, 0.0]]))[0])
        np.testing.assert_allclose(got, expected, atol=1e-9)
        assert vol.spacing_zyx_mm == pytest.approx((0.5, 0.3, 0.2))


def test_bad_plus_inputs(tmp_path):
    (tmp_path / "c.xml").write_text("<PlusConfiguration><CoordinateDefinitions/></PlusConfiguration>")
    with pytest.raises(InputError, match="Image-to-Probe"):
        read_plus_config(tmp_path / "c.xml")
    (tmp_path / "bad.xml").write_text("<Plus")
    with pytest.raises(InputError, match="XML"):
        read_plus_config(tmp_path / "bad.xml")
    sitk.WriteImage(sitk.GetImageFromArray(np.zeros((2, 4, 4), np.uint8)), str(tmp_path / "plain.igs.mha"))
    with pytest.raises(InputError, match="ProbeToTracker"):
        read_plus_sequence(tmp_path / "plain.igs.mha", np.eye(4))


def test_spine_phantom_matches_plus_reconstruction(real_data):
    """MEAN + linear into PLUS's own output grid: high correlation with PLUS where both have data."""
    plus = real_data / "plus"
    config = read_plus_config(plus / "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml")
    seq = read_plus_sequence(plus / "SpinePhantomFreehand.igs.mha", config.T_probe_from_image,
                             slab_thickness_mm=0.5, shrink=6)
    reference = read_volume(plus / "SpinePhantomFreehandReconstructed.mha")
    comp = Compounder(reference, CompoundConfig(mode="mean", interpolation="linear"))
    for v, T in zip(seq.volumes, seq.T_reference_from_volume):
        comp.add(v, T)
    ours, covered = comp.result().array.astype(float), comp.covered()
    theirs = reference.array.astype(float)
    both = covered & (theirs > 0)
    assert both.sum() > 100_000
    assert ncc(ours, theirs, both) > 0.95
    # where PLUS holds 0 (the black border of the frames, or no frame) ours is 0 or dark too
    dark = covered & (theirs == 0)
    assert np.mean(ours[dark] == 0) > 0.9 and np.percentile(ours[dark], 99) < 5.0


def test_compound_cli_on_plus_sweep(real_data, tmp_path, capsys):
    """`echofusion compound SWEEP.igs.mha OUT --plus-config XML`: MEAN at the configuration's spacing,
    on a grid spanning the frames (margin 0) as PLUS's own output grid does."""
    from echofusion.cli.main import main

    plus = real_data / "plus"
    xml = plus / "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml"
    out = tmp_path / "spine.nii.gz"
    assert main(["compound", str(plus / "SpinePhantomFreehand.igs.mha"), str(out), "--plus-config", str(xml),
                 "--margin-mm", "0"]) == 0
    ours, theirs = read_volume(out), read_volume(plus / "SpinePhantomFreehandReconstructed.mha")
    assert ours.spacing_zyx_mm == (0.5, 0.5, 0.5)
    np.testing.assert_allclose(ours.origin_xyz_mm, theirs.origin_xyz_mm, atol=1.0)
    assert np.all(np.abs(np.array(ours.shape) - np.array(theirs.shape)) <= 2)
    assert "mode mean" in capsys.readouterr().out
    # a PLUS file brings its own poses; without the calibration it cannot be placed
    assert main(["compound", str(plus / "SpinePhantomFreehand.igs.mha"), str(out)]) == 2
    assert "--plus-config" in capsys.readouterr().err


def test_malformed_plus_values_are_input_errors(tmp_path):
    """A timestamp, a reconstruction setting or a singular transform that cannot be used: one clear
    InputError, not a ValueError or LinAlgError."""
    (tmp_path / "c.xml").write_text(CONFIG_XML.format(m=_flat(np.eye(4))).replace('OutputSpacing="0.5 0.5 0.5"',
                                                                                 'OutputSpacing="0.5 half 0.5"'))
    with pytest.raises(InputError, match="OutputSpacing"):
        read_plus_config(tmp_path / "c.xml")
    frames = [np.zeros((4, 4), np.uint8)] * 2
    write_igs(tmp_path / "t.igs.mha", frames, [np.eye(4)] * 2, [np.eye(4)] * 2)
    image = sitk.ReadImage(str(tmp_path / "t.igs.mha"))
    image.SetMetaData("Seq_Frame0001_Timestamp", "soon")
    sitk.WriteImage(image, str(tmp_path / "t.igs.mha"))
    with pytest.raises(InputError, match="Timestamp"):
        read_plus_sequence(tmp_path / "t.igs.mha", np.eye(4))
    write_igs(tmp_path / "s.igs.mha", frames, [np.eye(4)] * 2, [np.zeros((4, 4))] * 2)
    with pytest.raises(InputError, match="singular"):
        read_plus_sequence(tmp_path / "s.igs.mha", np.eye(4))
