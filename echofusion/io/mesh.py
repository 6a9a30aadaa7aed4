"""Triangle meshes (PLY and the other formats Open3D writes), vertices in mm."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echofusion.errors import InputError, MissingDependencyError, OutputError
from echofusion.io.atomic import atomic_path, write_text


def _o3d():
    try:
        import open3d as o3d
    except ImportError as exc:   # e.g. libusb-1.0 missing
        raise MissingDependencyError(f"Open3D is needed for meshes ({exc}); install open3d-cpu "
                                     "and the system library libusb-1.0-0") from None
    return o3d


_EMPTY_PLY = ("ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double y\nproperty double z\n"
              "element face 0\nproperty list uchar int vertex_indices\nend_header\n")


def write_mesh(path: str | Path, vertices_mm: np.ndarray, triangles: np.ndarray) -> None:
    """Write a mesh: ``vertices_mm`` (N, 3) float, ``triangles`` (M, 3) int indices; atomic."""
    o3d = _o3d()
    vertices_mm = np.asarray(vertices_mm, np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles, np.int64).reshape(-1, 3)
    if triangles.size and (triangles.min() < 0 or triangles.max() >= len(vertices_mm)):
        raise InputError("mesh triangles index vertices that do not exist")
    if len(vertices_mm) == 0:
        # Open3D refuses to write an empty mesh; a run that never saw its target still gets a valid PLY.
        write_text(path, _EMPTY_PLY)
        return
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices_mm),
                                     o3d.utility.Vector3iVector(triangles.astype(np.int32)))

    def verify(tmp: Path) -> None:
        # Open3D does not report a short write (a full disk): read the file back and count
        back = o3d.io.read_triangle_mesh(str(tmp))
        counts = (len(back.vertices), len(back.triangles))
        if counts != (len(vertices_mm), len(triangles)):
            raise OutputError(f"cannot write mesh {path}: the written file holds {counts[0]} vertices and "
                              f"{counts[1]} triangles, not {len(vertices_mm)} and {len(triangles)} (disk full?)")

    with atomic_path(path, verify=verify) as tmp:
        if not o3d.io.write_triangle_mesh(str(tmp), mesh, write_ascii=False):
            raise OutputError(f"cannot write mesh {path}")


def read_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a mesh: ``(vertices_mm (N, 3) float64, triangles (M, 3) int64)``."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such mesh file: {path}")
    o3d = _o3d()
    mesh = o3d.io.read_triangle_mesh(str(path))
    vertices = np.asarray(mesh.vertices, np.float64)
    if len(vertices) == 0:
        with open(path, "rb") as f:
            if f.read(len(_EMPTY_PLY)).decode("ascii", "replace") == _EMPTY_PLY:
                return np.zeros((0, 3)), np.zeros((0, 3), np.int64)
        raise InputError(f"{path} holds no mesh vertices (not a mesh, or unreadable)")
    return vertices, np.asarray(mesh.triangles, np.int64)


def is_watertight(vertices_mm: np.ndarray, triangles: np.ndarray) -> bool:
    """True when the mesh is closed: every edge is shared by exactly two triangles and every vertex
    is manifold (Open3D's edge- and vertex-manifold tests). Self-intersection is not tested (Open3D's
    ``is_watertight`` adds it, which takes minutes on a 300k-triangle surface). Empty: False."""
    if len(vertices_mm) == 0 or len(triangles) == 0:
        return False
    o3d = _o3d()
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(np.asarray(vertices_mm, np.float64)),
                                     o3d.utility.Vector3iVector(np.asarray(triangles, np.int32)))
    return bool(mesh.is_edge_manifold(allow_boundary_edges=False) and mesh.is_vertex_manifold())
