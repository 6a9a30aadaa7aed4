"""Typed configuration: dataclasses with the paper's defaults, overlaid from a TOML or JSON file.

Each stage defines its own dataclass next to its code; :func:`overlay` applies a nested mapping
(from a file or the command line) onto any dataclass instance and rejects unknown keys, so a typo in
a config file is an error rather than a silently ignored setting.
"""

from __future__ import annotations

import dataclasses
import json
import tomllib
from pathlib import Path
from typing import Any, TypeVar, get_type_hints

from echofusion.errors import ConfigError

T = TypeVar("T")


def overlay(config: T, values: dict[str, Any], where: str = "config") -> T:
    """Return a copy of dataclass ``config`` with ``values`` (a nested dict) applied.

    Nested dataclass fields take nested dicts. Unknown keys and values of the wrong type raise
    :class:`ConfigError` naming the key.
    """
    if not dataclasses.is_dataclass(config):
        raise TypeError("overlay() needs a dataclass instance")
    hints = get_type_hints(type(config))
    fields = {f.name: f for f in dataclasses.fields(config)}
    changes: dict[str, Any] = {}
    for key, value in values.items():
        name = key.replace("-", "_")
        if name not in fields:
            raise ConfigError(f"{where}: unknown setting '{key}' (known: {', '.join(sorted(fields))})")
        current = getattr(config, name)
        if dataclasses.is_dataclass(current):
            if not isinstance(value, dict):
                raise ConfigError(f"{where}.{key}: expected a table of settings")
            changes[name] = overlay(current, value, f"{where}.{key}")
        else:
            changes[name] = _coerce(value, hints.get(name), f"{where}.{key}")
    return dataclasses.replace(config, **changes)


def _coerce(value: Any, hint: Any, where: str) -> Any:
    if hint in (float,) and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if hint in (int,) and isinstance(value, bool):
        raise ConfigError(f"{where}: expected an integer, got {value!r}")
    if hint in (int, str, bool) and not isinstance(value, hint):
        raise ConfigError(f"{where}: expected {hint.__name__}, got {value!r}")
    if isinstance(value, list):
        return tuple(value)
    return value


def load_mapping(path: str | Path) -> dict[str, Any]:
    """Read a TOML (``.toml``) or JSON file into a dict; errors become :class:`ConfigError`."""
    path = Path(path)
    try:
        text = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"cannot read config file {path}: {exc.strerror}") from None
    try:
        if path.suffix.lower() == ".json":
            return json.loads(text)
        return tomllib.loads(text.decode("utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config file {path} is not valid {path.suffix or 'TOML'}: {exc}") from None


def load_config(default: T, path: str | Path | None) -> T:
    """``default`` overlaid with the file at ``path`` (nothing when ``path`` is None)."""
    if path is None:
        return default
    return overlay(default, load_mapping(path), where=str(path))


def to_dict(config: Any) -> dict[str, Any]:
    """A JSON-friendly dict of a (nested) dataclass."""
    return json.loads(json.dumps(dataclasses.asdict(config), default=list))
