"""General multibody assembler by partial velocities (Jourdain's principle / Kane's equations).

Every rigid body ``k`` of a system with ``n`` generalised speeds ``z`` moves with

.. math::

    v_{0k} = J_k z + \\bar v_k , \\qquad \\omega_{0k} = \\Omega_k z + \\bar\\omega_k ,

where the columns of ``J_k = dv_{0k}/dz`` (3 x n) are the *partial velocities* and those of
``Omega_k = d omega_{0k}/dz`` the *partial angular velocities* (notes, Eq. (3.44), tables 3.1
and 3.2).  Differentiating once more gives the accelerations

.. math::

    a_{0k} = J_k \\dot z + a^R_k , \\qquad \\alpha_{0k} = \\Omega_k \\dot z + \\alpha^R_k

with remainder terms ``a^R``, ``alpha^R`` (everything that does not contain ``dz/dt``: the
centripetal and Coriolis parts ``dJ/dt z``, and rheonomic terms).  Projecting the Newton-Euler
equations of every body onto the partial velocities (Jourdain's principle) eliminates the
constraint forces and gives

.. math::

    M \\dot z = Q , \\qquad
    M = \\sum_k J_k^T m_k J_k + \\Omega_k^T \\Theta_k \\Omega_k \\qquad \\text{Eq. (3.45)}

    Q = \\sum_k J_k^T (F^e_k - m_k a^R_k)
        + \\Omega_k^T (M^e_k - \\Theta_k \\alpha^R_k - \\omega_{0k} \\times \\Theta_k \\omega_{0k})
    \\qquad \\text{Eq. (3.46) plus the velocity-dependent terms}

(Eq. (3.47)).  With small rotations and constant partial velocities, as in the planar vehicle
of section 3.4, the remainder and gyroscopic terms vanish and ``Q`` is exactly Eq. (3.46).

Frames: translational quantities (``J``, ``a^R``, ``F``) must be given in one *inertial* frame.
The rotational quantities of a body (``Omega``, ``alpha^R``, ``omega``, ``Theta``, ``M``) may be
given in any one frame per body -- the inertial frame (then ``Theta = A Theta_B A^T``) or the
body-fixed frame (then ``Theta`` is constant) -- because the Euler equation
``Theta alpha + omega x Theta omega = M`` holds in both, with ``alpha`` the time derivative of
the components of ``omega`` in that frame.

Two ways to obtain the kinematics of a body:

* explicitly (tables, hand-derived Jacobians): :func:`body`;
* by automatic differentiation of a function ``v(q, z, t)`` that is linear in ``z``:
  :func:`body_from_velocities` computes ``J = dv/dz`` with ``jax.jacfwd`` and the remainder
  ``a^R = (dv/dq) qdot + dv/dt`` (at fixed ``z``) with one ``jax.jvp``.

All functions are pure JAX (jittable, vmappable, differentiable).  Shape and naming checks run at
trace time (shapes are static); value checks (positive mass, positive semi-definite inertia) run
when the values are concrete, i.e. outside ``jax.jit``: call :func:`check_system` once when a
model is set up.  :func:`solve_small` solves ``M zdot = Q`` (explicit inverse, hoisted out of the
time loop when ``M`` is constant); :func:`solve_spd` is an unrolled Cholesky solve (no LAPACK
call, fully differentiable, for batched or state-dependent small systems).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError, SimulationError

__all__ = [
    "ElementLoad",
    "RigidBody",
    "assemble",
    "assemble_floating_base",
    "body",
    "body_from_velocities",
    "check_mass_matrix",
    "check_system",
    "force_element",
    "generalized_accelerations",
    "kinetic_energy",
    "point_force",
    "solve_small",
    "solve_spd",
]


@dataclasses.dataclass(frozen=True)
class RigidBody:
    """Kinematics, inertia and applied loads of one rigid body (a JAX pytree).

    Attributes
    ----------
    name
        Body name (static), used in error messages.
    mass
        Mass ``m_k`` [kg].
    inertia
        Inertia tensor ``Theta_k`` about the centre of mass, shape (3, 3) [kg m^2], in the frame
        of the rotational quantities.
    J_v
        Partial velocities ``dv_0k/dz``, shape (3, n) [m/s per unit of z].
    J_w
        Partial angular velocities ``d omega_0k/dz``, shape (3, n).
    force
        Applied force ``F^e_k`` at the centre of mass (gravity included), shape (3,) [N].
    torque
        Applied torque ``M^e_k``, shape (3,) [N m].
    a_rem
        Acceleration remainder ``a^R_k`` (terms without ``dz/dt``), shape (3,) [m/s^2].
    alpha_rem
        Angular acceleration remainder ``alpha^R_k``, shape (3,) [rad/s^2].
    omega
        Angular velocity ``omega_0k`` (for the gyroscopic term), shape (3,) [rad/s].
    """

    name: str
    mass: Any
    inertia: Any
    J_v: Any
    J_w: Any
    force: Any
    torque: Any
    a_rem: Any
    alpha_rem: Any
    omega: Any

    @property
    def n_speeds(self) -> int:
        """Number of generalised speeds ``n`` (columns of the partial-velocity matrices)."""
        return int(jnp.shape(self.J_v)[1])


jax.tree_util.register_dataclass(
    RigidBody,
    data_fields=[
        "mass",
        "inertia",
        "J_v",
        "J_w",
        "force",
        "torque",
        "a_rem",
        "alpha_rem",
        "omega",
    ],
    meta_fields=["name"],
)


def _vec3(name: str, what: str, value: Any) -> Any:
    arr = jnp.asarray(value, dtype=jnp.float64)
    if arr.shape != (3,):
        raise SimulationError(f"body {name!r}: {what} has shape {arr.shape}, expected (3,)")
    return arr


def _inertia(name: str, value: Any) -> Any:
    arr = jnp.asarray(value, dtype=jnp.float64)
    if arr.shape == ():
        raise SimulationError(
            f"body {name!r}: inertia is a scalar, expected a (3, 3) tensor or its diagonal (3,)"
        )
    if arr.shape == (3,):
        arr = jnp.diag(arr)
    if arr.shape != (3, 3):
        raise SimulationError(
            f"body {name!r}: inertia has shape {arr.shape}, expected (3, 3) or a diagonal (3,)"
        )
    return arr


def body(
    name: str,
    *,
    mass: Any,
    inertia: Any,
    J_v: Any,
    J_w: Any,
    force: Any = (0.0, 0.0, 0.0),
    torque: Any = (0.0, 0.0, 0.0),
    a_rem: Any = (0.0, 0.0, 0.0),
    alpha_rem: Any = (0.0, 0.0, 0.0),
    omega: Any = (0.0, 0.0, 0.0),
) -> RigidBody:
    """A rigid body from explicit partial velocities (e.g. the rows of tables 3.1, 3.2).

    ``J_v`` and ``J_w`` must both have shape (3, n); ``inertia`` shape (3, 3) or its diagonal (3,).
    The optional remainder terms and ``omega`` default to zero (constant partial velocities, small
    rotations: the planar model of section 3.4).  Shapes are checked here; the message names the
    body.  Zero applied loads are the default because "no load" is a physical statement, not a
    missing value.
    """
    J_v = jnp.asarray(J_v, dtype=jnp.float64)
    J_w = jnp.asarray(J_w, dtype=jnp.float64)
    if J_v.ndim != 2 or J_v.shape[0] != 3:
        raise SimulationError(
            f"body {name!r}: partial-velocity matrix J_v has shape {J_v.shape}, expected (3, n)"
        )
    if J_w.shape != J_v.shape:
        raise SimulationError(
            f"body {name!r}: partial angular-velocity matrix J_w has shape {J_w.shape}, "
            f"expected {J_v.shape} like J_v"
        )
    mass = jnp.asarray(mass, dtype=jnp.float64)
    if mass.shape != ():
        raise SimulationError(f"body {name!r}: mass has shape {mass.shape}, expected a scalar")
    return RigidBody(
        name=name,
        mass=mass,
        inertia=_inertia(name, inertia),
        J_v=J_v,
        J_w=J_w,
        force=_vec3(name, "force", force),
        torque=_vec3(name, "torque", torque),
        a_rem=_vec3(name, "a_rem", a_rem),
        alpha_rem=_vec3(name, "alpha_rem", alpha_rem),
        omega=_vec3(name, "omega", omega),
    )


def body_from_velocities(
    name: str,
    *,
    mass: Any,
    inertia: Any,
    velocity: Callable[[Any, Any, Any], Any],
    angular_velocity: Callable[[Any, Any, Any], Any],
    q: Any,
    z: Any,
    t: Any = 0.0,
    qdot: Any = None,
    force: Any = (0.0, 0.0, 0.0),
    torque: Any = (0.0, 0.0, 0.0),
) -> RigidBody:
    """A rigid body whose partial velocities come from automatic differentiation.

    Parameters
    ----------
    velocity, angular_velocity
        Functions ``(q, z, t) -> (3,)``: the absolute velocity of the centre of mass (inertial
        frame) and the angular velocity of the body; both must be linear in ``z`` (affine:
        ``J(q, t) z + vbar(q, t)``), as any velocity is in the generalised speeds.
    q, z, t
        Generalised coordinates, generalised speeds (shape (n,)), time [s].
    qdot
        Time derivative of ``q`` (the kinematic equations ``qdot = K(q) z``); defaults to ``z``
        (then ``q`` and ``z`` must have the same shape).
    """
    q = jnp.asarray(q, dtype=jnp.float64)
    z = jnp.asarray(z, dtype=jnp.float64)
    if z.ndim != 1:
        raise SimulationError(
            f"body {name!r}: generalised speeds z have shape {z.shape}, expected (n,)"
        )
    if qdot is None:
        if q.shape != z.shape:
            raise SimulationError(
                f"body {name!r}: q has shape {q.shape} and z {z.shape}; give qdot = K(q) z"
            )
        qdot = z
    qdot = jnp.asarray(qdot, dtype=jnp.float64)
    t = jnp.asarray(t, dtype=jnp.float64)

    def parts(fn: Callable[[Any, Any, Any], Any], what: str) -> tuple[Any, Any, Any]:
        value = jnp.asarray(fn(q, z, t), dtype=jnp.float64)
        if value.shape != (3,):
            raise SimulationError(
                f"body {name!r}: {what}(q, z, t) has shape {value.shape}, expected (3,)"
            )
        jac = jax.jacfwd(fn, argnums=1)(q, z, t)
        # remainder: time derivative at fixed z, d/dt|_z v = dv/dq qdot + dv/dt
        _, rem = jax.jvp(lambda qq, tt: fn(qq, z, tt), (q, t), (qdot, jnp.ones_like(t)))
        return value, jac, rem

    _, J_v, a_rem = parts(velocity, "velocity")
    omega, J_w, alpha_rem = parts(angular_velocity, "angular_velocity")
    return body(
        name,
        mass=mass,
        inertia=inertia,
        J_v=J_v,
        J_w=J_w,
        force=force,
        torque=torque,
        a_rem=a_rem,
        alpha_rem=alpha_rem,
        omega=omega,
    )


def _check_same_n(bodies: Sequence[RigidBody]) -> int:
    if len(bodies) == 0:
        raise SimulationError("multibody system: expected at least one body, got none")
    n = bodies[0].n_speeds
    for b in bodies:
        if b.n_speeds != n:
            raise SimulationError(
                f"body {b.name!r}: partial-velocity matrix has {b.n_speeds} columns, expected "
                f"{n} (one per generalised speed, as body {bodies[0].name!r})"
            )
    names = [b.name for b in bodies]
    dup = {x for x in names if names.count(x) > 1}
    if dup:
        raise SimulationError(f"multibody system: body names used twice: {sorted(dup)}")
    return n


def assemble(bodies: Sequence[RigidBody]) -> tuple[Any, Any]:
    """Mass matrix ``M`` (n, n), Eq. (3.45), and generalised forces ``Q`` (n,), Eq. (3.46).

    ``Q`` includes the velocity-dependent terms ``-J^T m a^R`` and
    ``-Omega^T (Theta alpha^R + omega x Theta omega)``, so that ``M dz/dt = Q`` (Eq. (3.47)) is
    exact for large rotations.

    The sums run over stacked arrays with broadcasting and reductions (no small matrix products),
    which XLA fuses into a few kernels; terms that do not depend on the state (the mass matrix of
    constant partial velocities) are then hoisted out of a simulation's time loop by the compiler.
    """
    _check_same_n(bodies)
    m = jnp.stack([b.mass for b in bodies])  # (k,)
    Th = jnp.stack([b.inertia for b in bodies])  # (k, 3, 3)
    Jv = jnp.stack([b.J_v for b in bodies])  # (k, 3, n)
    Jw = jnp.stack([b.J_w for b in bodies])  # (k, 3, n)
    # Theta J_w : (k, 3, n)
    ThJw = jnp.sum(Th[:, :, :, None] * Jw[:, None, :, :], axis=2)
    M = jnp.sum(m[:, None, None, None] * Jv[:, :, :, None] * Jv[:, :, None, :], axis=(0, 1))
    M = M + jnp.sum(Jw[:, :, :, None] * ThJw[:, :, None, :], axis=(0, 1))
    F = jnp.stack([b.force - b.mass * b.a_rem for b in bodies])  # (k, 3)
    w = jnp.stack([b.omega for b in bodies])
    alpha = jnp.stack([b.alpha_rem for b in bodies])
    Th_w = jnp.sum(Th * w[:, None, :], axis=2)
    Th_a = jnp.sum(Th * alpha[:, None, :], axis=2)
    T = jnp.stack([b.torque for b in bodies]) - Th_a - jnp.cross(w, Th_w)
    Q = jnp.sum(Jv * F[:, :, None], axis=(0, 1)) + jnp.sum(Jw * T[:, :, None], axis=(0, 1))
    return M, Q


def _cross(a: Any, b: Any) -> Any:
    """``a x b`` over the last axis, written out (fuses with its neighbours, no kernel of its own)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return jnp.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def assemble_floating_base(
    *,
    base_mass: Any,
    base_inertia: Any,
    base_force: Any,
    base_torque: Any,
    base_a_rem: Any,
    base_alpha_rem: Any,
    base_omega: Any,
    mass: Any,
    inertia: Any,
    position: Any,
    D: Any,
    W: Any,
    force: Any,
    torque: Any,
    a_rem: Any,
    alpha_rem: Any,
    omega: Any,
) -> tuple[Any, Any]:
    """:func:`assemble` for a free base body carrying ``k`` bodies, by its block structure.

    Generalised speeds ``z = [v_b (3), w_b (3), s' (n)]``: the base's velocity and angular
    velocity (base axes) and ``n`` joint rates.  Carried body ``i`` moves with
    ``v_i = v_b + w_b x p_i + D_i s' + ...`` and ``w_i = w_b + W_i s' + ...``, i.e. the partial
    velocities of :func:`assemble` are ``J_v = [I, -[p_i]x, D_i]`` and ``J_w = [0, I, W_i]``
    (base: ``[I, 0, 0]``, ``[0, I, 0]``).  Every quantity in base components (the frame rule of
    the module docstring); the base's rotational quantities likewise.  The blocks of
    Eq. (3.45)/(3.46)::

        M_vv = (m_b + sum m_i) I          M_vw = -[sum m_i p_i]x        M_vs = sum m_i D_i
        M_ww = Theta_b + sum m_i (|p_i|^2 I - p_i p_i^T) + Theta_i
        M_ws = sum m_i p_i x D_i + Theta_i W_i
        M_ss = sum m_i D_i^T D_i + W_i^T Theta_i W_i
        Q_v = f_b + sum f_i,  Q_w = t_b + sum p_i x f_i + t_i,  Q_s = sum D_i^T f_i + W_i^T t_i

    with ``f = F - m a^R`` and ``t = M - Theta alpha^R - omega x Theta omega``.  The same ``M``
    and ``Q`` as :func:`assemble` of those bodies (the test suite compares them) at a fraction
    of the work: the dense sum over ``(k, 3, n+6, n+6)`` products becomes ``3 x 3`` and
    ``3 x n`` blocks.

    Shapes: base ``mass`` (), ``inertia`` (3, 3), vectors (3,); carried ``mass`` (k,),
    ``inertia`` (k, 3, 3), ``position`` (k, 3), ``D`` and ``W`` (k, 3, n) (``W=None``: zero,
    its terms are left out), vectors (k, 3).
    Returns ``M`` (n+6, n+6) and ``Q`` (n+6,).
    """
    m, Th, p = mass, inertia, position
    mp = m[:, None] * p
    c = jnp.sum(mp, axis=0)
    eye = jnp.eye(3)
    M_vv = (base_mass + jnp.sum(m)) * eye
    zero = jnp.zeros_like(c[0])
    M_vw = -jnp.stack(
        [
            jnp.stack([zero, -c[2], c[1]]),
            jnp.stack([c[2], zero, -c[0]]),
            jnp.stack([-c[1], c[0], zero]),
        ]
    )
    pp = jnp.sum(p * p, axis=-1)
    M_ww = base_inertia + jnp.sum(
        m[:, None, None] * (pp[:, None, None] * eye - p[:, :, None] * p[:, None, :]) + Th, axis=0
    )
    M_vs = jnp.sum(m[:, None, None] * D, axis=0)
    pxD = _cross(jnp.broadcast_to(mp[:, None, :], D.swapaxes(1, 2).shape), D.swapaxes(1, 2))
    M_ws = jnp.sum(pxD.swapaxes(1, 2), axis=0)
    M_ss = jnp.sum(m[:, None, None] * jnp.sum(D[:, :, :, None] * D[:, :, None, :], axis=1), 0)
    if W is not None:
        ThW = jnp.sum(Th[:, :, :, None] * W[:, None, :, :], axis=2)  # (k, 3, n)
        M_ws = M_ws + jnp.sum(ThW, axis=0)
        M_ss = M_ss + jnp.sum(W[:, :, :, None] * ThW[:, :, None, :], axis=(0, 1))
    f = force - m[:, None] * a_rem
    Th_w = jnp.sum(Th * omega[:, None, :], axis=-1)
    Th_a = jnp.sum(Th * alpha_rem[:, None, :], axis=-1)
    t = torque - Th_a - _cross(omega, Th_w)
    Tb_w = jnp.sum(base_inertia * base_omega[None, :], axis=-1)
    Tb_a = jnp.sum(base_inertia * base_alpha_rem[None, :], axis=-1)
    f_b = base_force - base_mass * base_a_rem
    t_b = base_torque - Tb_a - _cross(base_omega, Tb_w)
    Q_v = f_b + jnp.sum(f, axis=0)
    Q_w = t_b + jnp.sum(_cross(p, f) + t, axis=0)
    Q_s = jnp.sum(D * f[:, :, None], axis=(0, 1))
    if W is not None:
        Q_s = Q_s + jnp.sum(W * t[:, :, None], axis=(0, 1))
    M = jnp.block([[M_vv, M_vw, M_vs], [M_vw.T, M_ww, M_ws], [M_vs.T, M_ws.T, M_ss]])
    return M, jnp.concatenate([Q_v, Q_w, Q_s])


def point_force(J_point: Any, force: Any, J_w: Any = None, torque: Any = None) -> Any:
    """Generalised force ``Q = J_P^T F (+ Omega^T M)`` of a force ``F`` (3,) [N] acting at a point
    with partial velocities ``J_P = dv_P/dz`` (3, n), and optionally a torque ``M`` (3,) [N m] on a
    body with partial angular velocities ``Omega`` (3, n) -- Jourdain's principle, Eq. (3.46),
    for one applied load.  Leading batch axes are allowed (``J_P`` (..., 3, n), ``F`` (..., 3)) and
    summed over, so all corners' tire forces enter with one call.
    """
    Q = jnp.sum(J_point * force[..., :, None], axis=-2)
    if torque is not None:
        Q = Q + jnp.sum(J_w * torque[..., :, None], axis=-2)
    return jnp.sum(Q.reshape(-1, Q.shape[-1]), axis=0)


@dataclasses.dataclass(frozen=True)
class ElementLoad:
    """What :func:`force_element` returns: the element's length [m], its rate [m/s], the force
    [N] (> 0 pushes the end points apart) and the generalised force ``Q`` (n,)."""

    length: Any
    rate: Any
    force: Any
    Q: Any


jax.tree_util.register_dataclass(
    ElementLoad, data_fields=["length", "rate", "force", "Q"], meta_fields=[]
)


def force_element(
    r_a: Any,
    r_b: Any,
    J_a: Any,
    J_b: Any,
    z: Any,
    law: Callable[[Any, Any], Any],
) -> ElementLoad:
    """A force element between two bodies: force law along its line of action.

    ``r_a``, ``r_b`` (3,) [m] are the end points in the inertial frame, ``J_a``, ``J_b`` (3, n)
    their partial velocities, ``z`` (n,) the generalised speeds.  The element's length is
    ``L = |r_b - r_a|``, its rate ``dL/dt = e . (J_b - J_a) z`` with ``e = (r_b - r_a) / L``;
    ``law(L, dL/dt)`` gives the force magnitude ``F`` [N], positive when it pushes the ends apart
    (a compressed spring), acting with ``+F e`` on ``b`` and ``-F e`` on ``a``.  The generalised
    force is ``Q = F (J_b - J_a)^T e`` (Eq. (3.46) for the pair of point forces): the line of
    action follows the bodies (Chrono::Vehicle's split of force law and line of action).
    """
    d = r_b - r_a
    L = jnp.sqrt(jnp.sum(d * d))
    e = d / L
    dJ = J_b - J_a
    rate = jnp.sum(e[:, None] * dJ, axis=0) @ z
    F = law(L, rate)
    Q = F * jnp.sum(e[:, None] * dJ, axis=0)
    return ElementLoad(L, rate, F, Q)


def solve_small(M: Any, Q: Any) -> Any:
    """``M^-1 Q`` for a small, well-conditioned mass matrix (n <= ~20).

    Computes the inverse and a fused matrix-vector product.  Inside ``lax.scan`` a mass matrix
    that does not depend on the state (constant partial velocities) is inverted once, outside the
    time loop (XLA's loop-invariant code motion), which makes this the fastest choice for vehicle
    models; a state-dependent mass matrix costs one LAPACK inversion per evaluation.
    """
    return jnp.sum(jnp.linalg.inv(M) * Q[None, :], axis=1)


def kinetic_energy(bodies: Sequence[RigidBody], z: Any) -> Any:
    """Kinetic energy ``T = 1/2 z^T M z`` [J] of scleronomic systems (``vbar = 0``).

    ``T = sum 1/2 m_k |J_k z|^2 + 1/2 (Omega_k z) . Theta_k (Omega_k z)``; used as an invariant
    in tests and studies.
    """
    total = 0.0
    for b in bodies:
        v = b.J_v @ z
        w = b.J_w @ z
        total = total + 0.5 * b.mass * v @ v + 0.5 * w @ (b.inertia @ w)
    return total


def solve_spd(M: Any, Q: Any) -> Any:
    """Solve ``M x = Q`` for a small symmetric positive-definite ``M`` by an unrolled Cholesky.

    The loops run over the static size ``n`` at trace time (``n^3/6`` multiply-adds, no LAPACK
    call).
    ``Q`` may be (n,) or (n, k).  A non-positive pivot gives NaN (caught by the simulation's
    divergence check); :func:`check_mass_matrix` gives the readable message up front.
    """
    n = M.shape[0]
    L: list[list[Any]] = [[None] * n for _ in range(n)]
    for j in range(n):
        s = M[j, j]
        for k in range(j):
            s = s - L[j][k] * L[j][k]
        d = jnp.sqrt(s)
        L[j][j] = d
        for i in range(j + 1, n):
            s = M[i, j]
            for k in range(j):
                s = s - L[i][k] * L[j][k]
            L[i][j] = s / d
    y: list[Any] = [None] * n
    for i in range(n):
        s = Q[i]
        for k in range(i):
            s = s - L[i][k] * y[k]
        y[i] = s / L[i][i]
    x: list[Any] = [None] * n
    for i in reversed(range(n)):
        s = y[i]
        for k in range(i + 1, n):
            s = s - L[k][i] * x[k]
        x[i] = s / L[i][i]
    return jnp.stack(x)


def generalized_accelerations(bodies: Sequence[RigidBody]) -> Any:
    """``dz/dt = M^-1 Q`` (Eq. (3.47)) with :func:`assemble` and the unrolled :func:`solve_spd`
    (no LAPACK call, so it stays inside a compiled step loop; the mass matrix of Eq. (3.45) is
    symmetric positive definite for any system that :func:`check_system` accepts)."""
    M, Q = assemble(bodies)
    return solve_spd(M, Q)


def check_mass_matrix(
    M: Any, speed_names: Sequence[str] | None = None, *, rtol: float = 1e-10
) -> None:
    """Raise :class:`SimulationError` unless ``M`` is symmetric positive definite.

    The message names the generalised speeds that carry no inertia (the largest components of the
    null-space vector), e.g. ``"mass matrix singular: no inertia along generalised speed
    'phi_R1'"``.  Needs concrete values (call outside ``jax.jit``).
    """
    M = np.asarray(M, dtype=float)
    n = M.shape[0]
    names = list(speed_names) if speed_names is not None else [f"z[{i}]" for i in range(n)]
    if M.shape != (n, n) or len(names) != n:
        raise SimulationError(
            f"mass matrix has shape {M.shape} for {len(names)} generalised speeds, expected ({len(names)}, {len(names)})"
        )
    if not np.all(np.isfinite(M)):
        raise SimulationError("mass matrix contains NaN or inf")
    scale = max(float(np.max(np.abs(M))), 1e-300)
    asym = float(np.max(np.abs(M - M.T)))
    if asym > rtol * scale * 1e3:
        raise SimulationError(f"mass matrix not symmetric (max |M - M^T| = {asym:.3g})")
    w, V = np.linalg.eigh(0.5 * (M + M.T))
    if w[0] <= rtol * scale:
        v = np.abs(V[:, 0])
        involved = [names[i] for i in np.argsort(-v) if v[i] > 0.3 * v.max()]
        raise SimulationError(
            f"mass matrix singular (smallest eigenvalue {w[0]:.3g}): no inertia along "
            f"generalised speed{'s' if len(involved) > 1 else ''} {', '.join(repr(s) for s in involved)}"
        )


def check_system(bodies: Sequence[RigidBody], speed_names: Sequence[str] | None = None) -> None:
    """Eager checks of a whole system.

    Masses > 0, inertia symmetric positive semi-definite, finite entries, consistent shapes, and
    a positive-definite mass matrix.

    Raises :class:`~vehdyn.ParameterError` naming the body for bad inertia data and
    :class:`~vehdyn.SimulationError` for inconsistent kinematics.  Needs concrete values.
    """
    n = _check_same_n(bodies)
    if speed_names is not None and len(speed_names) != n:
        raise SimulationError(
            f"multibody system: {len(speed_names)} speed names for {n} generalised speeds"
        )
    for b in bodies:
        m = float(np.asarray(b.mass))
        if not (np.isfinite(m) and m > 0):
            raise ParameterError(f"body {b.name!r}: mass = {m:.6g} [kg]: expected > 0")
        Th = np.asarray(b.inertia, dtype=float)
        if not np.all(np.isfinite(Th)):
            raise ParameterError(f"body {b.name!r}: inertia contains NaN or inf [kg m^2]")
        if np.max(np.abs(Th - Th.T)) > 1e-9 * max(np.max(np.abs(Th)), 1.0):
            raise ParameterError(f"body {b.name!r}: inertia tensor not symmetric [kg m^2]")
        ev = np.linalg.eigvalsh(Th)
        if ev[0] < -1e-12 * max(ev[-1], 1.0):
            raise ParameterError(
                f"body {b.name!r}: inertia has a negative principal moment {ev[0]:.6g} [kg m^2]: "
                "expected >= 0"
            )
        for what, arr in (("J_v", b.J_v), ("J_w", b.J_w)):
            if not np.all(np.isfinite(np.asarray(arr))):
                raise SimulationError(f"body {b.name!r}: {what} contains NaN or inf")
    M, _ = assemble(bodies)
    check_mass_matrix(M, speed_names)
