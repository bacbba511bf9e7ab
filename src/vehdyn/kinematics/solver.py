"""Loop-closure solver: Newton's method in JAX, differentiable by implicit differentiation.

A suspension is a :class:`Mechanism`: the wheel carrier (or the axle body of a solid axle) is a
rigid body with the pose ``q = [r, θ]`` -- the displacement ``r`` [m] of its reference point
``C0`` and the rotation vector ``θ`` [rad] relative to the design position, so that a carrier
point designed at ``X0`` is at

    X(q) = C0 + r + R(θ) (X0 - C0),        R(θ) from Rodrigues' formula.

The mechanism supplies the residual ``F(q; travel, rack, hardpoints)`` of its joints (link
lengths, points on lines, coincident points) plus the driving constraints (the wheel-centre
height equals its design value plus the wheel travel).  :func:`solve_pose` finds ``F = 0`` by
Newton's method with a step limit (a ``lax.while_loop``, at most ``max_iter`` iterations), wrapped
in ``jax.lax.custom_root`` so that derivatives of the solution with respect to hardpoints,
travel and rack are the implicit-function derivatives ``dq = -F_q^{-1} dF`` -- exact, and
independent of the iteration history.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array
from jax.typing import ArrayLike

from vehdyn.core.errors import ParameterError, SimulationError
from vehdyn.core.frames import rotation_from_vector, unskew

__all__ = [
    "CLOSURE_TOL",
    "COMPILER_OPTIONS",
    "KinematicsError",
    "Mechanism",
    "carrier_point",
    "carrier_points",
    "check_closure",
    "check_design",
    "newton",
    "quick_jit",
    "solve_pose",
    "twist",
]

CLOSURE_TOL = 1e-10
"""Residual [m] below which a loop counts as closed (the tests' acceptance limit)."""


COMPILER_OPTIONS: dict[str, Any] = {
    "xla_cpu_use_fusion_emitters": False,
    "xla_backend_optimization_level": 0,
}
"""XLA options for the kinematic sweeps' compilations on the CPU backend (:func:`quick_jit`):
XLA:CPU's classic loop emitters at LLVM ``-O0`` compile a mechanism's sweep in about 0.4 of
the default time; the compiled sweep runs up to 2x slower (milliseconds), and its values agree
with the default compilation to a few 1e-15 (docs/benchmarks.md, "Kinematics compilation").
``vehdyn.kinematics.solver.COMPILER_OPTIONS = {}`` restores XLA's defaults (the next sweep
compiles anew)."""


def quick_jit(fun: Callable[..., Any], **jit_kwargs: Any) -> Callable[..., Any]:
    """``jax.jit(fun, **jit_kwargs)``, compiled with :data:`COMPILER_OPTIONS` on the CPU backend.

    The jitted function is made on the first call (the backend is known only then) and kept
    per option set; other backends compile with their defaults (the options are XLA:CPU's).
    """
    made: dict[str, Callable[..., Any]] = {}

    def call(*args: Any, **kwargs: Any) -> Any:
        opts = COMPILER_OPTIONS if jax.default_backend() == "cpu" else {}
        key = repr(sorted(opts.items()))
        fn = made.get(key)
        if fn is None:
            fn = jax.jit(fun, compiler_options=dict(opts) or None, **jit_kwargs)
            made[key] = fn
        return fn(*args, **kwargs)

    call.__doc__ = fun.__doc__
    call.__wrapped__ = fun  # type: ignore[attr-defined]
    return call


class KinematicsError(SimulationError):
    """A mechanism could not be closed (out of reach) or its hardpoints are inconsistent."""


@dataclasses.dataclass(frozen=True, eq=False)
class Mechanism:
    """Static description of a suspension mechanism (hashed by identity: define once).

    Attributes
    ----------
    name
        Suspension type, e.g. ``"double_wishbone"``.
    constraint_names
        One name per row of :attr:`residual` (joints first, then the drivers).
    n_travel
        Number of wheel-travel inputs: 1 for an independent wheel, 2 for a solid axle
        (left, right).
    residual
        ``residual(q, hp, travel, rack) -> (6,)`` with lengths in m.
    reference
        ``reference(hp) -> C0`` [m], the pose reference point (design wheel centre).
    wheel_centre
        ``wheel_centre(hp) -> M0`` [m], the design wheel centre of the reported corner.
    spring, damper
        ``f(q, hp) -> (upper, lower)`` end points [m] of the element, or ``None``.
    kingpin
        ``f(q, hp, v, omega) -> (point, e_S)`` for steered suspensions (``v, omega``: carrier
        twist per unit rack travel, for virtual kingpins), or ``None``.
    steered
        True if the residual depends on the rack travel.
    """

    name: str
    constraint_names: tuple[str, ...]
    n_travel: int
    residual: Callable[..., Array]
    reference: Callable[[Any], Array]
    wheel_centre: Callable[[Any], Array]
    spring: Callable[..., tuple[Array, Array]] | None = None
    damper: Callable[..., tuple[Array, Array]] | None = None
    kingpin: Callable[..., tuple[Array, Array]] | None = None
    steered: bool = False


def carrier_point(q: ArrayLike, c0: ArrayLike, x0: ArrayLike) -> Array:
    """Position of the carrier point designed at ``x0`` for the pose ``q`` [m]."""
    q, c0, x0 = jnp.asarray(q), jnp.asarray(c0), jnp.asarray(x0)
    return c0 + q[:3] + rotation_from_vector(q[3:]) @ (x0 - c0)


def carrier_points(q: ArrayLike, c0: ArrayLike, *x0: ArrayLike) -> list[Array]:
    """:func:`carrier_point` for several points (one rotation matrix)."""
    q, c0 = jnp.asarray(q), jnp.asarray(c0)
    rot = rotation_from_vector(q[3:])
    return [c0 + q[:3] + rot @ (jnp.asarray(x) - c0) for x in x0]


def twist(q: Array, dq: Array) -> tuple[Array, Array]:
    """Velocity of the reference point and angular velocity for a pose change ``dq``.

    ``omega = unskew(dR R^T)`` with ``dR`` the directional derivative of ``R(θ)``.
    """
    r_mat, d_r = jax.jvp(rotation_from_vector, (q[3:],), (dq[3:],))
    return dq[:3], unskew(d_r @ r_mat.T)


def newton(
    f: Callable[[Array], Array],
    q0: Array,
    *,
    tol: float = 1e-13,
    max_iter: int = 40,
    max_step: float = 0.05,
) -> Array:
    """Newton's method for ``f(q) = 0`` with a step limit (``|Δq| <= max_step``)."""

    def cond(state: tuple[Array, Array, Array]) -> Array:
        _, k, err = state
        return (err > tol) & (k < max_iter)

    def body(state: tuple[Array, Array, Array]) -> tuple[Array, Array, Array]:
        q, k, _ = state
        fq = f(q)
        jac = jax.jacfwd(f)(q)
        dq = jnp.linalg.solve(jac, fq)
        n = jnp.linalg.norm(dq)
        scale = jnp.minimum(1.0, max_step / jnp.maximum(n, 1e-300))
        q_new = q - scale * dq
        return q_new, k + 1, n

    q, _, _ = jax.lax.while_loop(cond, body, (q0, jnp.asarray(0), jnp.asarray(jnp.inf)))
    return q


def solve_pose(
    mech: Mechanism, hp: Any, travel: Array, rack: Array, q0: Array | None = None
) -> Array:
    """Pose ``q`` (6,) that closes the loops of ``mech`` at ``travel`` [m] and ``rack`` [m].

    Pure and differentiable (implicit differentiation through ``lax.custom_root``); ``q0`` is
    the initial guess (default: the design pose).  Use :func:`check_closure` on concrete
    results to detect a loop that could not be closed.
    """
    travel = jnp.atleast_1d(jnp.asarray(travel, dtype=float))
    q0 = jnp.zeros(6) if q0 is None else q0

    def f(q: Array) -> Array:
        return mech.residual(q, hp, travel, rack)

    def tangent_solve(g: Callable[[Array], Array], y: Array) -> Array:
        return jnp.linalg.solve(jax.jacobian(g)(y), y)

    return jax.lax.custom_root(f, q0, lambda fun, x0: newton(fun, x0), tangent_solve)


def check_closure(
    mech: Mechanism,
    residuals: Any,
    travel: Any,
    rack: Any,
    *,
    tol: float = CLOSURE_TOL,
) -> None:
    """Raise :class:`KinematicsError` naming the constraint and travel where closure failed.

    ``residuals`` has shape ``(n_points, 6)`` (concrete), ``travel`` ``(n_points,)`` or
    ``(n_points, n_travel)`` and ``rack`` ``(n_points,)``.
    """
    res = np.abs(np.asarray(residuals, dtype=float))
    res = np.where(np.isfinite(res), res, np.inf)
    bad = np.nonzero(res.max(axis=1) > tol)[0]
    if bad.size == 0:
        return
    i = int(bad[0])
    j = int(np.argmax(res[i]))
    trav = np.atleast_1d(np.asarray(travel, dtype=float)[i])
    t_txt = ", ".join(f"{v:.4g}" for v in trav)
    val = res[i, j]
    v_txt = "non-finite" if not np.isfinite(val) else f"{val:.3g} m"
    raise KinematicsError(
        f"{mech.name}: loop closure failed at wheel travel s = {t_txt} m, rack "
        f"{float(np.asarray(rack, dtype=float)[i]):.4g} m: constraint "
        f"{mech.constraint_names[j]!r} residual {v_txt} (beyond the mechanism's reach?)"
    )


def check_design(mech: Mechanism, hp: Any, jac: Any = None) -> None:
    """Raise :class:`ParameterError` if the design position is singular (inconsistent hardpoints).

    At the design pose the residual vanishes by construction; its Jacobian must be regular,
    otherwise the joints do not determine the pose (e.g. coincident pivots, links along one
    line).  The message names the constraint that depends on the others.  ``jac``: the
    Jacobian at the design pose if already computed.
    """
    if jac is None:
        z = jnp.zeros(6)
        trav = jnp.zeros(mech.n_travel)
        jac = jax.jit(jax.jacfwd(lambda q: mech.residual(q, hp, trav, 0.0)))(z)
    jac = np.asarray(jac)
    if not np.all(np.isfinite(jac)):
        raise ParameterError(
            f"{type(hp).__name__}: {mech.name} constraint Jacobian is not finite at the design "
            "position; expected distinct hardpoints"
        )
    u, sv, _ = np.linalg.svd(jac)
    if sv[-1] < 1e-9 * max(sv[0], 1e-300):
        j = int(np.argmax(np.abs(u[:, -1])))
        raise ParameterError(
            f"{type(hp).__name__}: {mech.name} joints are singular at the design position "
            f"(condition {sv[0] / max(sv[-1], 1e-300):.3g}); constraint "
            f"{mech.constraint_names[j]!r} depends on the others: expected hardpoints that fix "
            "the wheel carrier"
        )
