"""The IMAGE message geometry (RAS ijk-to-world) <-> Volume (LPS), and poses LPS <-> RAS."""

import numpy as np
import pytest

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.igtl import ijk_to_world, volume_from_image


def test_ras_matrix_to_lps_volume_known_answer(oblique_volume):
    # a RAS ijk-to-world written by hand: i along R scaled 0.6, j along A 0.8, k along S 1.5, origin (R,A,S) = (3, -4, 12.5)
    ras = np.array([[0.6, 0, 0, 3.0], [0, 0.8, 0, -4.0], [0, 0, 1.5, 12.5], [0, 0, 0, 1]])
    v = volume_from_image(np.zeros((6, 7, 8), np.float32), ras, "ras")
    assert v.spacing_zyx_mm == pytest.approx((1.5, 0.8, 0.6))
    assert v.origin_xyz_mm == pytest.approx((-3.0, 4.0, 12.5))            # L = -R, P = -A, S = S
    np.testing.assert_allclose(v.direction, np.diag([-1.0, -1.0, 1.0]))   # +i points to R = -L
    # voxel (i, j, k) = (2, 3, 4) is at RAS (4.2, -1.6, 18.5) = LPS (-4.2, 1.6, 18.5)
    np.testing.assert_allclose(v.physical_points([[2, 3, 4]]), [[-4.2, 1.6, 18.5]], atol=1e-12)


def test_round_trip_through_both_worlds(oblique_volume):
    for world in ("ras", "lps"):
        M = ijk_to_world(oblique_volume, world)
        back = volume_from_image(oblique_volume.array, M, world)
        assert back.same_grid(oblique_volume, atol=1e-9)
        np.testing.assert_array_equal(back.array, oblique_volume.array)
    # the same voxel lands on the same physical point, named in either world
    p_lps = oblique_volume.physical_points([[1.0, 2.0, 3.0]])[0]
    p_ras = (ijk_to_world(oblique_volume, "ras") @ [1.0, 2.0, 3.0, 1.0])[:3]
    np.testing.assert_allclose(p_ras, [-p_lps[0], -p_lps[1], p_lps[2]], atol=1e-12)


def test_pose_messages_carry_the_pose_in_ras():
    pytest.importorskip("pyigtl")
    from echofusion.io.igtl import pose_from_transform_message, transform_message

    T = se3.from_rotvec_deg([20, -35, 50], [12.0, -7.0, 30.0])
    message = transform_message(T, "HeadToVolume", timestamp=5.0)
    F = np.diag([-1.0, -1.0, 1.0, 1.0])
    np.testing.assert_allclose(message.matrix, F @ T @ F, atol=1e-5)    # what Slicer reads: RAS
    p = np.array([1.0, 2.0, 3.0])
    # mapping a point and converting commutes
    np.testing.assert_allclose(se3.apply(message.matrix.astype(float), F[:3, :3] @ p), F[:3, :3] @ se3.apply(T, p),
                               atol=1e-4)
    np.testing.assert_allclose(pose_from_transform_message(message), T, atol=1e-5)


def test_image_message_round_trip_through_pyigtl_bytes(oblique_volume):
    pyigtl = pytest.importorskip("pyigtl")
    from echofusion.io.igtl import image_message, volume_from_message

    message = image_message(oblique_volume, "Image_Reference", timestamp=12.25)
    packed = message.pack()
    header = pyigtl.MessageBase.parse_header(packed[:pyigtl.MessageBase.IGTL_HEADER_SIZE])
    received = pyigtl.ImageMessage()
    received.unpack(header, packed[pyigtl.MessageBase.IGTL_HEADER_SIZE:])
    assert received.world_coordinate_system == "ras"
    back = volume_from_message(received)
    assert back.same_grid(oblique_volume, atol=1e-4)   # the wire holds float32
    np.testing.assert_array_equal(back.array, oblique_volume.array)


def test_sheared_or_flat_images_are_refused():
    sheared = np.array([[1.0, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    with pytest.raises(InputError, match="not orthogonal"):
        volume_from_image(np.zeros((3, 3, 3)), sheared)
    with pytest.raises(InputError, match="3D"):
        volume_from_image(np.zeros((1, 3, 3)), np.eye(4))
    with pytest.raises(InputError, match="world"):
        volume_from_image(np.zeros((3, 3, 3)), np.eye(4), "xyz")
