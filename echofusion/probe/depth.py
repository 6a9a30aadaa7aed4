"""Segmentation -> depth image of the near surface, as seen by the volume's virtual camera.

The segmentation (binary mask or foreground probability, (Z, Y, X) on the volume's grid) becomes
a triangle mesh by marching cubes (scikit-image, on the cropped bounding box of the foreground),
which is moved into the camera frame and ray cast with Open3D's ``RaycastingScene``: every pixel's
ray ``K^-1 [u, v, 1]`` (scaled to z = 1, so the hit distance ``t`` is the z-depth in mm) gives the
first surface it meets. Depth images are z-depth in mm along the optical axis, 0 = no surface.

An empty or tiny segmentation gives an all-zero depth image with ``empty=True``, never an
exception, so a frame without the target does not stop a sequence.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.probe.camera import VirtualCamera
from echofusion.io.volume import Volume


@dataclasses.dataclass(frozen=True)
class DepthConfig:
    """Settings of the depth renderer."""

    threshold: float = 0.5          # iso-level of the segmentation (probability or 0/1 mask)
    step_size: int = 2              # marching-cubes step in voxels (1: finer mesh, about 2x slower)
    min_voxels: int = 8             # fewer foreground voxels: empty
    min_valid_pixels: int = 16      # fewer pixels with a surface: empty
    smooth_sigma_vox: float = 1.0   # Gaussian smoothing of the segmentation before marching cubes
                                    # (voxels; 0: none): removes the terraces of binary masks, so the
                                    # coarser step stays accurate (benchmarks/depth.py) and normals smooth
    cull_back_faces: bool = True    # drop triangles facing away from the camera before ray casting
                                    # (exact for a camera outside the closed surface; ~2x faster cast)


@dataclasses.dataclass
class DepthImage:
    """``depth_mm`` (H, W) float32 z-depth in mm (0 = no surface), ``valid`` (H, W) bool,
    ``empty`` True when nothing (or too little) of the target is seen."""

    depth_mm: np.ndarray
    valid: np.ndarray
    empty: bool

    @property
    def valid_pixels(self) -> int:
        return int(np.count_nonzero(self.valid))


def _open3d():
    from echofusion.slam.engine import open3d   # the one Open3D adapter: imported and silenced there

    return open3d()


class DepthRenderer:
    """Renders depth images for one camera; the ray bundle is built once and reused per frame."""

    def __init__(self, camera: VirtualCamera, config: DepthConfig | None = None):
        o3d = _open3d()
        self.camera = camera
        self.config = config or DepthConfig()
        directions = camera.pixel_rays()  # (H, W, 3) camera frame, z = 1: t_hit is the z-depth
        self._rays = np.concatenate([np.zeros_like(directions), directions], axis=-1).astype(np.float32)
        self._o3d = o3d

    def empty_image(self) -> DepthImage:
        shape = (self.camera.height_px, self.camera.width_px)
        return DepthImage(np.zeros(shape, np.float32), np.zeros(shape, bool), True)

    def render(self, segmentation, volume: Volume) -> DepthImage:
        """Depth image of ``segmentation`` on ``volume``'s grid.

        ``segmentation``: (Z, Y, X) array (bool/uint8 mask or float probability), a :class:`Volume`
        or anything with a ``probability`` array (``SegmentationResult``). ``volume`` gives the grid
        (spacing, origin, direction) that maps voxels into the volume frame the camera lives in.
        """
        array = _segmentation_array(segmentation)
        if array.shape != tuple(volume.shape):
            raise InputError(f"segmentation of shape {array.shape} does not match the volume grid {volume.shape}")
        vertices_index, triangles = surface_mesh(array, self.config.threshold, self.config.step_size,
                                                 self.config.min_voxels, self.config.smooth_sigma_vox)
        if len(triangles) == 0:
            return self.empty_image()
        T_camera_from_index = self.camera.T_camera_from_volume @ volume.T_volume_from_index()
        vertices_camera = se3.apply(T_camera_from_index, vertices_index)
        if self.config.cull_back_faces:
            triangles = front_faces(vertices_camera, triangles)
        return self._cast(vertices_camera, triangles)

    def render_mesh(self, vertices_camera_mm: np.ndarray, triangles: np.ndarray) -> DepthImage:
        """Depth image of a triangle mesh given in the camera frame (mm)."""
        return self._cast(np.asarray(vertices_camera_mm, float), np.asarray(triangles))

    def _cast(self, vertices_camera: np.ndarray, triangles: np.ndarray) -> DepthImage:
        o3d = self._o3d
        h, w = self.camera.height_px, self.camera.width_px
        # Only the rays of the pixels the mesh can cover: the bounding box of its projection.
        in_front = vertices_camera[:, 2] > 1e-6
        if len(triangles) == 0 or not np.any(in_front):
            return self.empty_image()
        if np.all(in_front):
            uv = self.camera.project(vertices_camera)
            u0, v0 = np.floor(uv.min(axis=0)).astype(int) - 1
            u1, v1 = np.ceil(uv.max(axis=0)).astype(int) + 2
            u0, v0, u1, v1 = max(u0, 0), max(v0, 0), min(u1, w), min(v1, h)
        else:  # the surface reaches behind the camera: cast every ray
            u0, v0, u1, v1 = 0, 0, w, h
        if u1 <= u0 or v1 <= v0:
            return self.empty_image()
        scene = o3d.t.geometry.RaycastingScene()
        scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices_camera, dtype=np.float32)),
                            o3d.core.Tensor(np.ascontiguousarray(triangles, dtype=np.uint32)))
        rays = o3d.core.Tensor(np.ascontiguousarray(self._rays[v0:v1, u0:u1]))
        t_hit = scene.cast_rays(rays)["t_hit"].numpy()
        depth = np.zeros((h, w), np.float32)
        valid = np.zeros((h, w), bool)
        hit = np.isfinite(t_hit) & (t_hit > 0)
        valid[v0:v1, u0:u1] = hit
        depth[v0:v1, u0:u1] = np.where(hit, t_hit, 0.0)
        if int(np.count_nonzero(valid)) < self.config.min_valid_pixels:
            return self.empty_image()
        return DepthImage(depth, valid, False)


def front_faces(vertices_camera_mm: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """The triangles of a closed mesh (camera frame) that face the camera at the origin.

    A ray from outside a closed surface first meets it where it enters, on a face turned towards
    the camera, so dropping the others changes no depth. ``det(v0, v1, v2)`` is the face normal
    (by its winding) dotted with the direction to the face; the mesh's signed volume (the sum of the
    determinants) tells whether the winding turns the normals outwards (marching cubes' winding
    depends on the axis order and on the volume's direction matrix).
    """
    v = np.asarray(vertices_camera_mm, dtype=np.float32)
    f = np.asarray(triangles)
    det = np.einsum("ij,ij->i", v[f[:, 0]], np.cross(v[f[:, 1]], v[f[:, 2]]))
    outward = 1.0 if float(det.sum(dtype=np.float64)) >= 0 else -1.0
    return f[outward * det < 0]


def render_depth(segmentation, volume: Volume, camera: VirtualCamera, threshold: float = 0.5) -> DepthImage:
    """One depth image (see :meth:`DepthRenderer.render`); per frame of a sequence keep a
    :class:`DepthRenderer` instead, which caches the rays."""
    return DepthRenderer(camera, DepthConfig(threshold=threshold)).render(segmentation, volume)


def surface_mesh(segmentation: np.ndarray, threshold: float = 0.5, step_size: int = 1,
                 min_voxels: int = 8, smooth_sigma_vox: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Marching-cubes surface of a (Z, Y, X) segmentation at ``threshold``.

    Returns vertices (N, 3) float64 as continuous voxel indices in (x, y, z) order (map them with
    ``Volume.T_volume_from_index``) and triangles (M, 3) int. Only the bounding box of the
    foreground is processed, padded with background so that the surface is closed at the volume's
    faces; with ``smooth_sigma_vox`` > 0 the crop is Gaussian-smoothed first (scipy). Fewer than
    ``min_voxels`` foreground voxels give an empty mesh.
    """
    from skimage.measure import marching_cubes

    foreground = segmentation >= threshold
    if int(np.count_nonzero(foreground)) < min_voxels:
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64)
    margin = 1 + (int(np.ceil(3 * smooth_sigma_vox)) if smooth_sigma_vox > 0 else 0)
    nonzero = [np.flatnonzero(foreground.any(axis=tuple(a for a in range(3) if a != k))) for k in range(3)]
    lo = [max(int(n[0]) - margin + 1, 0) for n in nonzero]
    hi = [min(int(n[-1]) + margin, size) for n, size in zip(nonzero, segmentation.shape)]
    crop = segmentation[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]].astype(np.float32)
    background = 0.0 if threshold > 0 else float(threshold) - 1.0
    crop = np.pad(crop, 1, mode="constant", constant_values=background)
    if smooth_sigma_vox > 0:
        from scipy.ndimage import gaussian_filter

        crop = gaussian_filter(crop, smooth_sigma_vox, mode="constant", cval=background)
    try:
        verts_zyx, faces, _, _ = marching_cubes(crop, level=float(threshold), step_size=max(1, int(step_size)),
                                                allow_degenerate=False)
    except (ValueError, RuntimeError):
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64)
    verts_zyx = verts_zyx.astype(np.float64) + (np.array(lo, float) - 1.0)
    return verts_zyx[:, ::-1].copy(), faces


def _segmentation_array(segmentation) -> np.ndarray:
    if isinstance(segmentation, Volume):
        array = segmentation.array
    elif hasattr(segmentation, "probability"):
        array = segmentation.probability
    else:
        array = segmentation
    array = np.asarray(array)
    if array.ndim != 3:
        raise InputError(f"a segmentation must be a 3D (Z, Y, X) array, got shape {array.shape}")
    if array.dtype == bool:
        array = array.astype(np.uint8)
    if np.issubdtype(array.dtype, np.floating) and not np.all(np.isfinite(array)):
        raise InputError("the segmentation contains NaN or infinite values")
    return array


def vertex_map(depth, camera: VirtualCamera) -> np.ndarray:
    """(H, W, 3) points in the camera frame (mm) of a depth image (:class:`DepthImage` or (H, W)
    depth_mm); 0 where there is no surface."""
    depth_mm = depth.depth_mm if isinstance(depth, DepthImage) else np.asarray(depth)
    return camera.unproject(depth_mm)


def normal_map(vertices_camera_mm: np.ndarray) -> np.ndarray:
    """(H, W, 3) unit surface normals (camera frame) of a vertex map (H, W, 3) mm, turned to face
    the camera; 0 where the pixel or its right or lower neighbour has no surface.

    The normal of pixel (u, v) is the cross product of the differences to its neighbours (u+1, v)
    and (u, v+1), as in KinectFusion; computed by Open3D's ``Image.create_normal_map``.
    """
    V = np.asarray(vertices_camera_mm, dtype=np.float64)
    if V.ndim != 3 or V.shape[2] != 3:
        raise InputError(f"a vertex map must be (H, W, 3), got {V.shape}")
    o3d = _open3d()
    image = o3d.t.geometry.Image(o3d.core.Tensor(np.ascontiguousarray(V, dtype=np.float32)))
    n = image.create_normal_map(0.0).as_tensor().numpy().astype(np.float64)
    valid = V[..., 2] > 0
    ok = valid.copy()
    ok[:, :-1] &= valid[:, 1:]
    ok[:-1] &= valid[1:]
    ok[:, -1] = False
    ok[-1] = False
    norm = np.linalg.norm(n, axis=-1)
    ok &= np.isfinite(norm) & (norm > 0)
    n = np.where(ok[..., None], n / np.where(ok, norm, 1.0)[..., None], 0.0)
    away = np.sum(n * V, axis=-1) > 0   # pointing away from the camera: flip
    n[away] *= -1.0
    return n
