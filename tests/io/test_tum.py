import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.trajectory import read_tum, write_tum


def test_tum_round_trip(tmp_path, rng):
    poses = np.array([se3.from_rotvec_deg(rng.normal(0, 60, 3), rng.normal(0, 30, 3)) for _ in range(20)])
    times = np.arange(20) * 0.04
    write_tum(tmp_path / "t.tum", times, poses)
    t, back = read_tum(tmp_path / "t.tum")
    np.testing.assert_allclose(t, times)
    np.testing.assert_allclose(back, poses, atol=1e-7)


def test_tum_order_is_t_then_qxyzw(tmp_path):
    T = se3.from_rotvec_deg([0, 0, 90], [1, 2, 3])  # 90 degrees about z: q = (0, 0, sin45, cos45)
    write_tum(tmp_path / "t.tum", [5.0], [T])
    values = [float(v) for v in (tmp_path / "t.tum").read_text().split()]
    np.testing.assert_allclose(values, [5.0, 1, 2, 3, 0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-7)


def test_evo_reads_our_tum(tmp_path, rng):
    from evo.tools import file_interface

    poses = np.array([se3.from_rotvec_deg(rng.normal(0, 30, 3), rng.normal(0, 10, 3)) for _ in range(5)])
    write_tum(tmp_path / "t.tum", np.arange(5.0), poses)
    traj = file_interface.read_tum_trajectory_file(str(tmp_path / "t.tum"))
    np.testing.assert_allclose(np.array(traj.poses_se3), poses, atol=1e-7)


def test_metres_for_evo_read_back_in_mm(tmp_path, rng):
    """units='m': evo (which assumes metres) reads metres; read_tum returns mm again."""
    from evo.tools import file_interface

    poses = np.array([se3.from_rotvec_deg(rng.normal(0, 30, 3), rng.normal(0, 40, 3)) for _ in range(5)])
    write_tum(tmp_path / "m.tum", np.arange(5.0), poses, units="m")
    traj = file_interface.read_tum_trajectory_file(str(tmp_path / "m.tum"))
    np.testing.assert_allclose(np.array(traj.positions_xyz), poses[:, :3, 3] / 1000.0, atol=1e-9)
    np.testing.assert_allclose(np.array(traj.poses_se3)[:, :3, :3], poses[:, :3, :3], atol=1e-7)
    _, back = read_tum(tmp_path / "m.tum")
    np.testing.assert_allclose(back, poses, atol=1e-6)
    with pytest.raises(InputError, match="units"):
        write_tum(tmp_path / "x.tum", [0.0], [np.eye(4)], units="cm")


@pytest.mark.parametrize("text", ["0 1 2 3\n", "0 a b c d e f g\n", "0 0 0 0 0 0 0 0\n", "0 nan 0 0 0 0 0 1\n"])
def test_bad_tum(tmp_path, text):
    (tmp_path / "t.tum").write_text(text)
    with pytest.raises(InputError):
        read_tum(tmp_path / "t.tum")


def test_comments_and_blank_lines(tmp_path):
    (tmp_path / "t.tum").write_text("# time tx ty tz qx qy qz qw\n\n1 0 0 0 0 0 0 1\n")
    t, poses = read_tum(tmp_path / "t.tum")
    assert t.tolist() == [1.0] and np.allclose(poses[0], np.eye(4))


def test_empty_mesh_round_trip(tmp_path):
    """A run that never saw its target still writes a valid (empty) mesh.ply."""
    from echofusion.io.mesh import read_mesh, write_mesh

    write_mesh(tmp_path / "m.ply", np.zeros((0, 3)), np.zeros((0, 3), int))
    vertices, triangles = read_mesh(tmp_path / "m.ply")
    assert vertices.shape == (0, 3) and triangles.shape == (0, 3)
    (tmp_path / "bad.ply").write_text("not a mesh")
    with pytest.raises(InputError):
        read_mesh(tmp_path / "bad.ply")
