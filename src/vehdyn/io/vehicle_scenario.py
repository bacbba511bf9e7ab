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

Missing inputs are zero.  (``vehdyn run`` does not yet check the wheel travels against the range
of the corner kinematics after the run; :func:`vehdyn.models.vehicle.checks.check_travel_range`
does, from Python.)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pydantic

from vehdyn.core.errors import ConfigError, VehdynError

__all__ = ["load_vehicle_scenario"]


class _Strict(pydantic.BaseModel):
    model_config = pydantic.ConfigDict(extra="forbid")


class _Table(_Strict):
    t: list[float]
    values: list[Any]


class _Spec(_Strict):
    table: _Table


class _Initial(_Strict):
    v: float = pydantic.Field(ge=0)
    gear: int | None = pydantic.Field(default=None, ge=1)
    x: float = 0.0
    y: float = 0.0
    psi: float = 0.0


class _Sim(_Strict):
    t_end: float = pydantic.Field(gt=0)
    dt: float = pydantic.Field(gt=0)
    method: str = "rk4"
    save_every: int = pydantic.Field(default=1, ge=1)


class _File(_Strict):
    description: str = ""
    model: str
    vehicle: str
    road: dict[str, Any]
    chassis: dict[str, str] | None = None
    initial: _Initial
    hold: dict[str, float | list[float]] = pydantic.Field(default_factory=dict)
    inputs: dict[str, float | list[float] | _Spec] = pydantic.Field(default_factory=dict)
    simulation: _Sim
    plot: list[str] | None = None


def _road(spec: dict[str, Any], source: str) -> Any:
    import vehdyn.road as road_pkg
    from vehdyn.io.config import params_from_mapping

    spec = dict(spec)
    name = spec.pop("type", None)
    cls = getattr(road_pkg, str(name), None)
    if cls is None:
        from vehdyn.road import analytic, base

        cls = getattr(analytic, str(name), None) or getattr(base, str(name), None)
    if cls is None:
        raise ConfigError(f"{source}: road.type = {name!r}: expected a vehdyn.road surface class")
    return params_from_mapping(cls, spec, source=f"{source}: road")


def load_vehicle_scenario(raw: dict[str, Any], path: Path) -> Any:
    """A :class:`vehdyn.io.scenario.Scenario` from a vehicle scenario mapping (module docstring)."""
    from vehdyn.io.scenario import Scenario
    from vehdyn.models import vehicle as veh

    source = str(path)
    try:
        doc = _File.model_validate(raw)
    except pydantic.ValidationError as err:
        # a union (number | list | table) reports one error per branch: the deepest names the
        # key that is wrong; the branch names (float, list[float], _Spec) are not keys
        errs = err.errors()
        unknown = [er for er in errs if er["type"] == "extra_forbidden"]
        e = unknown[0] if unknown else max(errs, key=lambda er: len(er["loc"]))
        branch = {"float", "list[float]", "_Spec", "int"}
        key = ".".join(str(x) for x in e["loc"] if str(x) not in branch)
        if e["type"] == "extra_forbidden":
            raise ConfigError(
                f"{source}: unknown key {key!r}; allowed keys: {', '.join(_File.model_fields)}"
            ) from None
        raise ConfigError(f"{source}: {key}: {e['msg'].lower()}") from None
    vfile = path.parent / doc.vehicle
    data = veh.load_vehicle(vfile if vfile.suffix in (".yaml", ".yml") else doc.vehicle)
    if doc.model == "vehicle_chassis":
        return _chassis_scenario(doc, data, path, source)
    if doc.chassis is not None or doc.initial.gear is not None:
        raise ConfigError(
            f"{source}: 'chassis' and 'initial.gear' need model: vehicle_chassis (the vehicle "
            "with its powertrain and brakes)"
        )
    p = veh.vehicle_params(data, road=_road(doc.road, source))
    model = veh.MODEL
    try:
        eq = veh.static_equilibrium(
            model, p, v=doc.initial.v, x=doc.initial.x, y=doc.initial.y, psi=doc.initial.psi,
            inputs=dict(doc.hold),
        )  # fmt: skip
    except VehdynError as exc:
        raise ConfigError(f"{source}: initial: {exc}") from None
    inputs: dict[str, Any] = {}
    for name, spec in doc.inputs.items():
        inputs[name] = (spec.table.t, spec.table.values) if isinstance(spec, _Spec) else spec
    try:
        mapping = veh.vehicle_inputs(model, **inputs)
    except VehdynError as exc:
        raise ConfigError(f"{source}: inputs: {exc}") from None
    plot = doc.plot or ["v_x", "yaw_rate", "a_y", "roll", "pitch"]
    known = set(model.output_layout.names) | set(model.output_layout.flat_names)
    known |= set(model.states.flat_names)
    bad = [c for c in plot if c not in known]
    if bad:
        raise ConfigError(f"{source}: plot: unknown channels {bad}")
    st = eq["state"]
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
    )


def _chassis_scenario(doc: Any, data: Any, path: Path, source: str) -> Any:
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
    try:
        p = ch.chassis_params(data if name is None else name, road=_road(doc.road, source), **subs)
    except VehdynError as exc:
        raise ConfigError(f"{source}: chassis: {exc}") from None
    try:
        x0 = ch.chassis_initial_state(
            model, p, v=doc.initial.v, gear=doc.initial.gear, x=doc.initial.x, y=doc.initial.y,
            psi=doc.initial.psi,
        )  # fmt: skip
    except VehdynError as exc:
        raise ConfigError(f"{source}: initial: {exc}") from None
    inputs: dict[str, Any] = {}
    for key, spec in doc.inputs.items():
        inputs[key] = (spec.table.t, spec.table.values) if isinstance(spec, _Spec) else spec
    from vehdyn.models import vehicle as veh

    try:
        mapping = veh.vehicle_inputs(model, **inputs)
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
