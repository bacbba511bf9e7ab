"""Electronic stability control: yaw-rate reference, side-slip limit, one-wheel brake
intervention and engine torque reduction.

* **yaw-rate reference** from the linear single-track model (notes section 4.3, Eq. (4.119) in
  the steady state): ``psi_dot_ref = v delta / (L + EG v^2)`` with the road-wheel angle
  ``delta = delta_sw / i_s``, the wheelbase ``L`` and the understeer gradient ``EG``
  [rad/(m/s^2)] (:func:`vehdyn.analysis.single_track.understeer_gradient`, see
  :func:`esc_params_from_single_track`), saturated by the friction: ``|psi_dot_ref| <=
  k_mu mu_peak g / v`` (a steady turn needs ``a_y = v psi_dot <= mu_peak g``; ``mu_peak`` is a
  physical force-over-load coefficient -- the controller knows no tire --, not the relative road
  friction ``mu`` of docs/conventions.md);
* the yaw-rate error ``e = psi_dot - psi_dot_ref`` is filtered (time constant ``tau_e``, state
  ``e_f``); the corrective yaw moment asked for is ``-(|e_f| - e_thr)_+ sign(e_f)`` plus the
  side-slip term ``k_beta (|beta| - beta_max)_+ sign(beta)`` (``beta`` the vehicle's side-slip
  output: an ideal estimate; a production ESC estimates it from the lateral acceleration and the
  yaw rate);
* **one-wheel brake intervention**: braking a left wheel yaws the car to the left (``M_z = +F_b
  b / 2``), so a positive demand brakes a left wheel, a negative one a right wheel; *oversteer*
  (the yaw rate exceeds the reference in its own direction, ``e psi_dot > 0``, or the side-slip
  limit is exceeded) brakes the **front outer** wheel, *understeer* the **rear inner** wheel,
  with the torque ``k_M`` times the demand (clipped to ``M_max``);
* **engine torque reduction** ``tq_red = clip(k_red (|e_f| - e_thr)_+, 0, 1)`` (and with the
  side-slip term);
* active above ``v_min`` (ramped in over 1 m/s).

Outputs: ``M_esc`` (4,) [N m] brake requests (added to the brake demand of the ABS modulator),
``tq_red`` [-], ``yaw_ref`` [rad/s], ``yaw_err`` [rad/s] (filtered).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import jax.numpy as jnp

from vehdyn.analysis.single_track import understeer_gradient
from vehdyn.core.params import ParamsBase, param, parameters

__all__ = [
    "EscParams",
    "esc_initial_state",
    "esc_outputs",
    "esc_params_from_single_track",
    "esc_rhs",
    "yaw_rate_reference",
]


@parameters
class EscParams(ParamsBase):
    """ESC reference model, thresholds and gains (module docstring)."""

    enabled: bool = param("", "ESC active", static=True)
    L: float = param("m", "wheelbase", gt=0)
    EG: float = param("rad s^2/m", "understeer gradient of the reference model")
    i_s: float = param("-", "steering ratio (steering-wheel / road-wheel angle)", gt=0)
    mu_peak: float = param(
        "-", "peak friction coefficient (force over load) assumed by the reference saturation", gt=0
    )
    k_mu: float = param(
        "-", "fraction of mu_peak g / v allowed as reference yaw rate", gt=0, le=1.5
    )
    g: float = param("m/s^2", "gravitational acceleration", gt=0)
    tau_e: float = param("s", "time constant of the yaw-error filter", gt=0)
    e_thr: float = param("rad/s", "yaw-rate error threshold (dead band)", ge=0)
    beta_max: float = param("rad", "side-slip limit", gt=0)
    k_beta: float = param("rad/s / rad", "side-slip term per rad beyond the limit", ge=0)
    k_M: float = param("N m s/rad", "brake torque per rad/s of corrective demand", ge=0)
    M_max: float = param("N m", "largest ESC brake torque on a wheel", ge=0)
    k_red: float = param("s/rad", "engine torque reduction per rad/s of demand", ge=0)
    v_min: float = param("m/s", "speed below which the ESC is inactive", ge=0)


def esc_params_from_single_track(p_st: Any, **kw: Any) -> EscParams:
    """ESC parameters whose reference model is the linear single-track model ``p_st``
    (:class:`~vehdyn.models.single_track.LinearSingleTrackParams`): wheelbase ``a1 + a2`` and
    understeer gradient from :func:`~vehdyn.analysis.single_track.understeer_gradient`; the other
    fields from ``kw``."""
    return EscParams(L=float(p_st.a1 + p_st.a2), EG=float(understeer_gradient(p_st)), **kw)


def yaw_rate_reference(v: Any, delta_sw: Any, p: EscParams) -> Any:
    """Reference yaw rate [rad/s] (module docstring), saturated by ``k_mu mu_peak g / v``."""
    v_abs = jnp.maximum(jnp.abs(v), 0.1)
    ref = v * (delta_sw / p.i_s) / (p.L + p.EG * v * v)
    lim = p.k_mu * p.mu_peak * p.g / v_abs
    return jnp.clip(ref, -lim, lim)


def esc_rhs(x: Mapping[str, Any], u: Mapping[str, Any], p: EscParams) -> dict[str, Any]:
    """``u``: ``v_x`` [m/s], ``yaw_rate`` [rad/s], ``delta_sw`` [rad], ``beta`` [rad]."""
    e = u["yaw_rate"] - yaw_rate_reference(u["v_x"], u["delta_sw"], p)
    return {"e_f": (e - x["e_f"]) / p.tau_e}


def esc_outputs(x: Mapping[str, Any], u: Mapping[str, Any], p: EscParams) -> dict[str, Any]:
    """Brake requests ``M_esc`` (4,), ``tq_red``, ``yaw_ref``, ``yaw_err`` (module docstring)."""
    e = x["e_f"]
    yaw, beta = u["yaw_rate"], u["beta"]
    dead = jnp.maximum(jnp.abs(e) - p.e_thr, 0.0)
    slip_term = p.k_beta * jnp.maximum(jnp.abs(beta) - p.beta_max, 0.0)
    demand = -dead * jnp.sign(e) + slip_term * jnp.sign(beta)  # corrective yaw demand [rad/s]
    oversteer = (e * yaw > 0.0) | (slip_term > 0.0)
    active = jnp.clip((jnp.abs(u["v_x"]) - p.v_min) / 1.0, 0.0, 1.0) * (1.0 if p.enabled else 0.0)
    M = jnp.minimum(p.k_M * jnp.abs(demand), p.M_max) * active
    left = demand > 0.0  # a positive demand (yaw to the left) brakes a left wheel
    fl = jnp.where(oversteer & left, M, 0.0)
    fr = jnp.where(oversteer & ~left, M, 0.0)
    rl = jnp.where(~oversteer & left, M, 0.0)
    rr = jnp.where(~oversteer & ~left, M, 0.0)
    red = jnp.clip(p.k_red * (dead + slip_term), 0.0, 1.0) * active
    return {
        "M_esc": jnp.stack([fl, fr, rl, rr]),
        "tq_red": red,
        "yaw_ref": yaw_rate_reference(u["v_x"], u["delta_sw"], p),
        "yaw_err": e,
    }


def esc_initial_state() -> dict[str, Any]:
    """No yaw-rate error."""
    return {"e_f": jnp.asarray(0.0)}
