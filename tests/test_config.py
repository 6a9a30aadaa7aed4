import dataclasses

import pytest

from echofusion.config import POSITIVE, load_config, or_auto, overlay, to_dict
from echofusion.errors import ConfigError


@dataclasses.dataclass(frozen=True)
class Inner:
    voxel_size_mm: float = 0.5
    levels: tuple = (10, 5, 3)


@dataclasses.dataclass(frozen=True)
class Outer:
    name: str = "x"
    frames: int = 3
    inner: Inner = Inner()


def test_overlay_nested_and_coerces():
    c = overlay(Outer(), {"frames": 5, "inner": {"voxel-size-mm": 1, "levels": [4, 2]}})
    assert c.frames == 5 and c.inner.voxel_size_mm == 1.0 and isinstance(c.inner.voxel_size_mm, float)
    assert c.inner.levels == (4, 2)
    assert Outer().frames == 3  # defaults untouched


@pytest.mark.parametrize("values", [{"nope": 1}, {"frames": "many"}, {"frames": True}, {"inner": 3}, {"inner": {"bad": 1}}])
def test_overlay_rejects(values):
    with pytest.raises(ConfigError):
        overlay(Outer(), values)


def test_load_toml_and_json(tmp_path):
    (tmp_path / "c.toml").write_text('name = "y"\n[inner]\nvoxel_size_mm = 0.75\n')
    assert load_config(Outer(), tmp_path / "c.toml").inner.voxel_size_mm == 0.75
    (tmp_path / "c.json").write_text('{"frames": 9}')
    assert load_config(Outer(), tmp_path / "c.json").frames == 9
    (tmp_path / "bad.toml").write_text("= =")
    with pytest.raises(ConfigError):
        load_config(Outer(), tmp_path / "bad.toml")
    with pytest.raises(ConfigError):
        load_config(Outer(), tmp_path / "missing.toml")
    assert to_dict(Outer())["inner"]["levels"] == [10, 5, 3]


@dataclasses.dataclass(frozen=True)
class Weighted:
    weight: float | str = "auto"

    LIMITS = {"weight": or_auto(POSITIVE)}


def test_a_setting_can_be_a_number_in_its_range_or_auto():
    assert overlay(Weighted(), {"weight": 2}).weight == 2.0 and isinstance(overlay(Weighted(), {"weight": 2}).weight, float)
    assert overlay(Weighted(weight=3.0), {"weight": "auto"}).weight == "auto"
    for bad in ("heavy", 0, -1.0, True):
        with pytest.raises(ConfigError, match="weight"):
            overlay(Weighted(), {"weight": bad})
    with pytest.raises(ConfigError, match="one of 'auto' or > 0"):
        overlay(Weighted(), {"weight": "heavy"})
