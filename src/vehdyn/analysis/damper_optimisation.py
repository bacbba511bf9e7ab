"""Optimal spring and damper characteristics of the quarter car, notes section 5.3.5.

The parameters ``p1 .. p5`` of the digressive damper (5.31) and the progressive spring (5.32) are
found by minimising ``G_K1`` (5.34) or ``G_K2`` (5.35) of an 8 s run at ``v_F = 20 m/s`` over a
random obstacle track (tables 5.3-5.6).  The objective is differentiated through the whole RK4
simulation with ``jax.value_and_grad`` and minimised with SciPy's bounded L-BFGS-B:

* linear characteristics (tables 5.3, 5.5): one variable ``d = p1 = p3``, ``p2 = p4 = p5 = 0``;
* nonlinear characteristics (tables 5.4, 5.6): all five, started from the linear optimum as in
  the notes, with ``p5 <= p5_max`` (0.6 for table 5.6).

Variables are scaled for the optimiser (``p1, p3`` in units of ``1e4 N s/m``) and the objective is
divided by its value at the start point.  One compiled value-and-gradient function serves all
vehicles, tracks and both criteria (they are traced arguments), so a table of 24 optimisations
compiles twice (linear / nonlinear).

A derivative-free cross-check (:func:`optimise` with ``method="Powell"``) uses the same
objective without gradients.
"""

from __future__ import annotations

import dataclasses
import functools
import logging
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError, VehdynError
from vehdyn.core.simulate import make_simulator
from vehdyn.models.quarter_car import MODEL, OUTPUTS, QuarterCarParams, TrackInput

__all__ = [
    "CRITERIA",
    "OptimisationError",
    "OptimisationResult",
    "criteria_function",
    "default_bounds",
    "notes_tables",
    "optimise",
    "with_characteristics",
]

log = logging.getLogger(__name__)

CRITERIA = {"G_K1": 0.0, "G_K2": 1.0}
"""Criterion name -> weight of the spring-travel part."""

PARAM_NAMES = ("p1", "p2", "p3", "p4", "p5")
_SCALE = np.array([1e4, 1.0, 1e4, 1.0, 1.0])


class OptimisationError(VehdynError, RuntimeError):
    """The optimiser did not converge (the message says why and where it stopped)."""


@dataclasses.dataclass(frozen=True)
class OptimisationResult:
    """Optimum of one row of tables 5.3-5.6."""

    p: dict[str, float]
    """Optimal ``p1 .. p5``."""
    comfort: float
    safety: float
    travel: float
    criterion: str
    value: float
    """Optimal value of the criterion."""
    start_value: float
    n_iterations: int
    n_evaluations: int
    converged: bool
    message: str
    method: str

    def row(self) -> list[float]:
        return [self.p[k] for k in PARAM_NAMES]


def with_characteristics(vehicle: QuarterCarParams, p: Any) -> QuarterCarParams:
    """``vehicle`` with ``p1 .. p5`` replaced (``p``: sequence of five values or a mapping)."""
    if isinstance(p, dict):
        vals = [p[k] for k in PARAM_NAMES]
    else:
        vals = list(p)
    return vehicle.replace(**dict(zip(PARAM_NAMES, vals, strict=True)))


@functools.lru_cache(maxsize=8)
def _simulator(t_end: float, dt: float) -> Any:
    return make_simulator(MODEL, t_end=t_end, dt=dt, method="rk4")


_IDX = {n: OUTPUTS.names.index(n) for n in ("a_B", "F_zD", "x_S")}


def _parts(p5vec: Any, vehicle: QuarterCarParams, track: Any, v_F: Any, t_end: float, dt: float):
    from vehdyn.analysis.vertical import quality_parts

    p = dataclasses.replace(
        vehicle, **{n: p5vec[i] for i, n in enumerate(PARAM_NAMES)}
    )  # tracer-safe (no validation of traced values)
    run = _simulator(t_end, dt)
    traj = run(p, jnp.zeros(4), TrackInput(track, v_F))
    y = traj.y
    q = quality_parts(traj.t, y[:, _IDX["a_B"]], y[:, _IDX["F_zD"]], y[:, _IDX["x_S"]], p)
    ok = traj.fail_step < 0
    bad = jnp.asarray(jnp.inf)
    return (
        jnp.where(ok, q.comfort, bad),
        jnp.where(ok, q.safety, bad),
        jnp.where(ok, q.travel, bad),
    )


@functools.lru_cache(maxsize=8)
def criteria_function(t_end: float = 8.0, dt: float = 1e-3) -> Any:
    """Jitted ``f(p_vector (5,), vehicle, track, v_F) -> (comfort, safety, travel)``."""
    return jax.jit(functools.partial(_parts, t_end=t_end, dt=dt))


@functools.lru_cache(maxsize=8)
def _objective(linear: bool, t_end: float, dt: float) -> Any:
    scale = jnp.asarray(_SCALE)

    def expand(y: Any) -> Any:
        if linear:
            d = y[0] * scale[0]
            return jnp.stack([d, 0.0, d, 0.0, 0.0])
        return y * scale

    def f(y: Any, vehicle: Any, track: Any, v_F: Any, w_travel: Any, norm: Any) -> Any:
        c, s, x = _parts(expand(y), vehicle, track, v_F, t_end, dt)
        return (c + s + w_travel * x) / norm

    def forward(y: Any, *args: Any) -> tuple[Any, Any]:
        val, lin = jax.linearize(lambda yy: f(yy, *args), y)
        return val, jax.vmap(lin)(jnp.eye(y.shape[0]))

    return {
        "reverse": jax.jit(jax.value_and_grad(f)),
        "forward": jax.jit(forward),
        "value": jax.jit(f),
        "expand": expand,
    }


def default_bounds(linear: bool, p5_max: float = 0.99) -> list[tuple[float, float]]:
    """Bounds of ``p1 .. p5`` (linear: of ``d`` only) in physical units."""
    if linear:
        return [(1e2, 2e6)]
    return [(1e2, 2e6), (0.0, 50.0), (1e2, 2e6), (0.0, 50.0), (0.0, p5_max)]


def optimise(
    vehicle: QuarterCarParams,
    track: Any,
    *,
    criterion: str,
    linear: bool,
    start: Any,
    bounds: list[tuple[float, float]] | None = None,
    p5_max: float = 0.99,
    v_F: float = 20.0,
    t_end: float = 8.0,
    dt: float = 1e-3,
    method: str = "L-BFGS-B",
    gradient: str = "reverse",
    maxiter: int = 200,
    tol: float = 1e-10,
    strict: bool = True,
) -> OptimisationResult:
    """Optimise the characteristics of ``vehicle`` on ``track`` (one row of tables 5.3-5.6).

    Parameters
    ----------
    vehicle
        Quarter car (its ``p1 .. p5`` are ignored; the optimiser sets them).
    track
        A :class:`~vehdyn.road.base.Track` (e.g. :func:`~vehdyn.road.obstacle_track.notes_track`).
    criterion
        ``"G_K1"`` (5.34) or ``"G_K2"`` (5.35).
    linear
        ``True``: optimise ``d = p1 = p3`` only (``start`` is ``d`` [N s/m] or five values whose
        first is taken); ``False``: all five (``start``: five values ``p1 .. p5``).
    bounds
        Physical bounds per variable; default :func:`default_bounds`.  The start point must lie
        inside.
    v_F, t_end, dt
        Speed [m/s], end time and RK4 step [s].  ``dt = 1 ms`` resolves the wheel mode
        (10 Hz) with ``omega dt = 0.06``; the criteria agree with ``dt = 0.5 ms`` to 1e-7
        (linear) ... 1e-5 (kinked digressive damper) relative (tested), so the optimiser uses
        the cheaper step.
    method
        ``"L-BFGS-B"`` (gradient by automatic differentiation through the simulation) or a
        derivative-free SciPy method (``"Powell"``, ``"Nelder-Mead"``) for cross-checks.
    gradient
        ``"reverse"``: ``jax.value_and_grad`` (reverse mode through ``lax.scan``);
        ``"forward"``: ``jax.linearize`` with one tangent per variable (faster for five
        variables, same numbers).
    strict
        Raise :class:`OptimisationError` when the optimiser reports no convergence (otherwise
        log a warning and return the result with ``converged=False``).
    """
    from scipy.optimize import minimize

    if criterion not in CRITERIA:
        raise ParameterError(f"optimise.criterion = {criterion!r}: expected 'G_K1' or 'G_K2'")
    if bounds is None:
        bounds = default_bounds(linear, p5_max)
    x0 = np.atleast_1d(np.asarray(start, dtype=float))
    if linear:
        x0 = x0[:1]
    n = 1 if linear else 5
    if x0.size != n or len(bounds) != n:
        raise ParameterError(
            f"optimise.start has {x0.size} values and bounds {len(bounds)}, expected {n}"
        )
    names = ("d",) if linear else PARAM_NAMES
    for name, v, (lo, hi) in zip(names, x0, bounds, strict=True):
        if not (lo <= v <= hi):
            raise ParameterError(
                f"optimise.start.{name} = {v:.6g}: expected inside the bounds [{lo:g}, {hi:g}]"
            )
    scale = _SCALE[:n]
    y0 = x0 / scale
    ybounds = [(lo / s, hi / s) for (lo, hi), s in zip(bounds, scale, strict=True)]
    if gradient not in ("reverse", "forward"):
        raise ParameterError(
            f"optimise.gradient = {gradient!r}: expected 'reverse' (jax.grad) or 'forward'"
        )
    obj = _objective(linear, float(t_end), float(dt))
    vg, f, expand = obj[gradient], obj["value"], obj["expand"]
    w = jnp.asarray(CRITERIA[criterion])
    args0 = (vehicle, track, jnp.asarray(v_F), w)
    norm = float(f(jnp.asarray(y0), *args0, 1.0))
    if not np.isfinite(norm):
        raise OptimisationError(
            f"optimise: the start point {dict(zip(names, x0, strict=True))} gives a diverging "
            "simulation"
        )
    args = (*args0, jnp.asarray(norm))
    if method == "L-BFGS-B":

        def fun(y: np.ndarray) -> tuple[float, np.ndarray]:
            val, g = vg(jnp.asarray(y), *args)
            val = float(val)
            if not np.isfinite(val):
                return 1e6, np.zeros_like(y)
            return val, np.asarray(g, dtype=float)

        res = minimize(
            fun,
            y0,
            jac=True,
            method="L-BFGS-B",
            bounds=ybounds,
            options={"maxiter": maxiter, "ftol": tol, "gtol": 1e-8},
        )
    else:

        def fun0(y: np.ndarray) -> float:
            val = float(f(jnp.asarray(y), *args))
            return val if np.isfinite(val) else 1e6

        opts: dict[str, Any] = {"maxiter": maxiter, "xtol": 1e-8, "ftol": tol}
        if method == "Nelder-Mead":
            opts = {"maxiter": maxiter, "xatol": 1e-6, "fatol": tol}
        res = minimize(fun0, y0, method=method, bounds=ybounds, options=opts)
    converged = bool(res.success)
    msg = str(res.message)
    if not converged:
        text = (
            f"optimise({criterion}, {'linear' if linear else 'nonlinear'}, {method}): no "
            f"convergence after {res.nit} iterations ({msg}); last point "
            f"{np.asarray(res.x) * scale}"
        )
        if strict:
            raise OptimisationError(text)
        log.warning(text)
    p_opt = np.asarray(expand(jnp.asarray(res.x)))
    comfort, safety, travel = (
        float(v) for v in criteria_function(t_end, dt)(jnp.asarray(p_opt), vehicle, track, v_F)
    )
    value = comfort + safety + CRITERIA[criterion] * travel
    return OptimisationResult(
        p=dict(zip(PARAM_NAMES, (float(v) for v in p_opt), strict=True)),
        comfort=comfort,
        safety=safety,
        travel=travel,
        criterion=criterion,
        value=value,
        start_value=norm,
        n_iterations=int(res.nit),
        n_evaluations=int(res.nfev),
        converged=converged,
        message=msg,
        method=method,
    )


TABLES: dict[str, dict[str, Any]] = {
    "5.3": {"criterion": "G_K1", "linear": True, "p5_max": 0.99, "start_from": None},
    "5.4": {"criterion": "G_K1", "linear": False, "p5_max": 0.99, "start_from": "5.3"},
    "5.5": {"criterion": "G_K2", "linear": True, "p5_max": 0.99, "start_from": None},
    "5.6": {"criterion": "G_K2", "linear": False, "p5_max": 0.6, "start_from": "5.5"},
}
"""The four optimisation tables of section 5.3.5 (nonlinear ones start from the linear optimum).

``p5 <= 0.99`` stands for the notes' open bound ``p5 < 1`` of table 5.4 (the spring blocks at
``|x| = x_R / p5``)."""

LOADS = {"+": "loaded", "-": "unloaded"}


def notes_tables(
    tables: tuple[str, ...] = ("5.3", "5.4", "5.5", "5.6"),
    *,
    tracks: tuple[int, ...] = (1, 2, 3),
    loads: tuple[str, ...] = ("+", "-"),
    linear_start: float = 30_000.0,
    **kwargs: Any,
) -> dict[str, list[tuple[int, str, OptimisationResult]]]:
    """Run the optimisations of tables 5.3-5.6 on vehdyn's tracks 1-3 and the bus of table 5.2.

    Returns ``{table: [(track, load sign, result), ...]}`` in the row order of the notes.  A
    nonlinear table needs its linear table (run first when both are requested, otherwise
    computed).  ``kwargs`` go to :func:`optimise`.
    """
    from vehdyn.models.quarter_car import bus
    from vehdyn.road.obstacle_track import notes_track

    out: dict[str, list[tuple[int, str, OptimisationResult]]] = {}
    order: list[str] = sorted(
        set(tables) | {TABLES[t]["start_from"] for t in tables if TABLES[t]["start_from"]}
    )
    for name in order:
        spec = TABLES[name]
        rows = []
        for load in loads:
            for k in tracks:
                vehicle = bus(LOADS[load])
                if spec["start_from"] is None:
                    start: Any = linear_start
                else:
                    prev = next(
                        r for (kk, ll, r) in out[spec["start_from"]] if kk == k and ll == load
                    )
                    start = prev.row()
                res = optimise(
                    vehicle,
                    notes_track(k),
                    criterion=spec["criterion"],
                    linear=spec["linear"],
                    start=start,
                    p5_max=spec["p5_max"],
                    **kwargs,
                )
                log.info("table %s track %d load %s: %s", name, k, load, res.p)
                rows.append((k, load, res))
        rows.sort(key=lambda r: (r[1] != "+", r[0]))
        out[name] = rows
    return {t: out[t] for t in order if t in tables}
