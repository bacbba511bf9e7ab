"""Linear analysis of the single-track model, Sect. 4.3 of the notes.

All functions take a :class:`~vehdyn.models.single_track.LinearSingleTrackParams` (the speed
``v`` may be an array for sweeps, ``v < 0`` backwards) and are pure JAX.

* :func:`state_matrices` -- ``A``, ``B`` of the state equation (4.96);
* :func:`eigenvalues` (exact, closed form of the 2x2 problem (4.100)),
  :func:`eigenvalues_low_speed` (4.102), :func:`eigenvalues_high_speed` (4.105);
* :func:`steady_state` -- ``β_st``, ``ω_st`` (4.115), (4.116); :func:`steady_state_kinematic`
  (4.117); :func:`speed_beta_zero` (4.118); :func:`characteristic_speed` (4.120);
  :func:`steering_tendency` (table 4.1); :func:`steady_side_forces` and slips (4.124)-(4.126);
* :func:`understeer_gradient`, :func:`yaw_rate_gain`, :func:`step_response` (closed form by the
  matrix exponential);
* wheel-load influence (4.127)-(4.132): :func:`cg_from_axle_loads`, :func:`stability_sum`.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp

from vehdyn.analysis._checks import check
from vehdyn.models.single_track import LinearSingleTrackParams

__all__ = [
    "cg_from_axle_loads",
    "characteristic_speed",
    "eigenvalues",
    "eigenvalues_high_speed",
    "eigenvalues_low_speed",
    "speed_beta_zero",
    "stability_margin",
    "stability_sum",
    "state_matrices",
    "steady_side_forces",
    "steady_state",
    "steady_state_kinematic",
    "steering_tendency",
    "step_response",
    "understeer_gradient",
    "yaw_rate_gain",
]


def _L(p: LinearSingleTrackParams) -> Any:
    return p.a1 + p.a2


def stability_margin(p: LinearSingleTrackParams) -> Any:
    """``a2 c_S2 - a1 c_S1`` [N m/rad]: > 0 understeer, = 0 neutral, < 0 oversteer (table 4.1)."""
    return p.a2 * p.c_S2 - p.a1 * p.c_S1


def state_matrices(p: LinearSingleTrackParams) -> tuple[Any, Any]:
    """System matrix ``A`` (..., 2, 2) and input matrix ``B`` (..., 2, 1) of Eq. (4.96)."""
    av = jnp.abs(p.v)
    sgn = p.v / av
    d = stability_margin(p)
    A11 = -(p.c_S1 + p.c_S2) / (p.m * av)
    A12 = d / (p.m * av * av) - sgn
    A21 = d / p.Theta * jnp.ones_like(av)
    A22 = -(p.a1**2 * p.c_S1 + p.a2**2 * p.c_S2) / (p.Theta * av)
    A = jnp.stack([jnp.stack([A11, A12], -1), jnp.stack([A21, A22], -1)], -2)
    B = jnp.stack([sgn * p.c_S1 / (p.m * av), sgn * p.a1 * p.c_S1 / p.Theta], -1)[..., None]
    return A, B


def eigenvalues(p: LinearSingleTrackParams) -> Any:
    """Eigenvalues (..., 2) [1/s] of ``A`` (4.100), complex, from trace and determinant.

    Ordered so that ``[..., 0]`` has the larger real part.
    """
    A, _ = state_matrices(p)
    tr = A[..., 0, 0] + A[..., 1, 1]
    det = A[..., 0, 0] * A[..., 1, 1] - A[..., 0, 1] * A[..., 1, 0]
    disc = jnp.sqrt((tr**2 / 4.0 - det).astype(jnp.complex128))
    return jnp.stack([tr / 2.0 + disc, tr / 2.0 - disc], -1)


def eigenvalues_low_speed(p: LinearSingleTrackParams) -> tuple[Any, Any]:
    """Low-speed approximation (4.102): ``-(c_S1+c_S2)/(m|v|)`` and ``-(a1² c_S1 + a2² c_S2)/(Θ|v|)``."""
    av = jnp.abs(p.v)
    return (
        -(p.c_S1 + p.c_S2) / (p.m * av),
        -(p.a1**2 * p.c_S1 + p.a2**2 * p.c_S2) / (p.Theta * av),
    )


def eigenvalues_high_speed(p: LinearSingleTrackParams) -> Any:
    """High-speed approximation (4.105): ``±sqrt(-v/|v| (a2 c_S2 - a1 c_S1)/Θ)`` (complex)."""
    sgn = p.v / jnp.abs(p.v)
    root = jnp.sqrt((-sgn * stability_margin(p) / p.Theta).astype(jnp.complex128))
    return jnp.stack([root, -root], -1)


def steady_state(p: LinearSingleTrackParams, delta0: Any) -> tuple[Any, Any]:
    """Steady side-slip angle ``β_st`` [rad] and yaw rate ``ω_st`` [rad/s], Eqs. (4.115), (4.116).

    Exists where ``det_D`` (4.114) does not vanish, i.e. except at ``v|v| = -v_ch²``
    (oversteering vehicles forward at their critical speed, understeering ones backwards).
    """
    v, av, L = p.v, jnp.abs(p.v), _L(p)
    den = L + p.m * v * av * stability_margin(p) / (p.c_S1 * p.c_S2 * L)
    beta = v / av * (p.a2 - p.m * v * av * p.a1 / (p.c_S2 * L)) / den * delta0
    omega = v / den * delta0
    return beta, omega


def steady_state_kinematic(p: LinearSingleTrackParams, delta0: Any) -> tuple[Any, Any]:
    """Kinematic limit ``v -> 0`` (4.117): ``β = v/|v| a2/(a1+a2) δ0``, ``ω = v/(a1+a2) δ0``."""
    L = _L(p)
    return p.v / jnp.abs(p.v) * p.a2 / L * delta0, p.v / L * delta0


def speed_beta_zero(p: LinearSingleTrackParams) -> Any:
    """Speed [m/s] beyond which ``β_st`` changes sign (forward), Eq. (4.118)."""
    return jnp.sqrt(p.a2 * p.c_S2 * _L(p) / (p.a1 * p.m))


def characteristic_speed(p: LinearSingleTrackParams) -> Any:
    """Characteristic speed ``v_ch`` [m/s] (4.120) of an understeering vehicle.

    For an oversteering vehicle the same expression with ``|a2 c_S2 - a1 c_S1|`` is its critical
    speed (``det_D = 0``, (4.114)); for a neutral one it is infinite.  The sign of
    :func:`stability_margin` tells which (see :func:`steering_tendency`).
    """
    return jnp.sqrt(p.c_S1 * p.c_S2 * _L(p) ** 2 / (p.m * jnp.abs(stability_margin(p))))


def steering_tendency(p: LinearSingleTrackParams, *, rtol: float = 1e-12) -> str:
    """Table 4.1 at forward driving: ``"understeer"``, ``"neutral"`` or ``"oversteer"``.

    Compares ``a1 c_S1 / (a2 c_S2)`` with 1 (``rtol`` decides neutrality).  Not traceable.
    """
    ratio = float(p.a1 * p.c_S1 / (p.a2 * p.c_S2))
    if abs(ratio - 1.0) <= rtol:
        return "neutral"
    return "understeer" if ratio < 1.0 else "oversteer"


def steady_side_forces(p: LinearSingleTrackParams, delta0: Any) -> dict[str, Any]:
    """Steady side forces (4.124) and slips (4.125); ``s_yA2/s_yA1 = a1 c_S1/(a2 c_S2)`` (4.126).

    Returns ``R`` (4.121) [m], ``F_y1``, ``F_y2`` [N], ``s_yA1``, ``s_yA2`` [-].
    """
    _beta, omega = steady_state(p, delta0)
    R = p.v / omega
    L = _L(p)
    F1 = p.a2 / L * p.m * p.v**2 / R
    F2 = p.a1 / L * p.m * p.v**2 / R
    return {"R": R, "F_y1": F1, "F_y2": F2, "s_yA1": F1 / p.c_S1, "s_yA2": F2 / p.c_S2}


def understeer_gradient(p: LinearSingleTrackParams) -> Any:
    """Understeer gradient ``EG`` [rad/(m/s²)]: ``δ0 = (a1+a2)/R + EG a_y`` at forward driving.

    From (4.116) with ``ω = v/R``, ``a_y = v²/R``: ``EG = m (a2 c_S2 - a1 c_S1)/(c_S1 c_S2 (a1+a2))``
    (> 0 understeer).  Independent of speed in the linear model.
    """
    return p.m * stability_margin(p) / (p.c_S1 * p.c_S2 * _L(p))


def yaw_rate_gain(p: LinearSingleTrackParams) -> Any:
    """Steady yaw-rate gain ``ω_st/δ0`` [1/s], Eq. (4.119)."""
    _, omega = steady_state(p, 1.0)
    return omega


def step_response(p: LinearSingleTrackParams, delta0: Any, t: Any) -> tuple[Any, Any]:
    """Closed-form response to a steering step ``δ = δ0`` at ``t = 0`` from rest (``β = ω = 0``).

    ``x(t) = (E - exp(A t)) x_st`` with ``x_st = -A⁻¹ B δ0`` (4.109); ``t`` is an array of times
    [s].  Returns ``(β(t), ω(t))``.  Requires a scalar speed.
    """
    A, _ = state_matrices(p)
    beta_st, omega_st = steady_state(p, delta0)
    x_st = jnp.stack([beta_st, omega_st])
    t = jnp.atleast_1d(jnp.asarray(t, dtype=jnp.float64))
    expm = jax.vmap(lambda tk: jax.scipy.linalg.expm(A * tk))(t)
    x = x_st[None, :] - jnp.einsum("kij,j->ki", expm, x_st)
    return x[:, 0], x[:, 1]


def cg_from_axle_loads(a: Any, F_z1: Any, F_z2: Any) -> tuple[Any, Any]:
    """Centre-of-gravity position ``(a1, a2)`` [m] from the axle loads, Eq. (4.128) inverted."""
    check("cg_from_axle_loads", "a", a, "m", gt=0.0)
    check("cg_from_axle_loads", "F_z1", F_z1, "N", gt=0.0)
    check("cg_from_axle_loads", "F_z2", F_z2, "N", gt=0.0)
    G = F_z1 + F_z2
    return a * F_z2 / G, a * F_z1 / G


def stability_sum(a1: Any, a2: Any, F_y1: Any, F_y2: Any) -> Any:
    """Yaw moment ``a1 F_y1 - a2 F_y2`` [N m] of the side forces; < 0 is stabilising, Eq. (4.132)."""
    return a1 * F_y1 - a2 * F_y2
