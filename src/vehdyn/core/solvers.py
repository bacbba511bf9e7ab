"""Solver and time-grid objects: keyword-only, frozen, validated once.

``simulate(model, p, x0, inputs, t_end=, dt=, solver=RK4())``.  The string ``method=`` of
earlier versions is the short form and stays accepted (:func:`resolve_solver` maps it):

==========================  =============================================
``method=``                 solver object
==========================  =============================================
``"rk4"``                   ``RK4()``
``"euler"``                 ``Euler()``
``"semi_implicit_euler"``   ``SemiImplicitEuler(stiff=stiff_states)``
``"reference"``             ``Reference(method="DOP853", rtol=, atol=)``
``"reference_radau"``       ``Reference(method="Radau", rtol=, atol=)``
==========================  =============================================

No option is silently ignored: ``rtol``/``atol`` are refused with a fixed-step solver,
``stiff_states`` with anything but the semi-implicit Euler, and unknown state names are refused
for every path (:meth:`SemiImplicitEuler.stepper` checks them against the model).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from typing import Any

from vehdyn.core.errors import SimulationError

__all__ = [
    "RK4",
    "Euler",
    "FixedStepSolver",
    "Reference",
    "SemiImplicitEuler",
    "Solver",
    "TimeGrid",
    "resolve_solver",
]


def _finite_positive(owner: str, name: str, value: Any, unit: str = "") -> float:
    ok = isinstance(value, int | float) and not isinstance(value, bool)
    if not (ok and math.isfinite(value) and value > 0):
        u = f" [{unit}]" if unit else ""
        raise SimulationError(f"{owner}: {name} = {value!r}{u}; expected a finite number > 0")
    return float(value)


@dataclasses.dataclass(frozen=True, kw_only=True)
class TimeGrid:
    """Fixed time grid ``t_k = t0 + k dt``, ``k = 0 .. n_steps``; every ``save_every``-th stored.

    Parameters
    ----------
    t_end
        End time [s], ``> t0``; ``(t_end - t0) / dt`` must be whole (to 1e-9 relative).
    dt
        Step [s], ``> 0``.
    save_every
        Store every k-th step (a divisor of the number of steps).
    t0
        Start time [s].
    """

    t_end: float
    dt: float
    save_every: int = 1
    t0: float = 0.0

    def __post_init__(self) -> None:
        dt = _finite_positive("TimeGrid", "dt", self.dt, "s")
        t0 = self.t0
        if not (isinstance(t0, int | float) and not isinstance(t0, bool) and math.isfinite(t0)):
            raise SimulationError(f"TimeGrid: t0 = {t0!r} [s]; expected a finite number")
        t_end = self.t_end
        ok = isinstance(t_end, int | float) and not isinstance(t_end, bool)
        if not (ok and math.isfinite(t_end) and t_end > t0):
            raise SimulationError(
                f"TimeGrid: t_end = {t_end!r} [s]; expected a finite number > t0 = {t0}"
            )
        se = self.save_every
        if not (isinstance(se, int) and not isinstance(se, bool) and se >= 1):
            raise SimulationError(f"TimeGrid: save_every = {se!r}; expected an integer >= 1")
        ratio = (t_end - t0) / dt
        n_steps = round(ratio)
        if n_steps < 1 or abs(ratio - n_steps) > 1e-9 * max(1.0, ratio):
            raise SimulationError(
                f"TimeGrid: t_end - t0 = {t_end - t0} s is not a whole number of steps dt = {dt} s"
            )
        if n_steps % se:
            raise SimulationError(
                f"TimeGrid: save_every = {se}; expected a divisor of the {n_steps} steps"
            )
        for name, v in (("t_end", float(t_end)), ("dt", dt), ("t0", float(t0))):
            object.__setattr__(self, name, v)

    @property
    def n_steps(self) -> int:
        """Number of integration steps."""
        return round((self.t_end - self.t0) / self.dt)

    @property
    def n_saved(self) -> int:
        """Number of stored samples (including the initial one)."""
        return self.n_steps // self.save_every + 1

    def times(self) -> Any:
        """Saved sample times [s] (NumPy array ``(n_saved,)``)."""
        import numpy as np

        return self.t0 + np.arange(self.n_saved) * (self.save_every * self.dt)


class Solver:
    """Base of the solver objects."""

    name: str = ""


class FixedStepSolver(Solver):
    """A one-step method run on :class:`TimeGrid` inside ``jax.lax.scan``."""

    order: int = 0

    def stepper(self, model: Any) -> Callable[[Any, Any, Any, Any], Any]:
        """``(f, t, x, h) -> x_next`` for ``model`` (validates model-dependent options)."""
        raise NotImplementedError  # pragma: no cover


@dataclasses.dataclass(frozen=True, kw_only=True)
class RK4(FixedStepSolver):
    """Classical explicit Runge-Kutta method, order 4 (the default)."""

    name = "rk4"
    order = 4

    def stepper(self, model: Any) -> Callable[[Any, Any, Any, Any], Any]:
        from vehdyn.core.integrators import ROLL_MIN_STATES, rk4_step, rk4_step_rolled

        # large right-hand sides: the stages as a loop (one copy of the RHS to compile)
        if getattr(model, "n_states", 0) >= ROLL_MIN_STATES:
            return rk4_step_rolled
        return rk4_step


@dataclasses.dataclass(frozen=True, kw_only=True)
class Euler(FixedStepSolver):
    """Explicit Euler, order 1 (tests and teaching)."""

    name = "euler"
    order = 1

    def stepper(self, model: Any) -> Callable[[Any, Any, Any, Any], Any]:
        from vehdyn.core.integrators import euler_step

        return euler_step


def _state_indices(model: Any, names: tuple[str, ...], option: str) -> tuple[int, ...]:
    """Flat positions of state names: a signal (all its entries, a group) or one column."""
    layout = model.states
    known = tuple(getattr(layout, "flat_names", ())) or layout.names
    out: list[int] = []
    for n in names:
        try:
            if hasattr(layout, "indices"):
                out.extend(layout.indices(n))
            else:
                out.append(layout.index(n))
        except Exception:
            raise SimulationError(
                f"{option}: model {model.name!r} has no state {n!r}; states: "
                f"{', '.join(dict.fromkeys((*layout.names, *known)))}"
            ) from None
    if len(set(out)) != len(out):
        raise SimulationError(f"{option}: states named twice in {names!r}")
    return tuple(sorted(out))


@dataclasses.dataclass(frozen=True, kw_only=True)
class SemiImplicitEuler(FixedStepSolver):
    """Linearly implicit (Rosenbrock-Euler) method, order 1, L-stable on linear problems.

    ``stiff``: names of the states treated implicitly (a structured signal counts as a group of
    all its entries, ``"omega[fl]"`` one entry); ``None`` treats all states implicitly.
    """

    stiff: tuple[str, ...] | None = None
    name = "semi_implicit_euler"
    order = 1

    def __post_init__(self) -> None:
        s = self.stiff
        if s is None:
            return
        if isinstance(s, str):
            s = (s,)
        try:
            s = tuple(s)
        except TypeError:
            raise SimulationError(
                f"SemiImplicitEuler: stiff = {self.stiff!r}; expected state names"
            ) from None
        if not s or not all(isinstance(n, str) and n for n in s):
            raise SimulationError(
                f"SemiImplicitEuler: stiff = {self.stiff!r}; expected a non-empty sequence of "
                "state names (or None for all states)"
            )
        object.__setattr__(self, "stiff", s)

    def stepper(self, model: Any) -> Callable[[Any, Any, Any, Any], Any]:
        from vehdyn.core.integrators import semi_implicit_euler_step

        if self.stiff is None:
            return semi_implicit_euler_step
        idx = _state_indices(model, self.stiff, "SemiImplicitEuler.stiff")
        return functools.partial(semi_implicit_euler_step, stiff=idx)


_REFERENCE_SHORT = {"DOP853": "reference", "Radau": "reference_radau"}


@dataclasses.dataclass(frozen=True, kw_only=True)
class Reference(Solver):
    """SciPy ``solve_ivp`` (adaptive) evaluated on the saved grid: for checking, not for speed.

    ``method``: ``"DOP853"`` (explicit, order 8) or ``"Radau"`` (implicit, with the exact JAX
    Jacobian, for stiff models); ``rtol``, ``atol``: SciPy's tolerances.
    """

    method: str = "DOP853"
    rtol: float = 1e-10
    atol: float = 1e-12

    def __post_init__(self) -> None:
        if self.method not in _REFERENCE_SHORT:
            raise SimulationError(
                f"Reference: method = {self.method!r}; expected 'DOP853' or 'Radau'"
            )
        for name in ("rtol", "atol"):
            object.__setattr__(self, name, _finite_positive("Reference", name, getattr(self, name)))

    @property
    def name(self) -> str:  # type: ignore[override]
        return _REFERENCE_SHORT[self.method]


_SHORT: dict[str, Any] = {
    "rk4": RK4,
    "euler": Euler,
    "semi_implicit_euler": SemiImplicitEuler,
    "reference": "DOP853",
    "reference_radau": "Radau",
}


def resolve_solver(
    method: str | None = None,
    solver: Solver | None = None,
    *,
    rtol: float | None = None,
    atol: float | None = None,
    stiff_states: Any = None,
) -> Solver:
    """One solver object from the long form (``solver=``) or the short form (``method=`` +
    ``rtol``/``atol``/``stiff_states``); contradicting or unused options are refused."""
    if solver is not None:
        if not isinstance(solver, Solver):
            raise SimulationError(
                f"solver = {solver!r}: expected RK4(), Euler(), SemiImplicitEuler(...) or "
                "Reference(...)"
            )
        given = [
            n
            for n, v in (
                ("method", method),
                ("rtol", rtol),
                ("atol", atol),
                ("stiff_states", stiff_states),
            )
            if v is not None
        ]
        if given:
            raise SimulationError(
                f"{', '.join(given)} given together with solver = {solver!r}: set the options "
                "on the solver object"
            )
        return solver
    method = "rk4" if method is None else method
    if method not in _SHORT:
        raise SimulationError(f"method = {method!r}: expected one of {', '.join(_SHORT)}")
    kind = _SHORT[method]
    if isinstance(kind, str):
        if stiff_states is not None:
            raise SimulationError(
                f"stiff_states given with method = {method!r}: only 'semi_implicit_euler' uses it"
            )
        kw = {k: v for k, v in (("rtol", rtol), ("atol", atol)) if v is not None}
        return Reference(method=kind, **kw)
    if rtol is not None or atol is not None:
        raise SimulationError(
            f"rtol/atol given with method = {method!r}: tolerances apply to the adaptive "
            "reference only (method='reference' or solver=Reference(...))"
        )
    if kind is SemiImplicitEuler:
        return SemiImplicitEuler(stiff=stiff_states)
    if stiff_states is not None:
        raise SimulationError(
            f"stiff_states given with method = {method!r}: expected 'semi_implicit_euler'"
        )
    return kind()
