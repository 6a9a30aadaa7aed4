"""Intensity normalisation of the network input: any encoding in, the same numbers out.

Scanners and converters store the same echo as uint8, 12-bit values in uint16, int16 with an
offset, or float32 in [0, 1] or [0, 255], and fill the outside of the sector with 0 or another
constant. The ``percentile`` normalisation maps the in-sector voxels' ``lower_percentile`` and
``upper_percentile`` to ``lower_value`` and ``upper_value`` (an affine map, not clipped) and sets
the outside to ``outside_value``; any affine re-encoding of a volume (scale, offset, type) then
gives the same network input, up to the rounding of the stored type.

The outside of the sector is the constant that fills most of the volume's 12 box edges (the
corners of a scan-converted volume lie outside any fan); when no value fills at least half of
them, every voxel counts as inside. The ``linear`` kind (``(grey - offset) / scale``) is that of
the first weights, which assumed uint8 grey.

The setting is stored in the weights' JSON and applied by the same :meth:`Normalisation.apply` in
training (``segment/data.py``) and inference (``segment/inference.py``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from echofusion.errors import InputError

KINDS = ("linear", "percentile")
_SAMPLE_STRIDE = 3          # percentiles from every 3rd in-sector voxel (the same voxels for every encoding)


def outside_value(array: np.ndarray) -> float | None:
    """The constant filling the outside of the sector: the most common value on the 12 edges of a
    (Z, Y, X) array when it fills at least half of them, else None."""
    a = np.asarray(array)
    edges = [a[i, j, :] for i in (0, -1) for j in (0, -1)] + [a[i, :, k] for i in (0, -1) for k in (0, -1)] \
        + [a[:, j, k] for j in (0, -1) for k in (0, -1)]
    values = np.concatenate([e.ravel() for e in edges])
    uniq, counts = np.unique(values, return_counts=True)
    best = int(np.argmax(counts))
    return float(uniq[best]) if counts[best] >= 0.5 * values.size else None


def sector_mask(array: np.ndarray) -> np.ndarray:
    """(Z, Y, X) bool: the voxels that differ from the outside constant (all True when there is none)."""
    return _differs_from(array, outside_value(array))


def _differs_from(array: np.ndarray, c: float | None) -> np.ndarray:
    """(Z, Y, X) bool: the voxels that differ from the outside constant ``c`` (all, for None)."""
    if c is None:
        return np.ones(np.shape(array), bool)
    return np.asarray(array) != np.asarray(c, dtype=np.asarray(array).dtype)


@dataclasses.dataclass
class Normalisation:
    """How raw voxel values become network input (see the module docstring)."""

    kind: str = "linear"
    offset: float = 0.0                 # linear: (grey - offset) / scale
    scale: float = 255.0
    lower_percentile: float = 1.0       # percentile: in-sector percentiles ...
    upper_percentile: float = 99.0
    lower_value: float = 0.0            # ... mapped to these values
    upper_value: float = 1.0
    outside_value: float = 0.0          # the outside of the sector

    def __post_init__(self):
        if self.kind not in KINDS:
            raise InputError(f"unknown intensity normalisation {self.kind!r} (known: {', '.join(KINDS)})")
        if self.kind == "linear" and not (np.isfinite(self.scale) and self.scale != 0):
            raise InputError(f"normalisation scale must be finite and non-zero, got {self.scale}")
        if self.kind == "percentile" and not 0.0 <= self.lower_percentile < self.upper_percentile <= 100.0:
            raise InputError("normalisation percentiles must satisfy 0 <= lower < upper <= 100")

    def apply(self, array: np.ndarray) -> np.ndarray:
        """(Z, Y, X) any numeric dtype -> (Z, Y, X) float32 network input."""
        x = np.asarray(array)
        if self.kind == "linear":
            return ((x.astype(np.float32) - self.offset) / self.scale).astype(np.float32)
        if x.dtype == np.uint8:
            return self._apply_uint8(x)
        inside = sector_mask(x)
        inner = x[inside].astype(np.float64)            # gathered once: percentiles and mapping
        out = np.full(x.shape, self.outside_value, np.float32)
        if inner.size == 0:
            return out
        lo, hi = np.percentile(inner[::_SAMPLE_STRIDE], [self.lower_percentile, self.upper_percentile])
        gain = self._gain(lo, hi)
        out[inside] = (self.lower_value + (inner - lo) * gain).astype(np.float32)
        return out

    def _apply_uint8(self, x: np.ndarray) -> np.ndarray:
        """:meth:`apply`'s percentile kind for uint8 volumes through a 256-value table: the same
        numbers (NumPy's linear-interpolated percentiles from the counts of the sampled voxels, the
        same float64 mapping), without gathering the in-sector voxels."""
        c = outside_value(x)
        inside = _differs_from(x, c)
        counts = np.bincount(x[inside][::_SAMPLE_STRIDE], minlength=256)
        n = int(counts.sum())
        if n == 0:
            return np.full(x.shape, self.outside_value, np.float32)
        below = np.cumsum(counts)                           # order statistic k has the value searchsorted(below, k + 1)
        lo, hi = (_order_statistic(below, n, p) for p in (self.lower_percentile, self.upper_percentile))
        gain = self._gain(lo, hi)
        table = (self.lower_value + (np.arange(256, dtype=np.float64) - lo) * gain).astype(np.float32)
        if c is not None:
            table[int(c)] = self.outside_value
        return table[x]

    def _gain(self, lo: float, hi: float) -> float:
        """The slope mapping the in-sector percentiles ``lo``, ``hi`` onto ``lower_value``,
        ``upper_value`` (a flat volume, ``hi <= lo``, gets a tiny range instead of a division by 0)."""
        if not hi > lo:
            hi = lo + max(abs(lo) * 1e-3, 1e-6)
        return (self.upper_value - self.lower_value) / (hi - lo)

    def to_json(self) -> dict:
        if self.kind == "linear":
            return {"kind": "linear", "offset": self.offset, "scale": self.scale}
        return {"kind": "percentile", "lower_percentile": self.lower_percentile,
                "upper_percentile": self.upper_percentile, "lower_value": self.lower_value,
                "upper_value": self.upper_value, "outside_value": self.outside_value}

    @classmethod
    def from_json(cls, d: dict) -> "Normalisation":
        if not isinstance(d, dict):
            raise InputError(f"the normalisation must be a JSON object, got {type(d).__name__}")
        kind = str(d.get("kind", "linear"))
        try:
            if kind == "linear":
                return cls(kind="linear", offset=float(d.get("offset", 0.0)), scale=float(d.get("scale", 255.0)))
            fields = ("lower_percentile", "upper_percentile", "lower_value", "upper_value", "outside_value")
            return cls(kind=kind, **{k: float(d[k]) for k in fields if k in d})
        except (TypeError, ValueError) as exc:
            raise InputError(f"bad normalisation setting: {exc}") from None


def _order_statistic(below: np.ndarray, n: int, percentile: float) -> float:
    """NumPy's default (linear) ``percentile`` of ``n`` integer samples given by ``below``, the
    cumulative counts of the values 0, 1, 2, ..."""
    position = percentile / 100.0 * (n - 1)
    k = int(np.floor(position))
    v0 = float(np.searchsorted(below, k + 1))
    v1 = float(np.searchsorted(below, min(k + 1, n - 1) + 1))
    return v0 + (position - k) * (v1 - v0)


def encodings(grey: np.ndarray) -> dict[str, np.ndarray]:
    """Five encodings of one (Z, Y, X) uint8 volume (0 outside the sector), as scanners and
    converters store it: uint8, 12-bit values in uint16, int16 with an offset (``16 grey - 1000``)
    and the constant -3000 outside, float32 in [0, 1] and float32 in [0, 255]. For tests and
    benchmarks of the normalisation."""
    grey = np.asarray(grey)
    if grey.dtype != np.uint8:
        raise InputError(f"encodings() takes a uint8 volume, got {grey.dtype}")
    inside = grey > 0
    int16 = (grey.astype(np.int16) * 16 - 1000).astype(np.int16)
    int16[~inside] = -3000
    return {"uint8": grey,
            "uint16 12-bit": np.rint(grey * (4095 / 255)).astype(np.uint16),
            "int16 offset": int16,
            "float32 [0, 1]": (grey / np.float32(255)).astype(np.float32),
            "float32 [0, 255]": grey.astype(np.float32)}
