"""Scenario files: which model, which parameters, initial state, inputs and time grid.

Format (YAML, SI units, ``yaml.safe_load``)::

    description: Step steer of 2 degrees at 0.5 s
    model: single_track_lag          # a built-in model (vehdyn list)
    preset: compact_car              # data/presets/<model>/<preset>.yaml   (optional)
    params_file: my_car.yaml         # or a parameter file, relative to the scenario (optional)
    params: {v: 25.0}                # overrides on top of preset/params_file, or the full set
    x0: {v_y: 0.0, r: 0.0, F_y1: 0.0, F_y2: 0.0}
    inputs:                          # one entry per model input
      delta: {step: {t: 0.5, before: 0.0, after: 0.0349}}
      # or: 0.01  |  {table: {t: [0, 1, 2], values: [0, 0.01, 0.0]}}
    simulation: {t_end: 5.0, dt: 0.001, method: rk4, save_every: 10}
    plot: [v_y, r]                   # channels for the PNG (default: all states)

Exactly one source of the full parameter set is needed: ``preset``, ``params_file`` or a
complete ``params`` mapping.  ``params`` is deep-merged into the preset or file (a nested
mapping changes only the keys it gives; ``{preset: NAME, ...}`` at any level starts a nested set
from a preset of its class).  Presets are names, never paths.  Numbers are numbers: booleans and
strings are refused.  Unknown keys are rejected with the allowed ones listed.

Size limits: a run of more than :data:`MAX_STEPS` steps or an estimated result above
:data:`MAX_RESULT_BYTES` is refused up front with its estimate; raise the limits with
``load_scenario(..., max_steps=...)`` or ``vehdyn run --max-steps N``.
"""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path
from typing import Any

import numpy as np
import pydantic

from vehdyn.core.errors import ConfigError, VehdynError
from vehdyn.core.inputs import InputSource, StepInput, TableInput
from vehdyn.core.model import Model
from vehdyn.io.catalog import MAX_STEPS, scenarios_root
from vehdyn.io.config import (
    check_preset_name,
    deep_merge,
    load_yaml,
    params_from_mapping,
    preset_path,
)
from vehdyn.io.paths import printable

__all__ = [
    "MAX_RESULT_BYTES",
    "MAX_STEPS",
    "Scenario",
    "builtin_scenarios",
    "estimate_run",
    "load_scenario",
    "scenario_path",
]

#: Largest estimated result (saved samples x channels x 8 bytes) without raising the limit (1 GiB).
MAX_RESULT_BYTES = 1 << 30


class _Strict(pydantic.BaseModel):
    # strict: booleans and strings are not numbers ('1500', true)
    model_config = pydantic.ConfigDict(extra="forbid", strict=True)


_Finite = typing.Annotated[float, pydantic.Field(allow_inf_nan=False)]


class _Step(_Strict):
    t: _Finite
    before: _Finite
    after: _Finite


class _Table(_Strict):
    t: list[_Finite]
    values: list[_Finite]


class _InputSpec(_Strict):
    step: _Step | None = None
    table: _Table | None = None


class _Simulation(_Strict):
    t_end: float = pydantic.Field(gt=0, allow_inf_nan=False)
    dt: float = pydantic.Field(gt=0, allow_inf_nan=False)
    method: str = "rk4"
    save_every: int = pydantic.Field(default=1, ge=1)


class _ScenarioFile(_Strict):
    description: str = ""
    model: str
    preset: str | None = None
    params_file: str | None = None
    params: dict[str, Any] | None = None
    x0: dict[str, typing.Annotated[float, pydantic.Field(allow_inf_nan=False)]]
    inputs: dict[str, typing.Annotated[float, pydantic.Field(allow_inf_nan=False)] | _InputSpec] = (
        pydantic.Field(default_factory=dict)
    )
    simulation: _Simulation
    plot: list[str] | None = None


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A validated scenario, ready for :func:`vehdyn.simulate`."""

    name: str
    description: str
    model: Model
    params: Any
    x0: Any  # a mapping of state names (or, for a composition, its state vector)
    inputs: dict[str, float | InputSource]
    t_end: float
    dt: float
    method: str
    save_every: int
    plot: list[str]
    initial_state: Any = None
    """Optional ``params -> x0``: the scenario's initial state for other parameter values (the
    vehicle's static equilibrium at the scenario's speed), so that a sweep over the vehicle's
    parameters starts every design point settled (:mod:`vehdyn.sweeps`).  ``None``: ``x0``
    does not depend on the parameters."""

    def simulate(self, *, strict: bool = True) -> Any:
        from vehdyn.core.simulate import simulate

        return simulate(
            self.model,
            self.params,
            self.x0,
            self.inputs or None,
            t_end=self.t_end,
            dt=self.dt,
            method=self.method,
            save_every=self.save_every,
            strict=strict,
        )


def _check_signal_ranges(source: str, model: Model, doc: Any) -> None:
    """x0 and input values within the plausible range of their unit (``PLAUSIBLE_BY_UNIT``)."""
    from vehdyn.core.params import PLAUSIBLE_BY_UNIT

    def check(where: str, unit: str, values: Any) -> None:
        rng = PLAUSIBLE_BY_UNIT.get(unit)
        if rng is None:
            return
        arr = np.atleast_1d(np.asarray(values, dtype=float))
        bad = arr[(arr < rng[0]) | (arr > rng[1])]
        if bad.size:
            raise ConfigError(
                f"{source}: {where} = {bad[0]:.6g} [{unit}]: outside the plausible range "
                f"[{rng[0]:g}, {rng[1]:g}] {unit}; for research values use --allow-out-of-range"
            )

    for name, value in doc.x0.items():
        check(f"x0.{name}", model.states.units[model.states.index(name)], value)
    for name, spec in doc.inputs.items():
        unit = model.inputs.units[model.inputs.index(name)]
        if isinstance(spec, float):
            check(f"inputs.{name}", unit, spec)
        elif spec.step is not None:
            check(f"inputs.{name}.step.before", unit, spec.step.before)
            check(f"inputs.{name}.step.after", unit, spec.step.after)
            check(f"inputs.{name}.step.t", "s", spec.step.t)
        elif spec.table is not None:
            check(f"inputs.{name}.table.values", unit, spec.table.values)
            check(f"inputs.{name}.table.t", "s", spec.table.t)


def _file_params(cls: type, path: Path, *, allow_out_of_range: bool) -> dict[str, Any]:
    """The raw ``params`` mapping of a parameter file (checked whole by :func:`load_params`)."""
    from vehdyn.io.config import load_params

    load_params(cls, path, allow_out_of_range=allow_out_of_range)  # errors name the file
    raw = load_yaml(path)
    return dict(raw["params"])


def _scenarios_root() -> Path:
    return scenarios_root()


def builtin_scenarios() -> dict[str, str]:
    """Built-in scenario name -> description."""
    root = _scenarios_root()
    out = {}
    for p in sorted(root.glob("*.yaml")):
        raw = load_yaml(p)
        out[p.stem] = raw.get("description", "") if isinstance(raw, dict) else ""
    return out


def scenario_path(name_or_path: str | Path) -> Path:
    """A path to an existing file, or the built-in scenario of that name."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml"):
        if not p.is_file():
            raise ConfigError(f"{p}: file not found")
        return p
    builtin = _scenarios_root() / f"{name_or_path}.yaml"
    if builtin.is_file():
        return builtin
    raise ConfigError(
        f"scenario {str(name_or_path)!r} is neither a .yaml file nor a built-in scenario "
        f"({', '.join(builtin_scenarios())})"
    )


def _pydantic_message(err: pydantic.ValidationError, source: str, allowed: dict[str, Any]) -> str:
    errors = err.errors()
    # a union (number | mapping) reports one error per member: prefer the most specific one
    e = max(errors, key=lambda x: len([p for p in x["loc"] if not _is_tag(p)]))
    loc = [str(x) for x in e["loc"] if not _is_tag(x)]
    key = printable(".".join(loc), 120)
    if e["type"] == "extra_forbidden":
        parent = loc[-2] if len(loc) > 1 else ""
        names = allowed.get(parent, allowed[""])
        return f"{source}: unknown key {key!r}; allowed keys: {', '.join(names)}"
    if e["type"] == "missing":
        return f"{source}: missing required key {key!r}"
    value = printable(repr(e.get("input")), 80)
    return f"{source}: {key} = {value}: {printable(e['msg'].lower())}"


def _is_tag(part: Any) -> bool:
    """pydantic's union-member tags in an error location ('float', '_InputSpec', ...)."""
    return isinstance(part, str) and (
        part.startswith(("float", "_InputSpec", "_Spec", "constrained-float"))
        or not part.isidentifier()
    )


def estimate_run(
    n_states: int, n_channels: int, *, t_end: float, dt: float, save_every: int
) -> tuple[int, int]:
    """Estimated ``(steps, result bytes)`` of a fixed-step run (float64 samples)."""
    steps = int(np.ceil(t_end / dt))
    samples = steps // max(save_every, 1) + 1
    return steps, samples * (n_channels + 1) * 8


def _check_size(
    source: str,
    model: Model,
    sim: Any,
    *,
    max_steps: int,
    max_result_bytes: int,
) -> None:
    n_channels = model.n_states + len(model.inputs.names) + len(model.output_layout.names)
    steps, nbytes = estimate_run(
        model.n_states, n_channels, t_end=sim.t_end, dt=sim.dt, save_every=sim.save_every
    )
    if steps > max_steps:
        raise ConfigError(
            f"{source}: simulation t_end / dt = {sim.t_end:g} / {sim.dt:g} s = {steps:.3g} steps, "
            f"above the limit of {max_steps:.3g} (raise it with --max-steps)"
        )
    if nbytes > max_result_bytes:
        raise ConfigError(
            f"{source}: the result would take about {nbytes / 2**20:.0f} MiB "
            f"({steps // sim.save_every + 1} samples x {n_channels + 1} channels), above the limit "
            f"of {max_result_bytes / 2**20:.0f} MiB (raise save_every, or --max-steps)"
        )


_ALLOWED = {
    "": list(_ScenarioFile.model_fields),
    "simulation": list(_Simulation.model_fields),
}


def load_scenario(
    name_or_path: str | Path,
    *,
    max_steps: int = MAX_STEPS,
    max_result_bytes: int = MAX_RESULT_BYTES,
    allow_out_of_range: bool = False,
) -> Scenario:
    """Load and validate a scenario file (or a built-in scenario by name).

    ``max_steps``/``max_result_bytes`` bound the run (module docstring); ``allow_out_of_range``
    admits parameter values outside their plausible ranges (research).
    """
    path = scenario_path(name_or_path)
    source = printable(path)
    try:
        return _load(
            path,
            source,
            max_steps=max_steps,
            max_result_bytes=max_result_bytes,
            allow_out_of_range=allow_out_of_range,
        )
    except VehdynError as exc:
        text = str(exc)
        if text.startswith(source):
            raise
        raise ConfigError(f"{source}: {text}") from None


def _load(
    path: Path, source: str, *, max_steps: int, max_result_bytes: int, allow_out_of_range: bool
) -> Scenario:
    from vehdyn.models.registry import get_model

    raw = load_yaml(path)
    if not isinstance(raw, dict):
        raise ConfigError(f"{source}: expected a mapping at the top level")
    if raw.get("model") in ("vehicle", "vehicle_chassis"):  # the full vehicle: equilibrium start
        from vehdyn.io.vehicle_scenario import load_vehicle_scenario

        return load_vehicle_scenario(
            raw,
            path,
            max_steps=max_steps,
            max_result_bytes=max_result_bytes,
            allow_out_of_range=allow_out_of_range,
        )
    try:
        doc = _ScenarioFile.model_validate(raw)
    except pydantic.ValidationError as err:
        raise ConfigError(_pydantic_message(err, source, _ALLOWED)) from None
    try:
        model = get_model(doc.model)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    cls = model.params_type
    if doc.preset and doc.params_file:
        raise ConfigError(f"{source}: give either preset or params_file, not both")
    base: dict[str, Any] = {}
    if doc.preset:
        try:
            check_preset_name(doc.preset)
        except ConfigError as exc:
            raise ConfigError(f"{source}: {exc}") from None
        base = _file_params(
            cls, preset_path(model.name, doc.preset), allow_out_of_range=allow_out_of_range
        )
    elif doc.params_file:
        base = _file_params(
            cls, path.parent / doc.params_file, allow_out_of_range=allow_out_of_range
        )
    params = params_from_mapping(
        cls,
        deep_merge(base, doc.params or {}),
        source=source,
        allow_out_of_range=allow_out_of_range,
        prefix="params",
    )
    inputs: dict[str, float | InputSource] = {}
    for name, spec in doc.inputs.items():
        if isinstance(spec, float):
            inputs[name] = spec
        elif spec.step is not None and spec.table is None:
            try:
                inputs[name] = StepInput(spec.step.t, spec.step.before, spec.step.after)
            except VehdynError as exc:
                raise ConfigError(f"{source}: inputs.{name}.step: {exc}") from None
        elif spec.table is not None and spec.step is None:
            try:
                inputs[name] = TableInput(spec.table.t, spec.table.values)
            except VehdynError as exc:
                raise ConfigError(f"{source}: inputs.{name}.table: {exc}") from None
        else:
            raise ConfigError(f"{source}: inputs.{name}: expected exactly one of step, table")
    missing = [n for n in model.inputs.names if n not in inputs]
    extra = [n for n in inputs if n not in model.inputs.names]
    if missing or extra:
        raise ConfigError(
            f"{source}: inputs missing {missing or 'none'}, unknown {extra or 'none'}; "
            f"model {model.name!r} has inputs {', '.join(model.inputs.names) or 'none'}"
        )
    bad_x0 = [n for n in doc.x0 if n not in model.states.names]
    miss_x0 = [n for n in model.states.names if n not in doc.x0]
    if bad_x0 or miss_x0:
        raise ConfigError(
            f"{source}: x0 missing {miss_x0 or 'none'}, unknown {bad_x0 or 'none'}; "
            f"states of {model.name!r}: {', '.join(model.states.names)}"
        )
    if not allow_out_of_range:
        _check_signal_ranges(source, model, doc)
    plot = doc.plot or list(model.states.names)
    known = set(model.states.names) | set(model.inputs.names) | set(model.output_layout.names)
    unknown_plot = [n for n in plot if n not in known]
    if unknown_plot:
        raise ConfigError(
            f"{source}: plot: unknown channels {unknown_plot}; known: {sorted(known)}"
        )
    sim = doc.simulation
    _check_size(source, model, sim, max_steps=max_steps, max_result_bytes=max_result_bytes)
    return Scenario(
        name=path.stem,
        description=doc.description,
        model=model,
        params=params,
        x0=dict(doc.x0),
        inputs=inputs,
        t_end=sim.t_end,
        dt=sim.dt,
        method=sim.method,
        save_every=sim.save_every,
        plot=plot,
    )
