"""Scenario files of the full vehicle (``model: vehicle``), read by :func:`vehdyn.io.scenario.load_scenario`.

Format (YAML, SI units)::

    description: Sine steer at 20 m/s
    model: vehicle
    vehicle: lfdm_sedan              # preset name or a VehicleData file (relative to the scenario)
    road: {type: FlatRoad, mu: 1.0}  # any vehdyn.road surface class with its parameters
    initial: {v: 20.0}               # static equilibrium at this speed (x, y, psi optional)
    hold: {M_brake: 0.0}             # inputs held during the equilibrium (optional)
    inputs:                          # structured inputs; per-corner values broadcast
      delta_sw: {table: {t: [0, 1, 2], values: [0, 0.5, 0]}}
      M_drive: 22.0
    simulation: {t_end: 5.0, dt: 0.001, method: rk4, save_every: 10}
    plot: [v_x, yaw_rate, a_y]

Missing inputs are zero.  Checked before anything is computed, each failure one line naming the
key: types (numbers are numbers, no NaN/inf), the input names and shapes, plausible ranges
(:data:`PLAUSIBLE_INPUTS` for the inputs, the units' ranges of docs/conventions.md for the initial
state; the vehicle file and the road through their parameter classes), the size of the run
(``max_steps``/``max_result_bytes`` as for every scenario) and the plot channels; then the
static equilibrium.  ``allow_out_of_range`` (``--allow-out-of-range``) admits research values.
A ``vehicle:`` that does not end in ``.yaml``/``.yml`` is a preset name, never a path.
A run that takes a wheel travel outside the range of its corner kinematics fails with a one-line
error naming the corner, the travel and the time (the vehicle model's ``result_check``,
:func:`vehdyn.models.vehicle.checks.check_travel_range`).
"""

from __future__ import annotations

import typing
from pathlib import Path
from typing import Any

import numpy as np
import pydantic

from vehdyn.core.errors import ConfigError, VehdynError

__all__ = ["PLAUSIBLE_INPUTS", "load_vehicle_scenario"]

#: Plausible range of each vehicle input [SI] (passenger car to heavy truck; per wheel where the
#: input is per corner): a steering-wheel angle of up to 4 turns either way (a bus's lock is about
#: 3.5 turns), 20 kN m of drive or brake torque on one wheel (a truck's wheel: ~10 kN m), brake
#: demands never negative, wind up to 100 m/s, forces at attachment points up to 1 MN.
PLAUSIBLE_INPUTS: dict[str, tuple[float, float]] = {
    "delta_sw": (-25.0, 25.0),
    "M_drive": (-2e4, 2e4),
    "M_brake": (0.0, 2e4),
    "wind": (-100.0, 100.0),
    "F_attach": (-1e6, 1e6),
}

_Finite = typing.Annotated[float, pydantic.Field(allow_inf_nan=False)]
_Value = _Finite | list[_Finite] | list[list[_Finite]]


class _Strict(pydantic.BaseModel):
    # strict: booleans and strings are not numbers ('1500', true)
    model_config = pydantic.ConfigDict(extra="forbid", strict=True)


class _Table(_Strict):
    t: list[_Finite]
    values: list[_Finite | list[_Finite] | list[list[_Finite]]]


class _Spec(_Strict):
    table: _Table


class _Initial(_Strict):
    v: _Finite = pydantic.Field(ge=0)
    x: _Finite = 0.0
    y: _Finite = 0.0
    psi: _Finite = 0.0


class _Sim(_Strict):
    t_end: float = pydantic.Field(gt=0, allow_inf_nan=False)
    dt: float = pydantic.Field(gt=0, allow_inf_nan=False)
    method: str = "rk4"
    save_every: int = pydantic.Field(default=1, ge=1)


class _File(_Strict):
    description: str = ""
    model: str
    vehicle: str
    road: dict[str, Any]
    initial: _Initial
    hold: dict[str, _Value] = pydantic.Field(default_factory=dict)
    inputs: dict[str, _Value | _Spec] = pydantic.Field(default_factory=dict)
    simulation: _Sim
    plot: list[str] | None = None


_ALLOWED = {
    "": list(_File.model_fields),
    "initial": list(_Initial.model_fields),
    "simulation": list(_Sim.model_fields),
    "table": list(_Table.model_fields),
}


def _road(spec: dict[str, Any], source: str, *, allow_out_of_range: bool) -> Any:
    import vehdyn.road as road_pkg
    from vehdyn.io.config import params_from_mapping

    spec = dict(spec)
    name = spec.pop("type", None)
    cls = getattr(road_pkg, name, None) if isinstance(name, str) else None
    if cls is None and isinstance(name, str):
        from vehdyn.road import analytic, base

        cls = getattr(analytic, name, None) or getattr(base, name, None)
    if not (isinstance(cls, type) and issubclass(cls, road_pkg.RoadSurface)):
        from vehdyn.io.paths import printable

        raise ConfigError(
            f"{source}: road.type = {printable(repr(name), 80)}: expected a vehdyn.road surface "
            "class (FlatRoad, InclinedPlane, ...)"
        )
    return params_from_mapping(
        cls, spec, source=f"{source}: road", allow_out_of_range=allow_out_of_range
    )


def _check_range(source: str, where: str, values: Any, rng: tuple[float, float], unit: str) -> None:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    bad = arr[(arr < rng[0]) | (arr > rng[1])]
    if bad.size:
        raise ConfigError(
            f"{source}: {where} = {bad[0]:.6g} [{unit}]: outside the plausible range "
            f"[{rng[0]:g}, {rng[1]:g}] {unit}; for research values use --allow-out-of-range"
        )


def _signal_value(source: str, where: str, value: Any, sig: Any) -> np.ndarray:
    """A constant input value broadcast to the signal's shape (one-line error otherwise)."""
    arr = np.asarray(value, dtype=float)
    try:
        return np.array(np.broadcast_to(arr, sig.shape))
    except ValueError:
        raise ConfigError(
            f"{source}: {where}: shape {arr.shape} does not fit the signal's shape {sig.shape} "
            f"({sig.doc})"
        ) from None


def _checked_inputs(
    source: str, model: Any, doc: _File, *, allow_out_of_range: bool
) -> tuple[dict[str, Any], dict[str, Any]]:
    """``(hold, inputs)`` checked against the model's inputs: names, shapes, ranges, tables."""
    from vehdyn.core.inputs import TableInput

    sigs = {s.name: s for s in model.inputs.signals}
    for group, entries in (("hold", doc.hold), ("inputs", doc.inputs)):
        unknown = [k for k in entries if k not in sigs]
        if unknown:
            raise ConfigError(
                f"{source}: {group}.{unknown[0]}: unknown input; the vehicle has inputs "
                f"{', '.join(sigs)}"
            )

    def check(where: str, name: str, values: Any) -> None:
        if not allow_out_of_range and name in PLAUSIBLE_INPUTS:
            _check_range(source, where, values, PLAUSIBLE_INPUTS[name], sigs[name].unit)

    hold: dict[str, Any] = {}
    for name, value in doc.hold.items():
        hold[name] = _signal_value(source, f"hold.{name}", value, sigs[name])
        check(f"hold.{name}", name, hold[name])
    inputs: dict[str, Any] = {}
    for name, spec in doc.inputs.items():
        sig = sigs[name]
        if not isinstance(spec, _Spec):
            inputs[name] = _signal_value(source, f"inputs.{name}", spec, sig)
            check(f"inputs.{name}", name, inputs[name])
            continue
        where = f"inputs.{name}.table"
        tt = np.asarray(spec.table.t, dtype=float)
        if len(spec.table.values) != tt.size:
            raise ConfigError(
                f"{source}: {where}.values: {len(spec.table.values)} rows for {tt.size} times t"
            )
        rows = [_signal_value(source, f"{where}.values[{i}]", v, sig)
                for i, v in enumerate(spec.table.values)]  # fmt: skip
        vv = np.stack(rows) if rows else np.zeros((0, *sig.shape))
        check(f"{where}.values", name, vv)
        if not allow_out_of_range:
            from vehdyn.core.params import PLAUSIBLE_BY_UNIT

            _check_range(source, f"{where}.t", tt, PLAUSIBLE_BY_UNIT["s"], "s")
        try:
            TableInput(tt, vv.reshape(tt.size, -1))  # validates the times (one line)
        except VehdynError as exc:
            raise ConfigError(f"{source}: {where}: {exc}") from None
        inputs[name] = (tt, vv)
    return hold, inputs


def load_vehicle_scenario(
    raw: dict[str, Any],
    path: Path,
    *,
    max_steps: int | None = None,
    max_result_bytes: int | None = None,
    allow_out_of_range: bool = False,
) -> Any:
    """A :class:`vehdyn.io.scenario.Scenario` from a vehicle scenario mapping (module docstring)."""
    from vehdyn.core.params import PLAUSIBLE_BY_UNIT
    from vehdyn.io.catalog import MAX_STEPS
    from vehdyn.io.config import check_preset_name
    from vehdyn.io.paths import printable
    from vehdyn.io.scenario import MAX_RESULT_BYTES, Scenario, _check_size, _pydantic_message
    from vehdyn.models import vehicle as veh

    source = printable(path)
    try:
        doc = _File.model_validate(raw)
    except pydantic.ValidationError as err:
        raise ConfigError(_pydantic_message(err, source, _ALLOWED)) from None
    model = veh.MODEL
    if not allow_out_of_range:
        ini = doc.initial
        for key, unit in (("v", "m/s"), ("x", "m"), ("y", "m"), ("psi", "rad")):
            _check_range(source, f"initial.{key}", getattr(ini, key), PLAUSIBLE_BY_UNIT[unit], unit)
    hold, inputs = _checked_inputs(source, model, doc, allow_out_of_range=allow_out_of_range)
    _check_size(
        source,
        model,
        doc.simulation,
        max_steps=MAX_STEPS if max_steps is None else max_steps,
        max_result_bytes=MAX_RESULT_BYTES if max_result_bytes is None else max_result_bytes,
    )
    plot = doc.plot or ["v_x", "yaw_rate", "a_y", "roll", "pitch"]
    known = set(model.output_layout.names) | set(model.output_layout.flat_names)
    known |= set(model.states.flat_names)
    bad = [c for c in plot if c not in known]
    if bad:
        raise ConfigError(f"{source}: plot: unknown channels {printable(repr(bad), 120)}")
    # the vehicle (a file relative to the scenario, or a preset name) and the road
    if doc.vehicle.endswith((".yaml", ".yml")):
        from vehdyn.io.config import load_params

        data = load_params(
            veh.VehicleData, path.parent / doc.vehicle, allow_out_of_range=allow_out_of_range
        )
    else:
        try:
            check_preset_name(doc.vehicle)
        except ConfigError as exc:
            raise ConfigError(f"{source}: vehicle: {exc}") from None
        if doc.vehicle not in veh.vehicle_presets():
            raise ConfigError(
                f"{source}: vehicle = {printable(repr(doc.vehicle), 80)}: neither a .yaml file "
                f"nor a preset; presets: {', '.join(veh.vehicle_presets())}"
            )
        data = veh.load_vehicle(doc.vehicle)
    model = veh.vehicle_model_for(data)  # the state layout of this vehicle (twin rear tires)
    p = veh.vehicle_params(
        data, road=_road(doc.road, source, allow_out_of_range=allow_out_of_range)
    )
    try:
        mapping = veh.vehicle_inputs(model, **inputs)
    except VehdynError as exc:
        raise ConfigError(f"{source}: inputs: {exc}") from None
    try:
        eq = veh.static_equilibrium(
            model, p, v=doc.initial.v, x=doc.initial.x, y=doc.initial.y, psi=doc.initial.psi,
            inputs=hold,
        )  # fmt: skip
    except VehdynError as exc:
        raise ConfigError(f"{source}: initial: {exc}") from None
    st = eq["state"]

    def initial_state(params: Any) -> dict[str, Any]:
        """The static equilibrium of ``params`` at the scenario's initial speed and pose."""
        e = veh.static_equilibrium(
            model, params, v=doc.initial.v, x=doc.initial.x, y=doc.initial.y,
            psi=doc.initial.psi, inputs=hold,
        )  # fmt: skip
        return {k: getattr(e["state"], k) for k in model.states.names}

    return Scenario(
        name=path.stem,
        description=doc.description,
        model=model,
        params=p,
        x0={k: getattr(st, k) for k in model.states.names},
        inputs=mapping,
        t_end=doc.simulation.t_end,
        dt=doc.simulation.dt,
        method=doc.simulation.method,
        save_every=doc.simulation.save_every,
        plot=plot,
        initial_state=initial_state,
    )
