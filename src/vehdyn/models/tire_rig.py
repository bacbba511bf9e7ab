"""Tire on a flat-track test rig (notes, Fig. 2.4), simulated with the dynamic TMeasy tire.

The track runs at the constant speed ``v``; the rig prescribes the wheel load ``F_z``, the
camber angle ``gamma``, the slip angle ``alpha`` and the longitudinal slip ``kappa`` (the wheel
speed is set so that the regularised slip of Eq. (2.51) equals ``kappa``; valid for
``kappa < 1``).  Contact-point velocities: ``v_x = v cos(alpha)``, ``v_y = -v sin(alpha)``, so a
freely rolling tire has ``s_y = tan(alpha)``.  The loaded radius follows from the prescribed load
(inverse of Eq. (2.36), ``Δr = Δz / cos(gamma)``), the rolling radius from Eq. (2.6).

States: the tire deflections ``x_e``, ``y_e`` of :mod:`vehdyn.tire.dynamics`.  Outputs: dynamic
and steady-state forces and the vertical torque ``M_z = M_S + M_B`` (bore torque from
``omega_n = Omega sin(gamma)``, Eq. (2.69)).

Slow sweeps give the steady-state curves (the relaxation length is a few decimetres); a step in
the slip angle shows the force build-up.  :func:`sweep` runs one such test;
:func:`steady_state_curve` holds each operating point of a grid until the dynamic tire has
settled (a batch of runs) and returns the final outputs.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.model import Model
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.result import SimResult
from vehdyn.core.signals import SignalLayout
from vehdyn.tire.dynamics import dynamic_forces
from vehdyn.tire.forces import (
    bore_torque,
    camber_slip,
    contact_length,
    rolling_radius,
    self_aligning_torque,
    static_deflection,
    transport_velocity,
)
from vehdyn.tire.params import TMeasyParams

__all__ = ["MODEL", "TireRigParams", "steady_state_curve", "sweep"]


@parameters
class TireRigParams(ParamsBase):
    """Flat-track tire test rig."""

    tire: TMeasyParams = param("", "tire parameters")
    v: float = param("m/s", "track speed", ge=0)
    mu: float = param("-", "track friction relative to the tire's reference", gt=0)


STATES = SignalLayout.of(
    "TireRigState",
    ("x_e", "m", "longitudinal tire deflection"),
    ("y_e", "m", "lateral tire deflection"),
)
INPUTS = SignalLayout.of(
    "TireRigInput",
    ("alpha", "rad", "slip angle"),
    ("kappa", "-", "prescribed longitudinal slip (< 1)"),
    ("gamma", "rad", "camber angle"),
    ("F_z", "N", "wheel load"),
)
OUTPUTS = SignalLayout.of(
    "TireRigOutput",
    ("F_x", "N", "longitudinal force (dynamic tire)"),
    ("F_y", "N", "lateral force (dynamic tire)"),
    ("M_z", "N m", "vertical torque M_S + M_B (dynamic side force)"),
    ("F_x_ss", "N", "steady-state longitudinal force"),
    ("F_y_ss", "N", "steady-state lateral force"),
    ("M_z_ss", "N m", "steady-state vertical torque"),
    ("s_x", "-", "longitudinal slip"),
    ("s_y", "-", "lateral slip"),
    ("omega", "rad/s", "wheel speed"),
)


def _evaluate(x: Any, u: Any, p: TireRigParams) -> dict[str, Any]:
    s = STATES.unpack(x)
    i = INPUTS.unpack(u)
    tp = p.tire
    dz = static_deflection(i.F_z, tp)
    dr = dz / jnp.cos(i.gamma)
    r_D = rolling_radius(dr, tp)
    L = contact_length(dr, tp.r0)
    v_x = p.v * jnp.cos(i.alpha)
    v_y = -p.v * jnp.sin(i.alpha)
    omega = (v_x + i.kappa * tp.v_N) / ((1.0 - i.kappa) * r_D)
    v_t = transport_velocity(omega, r_D, tp)
    s_x = (r_D * omega - v_x) / v_t
    s_y = -v_y / v_t
    s_g = camber_slip(omega, i.gamma, r_D, L, tp)
    d = dynamic_forces(s.x_e, s.y_e, s_x, s_y, omega, r_D, i.F_z, tp, p.mu, s_g)
    M_B = bore_torque(omega * jnp.sin(i.gamma), omega, r_D, d.steady, tp)
    return {
        "d": d,
        "F_x": d.F_x,
        "F_y": d.F_y,
        "M_z": self_aligning_torque(d.steady._replace(F_y=d.F_y), L) + M_B,
        "F_x_ss": d.steady.F_x,
        "F_y_ss": d.steady.F_y,
        "M_z_ss": self_aligning_torque(d.steady, L) + M_B,
        "s_x": s_x,
        "s_y": s_y,
        "omega": omega,
    }


def rhs(t: Any, x: Any, u: Any, p: TireRigParams) -> Any:
    """Deflection rates of the dynamic tire."""
    d = _evaluate(x, u, p)["d"]
    return STATES.pack(x_e=d.dx_e, y_e=d.dy_e)


def outputs(t: Any, x: Any, u: Any, p: TireRigParams) -> dict[str, Any]:
    e = _evaluate(x, u, p)
    return {k: e[k] for k in OUTPUTS.names}


MODEL = Model(
    name="tire_rig",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=TireRigParams,
    rhs=rhs,
    output_fn=outputs,
    description="TMeasy tire on a flat-track test rig (dynamic tire, 2 states)",
)


def sweep(
    p: TireRigParams,
    *,
    alpha: Any = 0.0,
    kappa: Any = 0.0,
    gamma: Any = 0.0,
    F_z: Any = None,
    t_end: float = 2.0,
    dt: float = 1e-3,
    method: str = "semi_implicit_euler",
    save_every: int = 10,
) -> SimResult:
    """Run the rig; each of ``alpha``, ``kappa``, ``gamma``, ``F_z`` is a number, a callable
    ``f(t)`` or a ``(t, values)`` table (see :mod:`vehdyn.core.inputs`).  ``F_z`` defaults to the
    tire's nominal load.  Starts from the undeflected tire.
    """
    from vehdyn.core.simulate import simulate

    inputs = {
        "alpha": alpha,
        "kappa": kappa,
        "gamma": gamma,
        "F_z": float(np.asarray(p.tire.Fz_N)) if F_z is None else F_z,
    }
    return simulate(
        MODEL,
        p,
        {"x_e": 0.0, "y_e": 0.0},
        inputs,
        t_end=t_end,
        dt=dt,
        method=method,
        save_every=save_every,
    )


def steady_state_curve(
    p: TireRigParams,
    *,
    alpha: Any = 0.0,
    kappa: Any = 0.0,
    gamma: Any = 0.0,
    F_z: Any = None,
    t_end: float = 0.5,
    dt: float = 1e-3,
    method: str = "semi_implicit_euler",
) -> dict[str, np.ndarray]:
    """Steady state of the dynamic tire at each operating point (arrays broadcast together).

    Each point is held for ``t_end`` (many relaxation times: the deflection time constant is
    ``(d + G/v_T)/c``, a few ms to some 10 ms at speed); returns ``{output name: array}`` of the
    broadcast shape, plus the operating point itself and ``"settled"``: the largest
    ``|F - F_ss|`` over the outputs ``F_x``, ``F_y`` at the end [N] (the caller can check it).
    """
    from vehdyn.core.inputs import ConstantInput
    from vehdyn.core.simulate import simulate_batch

    fz = float(np.asarray(p.tire.Fz_N)) if F_z is None else F_z
    a, k, g, f = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (alpha, kappa, gamma, fz))
    )
    shape = a.shape
    u = np.stack([a.ravel(), k.ravel(), g.ravel(), f.ravel()], axis=-1)
    n_steps = round(t_end / dt)
    res = simulate_batch(
        MODEL,
        p,
        {"x_e": 0.0, "y_e": 0.0},
        ConstantInput(u),
        t_end=t_end,
        dt=dt,
        method=method,
        save_every=n_steps,
        batch_inputs=True,
        strict=True,
    )
    out = {name: np.asarray(res[name])[:, -1].reshape(shape) for name in OUTPUTS.names}
    out.update(alpha=a, kappa=k, gamma=g, F_z=f)
    out["settled"] = np.maximum(
        np.abs(out["F_x"] - out["F_x_ss"]), np.abs(out["F_y"] - out["F_y_ss"])
    )
    return out
