"""Sector geometry from the 3D faces of the non-zero region, each face fitted on its own.

A scan-converted sector is bounded by four planar faces (two azimuth faces meeting in a line along
``v`` through the azimuth apex, two elevation faces meeting in a line along ``u`` through the
elevation apex; :mod:`echofusion.geometry.sector`), a far and a near cap and the faces of the
volume box. The method:

1. the non-zero region, cleaned (largest connected part, a closing of physical radius, holes
   filled), and its sub-voxel surface (scikit-image ``marching_cubes``) in the volume frame (mm),
   so any spacing and direction matrix works; surface points on the box faces are dropped;
2. planes found one after another by RANSAC (a hypothesis is a surface point with its normal, from
   the gradient of the smoothed mask; inliers lie near the plane and share its normal, so points at
   the edges between faces and caps are left out), each refitted by total least squares on its
   inliers; the planes that have all the data on one side are the candidates;
3. of all choices of two candidate pairs whose lines of intersection are perpendicular (the beam
   ``b`` is their common perpendicular, pointing into the data) the one whose sector covers the data
   best (intersection over union) wins — no beam axis is assumed, so oblique beams work;
4. one joint robust least-squares fit (SciPy ``least_squares``) of the frame (b, u, v), the apexes
   and the four face angles to the faces' points: a tilted or asymmetric fan keeps its own angles;
5. the outer radius from the data: the radius that maximises the overlap of the fan with the data
   (a far surface that is not a sphere about the apex still gets the best sphere).
"""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np

from echofusion.errors import InputError, SectorNotFoundError
from echofusion.geometry.sector import SectorGeometry, nearest_beam_axis, sector_axes
from echofusion.io.volume import Volume


@dataclasses.dataclass
class _Plane:
    normal: np.ndarray   # outward unit normal (away from the data), volume frame
    offset_mm: float     # normal . p = offset on the plane
    points: np.ndarray   # (N, 3) surface points on the plane, mm


def detect_faces(volume: Volume, mask3d: np.ndarray, config, beam_hint: np.ndarray | None = None) -> SectorGeometry:
    """The sector of ``mask3d`` ((Z, Y, X) bool, the grid of ``volume``) from its faces.

    ``beam_hint``: a unit beam direction (volume frame); the beam found must lie within
    ``config.max_hint_angle_deg`` of it. ``config``: a :class:`SectorDetectConfig`. Raises
    :class:`SectorNotFoundError` when no four faces make a sector that covers the data.
    """
    spacing_zyx = np.asarray(volume.spacing_zyx_mm, float)
    mask = _clean(mask3d, config.closing_radius_px)
    samples, sample_mask = _grid_sample(volume, mask, config.max_points)
    data = samples[sample_mask]
    coarse = (samples[::8], sample_mask[::8], data[::8])  # enough to rank the candidates
    surface = _surface_points(volume, mask, config.max_points)
    tol = config.plane_tolerance_voxels * float(spacing_zyx.max())
    planes = _find_planes(surface, data, tol, config)
    if len(planes) < 4:
        raise SectorNotFoundError(f"no ultrasound sector: the non-zero region has {len(planes)} flat sides "
                                  "(a sector has four)")
    best, best_score = None, 0.0
    for candidate in _candidates(planes, data, beam_hint, config):
        score = _overlap(candidate, *coarse)
        if score > best_score:
            best, best_score = candidate, score
    if best is None:
        from echofusion.probe.sector_detect import EXPLICIT_HINT

        where = "" if beam_hint is None else f" with a beam within {config.max_hint_angle_deg:g} deg of the one given"
        raise SectorNotFoundError(f"no ultrasound sector: no two pairs of flat sides of the non-zero region converge "
                                  f"to an apex{where} ({EXPLICIT_HINT})")
    sector, faces = best
    sector = _refine(sector, faces, tol, float(spacing_zyx.max()), config)
    sector = _radii(sector, samples, sample_mask, data, float(spacing_zyx.min()))
    overlap = _overlap((sector, faces), samples, sample_mask, data, fit_radii=False)
    if overlap < config.min_overlap:
        raise SectorNotFoundError(f"no ultrasound sector: the best fan covers the non-zero region with an overlap "
                                  f"of only {overlap:.2f} (need {config.min_overlap:.2f})")
    return sector


# --- the data -------------------------------------------------------------------------------

def _clean(mask3d: np.ndarray, radius_voxels: int) -> np.ndarray:
    """The largest connected part, closed by ``radius_voxels`` steps of the 6-neighbourhood (in
    empty space: zero padding, so no material is gained at the box faces), holes filled."""
    from scipy import ndimage

    labels, count = ndimage.label(mask3d)
    if count > 1:
        sizes = np.bincount(labels.ravel())[1:]
        mask3d = labels == (1 + int(np.argmax(sizes)))
    if radius_voxels > 0:
        r = int(radius_voxels)
        closed = ndimage.binary_closing(np.pad(mask3d, r + 1), structure=ndimage.generate_binary_structure(3, 1),
                                        iterations=r)
        mask3d = closed[r + 1:-r - 1, r + 1:-r - 1, r + 1:-r - 1] | mask3d
    return ndimage.binary_fill_holes(mask3d)


def _grid_sample(volume: Volume, mask: np.ndarray, max_points: int) -> tuple[np.ndarray, np.ndarray]:
    """Voxel centres on a regular sub-grid of at most about ``max_points``: (N, 3) mm and their mask."""
    stride = max(1, int(math.ceil((mask.size / max_points) ** (1 / 3))))
    idx = np.stack(np.meshgrid(*[np.arange(0, n, stride) for n in mask.shape], indexing="ij"), -1).reshape(-1, 3)
    inside = mask[idx[:, 0], idx[:, 1], idx[:, 2]]
    return volume.physical_points(idx[:, ::-1].astype(np.float64)), inside


def _surface_points(volume: Volume, mask: np.ndarray, max_points: int) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) points (mm) of the mask's iso-surface at 0.5 (between the voxel centres in and out),
    without those on the faces of the volume box, and their (N, 3) outward unit normals (volume
    frame) from the gradient of the mask smoothed by one voxel."""
    from scipy import ndimage
    from skimage.measure import marching_cubes

    verts, _, _, _ = marching_cubes(np.pad(mask, 1).astype(np.float32), 0.5)
    verts -= 1.0
    shape = np.array(mask.shape, float)
    verts = verts[np.all((verts > -0.25) & (verts < shape - 0.75), axis=1)]
    verts = verts[:: max(1, len(verts) // max_points)]
    smooth = ndimage.gaussian_filter(mask.astype(np.float32), 1.0)
    grad_zyx = np.stack([ndimage.map_coordinates(g, verts.T, order=1, mode="nearest")
                         for g in np.gradient(smooth)], axis=1)
    # d/d(physical) = D diag(1/spacing) d/d(index xyz); outward = down the gradient
    T = volume.T_volume_from_index()[:3, :3]
    normals = -(grad_zyx[:, ::-1] @ np.linalg.inv(T))
    length = np.linalg.norm(normals, axis=1)
    keep = length > 1e-6
    return volume.physical_points(verts[keep][:, ::-1]), normals[keep] / length[keep, None]


def _find_planes(surface: tuple[np.ndarray, np.ndarray], data: np.ndarray, tol: float, config) -> list[_Plane]:
    """Planes of the surface, one after another: RANSAC whose hypotheses are a surface point with its
    normal, inliers within ``tol`` of the plane with a normal within ``config.max_normal_angle_deg``;
    each refitted by total least squares. Kept: those with (nearly) all the data inside."""
    points, normals = surface
    rng = np.random.default_rng(0)
    min_cos = math.cos(math.radians(config.max_normal_angle_deg))
    min_points = max(config.min_face_points, int(config.min_face_fraction * len(points)))
    free = np.ones(len(points), bool)
    planes: list[_Plane] = []
    for _ in range(config.max_planes):
        pool = np.flatnonzero(free)
        if len(pool) < min_points:
            break
        sub = pool[rng.permutation(len(pool))[: config.ransac_points]]
        hyp = sub[rng.integers(len(sub), size=config.ransac_iterations)]
        n_h, d_h = normals[hyp], np.einsum("ij,ij->i", normals[hyp], points[hyp])
        votes = ((np.abs(points[sub] @ n_h.T - d_h) <= tol) & (normals[sub] @ n_h.T >= min_cos)).sum(axis=0)
        normal, offset = normals[hyp[np.argmax(votes)]], float(d_h[np.argmax(votes)])
        for _ in range(3):
            near = free & (np.abs(points @ normal - offset) <= tol) & (normals @ normal >= min_cos)
            if near.sum() < 3:
                break
            fitted, offset = _fit_plane(points[near])
            if fitted @ normal < 0:
                fitted, offset = -fitted, -offset
            normal = fitted
        near = free & (np.abs(points @ normal - offset) <= tol) & (normals @ normal >= min_cos)
        if near.sum() < min_points:
            break
        # the points of this plane are used up, and so are those of a thin band about it
        free &= ~(np.abs(points @ normal - offset) <= 2 * tol) | (normals @ normal < min_cos)
        if np.mean(data @ normal - offset <= tol) >= config.min_inside_fraction:
            planes.append(_Plane(normal, offset, points[near]))
    return planes


def _fit_plane(points: np.ndarray) -> tuple[np.ndarray, float]:
    centre = points.mean(axis=0)
    normal = np.linalg.svd(points - centre, full_matrices=False)[2][2]
    return normal, float(normal @ centre)


# --- choosing the four faces ------------------------------------------------------------------

def _candidates(planes: list[_Plane], data: np.ndarray, beam_hint, config):
    """Sectors (with their faces: az -, az +, el -, el +) made of two pairs of candidate planes."""
    centroid = data.mean(axis=0)
    pairs = []
    for i, j in itertools.combinations(range(len(planes)), 2):
        line = np.cross(planes[i].normal, planes[j].normal)
        opening = 180.0 - math.degrees(math.acos(np.clip(planes[i].normal @ planes[j].normal, -1, 1)))
        if config.min_fov_deg <= opening <= config.max_fov_deg:
            pairs.append((i, j, line / np.linalg.norm(line)))
    max_cos = math.sin(math.radians(config.max_skew_deg))
    min_sin = math.sin(math.radians(config.min_edge_angle_deg))
    for (i, j, la), (k, m, lb) in itertools.combinations(pairs, 2):
        if len({i, j, k, m}) < 4 or abs(la @ lb) > max_cos:
            continue
        b = np.cross(la, lb)
        b /= np.linalg.norm(b)
        normals = np.array([planes[n].normal for n in (i, j, k, m)])
        if normals.sum(axis=0) @ b > 0:
            b = -b
        if np.any(normals @ b > -min_sin):
            continue  # every face looks back towards the probe
        if beam_hint is not None and math.degrees(math.acos(np.clip(b @ beam_hint, -1, 1))) > config.max_hint_angle_deg:
            continue
        # azimuth: the pair whose line (v) lies across the named axis's azimuth axis u
        _, u_named, _ = sector_axes(nearest_beam_axis(b))
        if abs(lb @ u_named) < abs(la @ u_named):
            (i, j, la), (k, m, lb) = (k, m, lb), (i, j, la)
        u = lb - (lb @ b) * b
        u = u / np.linalg.norm(u)
        if u @ u_named < 0:
            u = -u
        candidate = _from_planes(planes, (i, j), (k, m), b, u, centroid)
        if candidate is not None:
            yield candidate


def _from_planes(planes, az_pair, el_pair, b, u, centroid):
    """The sector of two plane pairs in the frame (b, u): apexes where each pair's lines meet in its
    fan plane, face angles from the normals. None when the fans do not open towards the data."""
    probe = SectorGeometry(beam_direction=tuple(b), azimuth_direction=tuple(u), apex_mm=(0.0, 0.0, 0.0),
                           radius_min_mm=0.0, radius_max_mm=1e9)
    b, u, v = probe.axes()
    out = {}
    ordered = []
    for name, pair, lat in (("azimuth", az_pair, u), ("elevation", el_pair, v)):
        lines = []
        for n in pair:
            nl, nb = planes[n].normal @ lat, planes[n].normal @ b
            norm = math.hypot(nl, nb)
            lines.append((nl / norm, nb / norm, planes[n].offset_mm / norm, n))
        lines.sort(key=lambda line: line[0])  # the - side (normal towards -lateral) first
        (l1, b1, d1, n1), (l2, b2, d2, n2) = lines
        if not (l1 < 0 < l2):
            return None
        A = np.array([[l1, b1], [l2, b2]])
        if abs(np.linalg.det(A)) < 1e-9:
            return None
        apex_l, apex_w = np.linalg.solve(A, [d1, d2])
        minus = math.degrees(math.atan2(b1, -l1))    # signed face angles from the beam
        plus = math.degrees(math.atan2(-b2, l2))
        if not minus < plus:
            return None
        out[name] = (apex_l, apex_w, plus - minus, 0.5 * (plus + minus))
        ordered += [planes[n1].points, planes[n2].points]
    (au, aw, afov, atilt), (ev, ew, efov, etilt) = out["azimuth"], out["elevation"]
    near_w = max(aw, ew)
    if (centroid @ b) < near_w:
        return None
    try:
        sector = SectorGeometry(apex_mm=tuple(au * u + ev * v + near_w * b), beam_direction=tuple(b),
                                azimuth_direction=tuple(u), azimuth_fov_deg=afov, elevation_fov_deg=efov,
                                azimuth_tilt_deg=atilt, elevation_tilt_deg=etilt, radius_min_mm=0.0,
                                radius_max_mm=1e9, azimuth_offset_mm=float(near_w - aw),
                                elevation_offset_mm=float(near_w - ew))
    except InputError:  # faces beyond 90 deg from the beam: not a sector
        return None
    return sector, ordered


# --- the joint fit ----------------------------------------------------------------------------

def _refine(sector: SectorGeometry, faces: list[np.ndarray], tol: float, voxel_mm: float, config) -> SectorGeometry:
    """Joint robust least squares of the frame, apexes and face angles to the faces' points (then
    trimmed at 2.5 robust sigmas per face). Two apexes closer along the beam than
    ``config.pyramid_tolerance_mm`` or half the largest voxel ``voxel_mm`` are one (a pyramid)."""
    from scipy.optimize import least_squares
    from scipy.spatial.transform import Rotation

    b0, u0, v0 = sector.axes()
    R0 = np.stack([u0, v0, b0], axis=1)
    apex0 = np.asarray(sector.apex_mm, float)
    aw0, ew0 = -sector.azimuth_offset_mm, -sector.elevation_offset_mm
    angles0 = np.radians(sector.face_angles_deg())
    rng = np.random.default_rng(0)
    pts = [f[rng.permutation(len(f))[: config.max_face_points]] - apex0 for f in faces]

    def unpack(x, shared):
        R = Rotation.from_rotvec(x[:3]).as_matrix() @ R0
        u, v, b = R[:, 0], R[:, 1], R[:, 2]
        lat_u, lat_v, aw = x[3], x[4], x[5]
        ew = aw if shared else x[6]
        return u, v, b, lat_u, lat_v, aw, ew, x[-4:]

    def residuals(x, shared):
        u, v, b, lat_u, lat_v, aw, ew, ang = unpack(x, shared)
        out = []
        for k, p in enumerate(pts):
            lat, w0, c = (u, aw, lat_u) if k < 2 else (v, ew, lat_v)
            # face k: the line through (c, w0) at angle ang[k] from the beam in the (lat, b) plane
            s = p @ lat - c
            w = p @ b - w0
            out.append(s * math.cos(ang[k]) - w * math.sin(ang[k]))
        return np.concatenate(out)

    def fit(x0, shared):
        # robust fit, then twice: drop the points beyond 2.5 robust sigmas of their face, refit
        result = least_squares(residuals, x0, args=(shared,), loss="soft_l1", f_scale=max(tol / 2, 1e-3),
                               x_scale="jac")
        for _ in range(2):
            r = residuals(result.x, shared)
            keep, start = [], 0
            for p in pts:
                rk = r[start:start + len(p)]
                start += len(p)
                sigma = 1.4826 * np.median(np.abs(rk - np.median(rk)))
                keep.append(np.abs(rk) <= max(2.5 * sigma, 1e-6))
            if all(k.sum() >= 3 for k in keep):
                pts[:] = [p[k] for p, k in zip(pts, keep)]
            result = least_squares(residuals, result.x, args=(shared,), loss="linear", x_scale="jac")
        return result.x

    all_pts = list(pts)
    pyramid_tol = max(config.pyramid_tolerance_mm, 0.5 * voxel_mm)
    shared = abs(aw0 - ew0) <= pyramid_tol
    if shared:
        aw0 = max(aw0, ew0)
    x = fit(np.concatenate([np.zeros(3), [0.0, 0.0, aw0], [] if shared else [ew0], angles0]), shared)
    u, v, b, lat_u, lat_v, aw, ew, ang = unpack(x, shared)
    if not shared and abs(aw - ew) <= pyramid_tol:
        # two apexes closer than the tolerance (or half a voxel): one apex, fitted again
        pts[:] = all_pts
        shared = True
        x = fit(np.concatenate([x[:5], [0.5 * (aw + ew)], ang]), shared)
        u, v, b, lat_u, lat_v, aw, ew, ang = unpack(x, shared)
    near = max(aw, ew)
    deg = np.degrees(ang)
    # the sector's v follows the handedness of the beam's nearest named axis: mirror the elevation
    # angles when that v is the opposite of the fitted one
    if SectorGeometry(beam_direction=tuple(b), azimuth_direction=tuple(u)).axes()[2] @ v < 0:
        deg[2], deg[3] = -deg[3], -deg[2]
    return dataclasses.replace(
        sector, apex_mm=tuple(float(c) for c in apex0 + lat_u * u + lat_v * v + near * b),
        beam_direction=tuple(b), azimuth_direction=tuple(u),
        azimuth_fov_deg=float(deg[1] - deg[0]), azimuth_tilt_deg=float(0.5 * (deg[0] + deg[1])),
        elevation_fov_deg=float(deg[3] - deg[2]), elevation_tilt_deg=float(0.5 * (deg[2] + deg[3])),
        azimuth_offset_mm=float(near - aw), elevation_offset_mm=float(near - ew))


# --- radii and overlap ------------------------------------------------------------------------

def _radii(sector: SectorGeometry, samples, sample_mask, data, step_mm: float) -> SectorGeometry:
    """Inner radius: the data's nearest; outer radius: the one that maximises the overlap of the fan
    with the data (the data's own far boundary, also where it is no sphere about the apex)."""
    _, _, r_data = sector.beam_coordinates(data)
    r_min = max(float(np.quantile(r_data, 0.0005)) - 0.5 * step_mm, 0.0)
    wide = dataclasses.replace(sector, radius_min_mm=r_min, radius_max_mm=1e9)
    in_fan = wide.contains(samples)
    _, _, r = wide.beam_coordinates(samples[in_fan])
    hit = sample_mask[in_fan]
    order = np.argsort(r)
    r, hit = r[order], hit[order]
    both = np.cumsum(hit)                       # data and fan, radius <= r
    union = np.arange(1, len(r) + 1) + len(data) - both
    k = int(np.argmax(both / union))
    r_max = float(r[k]) + 0.5 * step_mm
    return dataclasses.replace(sector, radius_min_mm=r_min, radius_max_mm=max(r_max, r_min + 2 * step_mm))


def _overlap(candidate, samples, sample_mask, data, fit_radii: bool = True) -> float:
    """Intersection over union of the sector and the data on the sample grid."""
    sector = candidate[0]
    if fit_radii:
        sector = _radii(sector, samples, sample_mask, data, 0.0)
    inside = sector.contains(samples)
    union = np.count_nonzero(inside | sample_mask)
    return float(np.count_nonzero(inside & sample_mask)) / union if union else 0.0
