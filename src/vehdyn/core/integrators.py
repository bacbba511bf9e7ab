"""Fixed-step one-step methods for ``dx/dt = f(t, x)``.

Each stepper maps ``(f, t, x, h) -> x_next`` and is pure JAX; :mod:`vehdyn.core.simulate` runs them
inside ``jax.lax.scan``.

* ``"rk4"`` -- classical explicit Runge-Kutta, order 4 (from ``ROLL_MIN_STATES`` states on its
  four stages run as a loop over one copy of the right-hand side, :func:`rk4_step_rolled`).
* ``"euler"`` -- explicit Euler, order 1 (for tests and teaching).
* ``"semi_implicit_euler"`` -- linearly implicit (Rosenbrock-Euler) method, order 1:
  ``x_next = x + h (I - h J)^-1 f(t, x)`` with the Jacobian ``J = df/dx`` from ``jax.jacfwd``.
  It is L-stable for linear problems, so stiff parts (tire deflection states, stiff springs)
  stay stable at steps far above their time constants.  Costs one Jacobian and one LU solve per
  step: worth it from a few tens of states up only if the model is stiff.  The solve is an
  unrolled Gaussian elimination with partial pivoting (:func:`solve_lu_small`), not LAPACK, so
  the step loop stays free of custom calls (the speed rule of docs/architecture.md).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp

__all__ = [
    "STEPPERS",
    "euler_step",
    "rk4_step",
    "rk4_step_rolled",
    "semi_implicit_euler_step",
    "solve_lu_small",
]

F = Callable[[Any, Any], Any]


def rk4_step(f: F, t: Any, x: Any, h: Any) -> Any:
    """Classical Runge-Kutta step (order 4)."""
    k1 = f(t, x)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2)
    k4 = f(t + h, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


ROLL_MIN_STATES = 24
"""From this many states :class:`~vehdyn.core.solvers.RK4` uses :func:`rk4_step_rolled`."""

_RK4_C = (0.0, 0.5, 0.5, 1.0)


def rk4_step_rolled(f: F, t: Any, x: Any, h: Any) -> Any:
    """:func:`rk4_step` with its four stages as one loop (``lax.scan``) over one copy of ``f``.

    The stage arguments (``x + (c_i h) k_{i-1}``, ``t + c_i h`` with ``c = 0, 1/2, 1/2, 1``)
    and the final combination are the same operations in the same order as in
    :func:`rk4_step`, so the results agree to XLA's rounding choices in the two programs.  The
    compiled program holds one right-hand side instead of four: for the 3-D vehicle it halves
    XLA's compile time at the same run time (docs/benchmarks.md).
    """
    c = jnp.asarray(_RK4_C, dtype=jnp.result_type(x))

    def stage(k: Any, ci: Any) -> tuple[Any, Any]:
        ch = ci * h
        k_new = f(t + ch, x + ch * k)
        return k_new, k_new

    _, ks = jax.lax.scan(stage, jnp.zeros_like(x), c)
    return x + (h / 6.0) * (ks[0] + 2.0 * ks[1] + 2.0 * ks[2] + ks[3])


def euler_step(f: F, t: Any, x: Any, h: Any) -> Any:
    """Explicit Euler step (order 1)."""
    return x + h * f(t, x)


UNROLL_MAX = 24
"""Largest system :func:`solve_lu_small` unrolls; larger ones use LAPACK (``jnp.linalg.solve``)."""


def solve_lu_small(a: Any, b: Any) -> Any:
    """Solve ``a x = b`` (``a`` (n, n), ``b`` (n,)) by Gaussian elimination with partial pivoting.

    Unrolled over the static size ``n`` at trace time: ``~n^3/3`` multiply-adds in plain XLA
    operations, no LAPACK custom call, so a step loop that calls it stays one compiled kernel.
    Sizes above :data:`UNROLL_MAX` fall back to ``jnp.linalg.solve`` (compile time grows as n^2).
    """
    n = a.shape[0]
    if n > UNROLL_MAX:
        return jnp.linalg.solve(a, b)
    m = jnp.concatenate([a, b[:, None]], axis=1)
    for k in range(n - 1):
        p = k + jnp.argmax(jnp.abs(m[k:, k]))
        row_k, row_p = m[k], m[p]
        m = m.at[p].set(row_k).at[k].set(row_p)
        factors = m[k + 1 :, k] / m[k, k]
        m = m.at[k + 1 :].add(-factors[:, None] * m[k][None, :])
    x: list[Any] = [None] * n
    for i in reversed(range(n)):
        s = m[i, n]
        for j in range(i + 1, n):
            s = s - m[i, j] * x[j]
        x[i] = s / m[i, i]
    return jnp.stack(x)


def semi_implicit_euler_step(
    f: F, t: Any, x: Any, h: Any, stiff: tuple[int, ...] | None = None
) -> Any:
    """Linearly implicit Euler step (order 1, L-stable on linear problems).

    Parameters
    ----------
    stiff
        Indices of the states treated implicitly (``None``: all).  The others take an explicit
        Euler step; only the Jacobian block ``d f_stiff / d x_stiff`` is formed (one forward-mode
        derivative per stiff state), which keeps large models with a few stiff states cheap.
    """
    fx = f(t, x)
    if stiff is None:
        jac = jax.jacfwd(lambda y: f(t, y))(x)
        lhs = jnp.eye(x.shape[0], dtype=x.dtype) - h * jac
        return x + solve_lu_small(lhs, h * fx)
    idx = jnp.asarray(stiff)
    basis = (
        jnp.zeros((len(stiff), x.shape[0]), dtype=x.dtype).at[jnp.arange(len(stiff)), idx].set(1.0)
    )
    cols = jax.vmap(lambda e: jax.jvp(lambda y: f(t, y), (x,), (e,))[1])(basis)  # (n_s, n)
    jac_ss = cols[:, idx].T  # d f_s / d x_s
    lhs = jnp.eye(len(stiff), dtype=x.dtype) - h * jac_ss
    dx = h * fx
    return (x + dx).at[idx].set(x[idx] + solve_lu_small(lhs, dx[idx]))


STEPPERS: dict[str, tuple[Callable[[F, Any, Any, Any], Any], int]] = {
    "rk4": (rk4_step, 4),
    "euler": (euler_step, 1),
    "semi_implicit_euler": (semi_implicit_euler_step, 1),
}
"""Name -> (stepper, order of accuracy)."""
