"""The speed rule of docs/architecture.md, checked on the compiled HLO of every model's step loop.

XLA:CPU compiles a ``while`` loop into one kernel only if the loop holds no custom call (LAPACK
solves and inverses, some FFT/linalg ops); with one, every fused operation of every step is a
separately dispatched kernel.  This test compiles each registered model's step loop (the exact
function ``vehdyn.simulate`` runs) and fails if any ``while`` body, or anything it calls, holds a
``custom-call``.  A new model must add an example below (the first test fails otherwise).
Nothing is timed.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from vehdyn.core import simulate as sim
from vehdyn.core.inputs import as_input_source
from vehdyn.core.solvers import RK4, SemiImplicitEuler, TimeGrid
from vehdyn.models.registry import all_models

GRID = TimeGrid(t_end=0.01, dt=1e-3, save_every=5)  # shapes only: the loop is compiled, not run


def _zeros_inputs(model: Any) -> Any:
    return as_input_source(model.inputs, dict.fromkeys(model.inputs.names, 0.0))


def _single_track_lag() -> tuple:
    from vehdyn.io.config import load_preset
    from vehdyn.models.single_track_lag import SingleTrackLagParams

    return load_preset(SingleTrackLagParams, "single_track_lag", "compact_car"), None


def _single_track_linear() -> tuple:
    from vehdyn.io.config import load_preset
    from vehdyn.models.single_track import LinearSingleTrackParams

    return load_preset(LinearSingleTrackParams, "single_track_linear", "fig4_14_car"), None


def _pitch_plane() -> tuple:
    from vehdyn.io.config import load_preset
    from vehdyn.models.pitch_plane import PitchPlaneParams

    return load_preset(PitchPlaneParams, "pitch_plane", "compact_car"), None


def _quarter_car() -> tuple:
    from vehdyn.models.quarter_car import TrackInput, bus
    from vehdyn.road.obstacle_track import notes_track

    return bus("loaded"), TrackInput(notes_track(2), 20.0)  # the table look-up is in the loop


def _body_oscillator() -> tuple:
    from vehdyn.models.quarter_car import BodyOscillatorParams

    return BodyOscillatorParams(M=400.0, c_S=2e4, d_S=1e3), None


def _wheel_oscillator() -> tuple:
    from vehdyn.models.quarter_car import WheelOscillatorParams

    return WheelOscillatorParams(m=50.0, c_S=2e4, d_S=1e3, c_T=2e5), None


def _tire_rig() -> tuple:
    from vehdyn.io.config import load_preset
    from vehdyn.models.tire_rig import TireRigParams
    from vehdyn.tire import TMeasyParams

    tire = load_preset(TMeasyParams, "tire", "passenger_car_205_55R16")
    return TireRigParams(tire=tire, v=20.0, mu=1.0), None


def _trailer() -> tuple:
    from vehdyn.models.trailer import TrailerParams

    return TrailerParams(a=2.7, b=1.0, c=3.0), None


def _pitch_plane_abs() -> tuple:
    from vehdyn.control import abs as cabs
    from vehdyn.io.config import load_preset

    p, _ = _pitch_plane()
    return cabs.braking_params(p, load_preset(cabs.AbsParams, "abs", "basic")), None


def _planar_single_track() -> tuple:
    from vehdyn.io.config import load_preset
    from vehdyn.models.planar_single_track import PlanarSingleTrackParams

    return load_preset(PlanarSingleTrackParams, "planar_single_track", "midsize_car"), None


def _vehicle() -> tuple:
    from vehdyn.models import vehicle as veh

    return veh.vehicle_params(veh.load_vehicle("lfdm_sedan")), None


def _vehicle_chassis() -> tuple:
    from vehdyn.control import chassis as ch

    return ch.chassis_params("lfdm_sedan"), None


EXAMPLES: dict[str, Callable[[], tuple]] = {
    "planar_single_track": _planar_single_track,
    "vehicle": _vehicle,
    "vehicle_chassis": _vehicle_chassis,
    "pitch_plane_abs": _pitch_plane_abs,
    "single_track_lag": _single_track_lag,
    "single_track_linear": _single_track_linear,
    "pitch_plane": _pitch_plane,
    "quarter_car": _quarter_car,
    "body_oscillator": _body_oscillator,
    "wheel_oscillator": _wheel_oscillator,
    "tire_rig": _tire_rig,
    "vehicle_trailer_kinematic": _trailer,
}

_HEADER = re.compile(r"^(?:ENTRY )?%?([\w.\-]+) .*\{\s*$")
_CALLS = re.compile(
    r"(?:calls|to_apply|body|condition|branch_computations|called_computations)="
    r"\{?((?:%?[\w.\-]+)(?:, %?[\w.\-]+)*)\}?"
)
_WHILE_BODY = re.compile(r" while\(.*body=%?([\w.\-]+)")


def _computations(hlo: str) -> dict[str, list[str]]:
    comps: dict[str, list[str]] = {}
    name = None
    for line in hlo.splitlines():
        m = _HEADER.match(line)
        if m and name is None:
            name = m.group(1)
            comps[name] = []
        elif line.startswith("}"):
            name = None
        elif name is not None:
            comps[name].append(line)
    return comps


def custom_calls_in_loops(hlo: str) -> list[str]:
    """Custom-call instructions reachable from any ``while`` body of compiled HLO text."""
    comps = _computations(hlo)
    bodies = {
        m.group(1) for lines in comps.values() for ln in lines if (m := _WHILE_BODY.search(ln))
    }
    seen: set[str] = set()
    found: list[str] = []
    todo = list(bodies)
    while todo:
        c = todo.pop()
        if c in seen or c not in comps:
            continue
        seen.add(c)
        for ln in comps[c]:
            if "custom-call(" in ln:
                target = re.search(r'custom_call_target="([^"]+)"', ln)
                found.append(target.group(1) if target else ln.strip()[:80])
            for m in _CALLS.finditer(ln):
                todo.extend(n.lstrip("%") for n in m.group(1).split(", "))
    return found


def _loop_hlo(model: Any, p: Any, source: Any, solver: Any) -> str:
    src = source if source is not None else _zeros_inputs(model)
    run = sim._compiled(model, GRID, solver, None, ())
    return run.lower(p, np.zeros(model.n_states), src).compile().as_text()


def test_every_registered_model_has_an_example() -> None:
    from vehdyn.models.catalog import CATALOG  # the built-in models (not run-time compositions)

    missing = sorted(set(CATALOG) - set(EXAMPLES))
    assert not missing, f"add a step-loop example for {missing} to {__name__}.EXAMPLES"


def test_detector_finds_a_custom_call_in_a_loop() -> None:
    # the check itself must be able to fail: a LAPACK solve inside a scan
    import jax
    import jax.numpy as jnp

    def f(a: Any) -> Any:
        def body(x: Any, _: Any) -> tuple[Any, None]:
            return jnp.linalg.solve(a + jnp.eye(3), x), None

        return jax.lax.scan(body, jnp.ones(3), None, length=4)[0]

    hlo = jax.jit(f).lower(jnp.eye(3)).compile().as_text()
    assert custom_calls_in_loops(hlo)


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_step_loop_has_no_custom_call(name: str) -> None:
    model = all_models()[name]
    p, source = EXAMPLES[name]()
    found = custom_calls_in_loops(_loop_hlo(model, p, source, RK4()))
    assert not found, f"{name}: custom calls in the RK4 step loop: {found}"


@pytest.mark.parametrize("stiff", [None, "all by name"])
def test_semi_implicit_euler_loop_has_no_custom_call(stiff: Any) -> None:
    model = all_models()["tire_rig"]
    p, _ = _tire_rig()
    if stiff is not None:
        stiff = tuple(model.states.names)
    found = custom_calls_in_loops(_loop_hlo(model, p, None, SemiImplicitEuler(stiff=stiff)))
    assert not found, f"tire_rig, semi-implicit Euler: custom calls in the loop: {found}"
