"""Anti-lock braking (notes, section 3.3.5) and braking with the planar pitch model.

The reusable ABS law (pure JAX, vectorised over any number of wheels)
---------------------------------------------------------------------
* Rolling condition, Eq. (3.35): ``r_D dOmega/dt = xdd`` (:func:`rolling_wheel_acceleration`);
  with ``|xdd| <= mu g`` (Eq. (3.17)) the wheel deceleration of a wheel that does not lock is
  bounded by Eq. (3.36), ``|dOmega/dt| <= |xdd| / r_D`` (:func:`wheel_deceleration_limit`).  A
  wheel decelerating faster than ``a_dec / r_D`` (``a_dec`` a design value of ``mu g`` on a dry
  road, with margin) is about to lock.
* The slip as second control variable: a reference speed is estimated from the wheel speeds
  (:func:`reference_speed_rate`: it follows the fastest wheel, but never falls faster than a
  plausible vehicle deceleration ``a_ref``), the slip of every wheel is computed against it
  (:func:`reference_slip`).
* Three-way valve (:func:`valve_mode`): *decrease* when a wheel decelerates faster than
  ``a_dec`` or its slip exceeds ``s_dec`` (or, already beyond ``s_hold``, it still decelerates
  faster than the reference speed by ``a_slip``); *hold* while the slip lies beyond ``s_hold`` or the
  wheel re-accelerates faster than ``a_acc`` (it is recovering); *increase* otherwise.  Below the
  limit speed ``v_min`` no control occurs (the reference speed is too imprecise there) and the
  pressure follows the driver.
* Brake torque (pressure) build-up (:func:`brake_torque_rate`): increase at most with
  ``rate_inc``, decrease with ``rate_dec`` -- slower than the increase, as the notes require "to
  prevent vibrations" -- never above the driver's demand and never below zero.

The wheel angular accelerations are those of the model (an ideal differentiation of the measured
wheel speeds); sensor noise and valve dead times are left out.  ``valve_mode`` returns
``-1 / 0 / +1`` (decrease / hold / increase) so that it can be logged.

Braking with the pitch model
----------------------------
:data:`MODEL` (``pitch_plane_abs``) closes the loop around :mod:`vehdyn.models.pitch_plane`:
states are the 14 states of the pitch model, the two axle brake torques ``M_B1``, ``M_B2`` and the
reference speed ``v_ref``; the input is the driver's total brake torque demand ``M_B``, split
with the fixed distribution ``nu`` (front share).  With ``AbsParams.enabled = False`` the same
brake hydraulics act without control (wheels may lock).  :func:`braking_test` runs a straight
stop and returns the figures of merit.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

import vehdyn
from vehdyn.analysis.pitch import rolling_state
from vehdyn.core.model import Model
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.models import pitch_plane as pp

__all__ = [
    "MODEL",
    "AbsBrakingParams",
    "AbsParams",
    "brake_torque_rate",
    "braking_test",
    "initial_state",
    "reference_slip",
    "reference_speed_rate",
    "rolling_wheel_acceleration",
    "valve_mode",
    "wheel_deceleration_limit",
]


@parameters
class AbsParams(ParamsBase):
    """Parameters of the ABS law and of the brake hydraulics (section 3.3.5)."""

    enabled: bool = param(
        "", "ABS active (False: the brake torque follows the driver)", static=True
    )
    nu: float = param("-", "front share of the brake torque (fixed distribution)", ge=0, le=1)
    s_hold: float = param("-", "slip magnitude beyond which the pressure is held", gt=0, lt=1)
    s_dec: float = param("-", "slip magnitude beyond which the pressure is decreased", gt=0, lt=1)
    a_dec: float = param(
        "m/s^2", "wheel deceleration r_D |dOmega/dt| that triggers a decrease, Eq. (3.36)", gt=0
    )
    a_acc: float = param("m/s^2", "wheel re-acceleration above which the pressure is held", gt=0)
    rate_inc: float = param("N m/s", "brake torque increase rate (per axle)", gt=0)
    rate_dec: float = param("N m/s", "brake torque decrease rate (per axle)", gt=0)
    tau_b: float = param("s", "time constant of the brake torque following the demand", gt=0)
    v_min: float = param("m/s", "limit speed below which no control occurs", gt=0)
    a_ref: float = param("m/s^2", "largest deceleration of the reference speed", gt=0)
    tau_ref: float = param("s", "time constant of the reference speed following the wheels", gt=0)
    a_slip: float = param(
        "m/s^2", "wheel deceleration beyond the reference's that ends a hold", gt=0
    )

    def _validate(self) -> None:
        if not self.s_dec > self.s_hold:
            self._fail("s_dec", f"> s_hold = {float(self.s_hold):g}")
        if not self.rate_dec < self.rate_inc:
            self._fail(
                "rate_dec",
                f"< rate_inc = {float(self.rate_inc):g} (the decrement slower than the increment, section 3.3.5)",
            )


# --------------------------------------------------------------------------- the ABS law
def rolling_wheel_acceleration(xdd: Any, r_D: Any) -> Any:
    """Angular acceleration ``dOmega/dt = xdd / r_D`` [rad/s^2] of a rolling wheel, Eq. (3.35)."""
    return xdd / r_D


def wheel_deceleration_limit(mu: Any, r_D: Any, g: float = G_NOTES) -> Any:
    """Largest angular deceleration ``|dOmega/dt| = mu g / r_D`` [rad/s^2] of a wheel that does
    not lock on a road of friction ``mu``, Eq. (3.36) with ``|xdd| = mu g`` (Eq. (3.17))."""
    return mu * g / r_D


def reference_speed_rate(v_ref: Any, v_wheels: Any, p: AbsParams) -> Any:
    """``dv_ref/dt`` [m/s^2]: follow the fastest wheel speed ``max r_D Omega_i`` with the time
    constant ``tau_ref``, but fall at most with ``a_ref`` (wheels in slip are slower than the
    vehicle; a plausible largest vehicle deceleration bounds the estimate).  On low friction the
    estimate falls faster than the vehicle, the slips are under-estimated and the wheels may lock
    -- the problem the notes describe for icy roads."""
    v_max = jnp.max(jnp.atleast_1d(v_wheels))
    return jnp.maximum((v_max - v_ref) / p.tau_ref, -p.a_ref)


def reference_slip(v_wheel: Any, v_ref: Any) -> Any:
    """Brake slip against the reference speed, ``(r_D Omega - v_ref) / v_ref`` [-] (negative when
    braking, as Eq. (2.51)); the reference speed is held above 0.1 m/s in the division."""
    return (v_wheel - v_ref) / jnp.maximum(v_ref, 0.1)


def valve_mode(slip: Any, a_wheel: Any, v_ref: Any, dv_ref: Any, p: AbsParams) -> Any:
    """Valve position per wheel: -1 decrease, 0 hold, +1 increase (module docstring).

    ``slip`` from :func:`reference_slip`, ``a_wheel = r_D dOmega/dt`` [m/s^2] the measured wheel
    (circumferential) acceleration, ``v_ref`` [m/s] and ``dv_ref`` [m/s^2] the reference speed and
    its slope.  A wheel beyond ``s_hold`` that still decelerates faster than the reference by
    ``a_slip`` is running into deeper slip (the held torque exceeds what the road takes, typical
    on ice, where the wheel deceleration stays below the dry-road threshold ``a_dec``): decrease.
    Below ``v_min`` or with the ABS disabled the valve stays open (+1).
    """
    sinking = (slip < -p.s_hold) & (a_wheel < dv_ref - p.a_slip)
    dec = (a_wheel < -p.a_dec) | (slip < -p.s_dec) | sinking
    hold = (slip < -p.s_hold) | (a_wheel > p.a_acc)
    mode = jnp.where(dec, -1.0, jnp.where(hold, 0.0, 1.0))
    active = (v_ref > p.v_min) & p.enabled
    return jnp.where(active, mode, 1.0)


def brake_torque_rate(mode: Any, M_B: Any, demand: Any, p: AbsParams) -> Any:
    """``dM_B/dt`` [N m/s] of the brake torque for a valve ``mode`` (-1, 0, +1).

    The torque follows the driver's ``demand`` with the time constant ``tau_b``, rising at most
    with ``rate_inc``; *hold* stops any rise, *decrease* lowers it with ``rate_dec``; it never
    exceeds the demand (released quickly) and never drops below zero.
    """
    follow = (demand - M_B) / p.tau_b
    inc = jnp.minimum(follow, p.rate_inc)
    hold = jnp.minimum(follow, 0.0)
    dec = jnp.minimum(follow, -p.rate_dec)
    rate = jnp.where(mode > 0.5, inc, jnp.where(mode < -0.5, dec, hold))
    return jnp.maximum(rate, -M_B / p.tau_b)  # soft floor at zero torque


# --------------------------------------------------------------------------- closed loop
@parameters
class AbsBrakingParams(ParamsBase):
    """The planar vehicle with its brake system and ABS."""

    vehicle: pp.PitchPlaneParams = param("", "planar pitch model")
    abs: AbsParams = param("", "ABS and brake hydraulics")


_N = len(pp.STATES)
STATES = SignalLayout.of(
    "AbsBrakingState",
    *pp.STATES.describe(),
    ("M_Bc1", "N m", "front brake torque (axle) set by the hydraulics"),
    ("M_Bc2", "N m", "rear brake torque (axle) set by the hydraulics"),
    ("v_ref", "m/s", "ABS reference speed"),
)
INPUTS = SignalLayout.of("AbsBrakingInput", ("M_B", "N m", "driver's total brake torque demand"))
OUTPUTS = SignalLayout.of(
    "AbsBrakingOutput",
    *(s for s in pp.OUTPUTS.describe() if s[0] not in ("T_B1", "T_B2")),
    ("T_B1", "N m", "front brake torque acting"),
    ("T_B2", "N m", "rear brake torque acting"),
    ("mode_1", "-", "front valve: -1 decrease, 0 hold, 1 increase"),
    ("mode_2", "-", "rear valve"),
    ("s_ref1", "-", "front slip against the reference speed"),
    ("s_ref2", "-", "rear slip against the reference speed"),
)


def _loop(x: Any, u: Any, p: AbsBrakingParams) -> tuple[Any, Any, dict[str, Any]]:
    xv, M_B1, M_B2, v_ref = x[:_N], x[_N], x[_N + 1], x[_N + 2]
    veh, ab = p.vehicle, p.abs
    u_v = pp.INPUTS.pack(M_A1=0.0, M_A2=0.0, M_B1=M_B1, M_B2=M_B2)
    zdot, f = pp.dynamics(xv, u_v, veh)
    sv = pp.STATES.unpack(xv)
    R = veh.R
    # wheel-speed sensors see the wheel rotation relative to the wheel body
    v_w = jnp.stack([R * sv.phid_R1, R * sv.phid_R2])
    a_w = R * jnp.stack([zdot[4], zdot[6]])
    slip = reference_slip(v_w, v_ref)
    dv_ref = reference_speed_rate(v_ref, v_w, ab)
    mode = valve_mode(slip, a_w, v_ref, dv_ref, ab)
    demand = INPUTS.unpack(u).M_B
    D = jnp.stack([ab.nu * demand, (1.0 - ab.nu) * demand])
    M = jnp.stack([M_B1, M_B2])
    dM = brake_torque_rate(mode, M, D, ab)
    dx = jnp.concatenate([xv[7:], zdot, dM, dv_ref[None]])
    f.update(mode_1=mode[0], mode_2=mode[1], s_ref1=slip[0], s_ref2=slip[1], a_x=zdot[0])
    return dx, zdot, f


def rhs(t: Any, x: Any, u: Any, p: AbsBrakingParams) -> Any:
    return _loop(x, u, p)[0]


def outputs(t: Any, x: Any, u: Any, p: AbsBrakingParams) -> dict[str, Any]:
    _, _, f = _loop(x, u, p)
    return {name: f[name] for name in OUTPUTS.names}


MODEL = Model(
    name="pitch_plane_abs",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=AbsBrakingParams,
    rhs=rhs,
    output_fn=outputs,
    description="planar pitch model with brake hydraulics and the ABS of section 3.3.5",
)


def initial_state(p: AbsBrakingParams, v0: float, eq: dict[str, float] | None = None) -> Any:
    """Rolling at ``v0`` [m/s] from the static position, brakes released, ``v_ref = v0``."""
    xv = np.asarray(rolling_state(p.vehicle, v0, eq))
    return np.concatenate([xv, [0.0, 0.0, v0]])


def braking_test(
    p: AbsBrakingParams,
    *,
    v0: float,
    M_B: float,
    t_end: float | None = None,
    dt: float = 2e-4,
    save_every: int = 25,
    v_stop: float = 0.05,
    eq: dict[str, float] | None = None,
) -> tuple[Any, dict[str, float]]:
    """Straight stop from ``v0`` [m/s] with the brake demand ``M_B`` [N m] applied at t = 0.

    ``t_end`` defaults to whole seconds enough for a mean deceleration of ``0.35 mu g``; the
    step ``dt`` = 0.2 ms keeps RK4 stable down to standstill (tire slip stiffness ~ 1/(v+v_N)).

    Returns the result and the figures of merit: stopping time and distance (first sample with
    speed ``< v_stop``), mean deceleration ``v0^2 / (2 x_stop)``, the bound ``v0^2 / (2 mu g)``,
    the mean brake slips ``kappa_i = (R phid_Ri - v) / v`` (in [-1, 0]) while the vehicle is
    faster than ``v_min`` and the brake slip of the tire's force peak at the nominal load
    (``kappa_peak = -s_M / (1 + s_M)``, the TMeasy slip ``s_M`` of Eq. (2.51) converted), the
    share of that time a wheel was locked (wheel speed below 5 % of the vehicle speed), and the
    largest pitch angle.
    """
    if t_end is None:  # long enough for a mean deceleration of 0.35 mu g, whole seconds
        t_end = float(np.ceil(v0 / (0.35 * float(p.vehicle.mu) * float(p.vehicle.g))) + 1.0)
    x0 = initial_state(p, v0, eq)
    res = vehdyn.simulate(MODEL, p, x0, {"M_B": M_B}, t_end=t_end, dt=dt, save_every=save_every)
    t = np.asarray(res.t)
    v = np.asarray(res["xd_A"])
    x = np.asarray(res["x_A"])
    stopped = np.nonzero(v < v_stop)[0]
    k = int(stopped[0]) if stopped.size else len(t) - 1
    x_stop = float(x[k] - x[0])
    mu, g = float(p.vehicle.mu), float(p.vehicle.g)
    fast = (v > float(p.abs.v_min)) & (np.arange(len(t)) <= k)
    R = float(p.vehicle.R)
    vs = np.maximum(v, 1e-3)
    kappa = [(R * np.asarray(res[n]) - v) / vs for n in ("phid_R1", "phid_R2")]
    locked = (kappa[0] < -0.95) | (kappa[1] < -0.95)  # wheel speed below 5 % of the vehicle's
    tp = p.vehicle.tire1
    s_M = float(tp.sMx_N) * mu / (float(tp.FMx_N) / float(tp.Fz_N))  # peak slip at F_z^N
    metrics = {
        "stopped": bool(stopped.size),
        "t_stop": float(t[k]),
        "x_stop": x_stop,
        "x_bound": v0**2 / (2.0 * mu * g),
        "a_mean": v0**2 / (2.0 * x_stop) if x_stop > 0 else float("nan"),
        "kappa1_mean": float(np.mean(kappa[0][fast])) if fast.any() else float("nan"),
        "kappa2_mean": float(np.mean(kappa[1][fast])) if fast.any() else float("nan"),
        "kappa_peak": -s_M / (1.0 + s_M),
        "locked_share": float(np.mean(locked[fast])) if fast.any() else float("nan"),
        "beta_max": float(np.max(np.asarray(res["beta_A"]))),
    }
    return res, metrics
