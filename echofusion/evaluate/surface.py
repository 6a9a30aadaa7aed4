"""Surface error and compounding coverage against the true target surface (Open3D RaycastingScene).

The reconstructed mesh lives in the model frame; the true surface in the target frame. The rigid
``T_target_from_model`` (e.g. the trajectory alignment of :func:`echofusion.evaluate.trajectory.ate`)
brings the one onto the other.
"""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.volume import Volume


def _scene(vertices_mm: np.ndarray, triangles: np.ndarray):
    import open3d as o3d

    v = np.asarray(vertices_mm, dtype=np.float32).reshape(-1, 3)
    t = np.asarray(triangles).reshape(-1, 3)
    if len(v) == 0 or len(t) == 0:
        raise InputError("the true target surface is an empty mesh")
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(v), o3d.core.Tensor(t.astype(np.uint32)))
    return scene


def surface_distances(vertices_mm: np.ndarray, reference_vertices_mm: np.ndarray, reference_triangles: np.ndarray,
                      T_reference_from_mesh: np.ndarray | None = None) -> np.ndarray:
    """(N,) unsigned distance (mm) of each mesh vertex, mapped by ``T_reference_from_mesh``, to the
    reference triangle surface."""
    import open3d as o3d

    pts = np.asarray(vertices_mm, float).reshape(-1, 3)
    if T_reference_from_mesh is not None:
        pts = se3.apply(np.asarray(T_reference_from_mesh, float), pts)
    scene = _scene(reference_vertices_mm, reference_triangles)
    return scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().astype(np.float64)


def surface_error(vertices_mm: np.ndarray, reference_vertices_mm: np.ndarray, reference_triangles: np.ndarray,
                  T_reference_from_mesh: np.ndarray | None = None) -> dict:
    """Distance of a reconstructed surface (its vertices, mm) to the true surface: ``median_mm``,
    ``p95_mm``, ``mean_mm``, ``max_mm`` and ``vertices``; NaNs for an empty mesh."""
    d = surface_distances(vertices_mm, reference_vertices_mm, reference_triangles, T_reference_from_mesh) \
        if len(np.asarray(vertices_mm).reshape(-1, 3)) else np.zeros(0)
    if len(d) == 0:
        return {"median_mm": float("nan"), "p95_mm": float("nan"), "mean_mm": float("nan"),
                "max_mm": float("nan"), "vertices": 0}
    return {"median_mm": float(np.median(d)), "p95_mm": float(np.percentile(d, 95)), "mean_mm": float(d.mean()),
            "max_mm": float(d.max()), "vertices": int(len(d))}


def inside_points(vertices_mm: np.ndarray, triangles: np.ndarray, spacing_mm: float) -> np.ndarray:
    """(N, 3) points of a regular grid (``spacing_mm``) that lie inside a closed triangle mesh."""
    import open3d as o3d

    v = np.asarray(vertices_mm, float).reshape(-1, 3)
    lo, hi = v.min(axis=0), v.max(axis=0)
    axes = [np.arange(a + spacing_mm / 2, b, spacing_mm) for a, b in zip(lo, hi)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    occ = _scene(v, triangles).compute_occupancy(o3d.core.Tensor(pts.astype(np.float32))).numpy()
    return pts[occ > 0.5]


def coverage(compounded: Volume, reference_vertices_mm: np.ndarray, reference_triangles: np.ndarray,
             T_reference_from_model: np.ndarray | None = None, spacing_mm: float | None = None,
             covered: Volume | None = None) -> float:
    """Fraction of the true target (inside its closed surface, target frame) covered by the
    compounded volume (model frame): points of the target mapped into the compounded grid that land
    inside it on a covered voxel: ``covered`` (non-zero where a volume reached, same grid) when
    given, else a non-zero compounded voxel (the compounder writes 0 where no volume reached, but an
    anechoic voxel can be 0 too)."""
    spacing_mm = spacing_mm or float(min(compounded.spacing_zyx_mm))
    pts_target = inside_points(reference_vertices_mm, reference_triangles, spacing_mm)
    if len(pts_target) == 0:
        raise InputError("the true target surface encloses no volume (is it closed?)")
    T_model_from_reference = np.eye(4) if T_reference_from_model is None else se3.invert(T_reference_from_model)
    pts_model = se3.apply(T_model_from_reference, pts_target)
    idx = np.rint(se3.apply(np.linalg.inv(compounded.T_volume_from_index()), pts_model)).astype(int)  # (x, y, z)
    size_xyz = np.array(compounded.shape[::-1])
    inside = np.all((idx >= 0) & (idx < size_xyz), axis=1)
    hit = np.zeros(len(idx), bool)
    i = idx[inside]
    if covered is not None and not covered.same_grid(compounded):
        raise InputError("the coverage mask is not on the compounded volume's grid")
    mask = (covered if covered is not None else compounded).array
    hit[inside] = mask[i[:, 2], i[:, 1], i[:, 0]] != 0
    return float(hit.mean())


def seen_fraction(reference_vertices_mm: np.ndarray, reference_triangles: np.ndarray, vertices_mm: np.ndarray,
                  triangles: np.ndarray, T_reference_from_mesh: np.ndarray | None = None,
                  tolerance_mm: float = 2.0) -> float:
    """The share of the true surface's area that a reconstruction saw: the fraction, by area, of
    the reference triangles whose centroid lies within ``tolerance_mm`` of the reconstructed
    surface (``vertices_mm``/``triangles``, mapped by ``T_reference_from_mesh``). The ground-truth
    counterpart of the live coverage (:mod:`echofusion.live.coverage`); 0 for an empty mesh."""
    rv = np.asarray(reference_vertices_mm, float).reshape(-1, 3)
    rt = np.asarray(reference_triangles, np.int64).reshape(-1, 3)
    if len(np.asarray(triangles).reshape(-1, 3)) == 0:
        return 0.0
    a, b, c = rv[rt[:, 0]], rv[rt[:, 1]], rv[rt[:, 2]]
    areas = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    T_mesh_from_reference = None if T_reference_from_mesh is None else se3.invert(np.asarray(T_reference_from_mesh))
    d = surface_distances((a + b + c) / 3.0, vertices_mm, triangles, T_mesh_from_reference)
    return float(areas[d <= tolerance_mm].sum() / areas.sum())
