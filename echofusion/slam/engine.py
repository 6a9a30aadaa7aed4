"""The one adapter to Open3D's tensor TSDF pipeline: every unit and frame conversion lives here.

Outside this module everything is in the project's conventions: depth images are z-depth in mm
(0 = no surface), poses are 4x4 ``T_model_from_camera`` in mm, intrinsics are 3x3 pixel matrices
whose integer pixel (u, v) is the image point (u, v) (ray through ``K^-1 [u, v, 1]``).

Inside, measured on open3d-cpu 0.20 (``/work/shared/NOTES-measured.md``, ``tests/slam/test_engine.py``):

* The TSDF (``VoxelBlockGrid``) lives in **metres**: in mm its raycast loses most of the surface.
* Odometry (``rgbd_odometry_multi_scale``) runs in **mm**: in metres the normal maps it builds at
  sub-millimetre pixel spacing are not unit length and ICP stops short.
* Open3D's extrinsic is ``T_camera_from_world`` (the inverse of our ``T_model_from_camera``).
* ``ray_cast`` returns the surface shifted by half a voxel along +x, +y and +z of the model frame
  (the extracted mesh is not); :meth:`TSDFEngine.render` casts from a camera shifted by the same
  amount, which puts the rendered surface back where it was integrated.
* ``ray_cast`` keeps pixels with a voxel weight above ``raycast_weight_threshold``; the default
  3.0 shows spurious surfaces after one frame, 0.5 does not.
* ``ray_cast`` hangs when its range-map factor does not divide the image size (e.g. 8 and a 30 px
  image): the factor is chosen to divide it.
* A ``ray_cast`` that has to grow Open3D's range-map buffer ("Reallocating ... fragments") returns
  an empty image; :meth:`TSDFEngine.render` casts once more when an image comes back empty.
* ``OdometryResult.fitness`` cannot tell a converged from a failed alignment: the loss detector
  (:mod:`echofusion.slam.loss`) judges alignments with its own residual test.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.errors import ConfigError, MissingDependencyError
from echofusion.geometry import se3
from echofusion.slam.config import ICPConfig, TSDFConfig

TSDF_UNITS_PER_MM = 1e-3      # the VoxelBlockGrid's scene unit: metres
ODOMETRY_UNITS_PER_MM = 1.0   # rgbd_odometry_multi_scale's scene unit: millimetres


def _o3d():
    try:
        import open3d as o3d
        import open3d.core as o3c
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise MissingDependencyError(
            f"Open3D is needed for tracking ({exc}); install it with `pip install open3d-cpu` "
            "(and the system library libusb-1.0: `apt-get install libusb-1.0-0`)") from None
    quiet(o3d)
    return o3d, o3c


def open3d():
    """The ``open3d`` module, its console messages silenced (:func:`quiet`); for the other modules
    that call Open3D (the depth renderer)."""
    return _o3d()[0]


def quiet(o3d) -> None:
    """Only Open3D's errors on the console. Its infos and warnings go to stdout, coloured, whatever
    ``--quiet`` says, and break the progress line: about 90 lines per 40-frame run, e.g. "Reallocating
    N fragments for EstimateRange" and "Could not generate full range map" from ``ray_cast``, a
    condition :meth:`TSDFEngine.render` handles (it casts again)."""
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def _check(tsdf: TSDFConfig, icp: ICPConfig) -> None:
    positive = {"tsdf.voxel_size_mm": tsdf.voxel_size_mm, "tsdf.trunc_voxels": tsdf.trunc_voxels,
                "tsdf.block_resolution": tsdf.block_resolution, "tsdf.block_count": tsdf.block_count,
                "tsdf.depth_max_mm": tsdf.depth_max_mm, "icp.outlier_mm": icp.outlier_mm, "icp.huber_mm": icp.huber_mm}
    for name, value in positive.items():
        if not value > 0:
            raise ConfigError(f"tracking {name} must be > 0, got {value}")
    if not icp.iterations or any(int(n) < 1 for n in icp.iterations):
        raise ConfigError(f"tracking icp.iterations must be positive integers, got {icp.iterations}")
    if not 0 <= tsdf.depth_min_mm < tsdf.depth_max_mm:
        raise ConfigError("tracking tsdf.depth_min_mm must lie in [0, depth_max_mm)")


class OdometryFailed(RuntimeError):
    """Open3D's ICP could not solve its linear system (empty or degenerate depth)."""


@dataclasses.dataclass
class OdometryOutcome:
    """``T_reference_from_live`` (4x4, mm) found by ICP; ``fitness`` is Open3D's inlier fraction
    over all pixels (not a loss test)."""

    T_reference_from_live: np.ndarray
    fitness: float
    inlier_rmse_mm: float


def scaled_intrinsics(K: np.ndarray, factor: int) -> np.ndarray:
    """Intrinsics of an image ``factor`` times smaller, with the pixel-index convention
    (pixel (u, v) of the small image is pixel (factor*u, factor*v) of the full one)."""
    K2 = np.array(K, dtype=np.float64)
    K2[0, 0] /= factor
    K2[1, 1] /= factor
    K2[0, 2] /= factor
    K2[1, 2] /= factor
    return K2


def _range_map_factor(width: int, height: int) -> int:
    """Open3D's range-map down-sampling factor: ray_cast hangs when it does not divide the image size."""
    for factor in (8, 4, 2):
        if width % factor == 0 and height % factor == 0:
            return factor
    return 1


def downsample_depth(depth_mm: np.ndarray, factor: int) -> np.ndarray:
    """Every ``factor``-th pixel of a depth image (nearest, so no surface is invented at edges)."""
    return np.ascontiguousarray(depth_mm[::factor, ::factor])


class TSDFEngine:
    """A TSDF model of one fragment, with raycasting, ICP and mesh extraction (Open3D).

    ``K`` is the 3x3 intrinsics of ``width_px`` x ``height_px`` depth images.
    """

    def __init__(self, K: np.ndarray, width_px: int, height_px: int, tsdf: TSDFConfig | None = None,
                 icp: ICPConfig | None = None):
        self.o3d, self.o3c = _o3d()
        self.K = np.asarray(K, dtype=np.float64).reshape(3, 3)
        self.width_px, self.height_px = int(width_px), int(height_px)
        self.tsdf = tsdf or TSDFConfig()
        self.icp = icp or ICPConfig()
        _check(self.tsdf, self.icp)
        self.frames_integrated = 0
        self._criteria = [self.o3d.t.pipelines.odometry.OdometryConvergenceCriteria(int(n))
                          for n in self.icp.iterations]
        self._loss_params = self.o3d.t.pipelines.odometry.OdometryLossParams(
            self.icp.outlier_mm * ODOMETRY_UNITS_PER_MM, self.icp.huber_mm * ODOMETRY_UNITS_PER_MM, 0.1)
        self.reset()

    # --- conversions ---------------------------------------------------------------------

    def _extrinsic(self, T_model_from_camera: np.ndarray, shift_mm=(0.0, 0.0, 0.0)):
        """Open3D extrinsic (``T_camera_from_world``, metres) of a camera at ``T_model_from_camera``
        moved by ``shift_mm`` in the model frame."""
        T = se3.make_pose(None, shift_mm) @ np.asarray(T_model_from_camera, dtype=np.float64)
        E = se3.invert(T)
        E[:3, 3] *= TSDF_UNITS_PER_MM
        return self.o3c.Tensor(E, self.o3c.float64)

    def _depth_image(self, depth_mm: np.ndarray):
        d = np.ascontiguousarray(np.asarray(depth_mm, dtype=np.float32))
        return self.o3d.t.geometry.Image(self.o3c.Tensor(d))

    def _rgbd(self, depth_mm: np.ndarray):
        # A colour image is mandatory for RGBDImage; its dtype must pair with depth's (float32).
        d = np.ascontiguousarray(np.asarray(depth_mm, dtype=np.float32))
        colour = np.zeros(d.shape + (1,), dtype=np.float32)
        return self.o3d.t.geometry.RGBDImage(self.o3d.t.geometry.Image(self.o3c.Tensor(colour)),
                                             self.o3d.t.geometry.Image(self.o3c.Tensor(d)))

    def _K(self, K: np.ndarray | None):
        return self.o3c.Tensor(self.K if K is None else np.asarray(K, np.float64), self.o3c.float64)

    # --- the model -------------------------------------------------------------------------

    def reset(self) -> None:
        """Forget the model (a new, empty fragment)."""
        o3d, o3c = self.o3d, self.o3c
        self.grid = o3d.t.geometry.VoxelBlockGrid(
            ["tsdf", "weight"], [o3c.float32, o3c.float32], [[1], [1]],
            voxel_size=self.tsdf.voxel_size_mm * TSDF_UNITS_PER_MM,
            block_resolution=self.tsdf.block_resolution, block_count=self.tsdf.block_count)
        self.frames_integrated = 0

    def integrate(self, depth_mm: np.ndarray, T_model_from_camera: np.ndarray) -> None:
        """Fuse a (H, W) float32 z-depth image (mm, 0 = none) seen from ``T_model_from_camera``."""
        image = self._depth_image(depth_mm)
        ext = self._extrinsic(T_model_from_camera)
        scale = 1.0 / TSDF_UNITS_PER_MM
        depth_max = self.tsdf.depth_max_mm * TSDF_UNITS_PER_MM
        blocks = self.grid.compute_unique_block_coordinates(image, self._K(None), ext, scale, depth_max,
                                                            self.tsdf.trunc_voxels)
        self.grid.integrate(blocks, image, self._K(None), ext, scale, depth_max, self.tsdf.trunc_voxels)
        self.frames_integrated += 1

    def render(self, T_model_from_camera: np.ndarray, K: np.ndarray | None = None,
               width_px: int | None = None, height_px: int | None = None) -> np.ndarray:
        """Raycast the model: (H, W) float32 z-depth (mm, 0 = no surface) seen from ``T_model_from_camera``.

        ``K``/size default to the engine's camera (give scaled ones for a smaller image).
        """
        width = self.width_px if width_px is None else int(width_px)
        height = self.height_px if height_px is None else int(height_px)
        if self.frames_integrated == 0:
            return np.zeros((height, width), np.float32)
        half = 0.5 * self.tsdf.voxel_size_mm if self.tsdf.half_voxel_correction else 0.0
        ext = self._extrinsic(T_model_from_camera, shift_mm=(half, half, half))
        # Only the active keys: the whole key buffer holds stale slots that hang ray_cast.
        hashmap = self.grid.hashmap()
        blocks = hashmap.key_tensor()[hashmap.active_buf_indices().to(self.o3c.int64)]
        for _ in range(2):
            result = self.grid.ray_cast(
                blocks, self._K(K), ext, width, height, ["depth"], 1.0 / TSDF_UNITS_PER_MM,
                self.tsdf.depth_min_mm * TSDF_UNITS_PER_MM, self.tsdf.depth_max_mm * TSDF_UNITS_PER_MM,
                self.tsdf.raycast_weight_threshold, self.tsdf.trunc_voxels, _range_map_factor(width, height))
            depth = result["depth"].numpy().reshape(height, width).astype(np.float32)
            depth[~np.isfinite(depth)] = 0.0
            # When Open3D has to grow its range-map buffer, that call renders nothing: cast again.
            if np.any(depth > 0):
                break
        return depth

    def odometry(self, live_depth_mm: np.ndarray, reference_depth_mm: np.ndarray,
                 T_reference_from_live_init: np.ndarray | None = None, K: np.ndarray | None = None) -> OdometryOutcome:
        """Projective point-to-plane ICP of a live depth image against a reference (raycast) depth
        image, both (H, W) mm with intrinsics ``K``: ``T_reference_from_live`` (mm).

        Raises :class:`OdometryFailed` when Open3D finds the system singular (empty/tiny depth).
        """
        o3d = self.o3d
        init = np.eye(4) if T_reference_from_live_init is None else np.array(T_reference_from_live_init, float)
        init[:3, 3] *= ODOMETRY_UNITS_PER_MM
        try:
            result = o3d.t.pipelines.odometry.rgbd_odometry_multi_scale(
                self._rgbd(live_depth_mm), self._rgbd(reference_depth_mm), self._K(K),
                self.o3c.Tensor(init, self.o3c.float64), 1.0 / ODOMETRY_UNITS_PER_MM,
                self.tsdf.depth_max_mm * ODOMETRY_UNITS_PER_MM, self._criteria_for(np.shape(live_depth_mm)),
                o3d.t.pipelines.odometry.Method.PointToPlane, self._loss_params)
        except RuntimeError as exc:
            raise OdometryFailed(str(exc).strip().splitlines()[-1] if str(exc).strip() else "ICP failed") from None
        T = result.transformation.numpy().astype(np.float64).copy()
        if not np.all(np.isfinite(T)):
            raise OdometryFailed("ICP returned a non-finite transform")
        T[:3, 3] /= ODOMETRY_UNITS_PER_MM
        return OdometryOutcome(T, float(result.fitness), float(result.inlier_rmse) / ODOMETRY_UNITS_PER_MM)

    def _criteria_for(self, shape) -> list:
        """Pyramid levels for an image size: the coarsest level keeps at least ~24 px a side
        (smaller images make Open3D's 6x6 system singular)."""
        levels = 1
        while levels < len(self._criteria) and min(shape) / 2 ** levels >= 24:
            levels += 1
        return self._criteria[:levels]

    def extract_mesh(self, weight_threshold: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Iso-surface of the TSDF: ``(vertices_mm (N, 3) float64 in the model frame, triangles (M, 3) int64)``."""
        if self.frames_integrated == 0:
            return np.zeros((0, 3)), np.zeros((0, 3), np.int64)
        w = self.tsdf.mesh_weight_threshold if weight_threshold is None else weight_threshold
        try:
            mesh = self.grid.extract_triangle_mesh(w)
        except RuntimeError:   # Open3D raises on a model with no surface above the weight threshold
            return np.zeros((0, 3)), np.zeros((0, 3), np.int64)
        vertices = mesh.vertex.positions.numpy().astype(np.float64) / TSDF_UNITS_PER_MM
        triangles = mesh.triangle.indices.numpy().astype(np.int64) if "indices" in mesh.triangle else np.zeros((0, 3), np.int64)
        return vertices.reshape(-1, 3), triangles.reshape(-1, 3)

    @property
    def active_blocks(self) -> int:
        return int(self.grid.hashmap().size())

    def memory_bytes(self) -> int:
        """Approximate memory of the voxel blocks (tsdf + weight, float32)."""
        return self.active_blocks * self.tsdf.block_resolution ** 3 * 8
