"""Equilibrium, steady drive and brake pitch, anti-dive / anti-squat and the brake pitch pole.

Section 3.4 of the notes, for :mod:`vehdyn.models.pitch_plane`:

* :func:`equilibrium` -- the static position by Newton's method on the equations of motion at
  rest (Eqs. (3.48)-(3.53)); the wheel loads and spring forces equal Eq. (3.54).
* :func:`steady_pitch` -- the linear solve of Eqs. (3.58)-(3.60) for given drive and brake
  torques, and the displacements of Eq. (3.62): steady acceleration, force changes, wheel
  travels, heave and pitch angle.
* :func:`anti_dive` -- the share of the load transfer carried by the suspension kinematics
  instead of the springs, per axle; :func:`full_anti_dive_slopes` -- the kinematic slopes
  ``dx_i/dz_i`` that leave the springs unloaded in steady braking (100 % anti-dive/anti-lift).
* :func:`pitch_pole` -- the brake (or drive) pitch pole from the motions of the wheel contact
  points (section 3.4.5, Fig. 3.9).
* :func:`rolling_state` -- a state vector at the equilibrium, rolling without slip at speed v.

Everything is plain NumPy/JAX on concrete parameter sets (call outside ``jax.jit``).
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn import tire
from vehdyn.core.errors import ParameterError, SimulationError
from vehdyn.core.params import check_choice
from vehdyn.models import pitch_plane as pp

__all__ = [
    "anti_dive",
    "brake_split",
    "equilibrium",
    "full_anti_dive_slopes",
    "pitch_pole",
    "rolling_state",
    "steady_pitch",
    "tire_stiffness",
]

_EQ_UNKNOWNS = ("z_A", "beta_A", "z_1", "z_2")


def _state(q: dict[str, Any], v: float = 0.0, R: float = 1.0) -> Any:
    x = dict.fromkeys(pp.STATES.names, 0.0)
    x.update(q)
    x["xd_A"] = v
    x["phid_R1"] = v / R
    x["phid_R2"] = v / R
    return pp.STATES.pack(x)


def _eq_residual(y: Any, p: pp.PitchPlaneParams) -> Any:
    q = dict(zip(_EQ_UNKNOWNS, y, strict=True))
    zdot, _ = pp.dynamics(_state(q), jnp.zeros(len(pp.INPUTS)), p)
    # accelerations are M^-1 Q with a regular M, so zdot = 0 <=> Q = 0
    return zdot[jnp.array([1, 2, 3, 5])]


_EQ_RESIDUAL = jax.jit(_eq_residual)
_EQ_JACOBIAN = jax.jit(jax.jacfwd(_eq_residual))
_FORCES = jax.jit(lambda q, u, p: pp.forces(q, jnp.zeros(7), u, p))
_KINEMATICS = jax.jit(lambda q, p: pp.wheel_kinematics(q, jnp.zeros(7), p))


def equilibrium(
    p: pp.PitchPlaneParams, *, tol: float = 1e-10, max_iter: int = 50
) -> dict[str, float]:
    """Static position and forces of the vehicle at rest (no drive, no brake torques).

    Newton's method on ``Q(z_A, beta_A, z_1, z_2) = 0`` (the generalised forces of Eqs.
    (3.50)-(3.52) at zero speeds), with the Jacobian from ``jax.jacfwd``.  Returns the positions
    and the wheel loads ``F_z1, F_z2``, spring forces ``F_F1, F_F2`` and longitudinal forces
    (zero), which equal Eq. (3.54) (:func:`vehdyn.models.pitch_plane.static_loads`).

    Raises :class:`~vehdyn.SimulationError` if Newton does not converge (e.g. a tire lifts off).
    """
    u0 = jnp.zeros(len(pp.INPUTS))
    res = lambda y: _EQ_RESIDUAL(jnp.asarray(y), p)  # noqa: E731
    jac = lambda y: _EQ_JACOBIAN(jnp.asarray(y), p)  # noqa: E731
    s0 = pp.static_loads(p)
    n = p.n_tires
    # start: springs at their static force, tires at the linear deflection
    z1 = float((s0["F_F1"] - p.F_F1_0) / p.c_A1)
    z2 = float((s0["F_F2"] - p.F_F2_0) / p.c_A2)
    d1 = float(tire.static_deflection(s0["F_z1"] / n, p.tire1))
    d2 = float(tire.static_deflection(s0["F_z2"] / n, p.tire2))
    beta = ((-d2 - z2) - (-d1 - z1)) / float(p.a1 + p.a2)
    y = np.array([-d1 - z1 + float(p.a1) * beta, beta, z1, z2])
    for _ in range(max_iter):
        r = np.asarray(res(y))
        if not np.all(np.isfinite(r)):
            break
        step = np.linalg.solve(np.asarray(jac(y)), -r)
        y = y + step
        if np.max(np.abs(step)) < tol:
            break
    else:
        raise SimulationError(f"equilibrium: Newton did not converge in {max_iter} iterations")
    r = np.asarray(res(y))
    if not (np.all(np.isfinite(r)) and np.max(np.abs(r)) < 1e-6):
        raise SimulationError(f"equilibrium: no static position found (residual {r})")
    q = dict(zip(_EQ_UNKNOWNS, (float(v) for v in y), strict=True))
    f = _FORCES(_state(q)[:7], u0, p)
    out = dict(q)
    for key in ("F_z1", "F_z2", "F_F1", "F_F2", "F_x1", "F_x2"):
        out[key] = float(f[key])
    return out


def rolling_state(p: pp.PitchPlaneParams, v: float, eq: dict[str, float] | None = None) -> Any:
    """State vector at the static position (``eq`` from :func:`equilibrium`, computed if None),
    rolling at speed ``v`` [m/s] without slip (``phid_Ri = v / R``)."""
    if eq is None:
        eq = equilibrium(p)
    return _state({k: eq[k] for k in _EQ_UNKNOWNS}, v, float(p.R))


def brake_split(M_B: Any, nu: float) -> tuple[Any, Any]:
    """Front and rear brake torques ``(nu M_B, (1 - nu) M_B)`` of a fixed distribution.

    ``nu`` [-] is the front share of the brake torque; it must lie in [0, 1].
    """
    nu_f = float(np.asarray(nu))
    if not (np.isfinite(nu_f) and 0.0 <= nu_f <= 1.0):
        raise ParameterError(f"brake distribution nu = {nu_f:.6g} [-]: expected in [0, 1]")
    return nu_f * M_B, (1.0 - nu_f) * M_B


def tire_stiffness(F_z_axle: float, tp: tire.TMeasyParams, n_tires: float) -> float:
    """Radial stiffness of an axle [N/m] (``n_tires`` tires) at the axle load ``F_z_axle``,
    the tangent ``dF_z/d dz`` of Eq. (2.36): ``c = sqrt(a1^2 + 4 a2 F_z)``."""
    a1, a2 = (float(v) for v in tire.radial_coefficients(tp))
    return float(n_tires * np.sqrt(a1**2 + 4.0 * a2 * F_z_axle / n_tires))


def steady_pitch(
    p: pp.PitchPlaneParams,
    *,
    M_A1: float = 0.0,
    M_A2: float = 0.0,
    M_B1: float = 0.0,
    M_B2: float = 0.0,
    eq: dict[str, float] | None = None,
) -> dict[str, float]:
    """Steady drive or brake pitch, Eqs. (3.58)-(3.62).

    Rolling without slip (Eq. (3.57)), constant pitch and wheel travel (Eq. (3.56)).  Unknowns of
    the linear system (3.58)-(3.60): acceleration ``a_x`` and the acceleration-dependent forces
    ``F_x1, F_x2, F_z1, F_z2, F_F1, F_F2`` (superscript ``a`` in the notes); then Eq. (3.62) with
    the linear springs ``c_Ai`` and the tangent tire stiffness at the static load gives the wheel
    travels ``z_1, z_2`` and the heave ``z_A`` and pitch ``beta_A`` of the chassis (all as changes
    from the static position).  Brake torques act as ``T_Bi = M_Bi`` (forward rolling).
    The kinematic slopes are taken at the static wheel travels; ``beta_susp = (z_1 - z_2) /
    (a1 + a2)`` is the part of the pitch due to the suspension alone.
    """
    if eq is None:
        eq = equilibrium(p)
    k = _KINEMATICS(jnp.asarray(rolling_state(p, 0.0, eq)[:7]), p)
    x1, b1, x2, b2 = (float(k[n]) for n in ("dx1", "db1", "dx2", "db2"))
    m1, m2 = float(p.m_RK1 + p.m_R1), float(p.m_RK2 + p.m_R2)
    mG = float(p.m_A) + m1 + m2
    a, b, hR, R = float(p.a1), float(p.a2), float(p.h_R), float(p.R)
    T1, T2 = float(p.Theta_R1), float(p.Theta_R2)
    h = hR + R  # Eq. (3.49)
    # unknowns y = [a_x, F_x1, F_x2, F_z1, F_z2, F_F1, F_F2]
    A = np.zeros((7, 7))
    rhs = np.zeros(7)
    A[0, :3] = [mG, -1.0, -1.0]  # (3.58) 1st
    A[1, 3:5] = [1.0, 1.0]  # (3.58) 2nd
    A[2, :5] = [-hR * (m1 + m2) + (T1 + T2) / R, h, h, a, -b]  # (3.58) 3rd
    A[3, [0, 1, 3, 5]] = [x1 * m1 + b1 * T1 / R, -x1 + b1 * R, -1.0, 1.0]  # (3.59) 1st
    rhs[3] = b1 * M_A1
    A[4, [0, 1]] = [T1 / R, R]  # (3.59) 2nd
    rhs[4] = M_A1 - M_B1
    A[5, [0, 2, 4, 6]] = [x2 * m2 + b2 * T2 / R, -x2 + b2 * R, -1.0, 1.0]  # (3.60) 1st
    rhs[5] = b2 * M_A2
    A[6, [0, 2]] = [T2 / R, R]  # (3.60) 2nd
    rhs[6] = M_A2 - M_B2
    y = np.linalg.solve(A, rhs)
    a_x, F_x1, F_x2, F_z1, F_z2, F_F1, F_F2 = (float(v) for v in y)
    # Eq. (3.62)
    c_R1 = tire_stiffness(eq["F_z1"], p.tire1, float(p.n_tires))
    c_R2 = tire_stiffness(eq["F_z2"], p.tire2, float(p.n_tires))
    z1, z2 = F_F1 / float(p.c_A1), F_F2 / float(p.c_A2)
    r1, r2 = -F_z1 / c_R1 - z1, -F_z2 / c_R2 - z2
    beta = (r2 - r1) / (a + b)
    z_A = r1 + a * beta
    return {
        "a_x": a_x,
        "F_x1": F_x1,
        "F_x2": F_x2,
        "F_z1": F_z1,
        "F_z2": F_z2,
        "F_F1": F_F1,
        "F_F2": F_F2,
        "z_1": z1,
        "z_2": z2,
        "z_A": z_A,
        "beta_A": beta,
        "beta_susp": (z1 - z2) / (a + b),
        "pitch_per_accel": beta / a_x if a_x != 0 else float("nan"),
    }


def anti_dive(p: pp.PitchPlaneParams, nu: float, *, drive: bool = False) -> dict[str, float]:
    """Anti-dive / anti-lift (braking) or anti-squat (``drive=True``) shares of both axles.

    ``1 - F_Fi^a / F_zi^a``: 0 when the springs take the whole load transfer, 1 when the
    kinematics take all of it (no spring deflection), from :func:`steady_pitch` with a unit
    torque split ``nu`` (front share) onto the brakes or the drives.
    """
    M1, M2 = brake_split(1000.0, nu)
    kw = {"M_A1": M1, "M_A2": M2} if drive else {"M_B1": M1, "M_B2": M2}
    st = steady_pitch(p, **kw)
    return {
        "front": 1.0 - st["F_F1"] / st["F_z1"],
        "rear": 1.0 - st["F_F2"] / st["F_z2"],
        "beta_per_accel": st["pitch_per_accel"],
    }


def full_anti_dive_slopes(p: pp.PitchPlaneParams, nu: float) -> tuple[float, float]:
    """Slopes ``dx_1/dz_1``, ``dx_2/dz_2`` (with ``dbeta_i/dz_i = 0``) that leave both springs
    unloaded in steady braking with the front share ``nu`` (100 % anti-dive and anti-lift).

    The first, second, third and the spin equations of (3.58)-(3.60) do not contain the
    kinematics; they give ``a_x``, ``F_xi``, ``F_zi``.  The remaining rows with ``F_Fi = 0`` give
    ``dx_i/dz_i = F_zi / (m_i a_x - F_xi)``.
    """
    M1, M2 = brake_split(1000.0, nu)
    p0 = p.replace(kin1=pp.linear_kinematics(0.0, 0.0), kin2=pp.linear_kinematics(0.0, 0.0))
    st = steady_pitch(p0, M_B1=M1, M_B2=M2)
    m1, m2 = float(p.m_RK1 + p.m_R1), float(p.m_RK2 + p.m_R2)
    s1 = st["F_z1"] / (m1 * st["a_x"] - st["F_x1"])
    s2 = st["F_z2"] / (m2 * st["a_x"] - st["F_x2"])
    return float(s1), float(s2)


def pitch_pole(
    p: pp.PitchPlaneParams, *, mode: str = "brake", eq: dict[str, float] | None = None
) -> dict[str, float]:
    """Pitch pole from the motions of the wheel contact points (section 3.4.5, Fig. 3.9).

    With brake torques supported by the wheel bodies, a braked wheel moves with its wheel body;
    its contact point (a distance ``R`` below the wheel centre) moves with
    ``dx_P/dz = dx_i/dz_i - R dbeta_i/dz_i`` per unit of wheel travel (``mode="brake"``).  With
    drive torques taken by the chassis the wheel centre path counts, ``dx_P/dz = dx_i/dz_i``
    (``mode="drive"``).  The pole is the intersection of the normals to both paths through the
    contact points (front at ``x = a1``, rear at ``x = -a2``, ground level):
    ``h_P = l t1 t2 / (t2 - t1)``, ``x_P = a1 + l t2 / (t1 - t2)`` with ``t_i = dx_P/dz``, ``l =
    a1 + a2``; ``x_P`` from the chassis centre of gravity (forward positive), ``h_P`` above the
    road.  Parallel paths (``t1 == t2``) put the pole at infinity (``inf``).
    """
    check_choice("pitch_pole: mode", mode, ("brake", "drive"))
    if eq is None:
        eq = equilibrium(p)
    k = _KINEMATICS(jnp.asarray(rolling_state(p, 0.0, eq)[:7]), p)
    R = float(p.R)
    t1 = float(k["dx1"]) - (R * float(k["db1"]) if mode == "brake" else 0.0)
    t2 = float(k["dx2"]) - (R * float(k["db2"]) if mode == "brake" else 0.0)
    length = float(p.a1 + p.a2)
    if abs(t2 - t1) < 1e-12:
        return {"x_P": float("inf"), "h_P": float("inf"), "t1": t1, "t2": t2}
    s = length * t2 / (t1 - t2)
    return {"x_P": float(p.a1) + s, "h_P": -s * t1, "t1": t1, "t2": t2}
