"""The virtual camera: placement, intrinsics (paper's focal length), pixel convention, round trips."""

import math

import numpy as np
import pytest

from echofusion.conventions import BEAM_AXES
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.probe.camera import VirtualCamera, camera_from_sector
from echofusion.geometry.sector import SectorGeometry


def test_paper_camera_for_a_plus_y_beam():
    sector = SectorGeometry(apex_mm=(1.0, -22.0, -2.0), azimuth_fov_deg=64.0, elevation_fov_deg=72.0)
    cam = camera_from_sector(sector, width_px=480)
    np.testing.assert_allclose(cam.position_mm, sector.apex_mm)
    assert cam.view_angle_deg == 72.0                       # the wider of the two
    assert cam.focal_px == pytest.approx(240.0 / math.tan(math.radians(36.0)))
    assert (cam.width_px, cam.height_px, cam.cx, cam.cy) == (480, 480, 239.5, 239.5)
    R = cam.T_volume_from_camera[:3, :3]
    np.testing.assert_allclose(R[:, 2], [0, 1, 0])   # looks along +y
    np.testing.assert_allclose(R[:, 0], [1, 0, 0])   # image x = azimuth axis
    np.testing.assert_allclose(R[:, 1], [0, 0, -1])  # image y down = -z (right-handed)
    np.testing.assert_allclose(cam.K(), [[cam.focal_px, 0, 239.5], [0, cam.focal_px, 239.5], [0, 0, 1]])


@pytest.mark.parametrize("axis", list(BEAM_AXES))
def test_camera_looks_along_any_beam_axis(axis):
    cam = camera_from_sector(SectorGeometry(apex_mm=(0.0, 0.0, 0.0), beam_axis=axis), width_px=64)
    assert se3.is_pose(cam.T_volume_from_camera)
    np.testing.assert_allclose(cam.T_volume_from_camera[:3, 2], BEAM_AXES[axis])
    np.testing.assert_allclose(cam.T_camera_from_volume @ cam.T_volume_from_camera, np.eye(4), atol=1e-12)


def test_sector_edge_projects_to_the_image_border():
    """A point on the wider fan's edge projects to the outer edge of the last pixel (u = w - 0.5)."""
    sector = SectorGeometry(apex_mm=(0.0, -20.0, 0.0), azimuth_fov_deg=70.0, elevation_fov_deg=50.0)
    cam = camera_from_sector(sector, width_px=200)
    edge_volume = sector.points_from_beam(math.radians(35.0), 0.0, np.array([80.0]))
    uv = cam.project(se3.apply(cam.T_camera_from_volume, edge_volume))
    np.testing.assert_allclose(uv[0], [199.5, 99.5], atol=1e-9)
    centre = sector.points_from_beam(0.0, 0.0, np.array([50.0]))
    np.testing.assert_allclose(cam.project(se3.apply(cam.T_camera_from_volume, centre))[0], [99.5, 99.5])


def test_project_unproject_round_trip(rng):
    cam = camera_from_sector(SectorGeometry(azimuth_fov_deg=60.0, elevation_fov_deg=60.0), width_px=40)
    depth = rng.uniform(10.0, 120.0, (40, 40))
    points = cam.unproject(depth)
    np.testing.assert_allclose(points[..., 2], depth)
    v, u = np.mgrid[0:40, 0:40]
    np.testing.assert_allclose(cam.project(points.reshape(-1, 3)), np.stack([u, v], -1).reshape(-1, 2), atol=1e-9)
    # and the other way: unproject(project(x)) = x for points in front of the camera
    p = rng.uniform([-30, -30, 20], [30, 30, 90], (100, 3))
    uv = cam.project(p)
    rays = np.stack([(uv[:, 0] - cam.cx) / cam.focal_px, (uv[:, 1] - cam.cy) / cam.focal_px, np.ones(100)], 1)
    np.testing.assert_allclose(rays * p[:, 2:3], p, atol=1e-9)
    # pixel (u, v) integer = image point (u, v): its ray is K^-1 [u, v, 1]
    np.testing.assert_allclose(cam.pixel_rays()[7, 3], np.linalg.inv(cam.K()) @ [3, 7, 1])


def test_json_round_trip_and_bad_input():
    cam = camera_from_sector(SectorGeometry(apex_mm=(2.0, -30.0, 1.0), beam_axis="-z"), width_px=96)
    again = VirtualCamera.from_json(cam.to_json())
    assert again.focal_px == cam.focal_px and again.width_px == 96
    np.testing.assert_allclose(again.T_volume_from_camera, cam.T_volume_from_camera)
    with pytest.raises(InputError):
        camera_from_sector(SectorGeometry(), width_px=1)
    with pytest.raises(InputError):
        VirtualCamera(10, 10, 5.0, 4.5, 4.5, 60.0, T_volume_from_camera=np.ones((4, 4)))
    with pytest.raises(InputError):
        cam.unproject(np.zeros((3, 3)))
