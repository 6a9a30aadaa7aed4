"""Sector geometry files: the JSON that ``echofusion probe-geometry --json`` prints (its ``sector``
key holds the whole geometry), or a bare ``probe`` entry of ``sequence.json`` (DESIGN.md's keys).

The owner of this format on the reading side; ``probe-geometry --json`` writes it
(:func:`echofusion.cli.probe_geometry.geometry_report`).
"""

from __future__ import annotations

import json
from pathlib import Path

from echofusion.errors import InputError
from echofusion.geometry.sector import SectorGeometry


def read_sector_file(path: str | Path) -> SectorGeometry:
    """The sector in a JSON file (volume frame, mm, degrees). Raises InputError when the file is
    missing, not JSON or holds no valid sector."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such sector file: {path}")
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise InputError(f"{path} is not a JSON file: {exc}") from None
    if isinstance(doc, dict) and isinstance(doc.get("sector"), dict):
        doc = doc["sector"]               # probe-geometry --json
    elif isinstance(doc, dict) and isinstance(doc.get("probe"), dict):
        doc = doc["probe"]                # a sequence.json
    if not isinstance(doc, dict) or "apex_mm" not in doc:
        raise InputError(f"{path} holds no sector (expected the JSON of 'echofusion probe-geometry --json' "
                         "or a probe entry with apex_mm, beam_axis, azimuth_fov_deg, elevation_fov_deg)")
    try:
        return SectorGeometry.from_json(doc)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None
