"""ABS per wheel for the full vehicle: the law of :mod:`vehdyn.control.abs` (section 3.3.5,
Eqs. (3.35), (3.36)) on four channels, with per-wheel reference speeds and friction estimates,
select-low on the rear axle, a differentiating wheel-speed filter and a valve dead time.

What changes against the idealised ECU of :mod:`vehdyn.control.abs`:

* **wheel acceleration measured, not known**: ``a_w = r_D (omega - omega_f) / tau_d`` with the
  filter state ``omega_f`` (``d omega_f/dt = (omega - omega_f) / tau_d``): a first-order
  differentiator of the measured wheel speed, lagging by ``tau_d``;
* **valve dead time**: the valve mode reaches the modulator through two first-order stages of
  ``t_dead / 2`` each (an Erlang-2 approximation of the dead time ``t_dead``; a fixed-step ODE has
  no delay line); the modulator's torque gradients ``rate_inc``, ``rate_pulse``, ``rate_dec`` are
  those of :class:`~vehdyn.control.abs.AbsParams`, per wheel;
* **per-wheel reference speed**: each wheel's reference is the wheel-plane speed of a car at
  ``v_ref`` with the yaw rate, the side-slip estimate ``beta`` and the road-wheel angles
  ``steer`` (:func:`wheel_reference`; ``v_ref - yaw_rate y_i`` straight ahead, ``y_i =
  +-track / 2`` left positive: in a turn the inner wheels are slower, and a wheel running at a
  slip angle turns slower than its centre moves -- without that projection the ABS reads the
  cornering of an ESC intervention as brake slip and releases the ESC's brake); the vehicle
  reference ``v_ref`` follows the fastest wheel translated to the CG, ``r_D omega_i + v_ref -
  v_ref,i``, and falls at most with the deceleration estimate
  (:func:`~vehdyn.control.abs.reference_speed_rate`).  ``beta`` and ``steer`` are the
  vehicle's outputs (ideal estimates, as the ESC's ``beta``);
* **per-wheel friction estimate**: each wheel's road force from its spin equation
  (:func:`~vehdyn.control.abs.torque_balance_deceleration` applied to one wheel) divided by the
  mass share it carries (static share ``share_f`` plus the load transfer ``chi a_est / g`` of
  the estimated deceleration, ``chi = h / (2 L)``) gives the deceleration this wheel's friction
  allows; its peak hold ``a_mu[i]`` (:func:`~vehdyn.control.abs.friction_estimate_rate`) falls
  only while that wheel is released *and still decelerating against the reference* (its force
  is then at the friction limit; the one-wheel estimate would otherwise collapse as the released
  wheel's force vanishes) and scales the wheel's slip thresholds and pulse rate -- on a mu-split
  road the low-friction wheels get the tight thresholds;
* **reference margin**: with a measured (lagging) wheel acceleration the deceleration estimate
  is not exact, so the reference may fall faster than it by ``a_margin`` and ``a_min`` (the
  idealised ECU of :mod:`vehdyn.control.abs` has none); without them a reference that got
  ahead of the car stays ahead and the ABS releases for good;
* **select-low** on the rear axle (``select_low`` = 1; 0: individual control): both rear wheels get the more releasing of
  their two valve modes (the lower-friction wheel governs the axle: the rear side forces stay
  symmetric, the yaw moment of a mu-split stop comes from the front axle alone).

* **ESC interventions** (the input ``M_esc``, added to the demand): a wheel whose demand is
  mostly the ESC's is held at the ESC's slip target ``s_esc`` (released beyond it, held beyond
  ``0.8 s_esc``) instead of the ABS thresholds, builds up at the first build-up rate and does
  not adapt the friction estimate.  The ESC brakes the front outer wheel of an oversteering car
  to take away its side force as well (a slip past the force peak is intended); with the ABS
  thresholds (slip of the force peak, deceleration trigger) the modulator would undo the
  ESC's request -- on the full vehicle that cost the sine with dwell at 270 deg;
* **yaw-moment build-up delay** (GMA, on the front axle): a front wheel whose torque is above
  its partner's rises at most with ``rate_gma`` (on a mu-split road the high-friction wheel
  follows the low one slowly, giving the driver time to counter-steer; not for ESC requests);
* **reset after braking**: a wheel whose demand is below ``M_off`` returns to the state before
  its first cycle (cycle flag 0, friction estimate ``a_max``) with ``tau_reset``: a new brake
  application (the driver's or the ESC's) starts with the first build-up rate.

Below ``v_min`` no control occurs (the modulator follows the demand at the first-build-up rate);
the friction estimates adapt only above ``2 v_min``.  States: ``M`` (4,) acting
brake torques, ``cycle`` (4,) control-cycle flags, ``valve1``, ``valve2`` (4,) the dead-time
stages, ``omega_f`` (4,) the differentiator filter, ``a_mu`` (4,) friction estimates, ``v_ref``,
``a_est`` (vehicle reference speed and deceleration estimate).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import jax
import jax.numpy as jnp

from vehdyn.control import abs as law
from vehdyn.core.params import ParamsBase, param, parameters

__all__ = [
    "WheelAbsParams",
    "wheel_abs_initial_state",
    "wheel_abs_outputs",
    "wheel_abs_rhs",
    "wheel_reference",
]


@parameters
class WheelAbsParams(ParamsBase):
    """ABS on four wheels: the law's parameters and what the ECU knows of the car."""

    law: law.AbsParams = param("", "ABS law and modulator gradients (per wheel)")
    select_low: float = param(
        "-", "select-low on the rear axle: 1 on, 0 off (a value: one compiled run serves both)",
        ge=0, le=1,
    )  # fmt: skip
    t_dead: float = param("s", "valve dead time (two first-order stages of t_dead / 2)", gt=0)
    tau_d: float = param("s", "time constant of the wheel-speed differentiator", gt=0)
    m: float = param("kg", "vehicle mass", gt=0)
    Theta: float = param("kg m^2", "wheel spin inertia", gt=0)
    r_D: float = param("m", "dynamic rolling radius", gt=0)
    track: float = param("m", "track width (per-wheel reference speeds)", gt=0)
    a1: float = param("m", "CG - front axle (per-wheel reference speeds)", ge=0)
    a2: float = param("m", "CG - rear axle (per-wheel reference speeds)", ge=0)
    share_f: float = param("-", "static load share of one front wheel", gt=0, lt=0.5)
    chi: float = param("-", "load transfer per wheel and unit deceleration / g, h / (2 L)", ge=0)
    M_off: float = param("N m", "demand below which a wheel counts as unbraked (reset)", ge=0)
    s_esc: float = param("-", "brake slip limit on a wheel the ESC brakes", gt=0, lt=1)
    rate_gma: float = param(
        "N m/s", "yaw-moment build-up delay: largest rate of the front torque difference", gt=0
    )
    tau_reset: float = param(
        "s", "time constant of the reset of an unbraked wheel's cycle flag and estimate", gt=0
    )

    @property
    def y(self) -> Any:
        """Lateral positions (4,) of the wheels [m], left positive."""
        b = 0.5 * self.track
        return jnp.stack([b, -b, b, -b])

    @property
    def x(self) -> Any:
        """Longitudinal positions (4,) of the wheels from the CG [m], forward positive."""
        return jnp.stack([self.a1, self.a1, -self.a2, -self.a2])


def wheel_reference(v_ref: Any, yaw: Any, beta: Any, steer: Any, p: WheelAbsParams) -> Any:
    """Per-wheel reference speeds (4,) [m/s]: the velocity of each wheel centre of a car at the
    speed ``v_ref`` with the side-slip ``beta`` and the yaw rate ``yaw``, projected on the wheel
    plane of the road-wheel angle ``steer`` (4,): ``(v cos beta - r y_i) cos delta_i + (v sin
    beta + r x_i) sin delta_i`` (``v_ref - r y_i`` straight ahead)."""
    vx = v_ref * jnp.cos(beta) - yaw * p.y
    vy = v_ref * jnp.sin(beta) + yaw * p.x
    d = jnp.asarray(steer)
    return vx * jnp.cos(d) + vy * jnp.sin(d)


def _signals(x: Mapping[str, Any], u: Mapping[str, Any], p: WheelAbsParams) -> dict[str, Any]:
    lw = p.law
    om = jnp.asarray(u["omega"])
    yaw = u["yaw_rate"]
    v_w = p.r_D * om
    v_ref_i = wheel_reference(x["v_ref"], yaw, u["beta"], u["steer"], p)
    v_line = v_w + x["v_ref"] - v_ref_i  # wheel speeds translated to the CG
    a_w = p.r_D * (om - x["omega_f"]) / p.tau_d
    slip = law.reference_slip(v_w, v_ref_i)
    dv_ref = law.reference_speed_rate(x["v_ref"], v_line, x["a_est"], lw)
    mode = law.valve_mode(slip, a_w, v_ref_i, dv_ref, x["a_mu"], lw)
    rear = jnp.minimum(mode[2], mode[3])
    low = jnp.stack([mode[0], mode[1], rear, rear])
    mode = jnp.where(p.select_low > 0.5, low, mode)
    # a wheel the ESC brakes (its request the larger part of the demand) is held at the ESC's
    # slip target instead: released beyond s_esc, held beyond 0.8 s_esc, built up otherwise
    M_esc = jnp.maximum(jnp.asarray(u["M_esc"]), 0.0)
    esc = (M_esc > p.M_off) & (M_esc >= 0.5 * (jnp.maximum(u["M_demand"], 0.0) + M_esc))
    esc_mode = jnp.where(slip < -p.s_esc, -1.0, jnp.where(slip < -0.8 * p.s_esc, 0.0, 1.0))
    mode = jnp.where(esc, esc_mode, mode)
    # road force of each wheel from its spin equation (one-wheel torque balance) ...
    F = jax.vmap(lambda M, a: law.torque_balance_deceleration(M, a, p.Theta, p.r_D, 1.0))(
        x["M"], a_w
    )
    a_obs = jnp.sum(F) / p.m
    # ... over the mass share it carries, with the load transfer of the estimated deceleration
    dz = p.chi * x["a_est"] / 9.81
    share = jnp.stack([p.share_f + dz, p.share_f + dz, 0.5 - p.share_f - dz, 0.5 - p.share_f - dz])
    a_obs_i = F / (p.m * jnp.maximum(share, 0.05))
    # a released wheel proves its friction only while it still decelerates against the
    # reference (past the force peak); once it spins up again its force is below the limit
    # (and only above 2 v_min: at walking speed the slips and the estimate are unreliable)
    adapt = x["v_ref"] > 2.0 * p.law.v_min
    limit = jnp.where((a_w - dv_ref < 0.0) & adapt & ~esc, mode, 0.0)
    active = (x["v_ref"] > p.law.v_min) & p.law.enabled
    return {"mode": mode, "slip": slip, "dv_ref": dv_ref, "a_obs": a_obs, "a_obs_i": a_obs_i,
            "limit": limit, "active": active, "esc": esc,
            "demand": jnp.maximum(u["M_demand"], 0.0) + M_esc}  # fmt: skip


def wheel_abs_rhs(x: Mapping[str, Any], u: Mapping[str, Any], p: WheelAbsParams) -> dict[str, Any]:
    """State derivatives.  ``u``: ``omega`` (4,) [rad/s] wheel speeds, ``yaw_rate`` [rad/s],
    ``beta`` [rad] side-slip estimate, ``steer`` (4,) [rad] road-wheel angles, ``M_demand`` (4,)
    [N m] brake torque demand (hydraulics + TCS requests), ``M_esc`` (4,) [N m] the ESC's
    requests."""
    lw = p.law
    s = _signals(x, u, p)
    k = 2.0 / p.t_dead
    mu_rate = jax.vmap(lambda a, ao, m: law.friction_estimate_rate(a, ao, m, lw))
    # an unbraked wheel (demand below M_off: the driver, ESC and TCS ask nothing of it) returns
    # to the state before its first cycle: flag 0, friction estimate at the dry-road value
    off = s["demand"] < p.M_off
    reset_c = jnp.where(off, -x["cycle"] / p.tau_reset, 0.0)
    reset_mu = jnp.where(off, (lw.a_max - x["a_mu"]) / p.tau_reset, 0.0)
    # yaw-moment build-up delay (GMA) on the front axle: the wheel braked harder than its
    # partner rises at most with rate_gma (not where the ESC asks for the difference)
    M = x["M"]
    dM = law.brake_torque_rate(
        x["valve2"],
        M,
        s["demand"],
        jnp.where(s["active"] & ~s["esc"], x["cycle"], 0.0),
        x["a_mu"],
        lw,
    )
    ahead = (M - jnp.stack([M[1], M[0], M[3], M[2]]) > p.M_off) & s["active"] & ~s["esc"]
    front = jnp.array([True, True, False, False])
    dM = jnp.where(ahead & front, jnp.minimum(dM, p.rate_gma), dM)
    return {
        # below v_min (no control) the modulator builds up at the first-build-up rate
        # (an ESC wheel builds up at the first build-up rate: the ESC asks for a torque step)
        "M": dM,
        "cycle": law.cycle_rate(x["cycle"], x["valve2"], lw) + reset_c,
        "valve1": k * (s["mode"] - x["valve1"]),
        "valve2": k * (x["valve1"] - x["valve2"]),
        "omega_f": (jnp.asarray(u["omega"]) - x["omega_f"]) / p.tau_d,
        "a_mu": jnp.where(off, reset_mu, mu_rate(x["a_mu"], s["a_obs_i"], s["limit"])),
        "v_ref": s["dv_ref"],
        "a_est": law.deceleration_estimate_rate(x["a_est"], s["a_obs"], lw),
    }  # fmt: skip


def wheel_abs_outputs(
    x: Mapping[str, Any], u: Mapping[str, Any], p: WheelAbsParams
) -> dict[str, Any]:
    """``M_brake`` (4,) [N m] acting brake torques (states: no feed-through), ``mode`` (4,)
    valve positions, ``slip`` (4,) slips against the per-wheel references, ``v_ref`` [m/s]."""
    s = _signals(x, u, p)
    return {"M_brake": x["M"], "mode": s["mode"], "slip": s["slip"], "v_ref": x["v_ref"],
            "a_mu": x["a_mu"]}  # fmt: skip


def wheel_abs_initial_state(p: WheelAbsParams, v0: float) -> dict[str, Any]:
    """Rolling at ``v0`` [m/s], brakes released, estimates at their floor (deceleration) and
    dry-road value (friction), valves open."""
    om = v0 / float(p.r_D)
    return {
        "M": jnp.zeros(4),
        "cycle": jnp.zeros(4),
        "valve1": jnp.ones(4),
        "valve2": jnp.ones(4),
        "omega_f": jnp.full(4, om),
        "a_mu": jnp.full(4, float(p.law.a_max)),
        "v_ref": jnp.asarray(v0),
        "a_est": jnp.asarray(float(p.law.a_min)),
    }
