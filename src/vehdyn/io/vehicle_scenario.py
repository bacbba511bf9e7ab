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

With ``model: vehicle_chassis`` the vehicle carries its powertrain, brake system, ABS, TCS and
ESC (:func:`vehdyn.control.chassis.chassis_model`); the key ``chassis`` names a preset per
sub-system (default: the presets named like the vehicle preset), ``initial`` may give the
``gear``, and the inputs are the driver's (``throttle``, ``F_pedal``, ``delta_sw``, ``park``,
``clutch``, ``gear_cmd``, ``xi_cmd``, ``wind``)::

    model: vehicle_chassis
    vehicle: lfdm_sedan
    chassis: {driveline: lfdm_sedan_converter}   # brakes, abs, tcs, esc: lfdm_sedan
    road: {type: FlatRoad, mu: 1.0}
    initial: {v: 0.0}
    inputs:
      throttle: {table: {t: [0, 1, 1.5, 7.5, 8.5, 10], values: [0, 0, 1, 1, 0, 0]}}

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
    # the driver's inputs of model: vehicle_chassis (pedal travels and switches are fractions;
    # a brake pedal force of up to 3 kN, twice what a strong driver can press; up to 12 gears)
    "throttle": (0.0, 1.0),
    "F_pedal": (0.0, 3000.0),
    "park": (0.0, 1.0),
    "clutch": (0.0, 1.0),
    "gear_cmd": (0.0, 12.0),
    "xi_cmd": (0.0, 1.0),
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
    gear: int | None = pydantic.Field(default=None, ge=1)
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
    chassis: dict[str, str] | None = None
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
    from vehdyn.io.paths import printable
    from vehdyn.io.scenario import MAX_RESULT_BYTES, Scenario, _check_size, _pydantic_message
    from vehdyn.models import vehicle as veh

    source = printable(path)
    try:
        doc = _File.model_validate(raw)
    except pydantic.ValidationError as err:
        raise ConfigError(_pydantic_message(err, source, _ALLOWED)) from None
    if not allow_out_of_range:
        ini = doc.initial
        for key, unit in (("v", "m/s"), ("x", "m"), ("y", "m"), ("psi", "rad")):
            _check_range(source, f"initial.{key}", getattr(ini, key), PLAUSIBLE_BY_UNIT[unit], unit)
    limits = {
        "max_steps": MAX_STEPS if max_steps is None else max_steps,
        "max_result_bytes": MAX_RESULT_BYTES if max_result_bytes is None else max_result_bytes,
    }
    if doc.model == "vehicle_chassis":
        data = _vehicle_data(doc, path, source, allow_out_of_range=allow_out_of_range)
        return _chassis_scenario(
            doc, data, path, source, allow_out_of_range=allow_out_of_range, limits=limits
        )
    if doc.chassis is not None or doc.initial.gear is not None:
        raise ConfigError(
            f"{source}: 'chassis' and 'initial.gear' need model: vehicle_chassis (the vehicle "
            "with its powertrain and brakes)"
        )
    model = veh.MODEL
    hold, inputs = _checked_inputs(source, model, doc, allow_out_of_range=allow_out_of_range)
    _check_size(source, model, doc.simulation, **limits)
    plot = doc.plot or ["v_x", "yaw_rate", "a_y", "roll", "pitch"]
    known = set(model.output_layout.names) | set(model.output_layout.flat_names)
    known |= set(model.states.flat_names)
    bad = [c for c in plot if c not in known]
    if bad:
        raise ConfigError(f"{source}: plot: unknown channels {printable(repr(bad), 120)}")
    data = _vehicle_data(doc, path, source, allow_out_of_range=allow_out_of_range)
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


def _vehicle_data(doc: Any, path: Path, source: str, *, allow_out_of_range: bool) -> Any:
    """The scenario's vehicle: a file relative to the scenario, or a preset name."""
    from vehdyn.io.config import check_preset_name
    from vehdyn.io.paths import printable
    from vehdyn.models import vehicle as veh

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
    return data


def _chassis_scenario(
    doc: Any,
    data: Any,
    path: Path,
    source: str,
    *,
    allow_out_of_range: bool,
    limits: dict[str, int],
) -> Any:
    """The ``vehicle_chassis`` branch of :func:`load_vehicle_scenario`."""
    from vehdyn.control import chassis as ch
    from vehdyn.io.scenario import Scenario

    model = ch.chassis_model()
    name = doc.vehicle if not doc.vehicle.endswith((".yaml", ".yml")) else None
    subs = dict(doc.chassis or {})
    if name is None:
        missing = [b for b in ch.SUBSYSTEMS if b not in subs]
        if missing:
            raise ConfigError(
                f"{source}: chassis: a vehicle file needs a preset per sub-system; missing "
                f"{', '.join(missing)}"
            )
    if doc.hold:
        raise ConfigError(f"{source}: hold: not used with model: vehicle_chassis")
    _, checked = _checked_inputs(source, model, doc, allow_out_of_range=allow_out_of_range)
    from vehdyn.io.scenario import _check_size

    _check_size(source, model, doc.simulation, **limits)
    try:
        road = _road(doc.road, source, allow_out_of_range=allow_out_of_range)
        p = ch.chassis_params(data if name is None else name, road=road, **subs)
    except VehdynError as exc:
        raise ConfigError(f"{source}: chassis: {exc}") from None
    try:
        x0 = ch.chassis_initial_state(
            model, p, v=doc.initial.v, gear=doc.initial.gear, x=doc.initial.x, y=doc.initial.y,
            psi=doc.initial.psi,
        )  # fmt: skip
    except VehdynError as exc:
        raise ConfigError(f"{source}: initial: {exc}") from None
    from vehdyn.models import vehicle as veh

    try:
        mapping = veh.vehicle_inputs(model, **checked)
    except VehdynError as exc:
        raise ConfigError(f"{source}: inputs: {exc}") from None
    plot = doc.plot or ["vehicle.v_x", "driveline.n_e", "vehicle.a_x", "vehicle.yaw_rate"]
    known = set(model.output_layout.names) | set(model.output_layout.flat_names)
    known |= set(model.states.flat_names)
    bad = [c for c in plot if c not in known]
    if bad:
        raise ConfigError(f"{source}: plot: unknown channels {bad}")
    return Scenario(
        name=path.stem,
        description=doc.description,
        model=model,
        params=p,
        x0=x0,
        inputs=mapping,
        t_end=doc.simulation.t_end,
        dt=doc.simulation.dt,
        method=doc.simulation.method,
        save_every=doc.simulation.save_every,
        plot=plot,
    )
