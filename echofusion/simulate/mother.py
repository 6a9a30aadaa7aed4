"""The mother (or the phantom's gel block), static in the world frame: layered abdominal wall,
uterine wall, amniotic fluid and placenta, as radial layers around the uterus centre (the world
origin). Evaluated analytically at any point, so it needs no grid."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from echofusion.simulate.tissues import ID


@dataclasses.dataclass
class Mother:
    """The mother (or the phantom's gel block), static in the world frame, as radial layers.

    Depth below the skin d = skin_radius - r_eff, with r_eff the distance from the uterus centre
    (world origin), stretched behind it (y > 0, towards the mother's back) so that the fetal body fits.
    ``layers`` [(depth_from_mm, tissue)] in increasing depth; the cavity (fluid) starts at
    ``cavity_depth_mm``. The placenta is a lens on the cavity wall around ``placenta_dir``.
    """

    skin_radius_mm: float
    layers: list[tuple[float, int]]
    cavity_depth_mm: float
    cavity_tissue: int
    placenta_dir: np.ndarray | None = None
    placenta_half_angle_deg: float = 40.0
    placenta_thickness_mm: float = 25.0
    stretch: bool = True
    outside_tissue: int = ID["fat"]    # beyond the skin sphere (seen only by a probe rocked far sideways)

    def tissue(self, points_world: np.ndarray) -> np.ndarray:
        """(N,) uint8 tissue ids of (N, 3) points (mother frame, mm)."""
        p = np.asarray(points_world, np.float32)
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        if self.stretch:
            w = np.clip(y / 60.0, 0.0, 1.0)
            r = np.sqrt((x * x + z * z) / (1.0 + 0.5 * w) ** 2 + (y / (1.0 + 2.5 * w)) ** 2)
        else:
            r = np.sqrt(x * x + y * y + z * z)
        depth = self.skin_radius_mm - r
        starts = np.array([d for d, _ in self.layers], np.float32)
        ids = np.array([self.outside_tissue] + [t for _, t in self.layers], np.uint8)
        out = ids[np.searchsorted(starts, depth, side="right")]
        cavity = depth >= self.cavity_depth_mm
        out[cavity] = self.cavity_tissue
        if self.placenta_dir is not None:
            # placenta: a lens on the cavity wall (only points near the wall are examined)
            cand = np.flatnonzero(cavity & (depth < self.cavity_depth_mm + self.placenta_thickness_mm + 1.0))
            q = p[cand]
            norm = np.maximum(np.sqrt((q * q).sum(axis=1)), 1e-3)
            cos = (q @ self.placenta_dir.astype(np.float32)) / norm
            ang = np.degrees(np.arccos(np.clip(cos, -1, 1)))
            frac = np.clip(1.0 - (ang / self.placenta_half_angle_deg) ** 2, 0.0, 1.0)
            thick = self.placenta_thickness_mm * np.sqrt(frac)
            inner = depth[cand] - self.cavity_depth_mm
            out[cand[(frac > 0) & (inner < thick)]] = ID["placenta"]
            out[cand[(frac > 0) & (inner >= thick) & (inner < thick + 0.9)]] = ID["septum"]   # chorionic plate
        return out


def build_mother(rng: np.random.Generator, skin_radius_mm: float, phantom: bool) -> Mother:
    """Layered abdominal wall (skin, fat with septa, fascia, rectus muscle, myometrium), amniotic
    fluid and a placenta; or, for the phantom, a thin plastic skin over gel."""
    if phantom:
        return Mother(skin_radius_mm, [(0.0, ID["phantom_skin"]), (1.5, ID["gel"])], 1.5, ID["gel"],
                      stretch=False, outside_tissue=ID["gel"])
    d = 0.0
    layers = [(d, ID["skin"])]
    d += rng.uniform(1.5, 2.2)
    fat = rng.uniform(6.0, 16.0)
    septa = np.sort(rng.uniform(0.25, 0.85, size=2)) * fat
    layers.append((d, ID["fat"]))
    for sp in septa:
        layers += [(d + sp, ID["septum"]), (d + sp + 0.6, ID["fat"])]
    d += fat
    layers.append((d, ID["septum"]))
    d += 1.0
    layers.append((d, ID["muscle"]))
    d += rng.uniform(5.0, 9.0)
    layers.append((d, ID["septum"]))
    d += 1.0
    layers.append((d, ID["fat"]))
    d += rng.uniform(1.0, 3.0)
    layers.append((d, ID["myometrium"]))
    d += rng.uniform(5.0, 8.0)
    # placenta: on the lateral/posterior wall, 50-120 degrees from the probe's side (-y)
    polar = math.radians(rng.uniform(55.0, 120.0))
    az = rng.uniform(0, 2 * math.pi)
    pdir = np.array([math.sin(polar) * math.cos(az), -math.cos(polar), math.sin(polar) * math.sin(az)])
    return Mother(skin_radius_mm, layers, d, ID["fluid"], placenta_dir=pdir,
                  placenta_half_angle_deg=rng.uniform(35, 50), placenta_thickness_mm=rng.uniform(18, 30))
