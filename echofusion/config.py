"""Typed configuration: dataclasses with the paper's defaults, overlaid from a TOML or JSON file.

Each stage defines its own dataclass next to its code; :func:`overlay` applies a nested mapping
(from a file or the command line) onto any dataclass instance and rejects unknown keys, so a typo in
a config file is an error rather than a silently ignored setting.

:func:`check` is the one place where settings are checked: every field against its declared type
(the dataclass annotation: ``float`` must be a finite number, ``int`` an integer, ``tuple[int, ...]``
a list of integers, ``X | None``...) and against its declared range or choices, a class attribute
``LIMITS = {"field": Limit(...)}`` beside the fields (e.g. ``POSITIVE``, ``between(1, 1000)``,
``one_of("linear", "nearest")``; applied to each element of a tuple). :func:`overlay` checks the
result; code that builds a config itself calls :func:`check` before using it.
"""

from __future__ import annotations

import dataclasses
import json
import math
import tomllib
import types
import typing
from pathlib import Path
from typing import Any, TypeVar, get_type_hints

from echofusion.errors import ConfigError

T = TypeVar("T")


@dataclasses.dataclass(frozen=True)
class Limit:
    """A setting's declared range (``low <= value <= high``, ``low < value`` when ``low_exclusive``;
    None: unbounded) or its ``choices``."""

    low: float | None = None
    high: float | None = None
    low_exclusive: bool = False
    choices: tuple = ()

    @property
    def ranged(self) -> bool:
        return self.low is not None or self.high is not None

    def describe(self) -> str:
        low = "" if self.low is None else f"{'>' if self.low_exclusive else '>='} {self.low:g}"
        high = "" if self.high is None else f"<= {self.high:g}"
        numbers = " and ".join(p for p in (low, high) if p)
        choices = "one of " + ", ".join(repr(c) for c in self.choices) if self.choices else ""
        return " or ".join(p for p in (choices, numbers) if p)

    def admits(self, value) -> bool:
        """A value among ``choices``, or a number in the range (with both, either will do)."""
        if value in self.choices:
            return True
        if not self.ranged or isinstance(value, (str, bool)):
            return False
        if self.low is not None and (value < self.low or (self.low_exclusive and value == self.low)):
            return False
        return self.high is None or value <= self.high


POSITIVE = Limit(0.0, low_exclusive=True)
NON_NEGATIVE = Limit(0.0)
FRACTION = Limit(0.0, 1.0)


def between(low: float, high: float) -> Limit:
    return Limit(low, high)


def one_of(*choices) -> Limit:
    return Limit(choices=tuple(choices))


def or_auto(limit: Limit) -> Limit:
    """``limit``'s range, or ``"auto"`` (a value decided later, e.g. from the target)."""
    return dataclasses.replace(limit, choices=limit.choices + ("auto",))


def check(config: Any, where: str = "config", _prefix: str = "") -> None:
    """Check every field of the (nested) dataclass ``config`` against its declared type and its
    declared ``LIMITS``; raise :class:`ConfigError` naming the first bad setting
    (``"WHERE: tracking.icp.iterations: expected a list, got 'abc'"``)."""
    hints = get_type_hints(type(config))
    limits = getattr(type(config), "LIMITS", {})
    for f in dataclasses.fields(config):
        value, key = getattr(config, f.name), f"{where}: {_prefix}{f.name}"
        if dataclasses.is_dataclass(value):
            check(value, where, f"{_prefix}{f.name}.")
            continue
        items = _check_type(value, hints.get(f.name, Any), key)
        limit = limits.get(f.name)
        if limit is not None:
            for item in items:
                if not limit.admits(item):
                    raise ConfigError(f"{key}: must be {limit.describe()}, got {_show(value)}")


def _show(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _check_type(value, hint, where: str) -> list:
    """Raise unless ``value`` matches ``hint``; return the values the field's limit applies to
    (the elements of a tuple, nothing for None)."""
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        options = typing.get_args(hint)
        if value is None and type(None) in options:
            return []
        errors = []
        for option in (o for o in options if o is not type(None)):
            try:
                return _check_type(value, option, where)
            except ConfigError as exc:
                errors.append(exc)
        raise errors[0]
    if origin is tuple:
        if not isinstance(value, (tuple, list)):
            raise ConfigError(f"{where}: expected a list, got {_show(value)}")
        args = typing.get_args(hint)
        element = args[0] if args else Any
        for item in value:
            _check_type(item, element, where)
        return list(value)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where}: expected a number, got {_show(value)}")
        if not math.isfinite(value):
            raise ConfigError(f"{where}: expected a finite number, got {_show(value)}")
    elif hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {_show(value)}")
    elif hint in (str, bool, dict) or origin is dict:
        expected = origin or hint
        if not isinstance(value, expected):
            raise ConfigError(f"{where}: expected {expected.__name__}, got {_show(value)}")
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"{where}: expected a finite number, got {_show(value)}")
    return [value]


def overlay(config: T, values: dict[str, Any], where: str = "config") -> T:
    """Return a copy of dataclass ``config`` with ``values`` (a nested dict) applied, checked
    (:func:`check`).

    Nested dataclass fields take nested dicts. Unknown keys and values of the wrong type or out of
    their declared range raise :class:`ConfigError` naming the key.
    """
    result = _overlay(config, values, where)
    check(result, where)
    return result


def _overlay(config: T, values: dict[str, Any], where: str) -> T:
    if not isinstance(values, dict):
        raise ConfigError(f"{where}: expected a table of settings, got {type(values).__name__}")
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
            changes[name] = _overlay(current, value, f"{where}.{key}")
        else:
            changes[name] = _coerce(value, hints.get(name), f"{where}.{key}")
    return dataclasses.replace(config, **changes)


def _coerce(value: Any, hint: Any, where: str) -> Any:
    options = typing.get_args(hint) if typing.get_origin(hint) in (typing.Union, types.UnionType) else (hint,)
    if float in options and isinstance(value, (int, float)) and not isinstance(value, bool):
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
        doc = json.loads(text) if path.suffix.lower() == ".json" else tomllib.loads(text.decode("utf-8"))
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise ConfigError(f"config file {path} is not valid {path.suffix or 'TOML'}: {str(exc)[:200]}") from None
    if not isinstance(doc, dict):
        raise ConfigError(f"config file {path}: expected a table of settings at the top, got {type(doc).__name__}")
    return doc


def load_config(default: T, path: str | Path | None) -> T:
    """``default`` overlaid with the file at ``path`` (nothing when ``path`` is None)."""
    if path is None:
        return default
    return overlay(default, load_mapping(path), where=str(path))


def to_dict(config: Any) -> dict[str, Any]:
    """A JSON-friendly dict of a (nested) dataclass."""
    return json.loads(json.dumps(dataclasses.asdict(config), default=list))
