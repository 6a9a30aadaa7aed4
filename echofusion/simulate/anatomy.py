"""The simulated fetus, in its own frame (the mother is in :mod:`echofusion.simulate.mother`).

Fetus frame (mm): origin at the centre of the head, x to the fetus's left, y anterior (the face), z
cranial (the vertex). Sizes follow the gestational age (biparietal diameter of about 56 mm at 23
weeks to 85 mm at 34 weeks); each seed varies head shape (cephalic index, asymmetries), size and
posture. The fetus is a list of painted strokes (tissue, implicit shape); the limbs are articulated
(hip/shoulder and knee/elbow flexion angles, degrees) so that they can move on their own.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from echofusion.simulate.shapes import (Band, Capsule, Ellipsoid, Grid, Halfspace, Intersect, Slab, Union,
                                        paint)
from echofusion.simulate.tissues import ID


def _rx(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]], float)


@dataclasses.dataclass
class Limb:
    """An articulated limb: root joint (mm, fetus frame), segment lengths and radii (mm), side (+1
    left / -1 right), kind ('arm' | 'leg') and rest angles (deg) of the two joints."""

    kind: str
    side: float
    root: np.ndarray
    lengths: tuple[float, float]
    radii: tuple[float, float, float]      # proximal, joint, distal soft-tissue radius
    bone_radius: float
    rest_deg: tuple[float, float]
    abduction_deg: float

    def strokes(self, angles_deg: tuple[float, float]) -> list:
        """Painted strokes of the limb with joint angles (flexion of root joint, of middle joint)."""
        a1, a2 = angles_deg
        down = np.array([math.sin(math.radians(self.abduction_deg)) * self.side, 0.0,
                         -math.cos(math.radians(self.abduction_deg))])
        d1 = _rx(a1) @ down
        d2 = _rx(a1 + a2) @ down if self.kind == "arm" else _rx(a1 - a2) @ down
        j = self.root + self.lengths[0] * d1
        end = j + self.lengths[1] * d2
        r0, r1, r2 = self.radii
        soft = ID["fetal_soft"]
        bone = ID["bone"]
        br = self.bone_radius
        upper, lower = Capsule(tuple(self.root), tuple(j), r0, r1), Capsule(tuple(j), tuple(end), r1, r2)
        # hand or foot: an ellipsoid at the distal end (a foot points forward/up, a hand is a fist)
        tip_dir = d2 if self.kind == "arm" else _rx(a1 - a2 + 90.0) @ down
        tip_len = 0.9 * r1 if self.kind == "arm" else 1.9 * r1
        tip = Capsule(tuple(end), tuple(end + tip_len * tip_dir), 1.05 * r2, 0.9 * r2)
        skin = ID["fetal_skin"]
        # skin over the whole limb, then the soft-tissue cores (so no skin line inside the joints)
        strokes = [(skin, upper), (skin, lower), (skin, tip), (soft, Band(upper, -1e9, -0.9)),
                   (soft, Band(lower, -1e9, -0.9)), (soft, Band(tip, -1e9, -0.9)),
                   (bone, Capsule(tuple(self.root + 0.08 * self.lengths[0] * d1),
                                  tuple(j - 0.08 * self.lengths[0] * d1), br, br)),
                   (bone, Capsule(tuple(j + 0.08 * self.lengths[1] * d2 + 0.4 * br * np.cross(d2, [1, 0, 0])),
                                  tuple(end - 0.05 * self.lengths[1] * d2), 0.8 * br, 0.8 * br)),
                   (bone, Capsule(tuple(j + 0.08 * self.lengths[1] * d2 - 0.4 * br * np.cross(d2, [1, 0, 0])),
                                  tuple(end - 0.05 * self.lengths[1] * d2), 0.6 * br, 0.6 * br))]
        return strokes

    def reach_mm(self) -> float:
        return self.lengths[0] + self.lengths[1] + 2.5 * max(self.radii)


@dataclasses.dataclass
class Fetus:
    """A fetus in its own frame: static strokes (everything but the limbs), limbs, the target shape,
    the ellipsoids a sonographer would guess for the target's far side, and the orbit centre."""

    gestational_age_weeks: float
    bpd_mm: float
    ofd_mm: float
    strokes: list
    limbs: list[Limb]
    target: object                    # shape with .signed (mm, < 0 inside), fetus frame
    target_hull: list[Ellipsoid]      # rough convex guess of the target (weak labels)
    target_centre_mm: np.ndarray      # orbit centre of the probe sweep, fetus frame
    head_strokes: int = 0             # strokes[:head_strokes] are the head's (it turns on the neck)
    neck_joint_mm: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lows, highs = [], []
        for _, shape in self.strokes:
            b = shape.bounds(0.0)
            if b is not None:
                lows.append(b[0])
                highs.append(b[1])
        for limb in self.limbs:
            lows.append(limb.root - limb.reach_mm())
            highs.append(limb.root + limb.reach_mm())
        return np.min(lows, axis=0), np.max(highs, axis=0)

    def rasterise(self, spacing_mm: float, limb_angles_deg=None) -> tuple[np.ndarray, Grid]:
        """Tissue ids (Z, Y, X) uint8 on a grid of ``spacing_mm`` in the fetus frame (0 = not fetus).
        ``limb_angles_deg`` (n_limbs, 2) or None (rest posture); limbs are painted under the body."""
        body, grid = self.rasterise_body(spacing_mm)
        return self.with_limbs(body, grid, limb_angles_deg), grid

    def rasterise_body(self, spacing_mm: float) -> tuple[np.ndarray, Grid]:
        """Like :meth:`rasterise` without the limbs (the grid has room for them)."""
        return _raster(self.strokes, self.bounds(), spacing_mm)

    def rasterise_parts(self, spacing_mm: float) -> tuple[tuple[np.ndarray, Grid], tuple[np.ndarray, Grid]]:
        """The head and the rest (neck, body, cord; room for the limbs) on two grids of the fetus frame,
        so that the head can turn on the neck: ``((head, head_grid), (body, body_grid))``."""
        head, rest = self.strokes[:self.head_strokes], self.strokes[self.head_strokes:]
        lo, hi = zip(*(shape.bounds(0.0) for _, shape in head))
        head_box = (np.min(lo, axis=0), np.max(hi, axis=0))
        return _raster(head, head_box, spacing_mm), _raster(rest, self.bounds(), spacing_mm)

    def with_limbs(self, body: np.ndarray, grid: Grid, limb_angles_deg=None, cache: dict | None = None) -> np.ndarray:
        """The limbless ``body`` grid with the limbs painted where the body is not.

        Without ``cache`` this returns a new array. With ``cache`` (a dict the caller keeps between
        calls) one grid is kept up to date in place: only limbs whose angles changed are repainted,
        and the returned array is the cached grid (valid until the next call)."""
        persistent = cache is not None
        cache = {} if cache is None else cache
        out = cache.get("out")
        if out is None:
            out = body.copy()
            cache["out"] = out if persistent else None
        for k, limb in enumerate(self.limbs):
            angles = tuple(float(a) for a in (limb.rest_deg if limb_angles_deg is None else limb_angles_deg[k]))
            if k not in cache or cache[k][0] != angles:
                if k in cache and cache[k][1] is not None:
                    old = cache[k][1]
                    out[old] = body[old]          # erase the limb's old position
                cache[k] = (angles, *self._paint_limb(limb, angles, grid))
        for k in range(len(self.limbs)):
            _, sl, local = cache[k]
            if sl is None:
                continue
            view = out[sl]
            free = (view == 0) & (local > 0)
            view[free] = local[free]
        return out

    @staticmethod
    def _paint_limb(limb: Limb, angles, grid: Grid):
        strokes = limb.strokes(angles)
        lo, hi = zip(*(shape.bounds(grid.spacing) for _, shape in strokes))
        found = grid.box(np.min(lo, axis=0), np.max(hi, axis=0))
        if found is None:
            return None, None
        sl, _ = found
        shape = tuple(s.stop - s.start for s in sl)
        start = np.array([sl[2].start, sl[1].start, sl[0].start])
        sub = Grid(shape=shape, spacing=grid.spacing, origin=tuple(np.asarray(grid.origin) + grid.spacing * start))
        local = np.zeros(shape, np.uint8)
        paint(local, sub, strokes)
        return sl, local


def _raster(strokes, box, spacing_mm: float) -> tuple[np.ndarray, Grid]:
    lo, hi = box[0] - 2 * spacing_mm, box[1] + 2 * spacing_mm
    shape = tuple(int(math.ceil((hi[k] - lo[k]) / spacing_mm)) + 1 for k in (2, 1, 0))
    grid = Grid(shape=shape, origin=tuple(lo), spacing=float(spacing_mm))
    array = np.zeros(shape, np.uint8)
    paint(array, grid, strokes)
    return array, grid


def build_fetus(rng: np.random.Generator, gestational_age_weeks: float, whole_body_target: bool,
                limb_variation: bool = True) -> Fetus:
    """A fetus of the given age with seed variation. ``whole_body_target``: target = head + neck +
    body without limbs (the phantom); otherwise the head with the face."""
    ga = float(gestational_age_weeks)
    bpd = (56.0 + 2.65 * (ga - 23.0)) * rng.uniform(0.95, 1.05)
    ci = rng.uniform(0.74, 0.85)                      # cephalic index BPD / OFD
    ofd = bpd / ci
    scalp = 2.2
    ax, ay, az = bpd / 2 + scalp, ofd / 2 + scalp, 0.5 * ofd * rng.uniform(0.84, 0.94) + scalp
    deform = (rng.uniform(-0.015, 0.015), rng.uniform(-0.05, 0.02), rng.uniform(-0.03, 0.03),
              rng.uniform(-0.03, 0.03))
    head = Ellipsoid((0.0, 0.0, 0.0), (ax, ay, az), None, deform)
    skull_t = 1.4 + 0.09 * (ga - 20.0)
    inner = -scalp - skull_t
    soft, bone, csf, fluid = ID["fetal_soft"], ID["bone"], ID["csf"], ID["fluid"]

    skin = ID["fetal_skin"]
    s: list = [(soft, head), (skin, Band(head, -0.9, 0.0)), (bone, Band(head, inner, -scalp)),
               (csf, Band(head, inner - 1.4, inner)), (ID["brain"], Band(head, -1e9, inner - 1.4))]
    # the anterior fontanelle: a gap in the skull where sound passes, rimmed by thinner bone
    skull_band = Band(head, inner - 0.1, -scalp + 0.1)
    s.append((ID["thin_bone"], Intersect((skull_band, Ellipsoid((0.0, 0.3 * ay, 0.9 * az),
                                                                (0.22 * ax, 0.2 * ay, 0.32 * az))))))
    s.append((soft, Intersect((skull_band, Ellipsoid((0.0, 0.3 * ay, 0.9 * az), (0.13 * ax, 0.12 * ay, 0.3 * az))))))
    brain_in = Band(head, -1e9, inner - 2.0)
    s.append((ID["falx"], Intersect((brain_in, Slab((1, 0, 0), 0.0, 0.6), Halfspace((0, 0, -1), 0.15 * az)))))
    for side in (-1.0, 1.0):
        vent = Ellipsoid((side * 0.13 * bpd, -0.08 * ofd, 0.12 * az), (0.05 * bpd, 0.3 * ofd, 0.1 * az),
                         _rx(-12.0))
        s.append((csf, vent))
        s.append((ID["choroid"], Ellipsoid((side * 0.13 * bpd, -0.2 * ofd, 0.1 * az),
                                           (0.035 * bpd, 0.1 * ofd, 0.06 * az))))
        s.append((ID["organ"], Ellipsoid((side * 0.08 * bpd, -0.02 * ofd, -0.12 * az),
                                         (0.09 * bpd, 0.1 * ofd, 0.1 * az))))   # thalamus
    s.append((csf, Ellipsoid((0.0, 0.17 * ofd, 0.02 * az), (0.035 * bpd, 0.07 * ofd, 0.06 * az))))  # cavum septi
    # face: soft-tissue mass anterior-inferior, eyes in bony orbits, nose, lips, mandible
    face = Ellipsoid((0.0, 0.55 * ay, -0.55 * az), (0.56 * ax, 0.43 * ay, 0.43 * az))
    s.append((soft, Intersect((face, Band(head, -scalp, 1e9)))))
    s.append((skin, Intersect((Band(face, -0.9, 0.0), Band(head, -0.9, 1e9)))))
    r_eye = 0.17 * ax
    for side in (-1.0, 1.0):
        ex, ez = side * 0.31 * ax, -0.3 * az
        ey = ay * math.sqrt(max(1 - (ex / ax) ** 2 - (ez / az) ** 2, 0.1)) - r_eye - 1.5
        orbit = Ellipsoid((ex, ey, ez), (r_eye + 1.8,) * 3)
        s.append((bone, Intersect((Band(orbit, -1.3, 0.0), Halfspace((0, 1, 0), ey + 0.35 * r_eye)))))
        s.append((fluid, Ellipsoid((ex, ey, ez), (r_eye,) * 3)))
        s.append((ID["lens"], Ellipsoid((ex, ey + 0.75 * r_eye, ez), (0.35 * r_eye, 0.14 * r_eye, 0.35 * r_eye))))
    nose = Ellipsoid((0.0, 0.96 * ay, -0.47 * az), (0.12 * ax, 0.1 * ay, 0.16 * az))
    lips = Union((Ellipsoid((0.0, 0.93 * ay, -0.67 * az), (0.19 * ax, 0.075 * ay, 0.055 * az)),
                  Ellipsoid((0.0, 0.9 * ay, -0.77 * az), (0.17 * ax, 0.07 * ay, 0.05 * az))))
    s += [(soft, nose), (soft, lips), (skin, Intersect((Band(nose, -0.9, 0.0), Band(face, -0.5, 1e9)))),
          (skin, Intersect((Band(lips, -0.9, 0.0), Band(face, -0.5, 1e9)))),
          (bone, Capsule((0.0, 0.88 * ay, -0.33 * az), (0.0, 0.97 * ay, -0.43 * az), 0.9, 0.7))]
    jaw = Ellipsoid((0.0, 0.42 * ay, -0.62 * az), (0.42 * ax, 0.5 * ay, 0.32 * az))
    s.append((bone, Intersect((Band(jaw, -1.8, -0.2), Halfspace((0, 0, 1), -0.64 * az),
                               Halfspace((0, -1, 0), -0.05 * ay)))))
    head_target = Union((head, face, nose, lips))
    head_strokes = list(s)
    s = []

    # neck, torso, spine, ribs, organs
    neck_len = 0.22 * ofd
    ad = bpd * rng.uniform(0.95, 1.08)                 # abdominal diameter
    torso_len = 1.75 * bpd
    neck_top = np.array([0.0, -0.18 * ay, -0.55 * az])
    neck_bot = neck_top + np.array([0.0, -0.05 * ay, -neck_len])
    neck = Capsule(tuple(neck_top), tuple(neck_bot), 0.36 * ax, 0.42 * ax)
    ty, tz = neck_bot[1] + 0.05 * ad, neck_bot[2] - 0.42 * torso_len
    torso = Ellipsoid((0.0, ty, tz), (0.52 * ad, 0.5 * ad, 0.5 * torso_len), _rx(rng.uniform(-8, 8)))
    s += [(soft, Intersect((neck, Band(head, -scalp, 1e9)))), (soft, torso), (skin, Band(torso, -0.9, 0.0)),
          (skin, Intersect((Band(neck, -0.9, 0.0), Band(head, 0.0, 1e9), Band(torso, 0.0, 1e9))))]
    s.append((ID["organ"], Ellipsoid((-0.1 * ad, ty + 0.05 * ad, tz - 0.02 * torso_len),
                                     (0.3 * ad, 0.3 * ad, 0.16 * torso_len))))           # liver
    s.append((ID["organ"], Ellipsoid((0.06 * ad, ty + 0.1 * ad, tz + 0.22 * torso_len), (0.2 * ad,) * 3)))  # heart
    s.append((fluid, Ellipsoid((0.06 * ad, ty + 0.1 * ad, tz + 0.22 * torso_len), (0.07 * ad, 0.06 * ad, 0.08 * ad))))
    s.append((fluid, Ellipsoid((0.2 * ad, ty + 0.05 * ad, tz + 0.02 * torso_len),
                               (0.11 * ad, 0.08 * ad, 0.13 * ad))))                      # stomach
    s.append((fluid, Ellipsoid((0.0, ty + 0.15 * ad, tz - 0.38 * torso_len), (0.08 * ad,) * 3)))  # bladder
    spine_top = np.array([0.0, -0.42 * ay, -0.5 * az])
    spine_bot = np.array([0.0, ty - 0.36 * ad, tz - 0.46 * torso_len])
    n_vert = 26
    for k in range(n_vert):
        p = spine_top + (spine_bot - spine_top) * k / (n_vert - 1)
        step = np.linalg.norm(spine_bot - spine_top) / (n_vert - 1)
        s.append((bone, Ellipsoid(tuple(p), (0.05 * ad, 0.04 * ad, 0.3 * step))))
        for side in (-1.0, 1.0):
            s.append((bone, Ellipsoid(tuple(p + [side * 0.055 * ad, -0.05 * ad, 0.0]),
                                      (0.018 * ad, 0.018 * ad, 0.3 * step))))
    for k in range(11):
        z = tz + 0.4 * torso_len - k * 0.045 * torso_len
        s.append((bone, Intersect((Band(torso, -3.4, -2.2), Slab((0, 0, 1), z, 0.75),
                                   Halfspace((0, 1, 0), ty + 0.3 * ad)))))

    # umbilical cord: a coiled tube from the umbilicus into the fluid, two arteries and a vein inside;
    # painted first so that body and head strokes cover it where they overlap
    s[:0] = _cord_strokes(rng, np.array([0.0, ty + 0.48 * ad, tz - 0.12 * torso_len]), bpd)
    n_head = len(head_strokes)
    s = head_strokes + s

    # limbs (flexed fetal posture), angles vary per seed
    jitter = (lambda: rng.uniform(-12, 12)) if limb_variation else (lambda: 0.0)
    limbs = []
    for side in (-1.0, 1.0):
        limbs.append(Limb("arm", side, np.array([side * 0.5 * ad, ty, tz + 0.36 * torso_len]),
                          (0.68 * bpd, 0.62 * bpd), (0.085 * bpd, 0.07 * bpd, 0.06 * bpd), 0.028 * bpd,
                          (45.0 + jitter(), 95.0 + jitter()), 20.0 + jitter() / 2))
        limbs.append(Limb("leg", side, np.array([side * 0.28 * ad, ty, tz - 0.4 * torso_len]),
                          (0.75 * bpd, 0.68 * bpd), (0.12 * bpd, 0.085 * bpd, 0.065 * bpd), 0.035 * bpd,
                          (85.0 + jitter(), 115.0 + jitter()), 12.0 + jitter() / 2))

    if whole_body_target:
        target = Union((head_target, Intersect((neck, Band(head, -scalp, 1e9))), torso))
        hull = [Ellipsoid((0.0, 0.1 * ay, -0.1 * az), (ax, ay * 1.05, az * 1.05)),
                Ellipsoid((0.0, ty, tz), (0.52 * ad, 0.5 * ad, 0.5 * torso_len))]
        centre = np.array([0.0, 0.5 * ty, 0.5 * (tz - 0.15 * az)])
    else:
        target = head_target
        hull = [Ellipsoid((0.0, 0.06 * ay, -0.08 * az), (ax, ay * 1.04, az * 1.06))]
        centre = np.zeros(3)
    return Fetus(gestational_age_weeks=ga, bpd_mm=bpd, ofd_mm=ofd, strokes=s, limbs=limbs, target=target,
                 target_hull=hull, target_centre_mm=centre, head_strokes=n_head, neck_joint_mm=neck_top.copy())


def _cord_strokes(rng: np.random.Generator, umbilicus: np.ndarray, bpd: float, n: int = 16) -> list:
    """Strokes of an umbilical cord leaving ``umbilicus`` (fetus frame) forward with coils."""
    forward = np.array([rng.uniform(-0.4, 0.4), 1.0, rng.uniform(-0.2, 0.5)])
    forward /= np.linalg.norm(forward)
    e1 = np.cross(forward, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(forward, e1)
    length = bpd * rng.uniform(1.0, 1.5)
    t = np.linspace(0.0, 1.0, n)
    path = (umbilicus + length * (t[:, None] * forward + 0.3 * np.sin(2 * np.pi * 1.2 * t)[:, None] * e1
                                  + 0.25 * (1 - np.cos(2 * np.pi * t))[:, None] * e2))
    radius = 0.085 * bpd
    strokes = []
    for k in range(n - 1):
        strokes.append((ID["organ"], Capsule(tuple(path[k]), tuple(path[k + 1]), radius, radius)))
    for vessel, (offset, r) in enumerate(((0.5, 0.22), (0.5, 0.22), (0.35, 0.34))):
        phase = 2 * np.pi * vessel / 3
        for k in range(n - 1):
            pts = []
            for j in (k, k + 1):
                ang = phase + 5 * np.pi * t[j]
                pts.append(path[j] + offset * radius * (np.cos(ang) * e1 + np.sin(ang) * e2))
            strokes.append((ID["fluid"], Capsule(tuple(pts[0]), tuple(pts[1]), r * radius, r * radius)))
    return strokes
