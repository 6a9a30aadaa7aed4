"""A full disk (a small tmpfs): every write is verified before its rename, a failed write ends in
one line and exit status 2, and nothing is left under the final name (issue 13, item 1)."""

import os
import subprocess

import numpy as np
import pytest
from fault_helpers import one_line_error, partials, run_cli

from echofusion.errors import OutputError
from echofusion.io.atomic import write_text
from echofusion.io.mesh import write_mesh
from echofusion.io.volume import Volume, write_volume


@pytest.fixture
def full(tmp_path):
    """A 256 KiB tmpfs (needs root to mount; skipped with the reason otherwise)."""
    if os.geteuid() != 0:
        pytest.skip("mounting a tmpfs for the full-disk tests needs root")
    folder = tmp_path / "full"
    folder.mkdir()
    result = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(folder)], capture_output=True,
                            text=True)
    if result.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {result.stderr.strip()}")
    yield folder
    subprocess.run(["umount", "-l", str(folder)], check=False)


def noise(n: int) -> Volume:
    """A volume that does not compress (n^3 float32 of noise)."""
    return Volume(np.random.default_rng(0).random((n, n, n), dtype=np.float32))


@pytest.mark.parametrize("name", ["v.nii.gz", "v.nii", "v.nrrd", "v.mha"])
def test_volume_short_write_is_refused(full, name):
    with pytest.raises(OutputError, match="v\\."):
        write_volume(noise(48), full / name)          # 442 KB of data into 256 KiB
    assert list(full.iterdir()) == []                 # nothing under the final name, no partial


def test_mesh_short_write_is_refused(full):
    import open3d as o3d

    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=10.0, resolution=120)
    with pytest.raises(OutputError, match="mesh"):
        write_mesh(full / "mesh.ply", np.asarray(sphere.vertices), np.asarray(sphere.triangles))
    assert list(full.iterdir()) == []


def test_text_short_write_is_refused(full):
    with pytest.raises(OutputError, match="No space left"):
        write_text(full / "big.json", "x" * 400_000)
    assert list(full.iterdir()) == []


def test_small_writes_still_succeed(full):
    write_volume(Volume(np.zeros((8, 8, 8), np.uint8)), full / "small.nii.gz")
    write_text(full / "small.txt", "ok\n")
    assert sorted(p.name for p in full.iterdir()) == ["small.nii.gz", "small.txt"]


def test_compound_on_a_full_disk(full, sequence):
    rc, _, err = run_cli("compound", sequence, full / "c.nii.gz", "--poses", sequence / "groundtruth.tum",
                         "--spacing-mm", "0.5", "--mode", "mean")
    assert one_line_error(rc, err), err
    assert not (full / "c.nii.gz").exists() and not partials(full)


def test_annotate_interpolate_on_a_full_disk(full, tmp_path):
    sparse = np.zeros((64, 64, 64), np.uint8)
    sparse[:, 10:54:8] = 1
    write_volume(Volume(sparse), tmp_path / "sparse.nii.gz")
    rc, _, err = run_cli("annotate-interpolate", tmp_path / "sparse.nii.gz", full / "label.nii", "--axis", "1")
    # an uncompressed 64^3 label (262 KB) does not fit in 256 KiB: refused, no short label under its name
    assert one_line_error(rc, err), err
    assert not (full / "label.nii").exists() and not partials(full)


def test_run_on_a_full_disk(full, sequence, small_config):
    rc, _, err = run_cli("run", sequence, full / "run", "--segmenter", "oracle", "--config", small_config, "--quiet")
    assert one_line_error(rc, err), err
    assert not (full / "run").exists() and not partials(full)


def test_weights_short_write_is_refused(full):
    import torch

    from echofusion.segment.weights import save_tensors

    with pytest.raises(OutputError, match="w.safetensors"):
        save_tensors(full / "w.safetensors", {"w": torch.rand(128, 1024)})   # 512 KB
    assert list(full.iterdir()) == []
