"""Strict YAML, presets referencing presets, deep merge, polymorphic fields, size bounds."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.core.models import OscParams
from vehdyn import ConfigError, param, parameters
from vehdyn.elements import LinearSpring, ProgressiveSpring, TabulatedSpring
from vehdyn.elements.base import ForceElement
from vehdyn.io.config import (
    MAX_YAML_NODES,
    deep_merge,
    load_params,
    load_preset,
    params_from_mapping,
    parse_yaml,
)
from vehdyn.io.paths import atomic_output_dir, atomic_output_file, check_output_path, read_text
from vehdyn.io.scenario import load_scenario
from vehdyn.models.pitch_plane import PitchPlaneParams
from vehdyn.tire.params import TMeasyParams

SCENARIO = Path(__file__).parents[2] / "src/vehdyn/data/scenarios/step_steer.yaml"


@parameters
class Corner:
    spring: ForceElement = param("", "suspension spring: any force element (type named in files)")
    m: float = param("kg", "wheel mass", gt=0)


def _scenario(tmp_path: Path, old: str, new: str) -> Path:
    f = tmp_path / "s.yaml"
    f.write_text(SCENARIO.read_text().replace(old, new, 1))
    return f


# ------------------------------------------------------------------------------ strict YAML
@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a: 1\na: 2\n", r"line 2, column 1\): duplicate key 'a' \(first at line 1\)"),
        ("m: 0x5DC\n", "integer 0x5DC in a non-decimal notation"),
        ("m: 017\n", "non-decimal"),
        ("m: 1_500\n", "non-decimal"),
        ("m: 1:30\n", "non-decimal"),
        ("a: [1, 2\n", r"invalid YAML \(line"),
        ("a: &a [*a]\n", "recursive alias"),
        ("? [1]\n: 2\n", "a mapping key must be a plain value"),
        ("a: !!python/object:os.system x\n", "could not determine a constructor"),
    ],
)
def test_strict_yaml_refuses(text: str, message: str) -> None:
    with pytest.raises(ConfigError, match=message) as err:
        parse_yaml(text, source="f.yaml")
    assert "\n" not in str(err.value)  # one line


def test_yaml_accepts_exponent_floats_and_shared_aliases() -> None:
    assert parse_yaml("a: 1e5\nb: -2.5E-3\nc: 7\n") == {"a": 1e5, "b": -2.5e-3, "c": 7}
    assert parse_yaml("x: &x {y: 1}\nz: *x\n") == {"x": {"y": 1}, "z": {"y": 1}}


def test_alias_bomb_is_refused_quickly() -> None:
    levels = ["a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]"]
    for i in range(1, 9):
        levels.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    text = "\n".join(levels) + "\n"
    assert len(text) < 1200  # a 1 kB file that would expand to 9^9 numbers
    with pytest.raises(ConfigError, match=f"more than {MAX_YAML_NODES} nodes"):
        parse_yaml(text)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"\x00\x01\x02binary", "a binary file"),
        (b"m: \xe9t\xe9\n", r"not UTF-8 text \(byte 0xe9 at line 1\)"),
    ],
)
def test_non_utf8_and_binary_files(tmp_path: Path, data: bytes, message: str) -> None:
    f = tmp_path / "p.yaml"
    f.write_bytes(data)
    with pytest.raises(ConfigError, match=message):
        load_params(OscParams, f)
    with pytest.raises(ConfigError, match=message):
        read_text(f)


def test_control_characters_are_escaped(tmp_path: Path) -> None:
    f = tmp_path / "p.yaml"
    f.write_text('type: OscParams\nprovenance: x\nparams: {m: 1, c: 1, d: 0, "e\\e[31m": 1}\n')
    with pytest.raises(ConfigError) as err:
        load_params(OscParams, f)
    assert "\x1b" not in str(err.value)
    assert "\\x1b" in str(err.value)


# ------------------------------------------------------------------------ types of values
@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("true", "params.m = True: expected a number, got a boolean"),
        ("'1500'", "params.m = '1500': expected a number, got a string"),
        ("[1500, 1600]", r"params.m = \[1500, 1600\]: expected a number, got a list"),
        ("[]", r"params.m = \[\]: expected a number, got an empty list"),
        ("null", "params.m = None: expected a number, got nothing"),
        ("{a: 1}", "params.m: a nested parameter set needs 'type: NAME'"),
        ("1e300", r"params.m = 1e\+300 \[kg\]: outside the plausible range"),
        (".nan", r"params.m = nan \[kg\]: expected a finite number"),
    ],
)
def test_field_values_name_the_key(tmp_path: Path, value: str, message: str) -> None:
    f = tmp_path / "p.yaml"
    f.write_text(f"type: OscParams\nprovenance: x\nparams: {{m: {value}, c: 1, d: 0}}\n")
    with pytest.raises(ConfigError, match=message):
        load_params(OscParams, f)


def test_research_values_with_the_opt_out(tmp_path: Path) -> None:
    f = tmp_path / "p.yaml"
    f.write_text("type: OscParams\nprovenance: x\nparams: {m: 1.0e6, c: 1, d: 0}\n")
    with pytest.raises(ConfigError, match="plausible range"):
        load_params(OscParams, f)
    assert float(load_params(OscParams, f, allow_out_of_range=True).m) == 1e6


def test_nested_errors_name_the_path() -> None:
    p = load_preset(PitchPlaneParams, "pitch_plane", "compact_car")
    data = p.to_dict()
    data["tire1"]["cz_N"] = -1.0
    with pytest.raises(ConfigError, match=r"^x: tire1\.cz_N = -1 \[N/m\]: expected > 0$"):
        params_from_mapping(PitchPlaneParams, data, source="x")


# ---------------------------------------------------------- presets, deep merge, polymorphism
def test_presets_reference_presets() -> None:
    car = load_preset(PitchPlaneParams, "pitch_plane", "compact_car")
    tire = load_preset(TMeasyParams, "tire", "passenger_car_205_55R16")
    assert float(car.tire1.v_N) == 0.001  # the one change
    assert float(car.tire1.cz_N) == float(tire.cz_N)  # the rest from the tire preset
    assert float(car.tire2.FMx_N) == float(tire.FMx_N)


def test_preset_reference_with_changes_and_errors() -> None:
    base = load_preset(PitchPlaneParams, "pitch_plane", "compact_car").to_dict()
    base["tire1"] = {"preset": "passenger_car_205_55R16", "cz_N": 2.1e5}
    p = params_from_mapping(PitchPlaneParams, base)
    assert float(p.tire1.cz_N) == 2.1e5
    base["tire1"] = {"preset": "../../etc/passwd"}
    with pytest.raises(ConfigError, match="expected a preset name"):
        params_from_mapping(PitchPlaneParams, base)
    base["tire1"] = {"preset": "nope"}
    with pytest.raises(
        ConfigError, match=r"no TMeasyParams preset of that name; known: .*205_55R16"
    ):
        params_from_mapping(PitchPlaneParams, base)


def test_deep_merge() -> None:
    a = {"x": 1, "t": {"a": 1, "b": 2}, "s": {"type": "linear", "c": 1}}
    b = {"t": {"b": 3}, "s": {"type": "progressive", "F_R": 2}}
    assert deep_merge(a, b) == {
        "x": 1,
        "t": {"a": 1, "b": 3},
        "s": {"type": "progressive", "F_R": 2},
    }
    assert a["t"] == {"a": 1, "b": 2}  # inputs untouched


def test_scenario_overrides_merge_deeply(tmp_path: Path) -> None:
    f = _scenario(tmp_path, "preset: compact_car", "preset: compact_car\nparams: {v: 30.0}")
    assert float(load_scenario(f).params.v) == 30.0
    f = _scenario(tmp_path, "preset: compact_car", "preset: ../../x")
    with pytest.raises(ConfigError, match="expected a preset name"):
        load_scenario(f)


def test_polymorphic_spring_from_yaml() -> None:
    lin = params_from_mapping(
        Corner, {"m": 30.0, "spring": {"type": "linear_spring", "c": 2e4, "F_0": 0.0}}
    )
    assert isinstance(lin.spring, LinearSpring)
    prog = params_from_mapping(
        Corner,
        {
            "m": 30.0,
            "spring": {"type": "progressive", "F_0": 0.0, "F_R": 3e3, "x_R": 0.1, "p5": 0.3},
        },
    )
    assert isinstance(prog.spring, ProgressiveSpring)
    np.testing.assert_allclose(prog.spring.force(0.0), 0.0, atol=1e-12)
    tab = params_from_mapping(
        Corner,
        {"m": 30.0, "spring": {"type": "tabulated", "u": [-0.1, 0.0, 0.1], "F": [-1e3, 0.0, 3e3]}},
    )
    assert isinstance(tab.spring, TabulatedSpring)
    # on the samples, between them, and continued with the end slopes beyond the table
    np.testing.assert_allclose(
        tab.spring.force(np.array([0.1, 0.05, -0.2, 0.2])), [3e3, 1.5e3, -2e3, 6e3], rtol=1e-12
    )
    with pytest.raises(ConfigError, match=r"spring\.u\[1\]|spring\.u = .*strictly increasing"):
        params_from_mapping(
            Corner, {"m": 30.0, "spring": {"type": "tabulated", "u": [0.0, 0.0], "F": [0.0, 1.0]}}
        )
    with pytest.raises(ConfigError, match=r"spring.type = 'linear': ambiguous; expected one of"):
        params_from_mapping(Corner, {"m": 30.0, "spring": {"type": "linear", "c": 1.0, "F_0": 0}})
    with pytest.raises(ConfigError, match=r"spring: a nested parameter set needs 'type: NAME'"):
        params_from_mapping(Corner, {"m": 30.0, "spring": {"c": 1.0}})
    with pytest.raises(ConfigError, match=r"unknown key 'spring.d'"):
        params_from_mapping(
            Corner, {"m": 30.0, "spring": {"type": "LinearSpring", "c": 1.0, "F_0": 0, "d": 1}}
        )


# ------------------------------------------------------------------------------ size limits
@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("t_end: 5.0", "t_end: 1e9", r"1e\+12 steps, above the limit of 1e\+07"),
        ("dt: 0.001", "dt: 1e-12", "steps, above the limit"),
        ("save_every: 10", "save_every: true", "simulation.save_every = True"),
        ("t: 0.5,", "t: .nan,", r"inputs.delta.step.t = nan"),
    ],
)
def test_scenario_size_and_values(tmp_path: Path, old: str, new: str, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        load_scenario(_scenario(tmp_path, old, new))


# ---------------------------------------------------------------------------- output folders
def test_atomic_output_dir_leaves_nothing_on_failure(tmp_path: Path) -> None:
    out = tmp_path / "a" / "b"

    def failing_writer() -> None:
        with atomic_output_dir(out) as tmp:
            (tmp / "half.csv").write_text("1,2")
            raise RuntimeError("writer failed")

    with pytest.raises(RuntimeError):
        failing_writer()
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []  # no temporary folder left either
    with atomic_output_dir(out) as tmp:
        (tmp / "ok.csv").write_text("1")
    assert (out / "ok.csv").read_text() == "1"
    with pytest.raises(ConfigError, match="pass --overwrite"), atomic_output_dir(out):
        pass
    with atomic_output_dir(out, overwrite=True) as tmp:
        (tmp / "two.csv").write_text("2")
    assert sorted(p.name for p in out.iterdir()) == ["ok.csv", "two.csv"]


def test_output_paths_below_files_and_directories_as_files(tmp_path: Path) -> None:
    f = tmp_path / "file.txt"
    f.write_text("x")
    with pytest.raises(ConfigError, match=r"file\.txt is a file, not a folder"):
        check_output_path(f / "sub", kind="folder")
    with pytest.raises(ConfigError, match="is a directory, expected a file name"):
        check_output_path(tmp_path, kind="file")
    with pytest.raises(ConfigError, match="exists and is not a directory"):
        check_output_path(f, kind="folder")
    with pytest.raises(ConfigError, match="pass --overwrite"), atomic_output_file(f):
        pass
    with atomic_output_file(f, overwrite=True) as tmp:
        tmp.write_text("y")
    assert f.read_text() == "y"
