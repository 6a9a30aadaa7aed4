"""The paper's sector detection on the two central slices through a named beam axis.

For a ``+y`` beam the xy-plane (azimuth) and the yz-plane (elevation), resampled in the physical
(volume) frame so any direction matrix works:

1. sector mask by thresholding, morphological closing (and hole filling) to remove dark holes;
2. Canny edges of the mask (scikit-image);
3. Hough transform (scikit-image ``hough_line`` / ``hough_line_peaks``) for the two sector edges;
4. intersection and angle of the two lines.

With ``refine`` each Hough line is refined by a total-least-squares fit to the sub-pixel mask
contour (``skimage.measure.find_contours``) near it and the pair is fitted jointly as a fan
symmetric about the beam direction; without it this is the paper's plain Hough step, the baseline
of ``benchmarks/probe_geometry.py``. It assumes a beam along a volume axis and a fan symmetric
about it; :mod:`echofusion.probe.sector_faces` does not.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from echofusion.errors import SectorNotFoundError
from echofusion.geometry.sector import SectorGeometry, sector_axes
from echofusion.io.volume import Volume


@dataclasses.dataclass
class _Plane:
    """One central slice: physical axes (beam b, lateral l, normal n), its grid and its mask."""

    b: np.ndarray
    l: np.ndarray
    n: np.ndarray
    offset_n_mm: float
    w0_mm: float
    l0_mm: float
    step_mm: float
    mask: np.ndarray       # (rows = along b, cols = along l) bool, closed and filled
    in_box: np.ndarray     # (rows, cols) bool: the pixel lies inside the volume box

    def physical(self, rows, cols) -> np.ndarray:
        w = self.w0_mm + np.asarray(rows, float) * self.step_mm
        lat = self.l0_mm + np.asarray(cols, float) * self.step_mm
        return (self.offset_n_mm * self.n + w[..., None] * self.b + lat[..., None] * self.l)


@dataclasses.dataclass
class _Edges:
    """The two refined sector edges of one slice, in slice mm coordinates (w along b, l lateral)."""

    apex_w_mm: float
    apex_l_mm: float
    fov_deg: float
    residual_px: float


def detect_hough(volume: Volume, mask3d: np.ndarray, points: np.ndarray, corners: np.ndarray, beam_axis: str,
            config) -> SectorGeometry:
    b, u, v = sector_axes(beam_axis)
    step = float(min(volume.spacing_zyx_mm))
    # First pass through the median of the non-zero region, second through the apex found.
    c_u, c_v = _snap(points @ u, np.median(points @ u)), _snap(points @ v, np.median(points @ v))
    for _ in range(2):
        az_plane = _slice(volume, mask3d, corners, b, u, v, c_v, step, config)
        el_plane = _slice(volume, mask3d, corners, b, v, u, c_u, step, config)
        az = _fit_edges(az_plane, config, "azimuth")
        el = _fit_edges(el_plane, config, "elevation")
        new_u, new_v = _snap(points @ u, az.apex_l_mm), _snap(points @ v, el.apex_l_mm)
        if abs(new_u - c_u) < step and abs(new_v - c_v) < step:
            break
        c_u, c_v = new_u, new_v
    w_apex = max(az.apex_w_mm, el.apex_w_mm)
    pyramid = abs(az.apex_w_mm - el.apex_w_mm) <= config.pyramid_tolerance_mm
    apex = w_apex * b + az.apex_l_mm * u + el.apex_l_mm * v
    # the fans as fitted (each at its own apex) are what the overlap test below measures
    sector = SectorGeometry(apex_mm=tuple(float(c) for c in apex), beam_axis=beam_axis,
                            azimuth_fov_deg=az.fov_deg, elevation_fov_deg=el.fov_deg,
                            radius_min_mm=0.0, radius_max_mm=1e9,
                            azimuth_offset_mm=float(w_apex - az.apex_w_mm),
                            elevation_offset_mm=float(w_apex - el.apex_w_mm))
    _, _, radius = sector.beam_coordinates(points)
    r_min, r_max = np.quantile(radius, [0.0005, 0.9995])
    sector = dataclasses.replace(sector, radius_min_mm=float(max(r_min - step, 0.0)),
                                 radius_max_mm=float(max(r_max + step, r_min + 2 * step)))
    for plane, name in ((az_plane, "azimuth"), (el_plane, "elevation")):
        overlap = _overlap(sector, plane)
        if overlap < config.min_overlap:
            raise SectorNotFoundError(f"no ultrasound sector: the best {name} fan covers the non-zero region "
                                      f"with an overlap of only {overlap:.2f} (need {config.min_overlap:.2f})")
    if pyramid:  # two apexes closer than the tolerance are one apex: their mean, no offset on either fan
        w_mean = 0.5 * (az.apex_w_mm + el.apex_w_mm)
        sector = dataclasses.replace(sector, apex_mm=tuple(float(c) for c in apex + (w_mean - w_apex) * b),
                                     azimuth_offset_mm=0.0, elevation_offset_mm=0.0)
    return sector


def _snap(values: np.ndarray, target: float) -> float:
    """The value in ``values`` nearest to ``target`` (keeps slices on voxel centres of aligned grids)."""
    return float(values[np.argmin(np.abs(values - target))])


def _slice(volume: Volume, mask3d: np.ndarray, corners: np.ndarray, b, l, n, offset_n: float, step: float,
           config) -> _Plane:
    """The central slice through the beam axis b and the lateral axis l at ``offset_n`` along n,
    covering the (8, 3) physical ``corners`` of the non-zero region's bounding box."""
    from scipy import ndimage
    from skimage.morphology import disk

    pad = config.closing_radius_px + 3
    w_all, l_all = corners @ b, corners @ l
    w0 = float(w_all.min()) - pad * step
    l0 = float(l_all.min()) - pad * step
    rows = int(math.ceil((w_all.max() - w_all.min()) / step)) + 2 * pad + 1
    cols = int(math.ceil((l_all.max() - l_all.min()) / step)) + 2 * pad + 1
    plane = _Plane(b, l, n, offset_n, w0, l0, step, np.zeros((rows, cols), bool), np.zeros((rows, cols), bool))
    rr, cc = np.mgrid[0:rows, 0:cols]
    phys = plane.physical(rr, cc).reshape(-1, 3)
    T = np.linalg.inv(volume.T_volume_from_index())
    index_xyz = phys @ T[:3, :3].T + T[:3, 3]
    index_zyx = index_xyz[:, ::-1].T
    shape = np.array(mask3d.shape)[:, None]
    eps = 1e-6
    in_box = np.all((index_zyx >= -eps) & (index_zyx <= shape - 1 + eps), axis=0).reshape(rows, cols)
    sampled = ndimage.map_coordinates(mask3d.astype(np.float32), index_zyx, order=1, cval=0.0)
    mask = sampled.reshape(rows, cols) >= 0.5
    mask = ndimage.binary_closing(mask, structure=disk(config.closing_radius_px))
    mask = ndimage.binary_fill_holes(mask)
    labels, count = ndimage.label(mask)
    if count > 1:
        sizes = ndimage.sum(mask, labels, index=np.arange(1, count + 1))
        mask = labels == (1 + int(np.argmax(sizes)))
    plane.mask, plane.in_box = mask, in_box
    return plane


def _fit_edges(plane: _Plane, config, name: str) -> _Edges:
    """Hough lines on the Canny edges of the slice mask, refined on its contour; apex and angle."""
    from scipy import ndimage
    from skimage.feature import canny
    from skimage.measure import find_contours
    from skimage.transform import hough_line, hough_line_peaks

    if plane.mask.sum() < 4 * config.min_edge_points ** 2:
        raise SectorNotFoundError(f"no ultrasound sector: the central {name} slice holds almost nothing")
    # Edges on the faces of the volume box (where it cuts the sector) are no sector edges.
    interior = ndimage.binary_erosion(plane.in_box, iterations=2)
    edges = canny(plane.mask.astype(np.float32), sigma=config.canny_sigma) & interior
    theta = np.linspace(-np.pi / 2, np.pi / 2, config.hough_angles, endpoint=False)
    accumulator, angles, dists = hough_line(edges, theta=theta)
    _, peak_angles, peak_dists = hough_line_peaks(accumulator, angles, dists, num_peaks=config.hough_peaks,
                                                  threshold=0.1 * accumulator.max())
    # Row index grows along the beam, column index along the lateral axis. skimage's line is
    # col cos(t) + row sin(t) = d; its direction (dcol, drow) = (-sin t, cos t) makes the angle
    # -t with the beam axis: t < 0 is the edge on the +lateral side, t > 0 the one on the - side.
    lo, hi = math.radians(config.min_edge_angle_deg), math.radians(config.max_edge_angle_deg)
    contour = np.concatenate(find_contours(plane.mask.astype(np.float32), 0.5) or [np.zeros((0, 2))])
    # Contour points on the box faces are not sector edges.
    if len(contour):
        ri = np.clip(np.round(contour[:, 0]).astype(int), 0, plane.mask.shape[0] - 1)
        ci = np.clip(np.round(contour[:, 1]).astype(int), 0, plane.mask.shape[1] - 1)
        contour = contour[interior[ri, ci]]
    sides = {}
    for side, sign in (("plus", -1), ("minus", 1)):
        fitted = [_refine(contour, t, d, config) for t, d in zip(peak_angles, peak_dists) if lo <= sign * t <= hi]
        sides[side] = _distinct([f for f in fitted if f is not None], contour)
    best, best_score = None, 0.0
    for line_plus in sides["plus"]:
        for line_minus in sides["minus"]:
            candidate = _wedge(line_plus, line_minus)
            if candidate is None:
                continue
            score = _wedge_overlap(plane, *candidate)
            if score > best_score:
                best, best_score = (line_plus, line_minus, candidate), score
    if best is None:
        raise SectorNotFoundError(f"no ultrasound sector: the central {name} slice has no pair of straight edges "
                                  "converging along the beam")
    line_plus, line_minus, (apex_rc, a_plus, a_minus) = best
    symmetric = _symmetric_fan(line_plus[3], line_minus[3]) if config.refine else None
    if symmetric is not None:
        apex_rc, half = symmetric
        fov = math.degrees(2.0 * half)
    else:
        fov = math.degrees(a_plus - a_minus)
    return _Edges(apex_w_mm=plane.w0_mm + apex_rc[0] * plane.step_mm,
                  apex_l_mm=plane.l0_mm + apex_rc[1] * plane.step_mm, fov_deg=fov,
                  residual_px=max(line_plus[2], line_minus[2]))


def _symmetric_fan(points_plus: np.ndarray, points_minus: np.ndarray):
    """Joint least-squares fit of a fan symmetric about the beam direction (the slice's row axis):
    edges ``col = A + t row`` (+ side) and ``col = B - t row`` (- side) with ``t = tan(half angle)``.

    Both edges share the angle and the axis, so the pixelisation errors of the two edges average
    out. Returns (apex (row, col), half angle rad), or None when the fit is degenerate.
    """
    rows = np.concatenate([points_plus[:, 0], -points_minus[:, 0]])
    design = np.zeros((len(rows), 3))
    design[: len(points_plus), 0] = 1.0
    design[len(points_plus):, 1] = 1.0
    design[:, 2] = rows
    cols = np.concatenate([points_plus[:, 1], points_minus[:, 1]])
    (A, B, t), *_ = np.linalg.lstsq(design, cols, rcond=None)
    if not t > 1e-6:
        return None
    return np.array([(B - A) / (2.0 * t), (A + B) / 2.0]), math.atan(t)


def _distinct(lines: list, contour: np.ndarray, angle_deg: float = 3.0, offset_px: float = 3.0) -> list:
    """Near-duplicate lines (several Hough peaks of one edge, some dragged towards a notch or a
    corner) reduced to one: of those with at least 80 % of the group's best support (contour points
    within 1 px) the one with the smallest rms residual."""
    def support(line):
        centre, direction = line[0], line[1]
        normal = np.array([-direction[1], direction[0]])
        return int(np.count_nonzero(np.abs((contour - centre) @ normal) <= 1.0))

    groups: list[list] = []
    for line in sorted(lines, key=support, reverse=True):
        centre, direction = line[0], line[1]
        for group in groups:
            other_centre, other_direction = group[0][0], group[0][1]
            angle = math.degrees(math.acos(min(1.0, abs(float(direction @ other_direction)))))
            normal = np.array([-other_direction[1], other_direction[0]])
            if angle <= angle_deg and abs(float((centre - other_centre) @ normal)) <= offset_px:
                group.append(line)
                break
        else:
            groups.append([line])
    kept = []
    for group in groups:
        best_support = support(group[0])
        strong = [line for line in group if support(line) >= 0.8 * best_support]
        kept.append(min(strong, key=lambda line: line[2]))
    return kept


def _wedge(line_plus, line_minus):
    """Apex (row, col) and the edge angles from the beam axis (rad) of two edges, or None when
    they do not form a fan opening along the beam."""
    (p1, d1), (p2, d2) = line_plus[:2], line_minus[:2]
    A = np.stack([d1, -d2], axis=1)
    if abs(np.linalg.det(A)) < 1e-6:
        return None
    s, _ = np.linalg.solve(A, p2 - p1)
    apex_rc = p1 + s * d1
    # Directions with a positive beam (row) component; signed angles from the beam axis.
    a1 = math.atan2(d1[1], d1[0]) if d1[0] >= 0 else math.atan2(-d1[1], -d1[0])
    a2 = math.atan2(d2[1], d2[0]) if d2[0] >= 0 else math.atan2(-d2[1], -d2[0])
    if not 0.0 < a1 - a2 < math.pi or a1 <= 0.0 or a2 >= 0.0:
        return None
    return apex_rc, a1, a2


def _wedge_overlap(plane: _Plane, apex_rc: np.ndarray, a_plus: float, a_minus: float) -> float:
    """Intersection over union, over the slice pixels in the box, of the slice mask and the 2D fan
    between two edges (cut to the range of distances from the apex that the mask covers)."""
    rows, cols = plane.mask.shape
    rr, cc = np.mgrid[0:rows, 0:cols]
    dr, dc = rr - apex_rc[0], cc - apex_rc[1]
    angle = np.arctan2(dc, dr)
    radius = np.hypot(dr, dc)
    mask = plane.mask & plane.in_box
    if not mask.any() or apex_rc[0] > rr[mask].min() + 2:
        return 0.0  # the apex must lie behind the sector's near end
    r_lo, r_hi = radius[mask].min(), radius[mask].max()
    fan = (angle >= a_minus) & (angle <= a_plus) & (radius >= r_lo) & (radius <= r_hi) & plane.in_box
    return float(np.count_nonzero(fan & mask)) / float(np.count_nonzero(fan | mask))


def _refine(contour: np.ndarray, theta: float, dist: float, config):
    """Total-least-squares line through the contour points (row, col) near a Hough line.

    Returns (point (row, col), unit direction (drow, dcol), rms residual px, inlier points) or None.
    """
    if len(contour) < config.min_edge_points:
        return None
    normal = np.array([math.sin(theta), math.cos(theta)])  # (row, col) components
    offset = dist
    tolerance = config.refine_tolerance_px
    if not config.refine:  # the Hough line itself; its support decides only whether it is an edge
        near = contour[np.abs(contour @ normal - offset) <= tolerance]
        direction = np.array([normal[1], -normal[0]])
        if len(near) < config.min_edge_points or np.ptp(near @ direction) < config.min_edge_points:
            return None
        centre = offset * normal + float(near.mean(axis=0) @ direction) * direction
        return centre, direction, float(np.sqrt(np.mean((near @ normal - offset) ** 2))), near
    for _ in range(4):
        residual = contour @ normal - offset
        near = contour[np.abs(residual) <= tolerance]
        if len(near) < config.min_edge_points:
            return None
        centre = near.mean(axis=0)
        _, _, vt = np.linalg.svd(near - centre, full_matrices=False)
        direction = vt[0]
        normal = np.array([-direction[1], direction[0]])
        offset = float(centre @ normal)
        tolerance = max(1.0, 0.6 * tolerance)
    rms = float(np.sqrt(np.mean((near @ normal - offset) ** 2)))
    extent = np.ptp(near @ direction)
    if extent < config.min_edge_points:
        return None
    return centre, direction, rms, near


def _overlap(sector: SectorGeometry, plane: _Plane) -> float:
    """Intersection over union of the sector and the slice mask, over the slice pixels in the box."""
    rows, cols = plane.mask.shape
    rr, cc = np.mgrid[0:rows, 0:cols]
    inside = sector.contains(plane.physical(rr, cc)) & plane.in_box
    mask = plane.mask & plane.in_box
    union = np.count_nonzero(inside | mask)
    return float(np.count_nonzero(inside & mask)) / union if union else 0.0
