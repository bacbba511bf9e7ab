"""The co-simulation engine inside a vehdyn FMU (pure vehdyn + JAX; no FMI library needed).

A :class:`CoSimEngine` holds a model, its parameter set, the state and the held inputs, and
advances with the model's fixed-step integrator: ``do_step(t, h)`` takes ``n = h / dt`` internal
steps (``h`` must be a whole multiple of the internal step ``dt``, within 1e-9 relative) with the
inputs held constant over the communication step (zero-order hold, the FMI 2.0 co-simulation
convention).  Internal step times are ``t0 + k dt`` with a step counter ``k``, exactly as in
:func:`vehdyn.simulate`, so an FMU run with inputs that change only at communication points
reproduces ``vehdyn.simulate`` to round-off.

The specification (``spec``, a JSON-serialisable mapping written into the FMU's resources) is::

    {"format": "vehdyn-fmu/1", "model": "<built-in model name>", "params": {... nested ...},
     "x0": [...], "u0": [...], "dt": 0.001, "method": "rk4", "description": "..."}

Tunable parameters are the scalar float fields of the parameter set (nested sets by dotted
name, e.g. ``front.c``); a changed parameter is validated when the next step starts (an invalid
value makes that ``doStep`` fail with the one-line :class:`~vehdyn.ParameterError` message).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ConfigError, SimulationError
from vehdyn.core.integrators import STEPPERS
from vehdyn.core.model import Model
from vehdyn.core.params import check_choice, is_parameters
from vehdyn.core.prepare import prepare_params

__all__ = ["FORMAT", "CoSimEngine", "Variable", "tunable_parameters"]

FORMAT = "vehdyn-fmu/1"


@dataclasses.dataclass(frozen=True)
class Variable:
    """One FMI scalar: name, unit, description and kind (input, output, parameter)."""

    name: str
    unit: str
    doc: str
    kind: str


def tunable_parameters(p: Any, prefix: str = "") -> list[tuple[str, str, str, float]]:
    """``(dotted name, unit, doc, value)`` of every scalar float field of ``p``, recursively.

    Static fields (integers, switches) and array-valued fields are not FMI parameters.
    """
    out = []
    for f in dataclasses.fields(p):
        v = getattr(p, f.name)
        name = f"{prefix}{f.name}"
        if is_parameters(v):
            out += tunable_parameters(v, prefix=name + ".")
            continue
        if f.metadata.get("static", False):
            continue
        arr = np.asarray(v) if isinstance(v, float | int | np.ndarray | jax.Array) else None
        if arr is None or arr.ndim != 0 or not np.issubdtype(arr.dtype, np.floating):
            continue
        out.append((name, f.metadata.get("unit", ""), f.metadata.get("doc", ""), float(arr)))
    return out


def _set_path(d: dict[str, Any], dotted: str, value: float) -> None:
    keys = dotted.split(".")
    for k in keys[:-1]:
        d = d[k]
    d[keys[-1]] = value


@functools.lru_cache(maxsize=16)
def _advance(model: Model, method: str, dt: float) -> Any:
    """Jitted ``(p, x, u, t0, k0, n) -> x after n steps``.

    ``n`` (the communication step in internal steps) is static: the loop is a ``lax.scan`` of
    fixed length, as in :func:`vehdyn.simulate`, compiled once per communication-step size (a
    co-simulation master usually keeps one).  A dynamic trip count would make it a ``while``
    loop, whose lowering fails for models that differentiate inside their right-hand side
    (the full vehicle's ``jacfwd`` of its kinematics: JAX cannot lower the float0 tangent
    constant in a while body).
    """
    stepper = STEPPERS[method][0]

    def run(p: Any, x: Any, u: Any, t0: Any, k0: Any, n: int) -> Any:
        p = prepare_params(model, p)  # derived parameters once per call, not in every step

        def f(t: Any, y: Any) -> Any:
            return model.rhs(t, y, u, p)

        def body(y: Any, i: Any) -> Any:
            return stepper(f, t0 + (k0 + i) * dt, y, dt), None

        return jax.lax.scan(body, x, jnp.arange(n))[0]

    return jax.jit(run, static_argnums=5)


@functools.lru_cache(maxsize=16)
def _outputs(model: Model) -> Any:
    """Jitted ``(t, x, u, p) -> flat outputs`` (one compilation per model)."""
    return jax.jit(lambda t, x, u, p: model.evaluate_outputs(t, x, u, prepare_params(model, p)))


class CoSimEngine:
    """Fixed-step co-simulation of a vehdyn model (see module docstring)."""

    def __init__(self, model: Model, params: Any, x0: Any, u0: Any, *, dt: float, method: str):
        check_choice("FMU method", method, tuple(STEPPERS), error=ConfigError)
        if not (math.isfinite(dt) and dt > 0):
            raise ConfigError(f"FMU dt = {dt!r} [s]: expected a finite number > 0")
        model.check_params(params)
        self.model = model
        self.dt = float(dt)
        self.method = method
        self.params = params
        self._param_values = {n: v for n, _, _, v in tunable_parameters(params)}
        self._dirty = False
        self.x = np.asarray(model.state_vector(x0), dtype=np.float64)
        self.u = np.asarray(u0, dtype=np.float64).reshape(len(model.inputs))
        from vehdyn.io.results import flat_channels

        self._flat = {
            "x": flat_channels(model.states),
            "u": flat_channels(model.inputs),
            "y": flat_channels(model.output_layout),
        }
        self._where = {
            n: (k, i) for k, chans in self._flat.items() for i, (n, _, _) in enumerate(chans)
        }
        self.t0 = 0.0
        self.k = 0
        self._run = _advance(model, method, self.dt)
        self._y: np.ndarray | None = None

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_spec(cls, spec: Mapping[str, Any]) -> CoSimEngine:
        """Build from the JSON specification stored in an FMU (module docstring)."""
        from vehdyn.io.config import params_from_mapping
        from vehdyn.models.registry import get_model

        if spec.get("format") != FORMAT:
            raise ConfigError(f"FMU spec format {spec.get('format')!r}, expected {FORMAT!r}")
        model = get_model(spec["model"])
        params = params_from_mapping(model.params_type, spec["params"], source="FMU spec")
        return cls(model, params, spec["x0"], spec["u0"], dt=spec["dt"], method=spec["method"])

    def spec(self, description: str = "") -> dict[str, Any]:
        """The JSON specification that rebuilds this engine (:meth:`from_spec`)."""
        return {
            "format": FORMAT,
            "model": self.model.name,
            "params": self.params.to_dict(),
            "x0": self.x.tolist(),
            "u0": self.u.tolist(),
            "dt": self.dt,
            "method": self.method,
            "description": description,
        }

    # ------------------------------------------------------------------ variables
    def variables(self) -> list[Variable]:
        """Inputs, outputs (every state and model output) and tunable parameters.

        Structured (per-corner) signals are one scalar per entry, named like the result
        columns (``travel[fl]``).
        """
        out = [Variable(n, u, d, "input") for n, u, d in self._flat["u"]]
        out += [Variable(n, u, d, "output") for n, u, d in self._flat["x"] + self._flat["y"]]
        out += [Variable(n, u, d, "parameter") for n, u, d, _ in tunable_parameters(self.params)]
        return out

    def get(self, name: str) -> float:
        where = self._where.get(name)
        if where is None:
            if name in self._param_values:
                return self._param_values[name]
            raise ConfigError(f"FMU of {self.model.name!r}: unknown variable {name!r}")
        kind, i = where
        if kind == "u":
            return float(self.u[i])
        if kind == "x":
            return float(self.x[i])
        if self._y is None:
            self._y = np.asarray(
                _outputs(self.model)(
                    self.time, jnp.asarray(self.x), jnp.asarray(self.u), self.params
                )
            )
        return float(self._y[i])

    def set(self, name: str, value: float) -> None:
        where = self._where.get(name)
        if where is not None and where[0] == "u":
            self.u[where[1]] = float(value)
        elif name in self._param_values:
            self._param_values[name] = float(value)
            self._dirty = True
        else:
            raise ConfigError(
                f"FMU of {self.model.name!r}: {name!r} is not an input or a parameter"
            )
        self._y = None

    # ------------------------------------------------------------------ time
    @property
    def time(self) -> float:
        return self.t0 + self.k * self.dt

    def setup(self, start_time: float) -> None:
        self.t0 = float(start_time)
        self.k = 0
        self._y = None

    def _apply_parameters(self) -> None:
        if not self._dirty:
            return
        from vehdyn.io.config import params_from_mapping

        d = self.params.to_dict()
        for name, value in self._param_values.items():
            _set_path(d, name, value)
        self.params = params_from_mapping(self.model.params_type, d, source="FMU parameters")
        self._dirty = False

    def do_step(self, current_time: float, step_size: float) -> None:
        """Advance from ``current_time`` by ``step_size`` [s] (a multiple of ``dt``)."""
        n = round(step_size / self.dt)
        if n < 1 or abs(step_size - n * self.dt) > 1e-9 * max(step_size, self.dt):
            raise SimulationError(
                f"doStep: communication step {step_size!r} s is not a whole multiple of the "
                f"FMU's internal step dt = {self.dt} s"
            )
        if abs(current_time - self.time) > 1e-9 * max(1.0, abs(self.time)):
            raise SimulationError(
                f"doStep: current time {current_time!r} s, but the FMU is at {self.time!r} s"
            )
        self._apply_parameters()
        x = self._run(self.params, jnp.asarray(self.x), jnp.asarray(self.u), self.t0, self.k, n)
        x = np.asarray(x)
        if not np.all(np.isfinite(x)):
            bad = [c[0] for c, ok in zip(self._flat["x"], np.isfinite(x), strict=True) if not ok]
            raise SimulationError(
                f"doStep at t = {current_time:.6g} s: non-finite states {', '.join(bad)}"
            )
        self.x = x.copy()
        self.k += n
        self._y = None
