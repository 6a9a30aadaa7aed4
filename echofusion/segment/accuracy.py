"""Accuracy of a segmenter on labelled sequences: what the tracker needs from the discriminator.

Per frame: Dice against the full label (frames showing the target); the mean distance (mm) of the
probe-facing surface of the prediction (the surface the virtual camera at the probe apex sees,
from :mod:`echofusion.probe.depth`) to the true target surface (the sequence's ``target_surface`` mesh
moved into the volume frame with the ground-truth pose, or else the boundary of the full label);
and on frames without the target, the predicted foreground as a fraction of the volume.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.geometry import se3
from echofusion.evaluate.segmentation import dice  # noqa: F401  (one Dice for the project)
from echofusion.slam.label_observation import sector_edge_distance_mm


@dataclasses.dataclass
class FrameAccuracy:
    sequence: str
    index: int
    visible: bool
    dice: float | None
    surface_mm: float | None          # mean distance of the predicted probe-facing surface to the truth
    foreground_fraction: float


class SurfaceDistance:
    """Distance (mm) from points in the volume frame to the true target surface of a sequence."""

    def __init__(self, sequence):
        self.sequence = sequence
        self.scene = None
        rel = sequence.meta.get("target_surface")
        if rel and sequence.groundtruth:
            import open3d as o3d

            from echofusion.io.mesh import read_mesh

            vertices, triangles = read_mesh(sequence.file(rel))
            self.scene = o3d.t.geometry.RaycastingScene()
            self.scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                                     o3d.core.Tensor(np.asarray(triangles, dtype=np.uint32)))

    def __call__(self, points_volume_mm: np.ndarray, i: int, truth_mask: np.ndarray, volume) -> np.ndarray:
        T = self.sequence.groundtruth_pose(i)
        if self.scene is not None and T is not None:
            import open3d as o3d

            pts = se3.apply(T, points_volume_mm).astype(np.float32)
            return self.scene.compute_distance(o3d.core.Tensor(pts)).numpy().astype(np.float64)
        return _distance_to_label_boundary(points_volume_mm, truth_mask, volume)


def _distance_to_label_boundary(points_volume_mm, truth_mask, volume) -> np.ndarray:
    from scipy import ndimage

    truth = np.asarray(truth_mask) > 0
    boundary = truth & ~ndimage.binary_erosion(truth)
    dist = ndimage.distance_transform_edt(~boundary, sampling=volume.spacing_zyx_mm)
    T = np.linalg.inv(volume.T_volume_from_index())
    index_xyz = se3.apply(T, points_volume_mm)
    return ndimage.map_coordinates(dist, index_xyz[:, ::-1].T, order=1, mode="nearest")


def probe_facing_points(mask: np.ndarray, volume, renderer) -> np.ndarray:
    """(N, 3) points (volume frame, mm) of the surface of ``mask`` that the camera sees."""
    image = renderer.render(mask, volume)
    if image.empty:
        return np.zeros((0, 3))
    pts_camera = renderer.camera.unproject(image.depth_mm)[image.valid]
    return se3.apply(renderer.camera.T_volume_from_camera, pts_camera)


def evaluate_sequence(segmenter, sequence, name: str = "", max_frames: int | None = None,
                      min_visible_voxels: int = 1) -> list[FrameAccuracy]:
    """Segment every frame of ``sequence`` (which must have labels and a probe geometry for the
    surface distance) and measure it against the full labels."""
    from echofusion.probe.depth import DepthRenderer
    from echofusion.probe.camera import camera_from_sector

    renderer = DepthRenderer(camera_from_sector(sequence.probe)) if sequence.probe is not None else None
    distance = SurfaceDistance(sequence) if renderer is not None else None
    rows = []
    count = len(sequence) if max_frames is None else min(max_frames, len(sequence))
    for i in range(count):
        volume = sequence.volume(i)
        label = sequence.label(i)
        if label is None:
            from echofusion.errors import InputError

            raise InputError(f"frame {i} of {name or 'the sequence'} has no label to measure the segmentation against")
        truth = np.asarray(label.array) > 0
        pred = segmenter.segment(volume, frame_index=i).mask > 0
        visible = int(truth.sum()) >= min_visible_voxels
        surface = None
        if visible and renderer is not None:
            pts = probe_facing_points(pred, volume, renderer)
            if len(pts):
                surface = float(np.mean(distance(pts, i, truth, volume)))
        rows.append(FrameAccuracy(name, i, visible, dice(pred, truth) if visible else None, surface,
                                  float(pred.mean())))
    return rows


def summarise(rows: list[FrameAccuracy]) -> dict:
    """Mean/std Dice (frames showing the target), mean surface distance, foreground on absent frames."""
    d = [r.dice for r in rows if r.dice is not None]
    s = [r.surface_mm for r in rows if r.surface_mm is not None]
    empty = [r.foreground_fraction for r in rows if not r.visible]
    return {"frames": len(rows), "visible_frames": len(d), "absent_frames": len(empty),
            "dice_mean": float(np.mean(d)) if d else None, "dice_std": float(np.std(d)) if d else None,
            "surface_mm_mean": float(np.mean(s)) if s else None,
            "surface_mm_median": float(np.median(s)) if s else None,
            "absent_foreground_mean": float(np.mean(empty)) if empty else None,
            "absent_foreground_max": float(np.max(empty)) if empty else None}


SIDES = ("probe_facing", "flanks", "far_side")
SIDE_COS = 0.5                  # cos 60 degrees: the sides' limits
EDGE_MARGIN_MM = 2.0            # surface points this close to the sector's edge are left out (cut, not segmented)


def surface_distances_by_side(prediction: np.ndarray, volume, true_vertices_mm: np.ndarray,
                              true_triangles: np.ndarray, apex_xyz_mm, inside: np.ndarray | None = None,
                              edge_margin_mm: float = EDGE_MARGIN_MM, level: float = 0.5) -> dict:
    """Symmetric sub-voxel distances (mm) between a predicted surface and the true target surface,
    split by the side of the target they lie on.

    ``prediction``: (Z, Y, X) probability or mask on ``volume``'s grid; its surface is the
    ``level`` iso-surface (marching cubes). ``true_vertices_mm`` (N, 3), ``true_triangles`` (M, 3):
    the true surface in the volume frame (e.g. the simulator's ``target_surface.ply`` moved by the
    ground-truth pose). ``apex_xyz_mm``: the probe apex (volume frame). ``inside``: the sector
    mask; points of either surface outside it or within ``edge_margin_mm`` of its edge are left out
    (the target is cut there, not segmented). Each remaining vertex of either surface gives its
    distance to the other surface; its side follows from the angle between the beam through the
    true surface's centre and the direction from that centre to the vertex: ``probe_facing`` (more
    than 60 degrees towards the probe), ``far_side`` (more than 60 degrees away) or ``flanks``.
    Returns {side: (K,) float64 mm}; no predicted surface gives inf for the true vertices."""
    import open3d as o3d
    from skimage.measure import marching_cubes

    pred = np.asarray(prediction, np.float32)
    true_v = np.asarray(true_vertices_mm, np.float64)
    T = volume.T_volume_from_index()
    edge = sector_edge_distance_mm(inside, volume.spacing_zyx_mm) if inside is not None else None

    def keep(points_mm):
        return away_from_sector_edge(points_mm, volume, edge, edge_margin_mm)

    def scene_of(vertices, triangles):
        scene = o3d.t.geometry.RaycastingScene()
        scene.add_triangles(o3d.core.Tensor(np.asarray(vertices, np.float32)),
                            o3d.core.Tensor(np.asarray(triangles, np.uint32)))
        return scene

    def distance(scene, points):
        return scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy().astype(np.float64)

    centre = true_v.mean(axis=0)
    pairs = []
    t_pts = true_v[keep(true_v)]
    if pred.max() > level and pred.min() < level:
        verts, faces, _, _ = marching_cubes(pred, level=level)
        p_all = se3.apply(T, verts[:, ::-1].astype(np.float64))
        p_pts = p_all[keep(p_all)]
        if len(p_pts):
            pairs.append((p_pts, distance(scene_of(true_v, true_triangles), p_pts)))
        if len(t_pts):
            pairs.append((t_pts, distance(scene_of(p_all, faces), t_pts)))
    elif len(t_pts):
        pairs.append((t_pts, np.full(len(t_pts), np.inf)))
    out = {side: [] for side in SIDES}
    for pts, dist in pairs:
        for side, sel in side_masks(pts, centre, apex_xyz_mm).items():
            out[side].append(dist[sel])
    return {side: np.concatenate(v) if v else np.zeros(0) for side, v in out.items()}


def side_masks(points_mm: np.ndarray, centre_mm, apex_xyz_mm) -> dict:
    """{side: (N,) bool}: the side of the target each of the (N, 3) points (volume frame, mm) lies on,
    from the angle between the beam through the target's centre ``centre_mm`` (from the probe apex
    ``apex_xyz_mm``) and the direction from the centre to the point: ``probe_facing`` more than 60
    degrees towards the probe, ``far_side`` more than 60 degrees away, ``flanks`` in between."""
    centre = np.asarray(centre_mm, float)
    beam = centre - np.asarray(apex_xyz_mm, float)
    beam /= np.linalg.norm(beam)
    d = np.asarray(points_mm, float) - centre
    cos = (d @ beam) / np.maximum(np.linalg.norm(d, axis=1), 1e-9)
    return {"probe_facing": cos < -SIDE_COS, "flanks": np.abs(cos) <= SIDE_COS, "far_side": cos > SIDE_COS}


def away_from_sector_edge(points_mm: np.ndarray, volume, edge_mm: np.ndarray | None, margin_mm: float) -> np.ndarray:
    """(N,) bool: which of the (N, 3) points (volume frame, mm) lie on ``volume``'s grid and, with
    ``edge_mm`` ((Z, Y, X) mm from :func:`~echofusion.slam.label_observation.sector_edge_distance_mm`
    on that grid), more than ``margin_mm`` from the sector's edge, where the target is cut rather
    than segmented."""
    from scipy import ndimage

    index_zyx = se3.apply(np.linalg.inv(volume.T_volume_from_index()), np.asarray(points_mm, float))[:, ::-1]
    ok = np.all((index_zyx >= 0) & (index_zyx <= np.array(volume.array.shape) - 1), axis=1)
    if edge_mm is not None:
        ok &= ndimage.map_coordinates(edge_mm, index_zyx.T, order=1, mode="constant", cval=0.0) > margin_mm
    return ok
