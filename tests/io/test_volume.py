import numpy as np
import pytest
import SimpleITK as sitk

from echofusion.errors import InputError
from echofusion.io.volume import Volume, read_volume, write_volume


@pytest.mark.parametrize("suffix", [".nii.gz", ".nrrd", ".mha"])
def test_round_trip_keeps_array_and_frame(tmp_path, oblique_volume, suffix):
    path = tmp_path / f"v{suffix}"
    write_volume(oblique_volume, path)
    back = read_volume(path)
    np.testing.assert_array_equal(back.array, oblique_volume.array)
    assert back.same_grid(oblique_volume, atol=1e-5)
    assert not list(tmp_path.glob(".*partial*")), "temporary file left behind"


def test_array_axes_match_simpleitk(tmp_path, oblique_volume):
    path = tmp_path / "v.nii.gz"
    write_volume(oblique_volume, path)
    image = sitk.ReadImage(str(path))
    assert image.GetSize() == (8, 7, 6)  # (x, y, z)
    np.testing.assert_allclose(image.GetSpacing(), (0.6, 0.8, 1.5), atol=1e-6)
    # index (x=2, y=3, z=4) maps to the same physical point in SimpleITK and in our T_volume_from_index
    expected = image.TransformContinuousIndexToPhysicalPoint((2.0, 3.0, 4.0))
    np.testing.assert_allclose(oblique_volume.physical_points([[2.0, 3.0, 4.0]])[0], expected, atol=1e-5)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_volume(tmp_path / "nope.nii.gz")


@pytest.mark.parametrize("suffix", [".nii.gz", ".nii", ".mha", ".nrrd"])
def test_truncated_file(tmp_path, oblique_volume, suffix):
    path = tmp_path / f"v{suffix}"
    write_volume(oblique_volume, path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(InputError, match="cannot read"):
        read_volume(path)


def test_not_an_image(tmp_path):
    path = tmp_path / "v.nii.gz"
    path.write_text("this is not an image")
    with pytest.raises(InputError):
        read_volume(path)


def test_2d_image_rejected(tmp_path):
    path = tmp_path / "slice.nrrd"
    sitk.WriteImage(sitk.GetImageFromArray(np.zeros((10, 12), np.uint8)), str(path))
    with pytest.raises(InputError, match="3D"):
        read_volume(path)


def test_single_slice_3d_rejected(tmp_path):
    path = tmp_path / "slice.nrrd"
    sitk.WriteImage(sitk.GetImageFromArray(np.zeros((1, 10, 12), np.uint8)), str(path))
    with pytest.raises(InputError, match="2D"):
        read_volume(path)


def test_nan_rejected(tmp_path):
    array = np.zeros((4, 5, 6), np.float32)
    array[1, 2, 3] = np.nan
    path = tmp_path / "nan.mha"  # (ITK's NIfTI I/O turns NaN into 0, so NIfTI cannot carry them)
    sitk.WriteImage(sitk.GetImageFromArray(array), str(path))
    with pytest.raises(InputError, match="NaN"):
        read_volume(path)


def test_rgb_volume_becomes_luminance(tmp_path):
    rgb = np.zeros((4, 5, 6, 3), np.uint8)
    rgb[..., 0], rgb[..., 1], rgb[..., 2] = 30, 60, 90
    path = tmp_path / "rgb.mha"
    sitk.WriteImage(sitk.GetImageFromArray(rgb, isVector=True), str(path))
    vol = read_volume(path)
    assert vol.shape == (4, 5, 6)
    np.testing.assert_allclose(vol.array, 60.0)


def test_real_resect_volume_reads_with_oblique_direction(real_data):
    vol = read_volume(real_data / "resect" / "Case3_US.nii.gz")
    assert vol.shape == (288, 256, 256)
    assert not np.allclose(vol.direction, np.eye(3))
    assert np.allclose(vol.direction.T @ vol.direction, np.eye(3), atol=1e-5)


def test_dicom_series_folder(tmp_path, rng):
    array = (rng.random((5, 8, 9)) * 1000).astype(np.int16)
    image = sitk.GetImageFromArray(array)
    image.SetSpacing((0.5, 0.5, 2.0))
    folder = tmp_path / "dicom"
    folder.mkdir()
    writer = sitk.ImageFileWriter()
    writer.KeepOriginalImageUIDOn()
    for k in range(array.shape[0]):
        sl = image[:, :, k]
        sl.SetMetaData("0020|0032", f"0\\0\\{2.0 * k}")  # image position (patient)
        sl.SetMetaData("0020|0013", str(k))  # instance number
        sl.SetMetaData("0020|000e", "1.2.826.0.1.3680043.2.1125.1")  # series instance UID
        sl.SetMetaData("0020|0037", "1\\0\\0\\0\\1\\0")
        writer.SetFileName(str(folder / f"{k:03d}.dcm"))
        writer.Execute(sl)
    vol = read_volume(folder)
    assert vol.shape == (5, 8, 9)
    np.testing.assert_array_equal(vol.array, array)
    assert vol.spacing_zyx_mm[0] == pytest.approx(2.0)


def test_volume_rejects_2d_array():
    with pytest.raises(InputError):
        Volume(np.zeros((3, 4)))


def test_multi_member_gzip_nifti_is_not_truncated(tmp_path, oblique_volume):
    """bgzip-style .nii.gz files are several concatenated gzip members; they are complete."""
    import gzip

    write_volume(oblique_volume, tmp_path / "v.nii")
    raw = (tmp_path / "v.nii").read_bytes()
    (tmp_path / "m.nii.gz").write_bytes(gzip.compress(raw[:1000]) + gzip.compress(raw[1000:]))
    np.testing.assert_array_equal(read_volume(tmp_path / "m.nii.gz").array, oblique_volume.array)
