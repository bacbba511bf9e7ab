"""Vehicle scenario files (``model: vehicle``): every value checked before anything is computed.

Each bad file fails in one line naming the key, before the vehicle is loaded or its equilibrium
solved (so these cases are fast and the fuzz can afford them, tests/fuzz/cases.py).
"""

from __future__ import annotations

import copy
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from vehdyn.core.errors import ConfigError
from vehdyn.io.scenario import load_scenario, scenario_path

BASE = yaml.safe_load(scenario_path("vehicle_lfdm_sine_steer").read_text())


def _edit(doc: dict[str, Any], path: str, value: Any) -> None:
    *head, last = path.split(".")
    for k in head:
        doc = doc.setdefault(k, {})
    doc[last] = value


CASES = [
    ("inputs.delta_sw", 1e6, r"inputs\.delta_sw = 1e\+06 \[rad\]: outside the plausible range"),
    ("inputs.delta_sw", -30.0, r"inputs\.delta_sw = -30 \[rad\]: outside"),
    ("inputs.M_drive", True, r"inputs\.M_drive"),
    ("inputs.M_drive", "22", r"inputs\.M_drive"),
    ("inputs.M_drive", float("nan"), r"inputs\.M_drive"),
    ("inputs.M_drive", [1.0, 2.0, 3.0], r"inputs\.M_drive: shape \(3,\) does not fit .*\(4,\)"),
    ("inputs.M_brake", [0.0, 0.0, -5.0, 0.0], r"inputs\.M_brake = -5 \[N m\]: outside"),
    ("inputs.M_brake", 1e300, r"inputs\.M_brake = 1e\+300 \[N m\]: outside"),
    ("inputs.wind", [1e3, 0.0], r"inputs\.wind = 1000 \[m/s\]: outside"),
    ("inputs.steer", 0.1, r"inputs\.steer: unknown input; the vehicle has inputs delta_sw"),
    ("inputs.delta_sw.table.values", [0.0, 1e9], r"inputs\.delta_sw\.table\.values"),
    ("inputs.delta_sw.table.t", [0.0, float("nan")], r"inputs\.delta_sw\.table\.t"),
    ("hold.M_brake", 1e9, r"hold\.M_brake = 1e\+09 \[N m\]: outside"),
    ("initial.v", 1e300, r"initial\.v = 1e\+300 \[m/s\]: outside"),
    ("initial.v", float("nan"), r"initial\.v"),
    ("initial.v", -1.0, r"initial\.v = -1"),
    ("initial.psi", 100.0, r"initial\.psi = 100 \[rad\]: outside"),
    ("initial.x", True, r"initial\.x"),
    ("initial.z", 0.0, r"unknown key 'initial\.z'"),
    ("simulation.t_end", 1e9, r"1e\+12 steps, above the limit"),
    ("simulation.dt", -1.0, r"simulation\.dt"),
    ("simulation.save_every", True, r"simulation\.save_every"),
    ("road", {"type": "FlatRoad", "mu": 1e300}, r"road: FlatRoad\.mu = 1e\+300|road.*mu.*1e\+300"),
    ("road", {"type": "os", "mu": 1.0}, r"road\.type = 'os': expected a vehdyn\.road surface"),
    ("road", {"type": "FlatRoad", "mu": True}, r"road.*mu"),
    ("vehicle", "../../etc/passwd", r"vehicle: .*expected a preset name"),
    ("vehicle", "no_such_car", r"vehicle = 'no_such_car': neither a \.yaml file nor a preset"),
    ("plot", ["v_x", "nope"], r"plot: unknown channels \['nope'\]"),
]


@pytest.mark.parametrize(("path", "value", "needle"), CASES)
def test_bad_value_one_line_naming_the_key(tmp_path: Path, path: str, value: Any, needle: str):
    doc = copy.deepcopy(BASE)
    _edit(doc, path, value)
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(doc))
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match=needle) as info:
        load_scenario(f)
    assert "\n" not in str(info.value), str(info.value)
    # refused before the vehicle's equilibrium is solved (that takes seconds; loading < 1 s;
    # 5 s leaves room for a loaded 2-core machine)
    assert time.perf_counter() - t0 < 5.0


def test_vehicle_file_values_are_range_checked(tmp_path: Path) -> None:
    from vehdyn.io.config import preset_path

    car = yaml.safe_load(preset_path("vehicle", "lfdm_sedan").read_text())
    car["params"]["chassis"]["m"] = 1e300
    (tmp_path / "car.yaml").write_text(yaml.safe_dump(car))
    doc = copy.deepcopy(BASE)
    doc["vehicle"] = "car.yaml"
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError, match=r"chassis\.m = 1e\+300 \[kg\]: outside the plausible"):
        load_scenario(f)


def test_allow_out_of_range_admits_research_inputs(tmp_path: Path) -> None:
    """Out-of-range input values load with ``allow_out_of_range=True`` (NaN still refused)."""
    doc = copy.deepcopy(BASE)
    doc["inputs"]["M_brake"] = [0.0, 0.0, 0.0, 3e4]  # above 20 kN m on one wheel
    doc["inputs"]["delta_sw"] = 30.0
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError, match=r"inputs\.(delta_sw = 30|M_brake = 30000)"):
        load_scenario(f)
    sc = load_scenario(f, allow_out_of_range=True)
    assert sc.model.name == "vehicle"
    doc["inputs"]["delta_sw"] = float("nan")
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError, match=r"inputs\.delta_sw"):
        load_scenario(f, allow_out_of_range=True)
