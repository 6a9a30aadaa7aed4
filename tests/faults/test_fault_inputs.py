"""Hostile volumes and probe entries: NaN/Inf in NIfTI raw data, sheared direction matrices,
probe entries without apex_mm or with a negative radius (issue 13, items 8, 11, 12)."""

import json
import shutil

import numpy as np
import pytest
import SimpleITK as sitk
from fault_helpers import one_line_error, run_cli

from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry
from echofusion.io.sequence import read_sequence
from echofusion.io.volume import read_volume


@pytest.mark.parametrize("name", ["nan.nii.gz", "nan.nii", "nan.nrrd"])
@pytest.mark.parametrize("bad", [np.nan, np.inf])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_nan_and_inf_voxels_are_refused(tmp_path, name, bad, dtype):
    array = np.ones((6, 7, 8), dtype)
    array[3, 2, 1] = bad
    sitk.WriteImage(sitk.GetImageFromArray(array), str(tmp_path / name))
    with pytest.raises(InputError, match="NaN or infinite"):
        read_volume(tmp_path / name)


def test_finite_float_nifti_reads(tmp_path):
    array = np.random.default_rng(0).random((6, 7, 8)).astype(np.float32)
    sitk.WriteImage(sitk.GetImageFromArray(array), str(tmp_path / "ok.nii.gz"))
    np.testing.assert_array_equal(read_volume(tmp_path / "ok.nii.gz").array, array)


def sheared(path, shear=0.3):
    image = sitk.GetImageFromArray(np.zeros((6, 7, 8), np.uint8))
    image.SetDirection([1.0, shear, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])
    sitk.WriteImage(image, str(path))
    return path


@pytest.mark.parametrize("name", ["s.nrrd", "s.mha"])
def test_sheared_direction_is_refused(tmp_path, name):
    with pytest.raises(InputError, match="not orthonormal"):
        read_volume(sheared(tmp_path / name))
    rc, _, err = run_cli("probe-geometry", tmp_path / name)
    assert one_line_error(rc, err) and "orthonormal" in err, err


def test_rotated_direction_still_reads(tmp_path):
    from scipy.spatial.transform import Rotation

    image = sitk.GetImageFromArray(np.zeros((6, 7, 8), np.uint8))
    image.SetDirection(Rotation.from_euler("xyz", [10, -20, 30], degrees=True).as_matrix().flatten().tolist())
    sitk.WriteImage(image, str(tmp_path / "r.nrrd"))
    assert read_volume(tmp_path / "r.nrrd").shape == (6, 7, 8)


def with_probe(sequence, tmp_path, change):
    seq = tmp_path / "seq"
    shutil.copytree(sequence, seq)
    doc = json.loads((seq / "sequence.json").read_text())
    change(doc["probe"])
    (seq / "sequence.json").write_text(json.dumps(doc))
    return seq


def test_probe_without_apex_is_refused(sequence, tmp_path):
    seq = with_probe(sequence, tmp_path, lambda p: p.pop("apex_mm"))
    with pytest.raises(InputError, match="apex_mm"):
        read_sequence(seq)
    rc, _, err = run_cli("run", seq, tmp_path / "out", "--segmenter", "oracle")
    assert one_line_error(rc, err) and "apex_mm" in err, err


def test_negative_near_radius_is_refused(sequence, tmp_path):
    with pytest.raises(InputError, match="radius_min_mm"):
        SectorGeometry(radius_min_mm=-5.0)
    seq = with_probe(sequence, tmp_path, lambda p: p.update(radius_min_mm=-5.0))
    rc, _, err = run_cli("info", seq)
    assert one_line_error(rc, err) and "radius_min_mm" in err, err
