"""Simulation: fixed-step integrators on ``jax.lax.scan``, batches, events and an adaptive reference.

``simulate`` runs one model, ``simulate_batch`` many variants at once (``jax.vmap`` or
``jax.lax.map``, chosen by :func:`batch_mode_for`), and
``make_simulator`` returns the underlying pure function for use inside ``jax.grad`` / ``jax.jit``
of the user's own code.  Time grid (:class:`~vehdyn.core.solvers.TimeGrid`):
``t_k = t0 + k dt``, ``k = 0 .. n_steps`` with ``n_steps = t_end / dt`` (must be an integer
within 1e-9 relative) and every ``save_every``-th sample stored.

Solvers (:mod:`vehdyn.core.solvers`): ``solver=RK4()`` (default), ``Euler()``,
``SemiImplicitEuler(stiff=(...))`` or ``Reference(method="DOP853" | "Radau", rtol=, atol=)``;
``method="rk4"`` etc. is the short form.  Events and stop conditions
(:mod:`vehdyn.core.events`): ``stop_when=StopWhen("v", below=0.1)`` or ``Event(fn, ...)``.

Step loop (the speed rule of docs/architecture.md): one ``scan`` over the saved blocks, each an
inner ``scan`` of ``save_every`` steps.  A model's derived parameters (``Model.prepare``,
:mod:`vehdyn.core.prepare`) are computed once per run inside the traced run (so gradients flow
through them), and the remaining parameter-only work of the right-hand side is evaluated once
before the loop (:mod:`vehdyn.core.hoist`).  Outputs are evaluated after the loop on the saved
samples only.

Divergence: after every saved block the state is checked for NaN/inf.  At the first non-finite
state the run is frozen at its last finite state and the step and offending states are recorded;
``simulate`` then reports them (``strict=True`` raises :class:`~vehdyn.SimulationError`).

Reference path (``solver=Reference()``): SciPy ``solve_ivp`` with DOP853 (or Radau with the exact
JAX Jacobian for stiff models), rtol 1e-10, atol 1e-12 by default, evaluated at the same saved
time grid.  It is for checking the fixed-step results, not for speed or gradients.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core import events as ev
from vehdyn.core.errors import SimulationError
from vehdyn.core.hoist import hoist_invariants
from vehdyn.core.inputs import InputSource, as_input_source
from vehdyn.core.model import Model
from vehdyn.core.prepare import prepare_params
from vehdyn.core.result import SimResult, mark_blowup
from vehdyn.core.solvers import (
    FixedStepSolver,
    Reference,
    Solver,
    TimeGrid,
    resolve_solver,
)

__all__ = [
    "Trajectory",
    "batch_mode_for",
    "make_simulator",
    "simulate",
    "simulate_batch",
    "time_grid",
]

REFERENCE_METHODS = {"reference": "DOP853", "reference_radau": "Radau"}


class Trajectory(NamedTuple):
    """Raw arrays of one run (a pytree; what :func:`make_simulator`'s function returns).

    ``fail_step`` is ``-1`` for a finite run; otherwise the last step of the saved block in
    which a state became non-finite (the run is frozen at that block's start, and ``fail_mask``
    marks the states non-finite at the block's end).  :func:`simulate` refines it to the exact
    step ``k`` whose state ``x_k`` is the first non-finite one, and the states that failed
    first.  ``t_event`` holds the first time of every event (NaN where it did not fire) and
    ``n_valid`` the number of saved samples up to a terminal event (all samples otherwise).
    """

    t: Any
    x: Any
    u: Any
    y: Any
    fail_step: Any
    fail_mask: Any
    t_event: Any = None
    n_valid: Any = None


def time_grid(t_end: float, dt: float, save_every: int = 1, t0: float = 0.0) -> tuple[int, int]:
    """Validate the grid and return ``(n_steps, n_saved_intervals)`` (see :class:`TimeGrid`)."""
    g = TimeGrid(t_end=t_end, dt=dt, save_every=save_every, t0=t0)
    return g.n_steps, g.n_saved - 1


def _loop_functions(
    model: Model, p: Any, source: InputSource, x0: Any, events: tuple[Any, ...]
) -> tuple[Callable[[Any, Any], Any], Callable[[Any, Any], Any] | None]:
    """``f(t, x)`` and the event vector ``g(t, x)`` with parameter-only work hoisted out."""
    leaves, tree = jax.tree_util.tree_flatten((p, source))

    def rhs(t: Any, x: Any, *lv: Any) -> Any:
        pp, ss = jax.tree_util.tree_unflatten(tree, lv)
        return model.rhs(t, x, ss(t), pp)

    t_ex = jnp.zeros((), dtype=jnp.float64)
    f = hoist_invariants(rhs, (t_ex, x0), leaves)
    if not events:
        return f, None

    def gvec(t: Any, x: Any, *lv: Any) -> Any:
        pp, ss = jax.tree_util.tree_unflatten(tree, lv)
        return ev.event_values(events, t, x, ss(t), pp)

    return f, hoist_invariants(gvec, (t_ex, x0), leaves)


def _as_grid(t_end: float, dt: float, save_every: int, t0: float) -> TimeGrid:
    if isinstance(t_end, TimeGrid):  # pragma: no cover - convenience
        return t_end
    return TimeGrid(t_end=t_end, dt=dt, save_every=save_every, t0=t0)


def make_simulator(
    model: Model,
    *,
    t_end: float,
    dt: float,
    method: str | None = None,
    solver: Solver | None = None,
    save_every: int = 1,
    t0: float = 0.0,
    stiff_states: tuple[str, ...] | None = None,
    stop_when: Any = None,
) -> Callable[[Any, Any, InputSource], Trajectory]:
    """Pure, jittable, differentiable simulation function ``run(params, x0, source)``.

    ``x0`` is the state vector ``(n_x,)``; ``source`` an :class:`~vehdyn.core.inputs.InputSource`
    (see :func:`~vehdyn.core.inputs.as_input_source`).  ``solver`` (or the short form ``method``
    with ``stiff_states``) must be a fixed-step solver; ``stop_when`` takes events
    (:mod:`vehdyn.core.events`).
    """
    grid = TimeGrid(t_end=t_end, dt=dt, save_every=save_every, t0=t0)
    sol = resolve_solver(method, solver, stiff_states=stiff_states)
    if not isinstance(sol, FixedStepSolver):
        raise SimulationError(
            f"make_simulator: solver {sol!r} is not a fixed-step solver; use simulate() for the "
            "reference path"
        )
    return _make_run(model, grid, sol, ev.as_events(model, stop_when))


def _make_run(
    model: Model, grid: TimeGrid, solver: FixedStepSolver, events: tuple[Any, ...]
) -> Callable[[Any, Any, InputSource], Trajectory]:
    stepper = solver.stepper(model)
    dt, t0, se = grid.dt, grid.t0, grid.save_every
    n_save = grid.n_saved - 1
    n_ev = len(events)
    terminal = np.array([e.terminal for e in events], dtype=bool)
    at_start = np.array([e.at_start for e in events], dtype=bool)

    def run(p: Any, x0: Any, source: InputSource) -> Trajectory:
        x0 = jnp.asarray(x0, dtype=jnp.float64)
        p = prepare_params(model, p)  # derived parameters: once per run, before the loop
        f, g = _loop_functions(model, p, source, x0, events)

        def one_step(carry: tuple, _: Any) -> tuple[tuple, None]:
            x, k = carry
            return (stepper(f, t0 + k * dt, x, dt), k + 1), None

        def one_step_events(carry: tuple, _: Any) -> tuple[tuple, None]:
            x, k, gp, hit, xa, xb, stopped = carry
            t = t0 + k * dt
            x_new = stepper(f, t, x, dt)
            g_new = g(t0 + (k + 1) * dt, x_new)  # type: ignore[misc]
            c = ev.crossed(events, gp, g_new) & (hit < 0) & ~stopped
            hit = jnp.where(c, k, hit)
            xa = jnp.where(c[:, None], x, xa)
            xb = jnp.where(c[:, None], x_new, xb)
            x_next = jnp.where(stopped, x, x_new)
            gp = jnp.where(stopped, gp, g_new)
            stopped = stopped | jnp.any(c & terminal)
            return (x_next, k + 1, gp, hit, xa, xb, stopped), None

        def block(carry: tuple, _: Any) -> tuple[tuple, Any]:
            # the finiteness check runs once per saved block, not per step (measured ~10 % of
            # a small model's step time); simulate() refines a failure to the exact step
            inner, fail_step, fail_mask = carry
            if n_ev:
                inner_end, _ = jax.lax.scan(one_step_events, inner, None, length=se)
            else:
                inner_end, _ = jax.lax.scan(one_step, inner, None, length=se)
            x, x_end, k_end = inner[0], inner_end[0], inner_end[1]
            finite = jnp.isfinite(x_end)
            newly_failed = (fail_step < 0) & ~jnp.all(finite)
            fail_step = jnp.where(newly_failed, k_end, fail_step)
            fail_mask = jnp.where(newly_failed, ~finite, fail_mask)
            x_next = jnp.where(fail_step >= 0, x, x_end)
            return ((x_next, *inner_end[1:]), fail_step, fail_mask), x_next

        k0 = jnp.asarray(0)
        if n_ev:
            g0 = g(jnp.asarray(t0, dtype=jnp.float64), x0)  # type: ignore[misc]
            start_hit = jnp.asarray(at_start) & (g0 <= 0)
            stopped0 = jnp.any(start_hit & terminal)
            zx = jnp.zeros((n_ev, x0.shape[0]), dtype=x0.dtype)
            hit0 = jnp.full((n_ev,), -1)
            inner0: tuple = (x0, k0, g0, hit0, zx, zx, stopped0)
        else:
            inner0 = (x0, k0)
        carry0 = (inner0, jnp.asarray(-1), jnp.zeros(x0.shape, dtype=bool))
        carry, xs = jax.lax.scan(block, carry0, None, length=n_save)
        x_all = jnp.concatenate([x0[None, :], xs], axis=0)
        t_all = t0 + jnp.arange(n_save + 1) * (se * dt)
        n_valid = jnp.asarray(n_save + 1)
        t_event = jnp.zeros((0,))
        if n_ev:
            _, _, _, hit, xa, xb, _ = carry[0]
            t_event, x_event = _locate_events(events, f, g, hit, xa, xb, t0, dt)  # type: ignore[arg-type]
            t_event = jnp.where(start_hit, t0, t_event)
            x_event = jnp.where(start_hit[:, None], x0, x_event)
            t_term = jnp.where(jnp.asarray(terminal), t_event, jnp.inf)
            t_term = jnp.where(jnp.isnan(t_term), jnp.inf, t_term)
            i_stop = jnp.argmin(t_term)
            t_stop = t_term[i_stop]
            after = t_all > t_stop
            x_all = jnp.where(after[:, None], x_event[i_stop], x_all)
            n_valid = jnp.sum(~after)
        u_all = jax.vmap(source)(t_all)
        u_all = jnp.reshape(u_all, (n_save + 1, -1))
        y_all = jax.vmap(lambda t, x, u: model.evaluate_outputs(t, x, u, p))(t_all, x_all, u_all)
        return Trajectory(t_all, x_all, u_all, y_all, carry[1], carry[2], t_event, n_valid)

    return run


def _locate_events(
    events: tuple[Any, ...],
    f: Callable[[Any, Any], Any],
    g: Callable[[Any, Any], Any],
    hit: Any,
    xa: Any,
    xb: Any,
    t0: float,
    dt: float,
) -> tuple[Any, Any]:
    """Event times and states inside the steps where they fired (NaN where they did not)."""
    ts, xsv = [], []
    for i in range(len(events)):
        t_a = t0 + hit[i] * dt
        f_a, f_b = f(t_a, xa[i]), f(t_a + dt, xb[i])

        def g_i(t: Any, x: Any, i: int = i) -> Any:
            return g(t, x)[i]

        t_i, x_i = ev.locate(g_i, t_a, dt, xa[i], xb[i], f_a, f_b)
        fired = hit[i] >= 0
        ts.append(jnp.where(fired, t_i, jnp.nan))
        xsv.append(x_i)
    return jnp.stack(ts), jnp.stack(xsv)


@functools.lru_cache(maxsize=64)
def _block_steps(model: Model, solver: FixedStepSolver, grid: TimeGrid) -> Callable[..., Any]:
    """Jitted ``(p, x, k0, source) -> states after each of save_every steps`` (refinement)."""
    stepper = solver.stepper(model)
    dt, t0, n = grid.dt, grid.t0, grid.save_every

    def run(p: Any, x: Any, k0: Any, source: InputSource) -> Any:
        p = prepare_params(model, p)

        def f(t: Any, y: Any) -> Any:
            return model.rhs(t, y, source(t), p)

        def one(carry: tuple, _: Any) -> tuple[tuple, Any]:
            y, k = carry
            y_new = stepper(f, t0 + k * dt, y, dt)
            return (y_new, k + 1), y_new

        return jax.lax.scan(one, (x, k0), None, length=n)[1]

    return jax.jit(run)


def _refine_failures(
    model: Model,
    traj: Trajectory,
    params: Any,
    source: InputSource,
    *,
    solver: FixedStepSolver,
    grid: TimeGrid,
    axes: tuple[int | None, int | None, int | None] | None,
) -> Trajectory:
    """Replace block-level failure records by the exact step and first offending states."""
    save_every = grid.save_every
    fail = np.array(traj.fail_step, copy=True)
    if save_every == 1 or not np.any(fail >= 0):
        return traj
    mask = np.array(traj.fail_mask, copy=True)
    steps = _block_steps(model, solver, grid)
    flat_fail = fail.reshape(-1)
    flat_mask = mask.reshape(flat_fail.size, -1)
    x_all = np.asarray(traj.x).reshape(flat_fail.size, *np.shape(traj.x)[-2:])
    for i in np.flatnonzero(flat_fail >= 0):
        k0 = int(flat_fail[i]) - save_every  # start of the failing block

        def pick(tree: Any, axis: int | None, i: int = int(i)) -> Any:
            return tree if axis is None else jax.tree_util.tree_map(lambda a: a[i], tree)

        p_i = pick(params, axes[0] if axes else None)
        s_i = pick(source, axes[2] if axes else None)
        xs = np.asarray(steps(p_i, x_all[i, k0 // save_every], k0, s_i))
        bad_rows = np.flatnonzero(~np.all(np.isfinite(xs), axis=1))
        if bad_rows.size:  # always true for a reproducible failure
            j = int(bad_rows[0])
            flat_fail[i] = k0 + j + 1
            flat_mask[i] = ~np.isfinite(xs[j])
    return traj._replace(
        fail_step=flat_fail.reshape(fail.shape), fail_mask=flat_mask.reshape(mask.shape)
    )


BATCH_MODES = ("auto", "vmap", "map")
MAP_MIN_STATES = 16
"""``batch_mode="auto"`` on the CPU runs the variants one after the other (``lax.map``) from
this many states on, else side by side (``jax.vmap``); see :func:`batch_mode_for`."""


def batch_mode_for(model: Model, batch_mode: str = "auto") -> str:
    """The batch mode ``simulate_batch`` uses for ``model``: ``"vmap"`` or ``"map"``.

    ``"auto"`` (measured on the 2-core CPU machine under load, docs/benchmarks.md, "Batch
    mode"): on the CPU a single run's step loop is one kernel (hoisted below XLA's loop-size
    threshold, :mod:`vehdyn._xla`); a vmapped batch's loop grows with the batch and runs one
    kernel per fusion over the batch axis.  Per vehicle-step, vmap was 2.6x faster than map for
    the 4-state single-track model, map 1.6x faster for the pitch plane (16 and 23 states) and
    3.7x for the 3-D vehicle (37 states), and compiled faster.  ``MAP_MIN_STATES`` is the
    smallest measured size at which map won.  On an accelerator the batch is always vmapped
    (wide kernels are what it is for).
    """
    if batch_mode not in BATCH_MODES:
        raise SimulationError(
            f"simulate_batch: batch_mode = {batch_mode!r}, expected one of {', '.join(BATCH_MODES)}"
        )
    if batch_mode != "auto":
        return batch_mode
    if jax.default_backend() == "cpu" and model.n_states >= MAP_MIN_STATES:
        return "map"
    return "vmap"


def _map_over(run: Callable[..., Trajectory], axes: tuple[int | None, ...]) -> Callable[..., Any]:
    """``run`` over the leading axis of the arguments marked in ``axes``, one after the other
    (``lax.map``: each variant's loop is the single run's loop); results stacked like vmap's."""

    def mapped(*args: Any) -> Any:
        batched = tuple(a for a, ax in zip(args, axes, strict=True) if ax is not None)

        def one(b: tuple[Any, ...]) -> Any:
            it = iter(b)
            return run(
                *(next(it) if ax is not None else a for a, ax in zip(args, axes, strict=True))
            )

        return jax.lax.map(one, batched)

    return mapped


@functools.lru_cache(maxsize=256)
def _compiled(
    model: Model,
    grid: TimeGrid,
    solver: FixedStepSolver,
    axes: tuple[int | None, int | None, int | None] | None,
    stop_when: tuple[Any, ...],
    mode: str = "vmap",
) -> Callable[..., Trajectory]:
    run = _make_run(model, grid, solver, ev.as_events(model, stop_when or None))
    if axes is not None:
        run = _map_over(run, axes) if mode == "map" else jax.vmap(run, in_axes=axes)
    return jax.jit(run)


def _is_traced(*trees: Any) -> bool:
    return any(
        isinstance(leaf, jax.core.Tracer)
        for tree in trees
        for leaf in jax.tree_util.tree_leaves(tree)
    )


def _wrap(
    model: Model,
    traj: Trajectory,
    grid: TimeGrid,
    solver: Solver,
    events: tuple[Any, ...] = (),
    reason: str = "",
) -> SimResult:
    n_saved = np.shape(traj.t)[-1]
    n_valid = traj.n_valid if traj.n_valid is not None else np.asarray(n_saved)
    t_event = traj.t_event if traj.t_event is not None else np.zeros((0,))
    return SimResult(
        t=traj.t if traj.t.ndim == 1 else traj.t[0],
        x=traj.x,
        u=traj.u,
        y=traj.y,
        fail_step=traj.fail_step,
        fail_mask=traj.fail_mask,
        model_name=model.name,
        states=model.states,
        inputs=model.inputs,
        outputs=model.output_layout,
        dt=grid.dt,
        method=solver.name,
        save_every=grid.save_every,
        t_event=t_event,
        n_valid=n_valid,
        event_names=tuple(e.name for e in events),
        event_terminal=tuple(e.terminal for e in events),
        reason=reason,
    )


def _finish(result: SimResult, strict: bool, check: Any = None) -> SimResult:
    if _is_traced(result.x):
        return result
    result = jax.tree_util.tree_map(np.asarray, result)
    result = mark_blowup(result)  # states/outputs beyond BLOWUP_BOUND, NaN outputs (result.py)
    if strict:
        if check is not None:  # the model's own check first: it names the cause of a failure
            check(result)
        result.raise_if_failed()
    return result


def _stop_key(stop_when: Any) -> tuple[Any, ...]:
    if stop_when is None:
        return ()
    if isinstance(stop_when, ev.Event | ev.StopWhen):
        return (stop_when,)
    try:
        return tuple(stop_when)
    except TypeError:
        raise SimulationError(
            f"stop_when = {stop_when!r}: expected StopWhen(...)/Event(...) or a sequence of them"
        ) from None


def _check_shapes(model: Model, params: Any, x0v: Any, source: InputSource, t0: float) -> None:
    """Set-up check (``jax.eval_shape``, nothing is computed): input and rhs shapes."""
    t = jax.ShapeDtypeStruct((), jnp.float64)
    x = jax.ShapeDtypeStruct((model.n_states,), jnp.float64)
    try:
        u = jax.eval_shape(source, t)
    except SimulationError:
        raise
    except Exception as exc:
        raise SimulationError(
            f"model {model.name!r}: evaluating the inputs failed: {type(exc).__name__}: "
            f"{str(exc).splitlines()[0] if str(exc) else ''}"
        ) from None
    n_u = len(model.inputs)
    if int(np.prod(u.shape)) != n_u:
        raise SimulationError(
            f"model {model.name!r}: the inputs give shape {tuple(u.shape)}, expected ({n_u},) "
            f"for {', '.join(model.inputs.names) or 'no inputs'}"
        )
    uu = jax.ShapeDtypeStruct((n_u,), jnp.float64)
    dx = jax.eval_shape(
        lambda t, x, u, p: model.rhs(t, x, u, prepare_params(model, p)), t, x, uu, params
    )
    shape = getattr(dx, "shape", None)
    if shape != (model.n_states,):
        raise SimulationError(
            f"model {model.name!r}: rhs returned shape {shape}, expected ({model.n_states},) "
            f"for states {', '.join(model.states.names)}"
        )


def _setup_checks(model: Model, params: Any, x0v: Any, source: InputSource, t0: float) -> None:
    """Run :func:`_check_shapes` once per (model, input structure, parameter structure)."""
    if _is_traced(params, x0v, source):
        return
    leaves, tree = jax.tree_util.tree_flatten((params, source))
    key = (model, tree, tuple(np.shape(leaf) for leaf in leaves))
    if key in _SHAPES_OK:
        return
    _check_shapes(model, params, x0v, source, t0)
    if len(_SHAPES_OK) > 1024:
        _SHAPES_OK.clear()
    _SHAPES_OK.add(key)


_SHAPES_OK: set[Any] = set()


def _run_fixed_step(
    model: Model,
    params: Any,
    x0v: Any,
    source: InputSource,
    grid: TimeGrid,
    solver: FixedStepSolver,
    axes: tuple[int | None, int | None, int | None] | None,
    strict: bool,
    stop_key: tuple[Any, ...],
    check: Any = None,
    mode: str = "vmap",
) -> SimResult:
    """Compiled run (batched over ``axes`` by ``mode``), exact failure refinement, wrapping."""
    try:
        run = _compiled(model, grid, solver, axes, stop_key, mode)
    except TypeError as exc:  # unhashable event objects
        raise SimulationError(f"stop_when: {exc}") from None
    traj = run(params, x0v, source)
    if not _is_traced(traj.x):
        traj = _refine_failures(model, traj, params, source, solver=solver, grid=grid, axes=axes)
    events = ev.as_events(model, stop_key or None)
    return _finish(_wrap(model, traj, grid, solver, events), strict, check)


def simulate(
    model: Model,
    params: Any,
    x0: Any,
    inputs: Any = None,
    *,
    t_end: float,
    dt: float,
    solver: Solver | None = None,
    method: str | None = None,
    save_every: int = 1,
    t0: float = 0.0,
    strict: bool = False,
    stop_when: Any = None,
    rtol: float | None = None,
    atol: float | None = None,
    stiff_states: tuple[str, ...] | list[str] | None = None,
) -> SimResult:
    """Simulate ``model`` from ``x0`` over ``[t0, t_end]`` with fixed step ``dt`` [s].

    Parameters
    ----------
    model
        The :class:`~vehdyn.Model`.
    params
        Parameter set of type ``model.params_type``.
    x0
        Initial state: mapping ``{state name: value}`` or array ``(n_x,)``.
    inputs
        Input specification, see :func:`~vehdyn.core.inputs.as_input_source`.
    t_end, dt
        End time and step [s]; ``(t_end - t0) / dt`` must be whole (see
        :class:`~vehdyn.core.solvers.TimeGrid`).
    solver
        ``RK4()`` (default), ``Euler()``, ``SemiImplicitEuler(stiff=(...))`` or
        ``Reference(method="DOP853" | "Radau", rtol=, atol=)``.
    method
        Short form of ``solver``: ``"rk4"``, ``"semi_implicit_euler"``, ``"euler"``,
        ``"reference"`` (DOP853) or ``"reference_radau"``; with ``rtol``/``atol`` (reference
        only) and ``stiff_states`` (semi-implicit Euler only).  Options a solver does not use are
        refused.
    save_every
        Store every k-th step (must divide the number of steps).
    strict
        Raise :class:`~vehdyn.SimulationError` when the run fails (non-finite states, failed
        reference solve) instead of returning a result with ``success == False``; a model's
        own post-run check (:attr:`Model.result_check`, e.g. the vehicle's kinematics range)
        runs first.
    stop_when
        One event or a sequence (:class:`~vehdyn.StopWhen`, :class:`~vehdyn.Event`); see
        :mod:`vehdyn.core.events`.  The result's ``status``, ``message``, ``t_event`` and
        ``n_valid`` report them.

    Notes
    -----
    Works under ``jax.grad``/``jax.jit`` of the caller (then nothing is checked eagerly).
    """
    model.check_params(params)
    sol = resolve_solver(method, solver, rtol=rtol, atol=atol, stiff_states=stiff_states)
    grid = TimeGrid(t_end=t_end, dt=dt, save_every=save_every, t0=t0)
    stop_key = _stop_key(stop_when)
    x0v = _state_vector(model, x0)
    source = as_input_source(model.inputs, inputs)
    check = (
        functools.partial(model.result_check, params) if model.result_check is not None else None
    )
    if isinstance(sol, Reference):
        if np.ndim(x0v) != 1:
            raise SimulationError(
                f"x0 has shape {np.shape(x0v)}: the reference path runs one initial state; "
                "loop over simulate() calls for several"
            )
        events = ev.as_events(model, stop_key or None)
        _setup_checks(model, params, x0v, source, grid.t0)
        traj, reason = _reference(model, params, x0v, source, grid, sol, events)
        return _finish(_wrap(model, traj, grid, sol, events, reason), strict, check)
    if np.ndim(x0v) != 1:
        raise SimulationError(
            f"x0 has shape {np.shape(x0v)}; for several initial states use "
            "simulate_batch(batch_x0=True)"
        )
    assert isinstance(sol, FixedStepSolver)
    sol.stepper(model)  # validates model-dependent options (stiff state names)
    _setup_checks(model, params, x0v, source, grid.t0)
    return _run_fixed_step(model, params, x0v, source, grid, sol, None, strict, stop_key, check)


def _state_vector(model: Model, x0: Any) -> Any:
    if _is_traced(x0):
        return jnp.asarray(x0) if not isinstance(x0, dict) else model.states.pack(x0)
    if isinstance(x0, np.ndarray) and x0.dtype == np.float64:
        if x0.ndim == 0 or x0.shape[-1] != model.n_states:
            return model.state_vector(x0)  # its error message
        model.check_finite_x0(x0)
        return x0  # no device transfer here: the compiled call takes NumPy arrays directly
    x0v = model.state_vector(x0)
    if not _is_traced(x0v):
        model.check_finite_x0(x0v)
    return x0v


def _batch_size(name: str, tree: Any) -> int:
    sizes = {
        np.shape(leaf)[0] if np.ndim(leaf) else None for leaf in jax.tree_util.tree_leaves(tree)
    }
    if not sizes or None in sizes or len(sizes) != 1:
        raise SimulationError(
            f"simulate_batch: {name} is marked as batched but its leaves do not share a leading "
            f"batch axis (leading sizes {sorted(s for s in sizes if s is not None)})"
        )
    return int(sizes.pop())  # type: ignore[arg-type]


def simulate_batch(
    model: Model,
    params: Any,
    x0: Any,
    inputs: Any = None,
    *,
    t_end: float,
    dt: float,
    solver: Solver | None = None,
    method: str | None = None,
    save_every: int = 1,
    t0: float = 0.0,
    batch_params: bool = False,
    batch_x0: bool = False,
    batch_inputs: bool = False,
    strict: bool = False,
    stop_when: Any = None,
    stiff_states: tuple[str, ...] | list[str] | None = None,
    batch_mode: str = "auto",
) -> SimResult:
    """Simulate many variants in one compiled call.

    Mark which arguments carry a leading batch axis with ``batch_params`` (e.g. from
    :func:`~vehdyn.stack_params` or a field set to an array), ``batch_x0`` (``x0`` of shape
    ``(n_batch, n_x)``) and ``batch_inputs`` (tables/steps whose leaves have a leading batch axis).
    Unmarked arguments are shared by all variants.  Result arrays have shape
    ``(n_batch, n_t, n_channels)``; events are located per variant (``t_event`` is
    ``(n_batch, n_events)``, ``n_valid`` and ``status`` ``(n_batch,)``).

    ``batch_mode``: ``"vmap"`` runs the variants side by side (``jax.vmap``), ``"map"`` one
    after the other in one compiled loop (``jax.lax.map``), ``"auto"`` (default) chooses by
    backend and model size (:func:`batch_mode_for`: on the CPU ``"map"`` from
    ``MAP_MIN_STATES`` = 16 states on).  Both give the same results (up to XLA's rounding
    choices in the two programs).
    """
    mode = batch_mode_for(model, batch_mode)
    if not (batch_params or batch_x0 or batch_inputs):
        raise SimulationError(
            "simulate_batch: expected at least one of batch_params, batch_x0, batch_inputs = True"
        )
    sol = resolve_solver(method, solver, stiff_states=stiff_states)
    if isinstance(sol, Reference):
        raise SimulationError(
            f"simulate_batch: solver {sol.name!r} (the adaptive reference) is not batched; "
            "use simulate() per variant"
        )
    assert isinstance(sol, FixedStepSolver)
    grid = TimeGrid(t_end=t_end, dt=dt, save_every=save_every, t0=t0)
    stop_key = _stop_key(stop_when)
    model.check_params(params)
    x0v = _state_vector(model, x0)
    source = as_input_source(model.inputs, inputs)
    sizes = {}
    if batch_params:
        sizes["params"] = _batch_size("params", params)
    if batch_x0:
        if np.ndim(x0v) != 2:
            raise SimulationError(
                f"simulate_batch: x0 has shape {np.shape(x0v)}, expected (n_batch, n_x)"
            )
        sizes["x0"] = np.shape(x0v)[0]
    elif np.ndim(x0v) != 1:
        raise SimulationError(f"simulate_batch: x0 has shape {np.shape(x0v)} but batch_x0 is False")
    if batch_inputs:
        sizes["inputs"] = _batch_size("inputs", source)
    if len(set(sizes.values())) != 1:
        raise SimulationError(f"simulate_batch: batch sizes differ: {sizes}")
    axes = (0 if batch_params else None, 0 if batch_x0 else None, 0 if batch_inputs else None)
    sol.stepper(model)
    return _run_fixed_step(model, params, x0v, source, grid, sol, axes, strict, stop_key, mode=mode)


def _reference(
    model: Model,
    p: Any,
    x0: Any,
    source: InputSource,
    grid: TimeGrid,
    solver: Reference,
    events: tuple[Any, ...],
) -> tuple[Trajectory, str]:
    """SciPy ``solve_ivp`` on the saved grid; returns the trajectory and the failure reason."""
    from scipy.integrate import solve_ivp

    t0, t_end = grid.t0, grid.t_end
    t_eval = grid.times()
    t_eval[-1] = min(t_eval[-1], t_end)
    n_t, n_x = t_eval.size, model.n_states
    p = jax.jit(functools.partial(prepare_params, model))(p) if model.prepare else p
    f = jax.jit(lambda t, x: model.rhs(t, x, source(t), p))
    jac = jax.jit(jax.jacfwd(lambda t, x: model.rhs(t, x, source(t), p), argnums=1))
    kwargs: dict[str, Any] = {}
    if solver.method == "Radau":
        kwargs["jac"] = lambda t, x: np.asarray(jac(t, x))
    x0n = np.asarray(x0, dtype=float)
    t_event = np.full(len(events), np.nan)
    start = np.zeros(len(events), bool)
    if events:
        gv = jax.jit(lambda t, x: ev.event_values(events, t, x, source(t), p))
        g0 = np.asarray(gv(t0, x0n))
        start = np.array([e.at_start for e in events]) & (g0 <= 0)
        t_event[start] = t0

        def make(i: int, e: Any) -> Callable[[float, Any], float]:
            def fn(t: float, x: Any) -> float:
                return float(gv(t, x)[i])

            fn.terminal = e.terminal  # type: ignore[attr-defined]
            fn.direction = float(e.direction)  # type: ignore[attr-defined]
            return fn

        kwargs["events"] = [make(i, e) for i, e in enumerate(events)]
    stop_at_start = bool(np.any(start & np.array([e.terminal for e in events], bool)))
    if stop_at_start:
        sol = None
        xs = np.repeat(x0n[None, :], n_t, axis=0)
        n_valid = 1
    else:
        sol = solve_ivp(
            lambda t, x: np.asarray(f(t, x)),
            (t0, float(t_eval[-1])),
            x0n,
            method=solver.method,
            t_eval=t_eval,
            rtol=solver.rtol,
            atol=solver.atol,
            **kwargs,
        )
        k = sol.t.size
        xs = sol.y.T
        n_valid = n_t
        if events:
            for i, te in enumerate(sol.t_events):
                if te.size and np.isnan(t_event[i]):
                    t_event[i] = te[0]
        if sol.status == 1:  # a terminal event: hold the state at the event time
            i_stop = int(np.nanargmin(np.where([e.terminal for e in events], t_event, np.nan)))
            x_hold = sol.y_events[i_stop][0]
            xs = np.vstack([xs, np.repeat(x_hold[None, :], n_t - k, axis=0)])
            n_valid = k
        elif k < n_t:
            last = xs[-1:] if k else x0n[None, :]
            xs = np.vstack([xs, np.repeat(last, n_t - k, axis=0)])
    fail_step, fail_mask, reason = -1, np.zeros(n_x, bool), ""
    if sol is not None and sol.status == -1:
        t_fail = float(sol.t[-1]) if sol.t.size else t0
        finite = np.isfinite(xs[max(sol.t.size - 1, 0)])
        fail_step = max(1, round((t_fail - t0) / grid.dt))
        fail_mask = ~finite
        what = (
            f"non-finite states {', '.join(n for n, b in zip(model.states.flat_names, fail_mask, strict=False) if b)}"
            if fail_mask.any()
            else "states finite"
        )
        reason = (
            f"reference solver ({solver.method}) failed after t = {t_fail:.6g} s ({what}): "
            f"{sol.message}"
        )
    t_all = jnp.asarray(t_eval)
    u_all = jnp.reshape(jax.vmap(source)(t_all), (n_t, -1))
    y_all = jax.vmap(lambda t, x, u: model.evaluate_outputs(t, x, u, p))(
        t_all, jnp.asarray(xs), u_all
    )
    traj = Trajectory(
        t_all,
        jnp.asarray(xs),
        u_all,
        y_all,
        np.asarray(fail_step),
        fail_mask,
        jnp.asarray(t_event),
        np.asarray(n_valid),
    )
    return traj, reason
