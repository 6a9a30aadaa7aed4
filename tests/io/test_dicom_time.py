"""Clinical 4D DICOM (Enhanced US Volume, a folder of 3D DICOM volumes) read as sequences with the
geometry and frame times they were written with; vendor-private files refused; NIfTI time units."""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from dicom_helpers import enhanced_us_volume, save, vendor_private_cine
from echofusion.errors import InputError
from echofusion.io.formats4d import TimeUnitWarning, nifti_time_unit, read_4d, write_4d
from echofusion.io.sequence import read_sequence
from echofusion.io.volume import Volume, read_volume

TOL = 1e-6


@pytest.fixture
def volumes(rng):
    """Three uint8 frames on one oblique, anisotropic grid (Z, Y, X) = (6, 7, 9)."""
    direction = Rotation.from_euler("xyz", [12, -25, 40], degrees=True).as_matrix()
    grid = dict(spacing_zyx_mm=(1.25, 0.4375, 0.3125), origin_xyz_mm=(-12.5, 30.25, 101.0), direction=direction)
    return [Volume(rng.integers(0, 255, (6, 7, 9), dtype=np.uint8), **grid) for _ in range(3)]


def assert_same_grid(found: Volume, truth: Volume) -> None:
    np.testing.assert_allclose(found.origin_xyz_mm, truth.origin_xyz_mm, atol=TOL)
    np.testing.assert_allclose(found.spacing_zyx_mm, truth.spacing_zyx_mm, atol=TOL)
    np.testing.assert_allclose(found.direction, truth.direction, atol=TOL)
    np.testing.assert_array_equal(found.array, truth.array)


def test_enhanced_us_volume_3d(tmp_path, volumes):
    save(enhanced_us_volume(volumes[:1], shuffle_seed=1), tmp_path / "vol.dcm")
    assert_same_grid(read_volume(tmp_path / "vol.dcm"), volumes[0])
    # the same physical points: index -> mm through the file's geometry
    found = read_volume(tmp_path / "vol.dcm")
    np.testing.assert_allclose(found.physical_points([[8, 6, 5]]), volumes[0].physical_points([[8, 6, 5]]), atol=TOL)


def test_enhanced_us_volume_4d_with_time_offsets(tmp_path, volumes):
    offsets = [0.0, 0.0523, 0.1046]
    save(enhanced_us_volume(volumes, offsets_s=offsets, shuffle_seed=2), tmp_path / "cine.dcm")
    seq = read_sequence(tmp_path / "cine.dcm")
    assert len(seq) == 3
    np.testing.assert_allclose(seq.times_s, offsets, atol=TOL)
    for i in range(3):
        assert_same_grid(seq.volume(i), volumes[i])
    with pytest.raises(InputError, match="3 volumes in time"):
        read_volume(tmp_path / "cine.dcm")


def test_frame_time_is_milliseconds(tmp_path, volumes):
    """The iE33 export's Frame Time 3.666667 is ms between volumes, not seconds."""
    save(enhanced_us_volume(volumes, frame_time_ms=3.666667), tmp_path / "cine.dcm")
    _, times = read_4d(tmp_path / "cine.dcm")
    np.testing.assert_allclose(times, [0.0, 0.003666667, 0.007333334], atol=TOL)


def test_folder_of_3d_dicom_volumes(tmp_path, volumes):
    folder = tmp_path / "series"
    folder.mkdir()
    stamps = ["20261215101500.000000", "20261215101500.250000", "20261215101500.500000"]
    for name, volume, stamp in zip(("c.dcm", "a.dcm", "b.dcm"), volumes, stamps):  # names not in time order
        save(enhanced_us_volume([volume], acquisition_datetime=stamp), folder / name)
    seq = read_sequence(folder)
    assert [f.volume for f in seq.frames] == ["c.dcm", "a.dcm", "b.dcm"]
    np.testing.assert_allclose(seq.times_s, [0.0, 0.25, 0.5], atol=TOL)
    for i in range(3):
        assert_same_grid(seq.volume(i), volumes[i])


@pytest.mark.parametrize("vendor,words", [("philips", "Philips"), ("ge", "GE ultrasound"), ("none", "2D cine")])
def test_vendor_private_and_2d_cine_are_refused(tmp_path, vendor, words):
    save(vendor_private_cine(vendor), tmp_path / "x.dcm")
    for read in (read_volume, read_sequence):
        with pytest.raises(InputError, match=words) as info:
            read(tmp_path / "x.dcm")
        assert "export" in str(info.value)


def test_kretz_vol_is_refused(tmp_path):
    (tmp_path / "scan.vol").write_bytes(b"KRETZFILE 1.0   " + bytes(200))
    with pytest.raises(InputError, match="Kretz"):
        read_volume(tmp_path / "scan.vol")


def test_cli_reads_a_4d_dicom(tmp_path, volumes, capsys):
    import json

    from echofusion.cli.main import main

    save(enhanced_us_volume(volumes, offsets_s=[0.0, 0.1, 0.2]), tmp_path / "cine.dcm")
    assert main(["info", str(tmp_path / "cine.dcm"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["frames"] == 3 and out["duration_s"] == pytest.approx(0.2, abs=TOL)
    save(vendor_private_cine("philips"), tmp_path / "p.dcm")
    assert main(["info", str(tmp_path / "p.dcm")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "Philips" in err


# --- NIfTI time units --------------------------------------------------------------------------

def _set_time_unit(path, code: int) -> None:
    data = bytearray(path.read_bytes())
    data[123] = (data[123] & 0x07) | code
    path.write_bytes(bytes(data))


@pytest.mark.parametrize("code,unit,scale", [(8, "s", 1.0), (16, "ms", 1e-3), (24, "us", 1e-6)])
def test_nifti_time_units_are_honoured(tmp_path, volumes, code, unit, scale):
    path = tmp_path / "seq.nii"
    write_4d(volumes, [0.0, 3.666667, 7.333334], path)
    _set_time_unit(path, code)
    assert nifti_time_unit(path) == unit
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _, times = read_4d(path)
    np.testing.assert_allclose(times, np.array([0.0, 3.666667, 7.333334]) * scale, rtol=1e-6)


def test_nifti_unset_time_unit_warns_and_frame_interval_overrides(tmp_path, volumes, capsys):
    from echofusion.cli.main import main

    path = tmp_path / "seq.nii"
    write_4d(volumes, [0.0, 3.666667, 7.333334], path)
    _set_time_unit(path, 0)
    assert nifti_time_unit(path) == "unset"
    with pytest.warns(TimeUnitWarning, match="--frame-interval-s"):
        _, times = read_4d(path)
    np.testing.assert_allclose(times, [0.0, 3.666667, 7.333334], rtol=1e-6)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        seq = read_sequence(path, frame_interval_s=0.04)
    np.testing.assert_allclose(seq.times_s, [0.0, 0.04, 0.08])
    # the CLI: one warning line, and the option that silences it exists
    assert main(["info", str(path)]) == 0
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "warning" in err and "--frame-interval-s" in err
    assert main(["info", str(path), "--frame-interval-s", "0.04", "--json"]) == 0
    captured = capsys.readouterr()
    assert "warning" not in captured.err and '"duration_s": 0.08' in captured.out
    with pytest.raises(InputError):
        read_sequence(path, frame_interval_s=-1.0)


def test_probe_geometry_on_a_4d_dicom(tmp_path, rng, capsys):
    """A 4D Enhanced US Volume of a known sector: probe-geometry measures its frames as a sequence."""
    import json
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "geometry"))
    from sector_helpers import fill_sector, sector_grid

    from echofusion.cli.main import main
    from echofusion.geometry.sector import SectorGeometry

    truth = SectorGeometry(apex_mm=(0.0, -12.0, 0.0), azimuth_fov_deg=66.0, elevation_fov_deg=54.0,
                           radius_min_mm=14.0, radius_max_mm=120.0)
    frames = [fill_sector(sector_grid(48, 1.0), truth, rng) for _ in range(2)]
    save(enhanced_us_volume(frames, offsets_s=[0.0, 0.1]), tmp_path / "cine.dcm")
    assert main(["probe-geometry", str(tmp_path / "cine.dcm"), "--frames", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(out["apex_mm"], truth.apex_mm, atol=1.0)
