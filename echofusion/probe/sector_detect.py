"""Sector geometry from the image: where the probe's apex is, which way the beam points and how
wide (and how tilted) its fans are.

Two methods (``SectorDetectConfig.method``):

- ``"faces"`` (default): each of the four faces of the sector fitted on its own in 3D
  (:mod:`echofusion.probe.sector_faces`): tilted and asymmetric fans, beams in any direction
  (found from the data), pyramid and curvilinear probes, coarse (6 mm) and fine (0.3 mm) voxels,
  any direction matrix;
- ``"hough"``: the paper's procedure on the two central slices through a named beam axis
  (:mod:`echofusion.probe.sector_hough`; with ``refine=False`` exactly the paper's plain Hough
  lines, the baseline of ``benchmarks/probe_geometry.py``).

Both check the result against the data (the fitted sector must cover the non-zero region with a high
overlap), so a volume without a sector raises :class:`~echofusion.errors.SectorNotFoundError`
instead of returning nonsense. All coordinates are in the volume frame (SimpleITK's physical frame),
mm; angles in degrees at the interface.
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Iterable

import numpy as np

from echofusion.conventions import BEAM_AXES
from echofusion.errors import InputError, SectorNotFoundError
from echofusion.geometry.sector import SectorGeometry, nearest_beam_axis
from echofusion.io.volume import Volume

# Where a sector cannot be found, what the user can say instead (options of run, compound and
# probe-geometry).
EXPLICIT_HINT = "give the beam with --beam-axis, or the whole sector with --sector FILE.json"


@dataclasses.dataclass(frozen=True)
class SectorDetectConfig:
    """Settings of :func:`detect_sector` (hough: pixels are slice pixels of the smallest spacing)."""

    method: str = "faces"               # "faces" (each face in 3D) or "hough" (the paper's central slices)
    threshold: float = 0.0              # a voxel belongs to the sector when its value exceeds this
    closing_radius_px: int = 3          # radius of the morphological closing (voxels; hough: slice pixels)
    min_edge_angle_deg: float = 2.0     # an edge makes at least this angle with the beam axis ...
    max_edge_angle_deg: float = 85.0    # ... and at most this (box faces are 0 or 90 degrees)
    pyramid_tolerance_mm: float = 1.0   # the two apexes closer than this along the beam: one apex
    min_overlap: float = 0.9            # intersection over union of fitted sector and mask
    min_voxels: int = 500               # fewer non-zero voxels: no sector
    max_points: int = 200_000           # voxels / surface points sampled for the 3D statistics
    # faces
    plane_tolerance_voxels: float = 0.6   # RANSAC inlier distance, in largest voxel spacings
    max_planes: int = 16                # planes taken from the surface, one after another
    min_face_points: int = 30           # surface points on a face, at least ...
    min_face_fraction: float = 0.01     # ... and this fraction of the surface
    max_normal_angle_deg: float = 25.0  # a face's points have normals within this of its normal
    ransac_iterations: int = 200        # plane hypotheses per plane ...
    ransac_points: int = 5_000          # ... voted on by this many surface points
    min_inside_fraction: float = 0.98   # a face has this fraction of the data on its inner side
    min_fov_deg: float = 4.0            # the opening of a face pair
    max_fov_deg: float = 170.0
    max_skew_deg: float = 12.0          # the two pairs' lines of intersection are perpendicular within this
    max_hint_angle_deg: float = 45.0    # a given beam axis and the beam found agree within this
    max_face_points: int = 2000         # surface points per face in the joint fit
    # hough
    canny_sigma: float = 1.0
    hough_angles: int = 1800            # angular bins of the Hough transform over 180 degrees
    hough_peaks: int = 30
    refine: bool = True                 # least-squares refinement (False: the paper's plain Hough lines)
    refine_tolerance_px: float = 2.0    # contour points this close to a Hough line refine it
    min_edge_points: int = 5            # contour points (and pixels of length) needed on each edge


def detect_sector(volume: Volume, beam_axis="auto", config: SectorDetectConfig | None = None) -> SectorGeometry:
    """The sector of one scan-converted 3D ultrasound volume (zero outside the sector).

    ``volume``: a :class:`Volume` (array (Z, Y, X), any spacing and direction). ``beam_axis``:
    ``"auto"`` (found from the data), one of ``+x, -x, +y, -y, +z, -z`` or a direction (x, y, z) in
    the volume frame; the faces method takes it as a hint (the beam found lies within
    ``max_hint_angle_deg`` of it), the hough method as the slicing axis. Returns a
    :class:`SectorGeometry` in the volume frame (mm, degrees): ``apex_mm`` is the nearer of the two
    fan apexes (where the virtual camera goes), the other apex lies ``azimuth_offset_mm`` /
    ``elevation_offset_mm`` behind it along the beam. Raises :class:`SectorNotFoundError` when no
    sector fits the non-zero region.
    """
    config = config or SectorDetectConfig()
    if not isinstance(volume, Volume):
        raise InputError("detect_sector needs a Volume")
    if config.method not in ("faces", "hough"):
        raise InputError(f"sector detection method must be 'faces' or 'hough', got '{config.method}'")
    hint = _beam_hint(beam_axis)
    array = np.asarray(volume.array)
    if array.dtype.kind not in "biuf" or (array.dtype.kind == "f" and not np.all(np.isfinite(array))):
        raise InputError("the volume must hold finite numbers")
    mask3d = array > config.threshold
    if int(mask3d.sum()) < config.min_voxels:
        raise SectorNotFoundError(f"no ultrasound sector: only {int(mask3d.sum())} voxels above {config.threshold:g}")
    if config.method == "faces":
        from echofusion.probe.sector_faces import detect_faces

        return detect_faces(volume, mask3d, config, hint)
    from echofusion.probe.sector_hough import detect_hough

    # Physical points (x, y, z) of the non-zero voxels; a regular subsample of at most
    # ``max_points`` is plenty for the beam axis, the slice extents (padded) and the radii.
    index_zyx = np.argwhere(mask3d)
    index_zyx = index_zyx[:: max(1, len(index_zyx) // config.max_points)]
    points = volume.physical_points(np.ascontiguousarray(index_zyx[:, ::-1], dtype=np.float64))
    # The slices must hold every non-zero voxel: their extent comes from the index bounding box.
    bounds = [np.flatnonzero(mask3d.any(axis=tuple(a for a in range(3) if a != k)))[[0, -1]] for k in range(3)]
    corners_zyx = np.array(np.meshgrid(*bounds, indexing="ij")).reshape(3, -1).T
    corners = volume.physical_points(corners_zyx[:, ::-1].astype(np.float64))
    axis = infer_beam_axis(points, step_mm=min(volume.spacing_zyx_mm)) if hint is None else nearest_beam_axis(hint)
    return detect_hough(volume, mask3d, points, corners, axis, config)


def _beam_hint(beam_axis) -> np.ndarray | None:
    """``"auto"`` -> None; a named axis or a 3-vector -> a unit vector; anything else an InputError."""
    if isinstance(beam_axis, str):
        if beam_axis == "auto":
            return None
        if beam_axis not in BEAM_AXES:
            raise InputError(f"beam axis must be 'auto', one of {', '.join(BEAM_AXES)} or a direction (x, y, z), "
                             f"got '{beam_axis}'")
        return np.array(BEAM_AXES[beam_axis], float)
    d = np.asarray(beam_axis, dtype=np.float64).reshape(-1)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) < 1e-9:
        raise InputError(f"a beam direction must be a non-zero 3-vector, got {beam_axis!r}")
    return d / np.linalg.norm(d)


def fan_overlap(volume: Volume, sector: SectorGeometry, threshold: float = 0.0, max_points: int = 400_000) -> float:
    """Intersection over union of ``sector`` with the volume's voxels above ``threshold`` (largest
    connected part, as the detector sees it), on a regular sub-grid of at most ``max_points``."""
    from scipy import ndimage

    mask = np.asarray(volume.array) > threshold
    labels, count = ndimage.label(mask)
    if count > 1:
        mask = labels == (1 + int(np.argmax(np.bincount(labels.ravel())[1:])))
    stride = max(1, int(np.ceil((mask.size / max_points) ** (1 / 3))))
    sub = mask[::stride, ::stride, ::stride]
    idx = np.argwhere(np.ones(sub.shape, bool)) * stride
    inside = sector.contains(volume.physical_points(idx[:, ::-1].astype(np.float64))).reshape(sub.shape)
    union = np.count_nonzero(inside | sub)
    return float(np.count_nonzero(inside & sub)) / union if union else 0.0


def infer_beam_axis(points_mm: np.ndarray, step_mm: float = 1.0) -> str:
    """The beam axis of a sector from its (N, 3) non-zero points (x, y, z, mm, volume frame).

    Along the beam the sector's cross-section grows (its square root linearly with depth for a fan);
    across the beam it is symmetric. For each axis the square root of the cross-section area is
    fitted linearly against the position; the axis with the steepest relative slope wins, the slope's
    sign gives the direction. Raises :class:`SectorNotFoundError` when no axis stands out.
    """
    best, best_score = None, 0.0
    for k, name in enumerate("xyz"):
        t = points_mm[:, k]
        lo, hi = np.quantile(t, [0.02, 0.98])
        if hi - lo < 4 * step_mm:
            continue
        edges = np.arange(lo, hi + step_mm, step_mm)
        counts, _ = np.histogram(t, bins=edges)
        centres = 0.5 * (edges[1:] + edges[:-1])
        width = np.sqrt(counts.astype(float))
        if width.mean() <= 0:
            continue
        slope = np.polyfit(centres, width, 1)[0]
        score = slope * (hi - lo) / width.mean()
        if abs(score) > abs(best_score):
            best, best_score = name, score
    if best is None or abs(best_score) < 0.3:
        raise SectorNotFoundError(f"no ultrasound sector: the non-zero region widens along no axis ({EXPLICIT_HINT})")
    return ("+" if best_score > 0 else "-") + best


def spread_indices(n_frames: int, count: int) -> list[int]:
    """Up to ``count`` (at least 1) frame indices spread evenly over ``n_frames``, first and last
    included: the frames the sector of a sequence is detected on."""
    n = min(n_frames, max(1, int(count)))
    return [int(i) for i in np.unique(np.linspace(0, n_frames - 1, n).round().astype(int))]


def estimate_sequence_sector(volumes: Iterable[Volume], beam_axis: str = "auto", max_frames: int | None = None,
                             apex_tolerance_mm: float = 2.0, fov_tolerance_deg: float = 2.0,
                             config: SectorDetectConfig | None = None) -> SectorGeometry:
    """The sector of a sequence, from the volumes given (the first ``max_frames`` of them, when set),
    checked for consistency.

    Each volume is measured with :func:`detect_sector`; frames in which no sector is found are
    skipped. The answer is the median of the frames' estimates; the frames must agree with it
    (apex within ``apex_tolerance_mm``, fields of view within ``fov_tolerance_deg``, the same beam
    axis) — a majority at least — otherwise :class:`SectorNotFoundError` says how they differ.
    """
    if max_frames is not None and max_frames < 1:
        raise InputError("max_frames must be at least 1")
    found: list[SectorGeometry] = []
    errors: list[str] = []
    for i, volume in enumerate(volumes):
        if max_frames is not None and i >= max_frames:
            break
        try:
            found.append(detect_sector(volume, beam_axis, config))
        except SectorNotFoundError as exc:
            errors.append(f"frame {i}: {exc}")
    if not found:
        raise SectorNotFoundError(errors[0] if errors else "no volumes given")
    axes = [s.beam_axis for s in found]
    axis = max(set(axes), key=axes.count)
    same_axis = [s for s in found if s.beam_axis == axis]
    params = np.array([_params(s) for s in same_axis])
    median = np.median(params, axis=0)
    agree = [s for s, p in zip(same_axis, params)
             if np.linalg.norm(p[:3] - median[:3]) <= apex_tolerance_mm
             and np.all(np.abs(p[3:5] - median[3:5]) <= fov_tolerance_deg)]
    n_tried = len(found) + len(errors)
    if 2 * len(found) < n_tried:
        raise SectorNotFoundError(f"a sector was found in only {len(found)} of {n_tried} frames ({'; '.join(errors)})")
    if len(found) > 1 and 2 * len(agree) <= len(found):
        raise SectorNotFoundError(
            f"the sector differs between frames ({len(agree)} of {n_tried} agree within {apex_tolerance_mm:g} mm "
            f"and {fov_tolerance_deg:g} deg): apexes {[list(np.round(p[:3], 1)) for p in params]}")
    p = np.median(np.array([_params(s) for s in agree]), axis=0)
    directions = {}
    if any(s.beam_direction is not None for s in agree):  # mean frame of the frames that agree
        b = np.mean([s.axes()[0] for s in agree], axis=0)
        u = np.mean([s.axes()[1] for s in agree], axis=0)
        directions = {"beam_direction": tuple(b / np.linalg.norm(b)), "azimuth_direction": tuple(u)}
    return dataclasses.replace(agree[0], apex_mm=tuple(float(c) for c in p[:3]), azimuth_fov_deg=float(p[3]),
                               elevation_fov_deg=float(p[4]), azimuth_offset_mm=float(p[5]),
                               elevation_offset_mm=float(p[6]), radius_min_mm=float(p[7]),
                               radius_max_mm=float(p[8]), azimuth_tilt_deg=float(p[9]),
                               elevation_tilt_deg=float(p[10]), **directions)


def _params(s: SectorGeometry) -> np.ndarray:
    return np.array([*s.apex_mm, s.azimuth_fov_deg, s.elevation_fov_deg, s.azimuth_offset_mm,
                     s.elevation_offset_mm, s.radius_min_mm, s.radius_max_mm, s.azimuth_tilt_deg,
                     s.elevation_tilt_deg], float)


SECTOR_POLICIES = ("auto", "detect")


def choose_sector(policy: str, probe: SectorGeometry | None, volume: Callable[[int], Volume], n_frames: int,
                  beam_axis="auto", frames: int = 3, config: SectorDetectConfig | None = None) -> SectorGeometry:
    """The sector of a sequence by a policy: ``"auto"`` (the sequence's ``probe`` entry when given,
    else detected), ``"detect"`` (always detected, on ``frames`` frames spread over the sequence,
    ``volume(i)`` giving frame i, with ``beam_axis`` as in :func:`detect_sector`) or the path of a
    sector JSON file (:func:`echofusion.io.sector_file.read_sector_file`)."""
    if policy == "auto" and probe is not None:
        return probe
    if policy not in SECTOR_POLICIES:
        from pathlib import Path

        from echofusion.io.sector_file import read_sector_file

        if not Path(policy).is_file():
            raise InputError(f"the sector must be {', '.join(SECTOR_POLICIES)} or a sector JSON file "
                             f"('probe-geometry --json'); no such file: {policy}")
        return read_sector_file(policy)
    if n_frames < 1:
        raise InputError("no frames to detect the sector on")
    return estimate_sequence_sector((volume(i) for i in spread_indices(n_frames, frames)), beam_axis, config=config)
