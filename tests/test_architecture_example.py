"""The worked example of docs/architecture.md ("the full vehicle as a composition of blocks").

The fast test checks every name the example uses against the composition (no compile); the
manual one executes the example's code block as printed (the 80-state composition compiles in
about a minute of CPU) and checks what its comments claim.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[1] / "docs" / "architecture.md"
HEADING = "## Worked example: the full vehicle as a composition of blocks"


def example_code() -> str:
    text = DOC.read_text()
    section = text.split(HEADING, 1)[1]
    m = re.search(r"```python\n(.*?)```", section, re.S)
    assert m is not None, "the section has no python block"
    return m.group(1)


def test_the_names_in_the_example_exist() -> None:
    from vehdyn.control import chassis as ch
    from vehdyn.models.registry import get_model

    model = ch.chassis_model()
    assert get_model("vehicle_chassis") is model
    assert set(model.blocks) == {"vehicle", "driveline", "brakes", "abs", "tcs", "esc"}
    assert len(model.states) == 80
    code = example_code()
    outputs = set(model.output_layout.flat_names) | set(model.output_layout.names)
    states = set(model.states.names) | set(model.states.flat_names)
    for name in re.findall(
        r'"((?:vehicle|abs|brakes|driveline|tcs|esc)\.[A-Za-z_]+(?:\[\w+\])?)"', code
    ):
        assert name in outputs or name in states, name
    assert "F_pedal" in model.inputs.names
    assert ch.chassis_model(esc=False).name == "vehicle_chassis_no_esc"
    # the connections the prose names
    from vehdyn.control.blocks import chassis_connections

    conns = set(chassis_connections(abs_="abs", tcs="tcs", esc="esc", steer=True))
    assert ("vehicle.omega", "abs.omega") in conns
    assert ("abs.M_brake", "vehicle.M_brake") in conns


@pytest.mark.manual
def test_the_example_runs_as_printed() -> None:
    ns: dict[str, object] = {}
    exec(compile(example_code(), str(DOC), "exec"), ns)  # our own documentation
    res = ns["res"]
    assert res.status == 1  # stopped by the event
    t_stop = float(res.event_time("vehicle.v below 0.1"))
    assert 2.5 < t_stop < 5.0  # 44 m from 100 km/h take about 3.3 s + 0.1 s onset
    assert res["abs.M_brake"].shape[1] == 4
