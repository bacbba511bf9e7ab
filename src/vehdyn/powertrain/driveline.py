"""The driveline: engine, clutch, gearbox, differentials and the driveline compliance.

States (named; ``z_lock`` per differential: front axle, rear axle, centre):

========== ========= =====================================================================
``omega_e`` rad/s     engine speed (engine inertia ``engine.J``)
``q_idle``  rad       integral of the idle controller's speed error
``z_cl``    rad       deflection of the clutch's stick-slip contact
``omega_c`` rad/s     carrier speed (gearbox input side, gears and final drive, reduced)
``gear``    -         continuous gear state (:mod:`vehdyn.powertrain.gearbox`)
``shift``   -         shift-direction latch of the gearbox
``theta``   rad       twist of the driveline compliance (prop shaft and half-shafts lumped)
``z_lock``  rad (3,)  clutch-pack deflections of the front, rear and centre differentials
========== ========= =====================================================================

Structure (positive torques drive forward; ``omega`` (4,) the wheel spin rates read from the
vehicle, corners ``fl, fr, rl, rr``):

* engine: ``J_e domega_e/dt = T_e - M_cl`` (``M_cl`` the coupling's load on the engine) (:func:`~vehdyn.powertrain.engine.engine_torque`);
* coupling (``coupling``), one or the other per vehicle: the friction clutch, ``M_cl`` =
  stick-slip friction of the sliding speed ``omega_e - omega_in``, ``omega_in = i(g)
  omega_c`` (:mod:`vehdyn.powertrain.clutch`), the gearbox input torque ``M_in = M_cl``; or the
  torque converter (:mod:`vehdyn.powertrain.converter`): pump torque ``M_p`` on the engine,
  turbine torque ``M_t = TR(nu) M_p`` on the gearbox input, plus its lock-up clutch (whose
  contact deflection is the state ``z_cl``);
* gearbox and final drive: ``J_c(g) domega_c/dt = eta^s i(g) M_in - T_s`` with the overall
  ratio ``i(g)``, the reduced inertia ``J_c(g)`` (:func:`~vehdyn.powertrain.gearbox.input_inertia`)
  and the efficiency ``eta`` acting on the power flow (``s = tanh(M_in omega_in / P_s)``: ``eta``
  driving, ``1 / eta`` coasting; ``P_s`` = 100 W); the shift's torque interruption opens the
  clutch (:func:`~vehdyn.powertrain.gearbox.torque_factor` in the capacity) and cuts the engine
  torque with the same factor (the transmission control's torque intervention; at the end of the
  shift the closing clutch slips and pulls the engine to the new input speed); with the
  converter the fluid path keeps transmitting, the lock-up opens and the engine torque is cut by
  ``shift_cut (1 - phi)``;
* driveline compliance: ``T_s = k theta + d dtheta/dt``, ``dtheta/dt = omega_c - sum_i w_i
  omega_i`` with the open-differential weights ``w = (xi/2, xi/2, (1-xi)/2, (1-xi)/2)`` (``xi``
  the front share: 1 FWD, 0 RWD, in between AWD, fixed or the input ``xi_cmd`` with
  ``split = "controlled"``): with open differentials the drive is one spring from the carrier to
  the weighted wheel angle (massless side gears), the lumped stiffness ``k`` stands for the
  prop shaft and half-shafts reduced to the carrier;
* differentials (:mod:`vehdyn.powertrain.differential`): axle torques ``T_F = xi T_s - M_c``,
  ``T_R = (1 - xi) T_s + M_c`` (centre lock ``M_c`` of the front/rear mean-speed difference),
  wheel torques ``T_F / 2 -+ M_f``, ``T_R / 2 -+ M_r`` (axle locks of the left/right
  differences).

Energy: ``T_e omega_e = sum_i M_i omega_i + d/dt(kinetic + elastic) + losses`` with the losses of
the clutch slip, the gearbox efficiency, the compliance damping and the locking torques -- each
reported as an output, so that the balance can be checked (tests/powertrain).

Left out: half-shaft compliance per wheel (one lumped compliance instead), gearbox drag torque,
a throttle-dependent lock-up schedule (the lock-up closes by turbine speed and gear).
"""

from __future__ import annotations

import typing
from collections.abc import Mapping
from typing import Any

import jax.numpy as jnp

from vehdyn.core.params import ParamsBase, check_choice, param, parameters
from vehdyn.powertrain import clutch as cl
from vehdyn.powertrain import converter as tc
from vehdyn.powertrain import differential as df
from vehdyn.powertrain import engine as en
from vehdyn.powertrain import gearbox as gb

__all__ = [
    "SPLIT_MODES",
    "DrivelineParams",
    "driveline_initial_state",
    "driveline_outputs",
    "driveline_rhs",
    "wheel_weights",
]

SPLIT_MODES = ("fixed", "controlled")
P_S = 100.0  # W: power that blends the efficiency between driving and coasting


@parameters
class DrivelineParams(ParamsBase):
    """Engine, clutch, gearbox, differentials and driveline compliance (module docstring)."""

    engine: en.EngineParams = param("", "engine")
    coupling: tc.Coupling = param(
        "", "engine-gearbox coupling: friction clutch or torque converter (with lock-up)"
    )
    gearbox: gb.GearboxParams = param("", "gearbox and final drive")
    split: str = param("", "'fixed' (xi) or 'controlled' (input xi_cmd) front share", static=True)
    xi: float = param("-", "front share of the drive torque (1 FWD, 0 RWD)", ge=0, le=1)
    front: df.DiffParams = param("", "front axle differential")
    rear: df.DiffParams = param("", "rear axle differential")
    centre: df.DiffParams = param("", "centre differential (AWD)")
    k: float = param("N m/rad", "driveline torsional stiffness, reduced to the carrier", gt=0)
    d: float = param("N m s/rad", "driveline torsional damping, reduced to the carrier", ge=0)

    def _validate(self) -> None:
        check_choice("DrivelineParams.split", self.split, SPLIT_MODES)


def wheel_weights(xi: Any) -> Any:
    """Open-differential weights ``(xi/2, xi/2, (1-xi)/2, (1-xi)/2)`` of the four wheels."""
    xi = jnp.asarray(xi)
    return jnp.stack([xi / 2, xi / 2, (1 - xi) / 2, (1 - xi) / 2], axis=-1)


def _xi(u: Mapping[str, Any], p: DrivelineParams) -> Any:
    return jnp.clip(u["xi_cmd"], 0.0, 1.0) if p.split == "controlled" else p.xi


def _coupling(
    x: Mapping[str, Any], u: Mapping[str, Any], p: DrivelineParams, g: Any, omega_in: Any, phi: Any
) -> dict[str, Any]:
    """The engine-gearbox coupling: the engine-side load ``M_e``, the gearbox input torque
    ``M_in``, the clutch (or lock-up) capacity and sliding speed, its power loss and the
    factor on the engine's fuel (the shift's torque cut)."""
    cp = p.coupling
    v_cl = x["omega_e"] - omega_in
    if isinstance(cp, tc.TorqueConverterParams):
        M_p, M_t = tc.converter_torques(x["omega_e"], omega_in, cp)
        cap = tc.lockup_capacity(omega_in, g, phi, cp)
        M_lu = cp.contact.force(x["z_cl"], v_cl, cap)
        return {
            "M_e": M_p + M_lu, "M_in": M_t + M_lu, "cap": cap, "v_cl": v_cl,
            "P_c": M_lu * v_cl + M_p * x["omega_e"] - M_t * omega_in,
            "fuel": 1.0 - cp.shift_cut * (1.0 - phi), "contact": cp.contact,
        }  # fmt: skip
    clutch = typing.cast(cl.ClutchParams, cp)  # the two Coupling kinds
    cap = cl.clutch_capacity(x["omega_e"], omega_in, u["clutch"], phi, clutch)
    M_cl = clutch.contact.force(x["z_cl"], v_cl, cap)
    # the gearbox control cuts the fuel while the clutch is open for a shift (factor phi)
    return {"M_e": M_cl, "M_in": M_cl, "cap": cap, "v_cl": v_cl, "P_c": M_cl * v_cl,
            "fuel": phi, "contact": clutch.contact}  # fmt: skip


def _forces(x: Mapping[str, Any], u: Mapping[str, Any], p: DrivelineParams) -> dict[str, Any]:
    eng, gbx = p.engine, p.gearbox
    g = x["gear"]
    i = gb.ratio(g, gbx)
    omega_in = i * x["omega_c"]
    phi = gb.torque_factor(g, gbx)
    a_idle = en.idle_throttle(x["omega_e"], x["q_idle"], eng)
    c = _coupling(x, u, p, g, omega_in, phi)
    a = c["fuel"] * en.effective_throttle(u["throttle"], a_idle, u["tq_red"])
    T_e = en.engine_torque(x["omega_e"], a, eng)
    eta = gb.efficiency(g, gbx)
    s = jnp.tanh(c["M_in"] * omega_in / P_S)
    T_out = eta**s * i * c["M_in"]  # at the carrier
    om = jnp.asarray(u["omega"])
    xi = _xi(u, p)
    w = wheel_weights(xi)
    dtheta = x["omega_c"] - jnp.sum(w * om, axis=-1)
    T_s = p.k * x["theta"] + p.d * dtheta
    om_F = 0.5 * (om[..., 0] + om[..., 1])
    om_R = 0.5 * (om[..., 2] + om[..., 3])
    z = x["z_lock"]
    dw = jnp.stack([om[..., 0] - om[..., 1], om[..., 2] - om[..., 3], om_F - om_R], axis=-1)
    M_c = df.lock_torque(z[..., 2], dw[..., 2], T_s, xi, p.centre)
    T_F = xi * T_s - M_c
    T_R = (1.0 - xi) * T_s + M_c
    M_f = df.lock_torque(z[..., 0], dw[..., 0], T_F, 0.5, p.front)
    M_r = df.lock_torque(z[..., 1], dw[..., 1], T_R, 0.5, p.rear)
    M_drive = jnp.stack([T_F / 2 - M_f, T_F / 2 + M_f, T_R / 2 - M_r, T_R / 2 + M_r], axis=-1)
    return {
        "g": g, "i": i, "omega_in": omega_in, "a": a, "T_e": T_e, "cap": c["cap"],
        "v_cl": c["v_cl"], "M_cl": c["M_e"], "M_in": c["M_in"], "P_c": c["P_c"],
        "contact": c["contact"], "T_out": T_out, "dtheta": dtheta, "T_s": T_s, "T_F": T_F,
        "T_R": T_R, "dw": dw, "M_lock": jnp.stack([M_f, M_r, M_c], axis=-1), "M_drive": M_drive,
        "phi": phi,
    }  # fmt: skip


def driveline_rhs(x: Mapping[str, Any], u: Mapping[str, Any], p: DrivelineParams) -> dict[str, Any]:
    """Derivatives of the driveline states (module docstring).

    ``x``: mapping of the states; ``u``: ``throttle`` [-], ``tq_red`` [-] (TCS/ESC torque
    reduction), ``clutch`` [-] (pedal, 1 = open), ``gear_cmd`` [-] (0 automatic), ``xi_cmd``
    [-] (front share, ``split = "controlled"``), ``omega`` [rad/s] (4,) wheel spin rates."""
    f = _forces(x, u, p)
    eng, gbx = p.engine, p.gearbox
    dg, dq = gb.gear_rate(x["gear"], x["shift"], x["omega_c"], u["throttle"], u["gear_cmd"], gbx)
    dz_lock = jnp.stack(
        [
            df.lock_rate(x["z_lock"][..., 0], f["dw"][..., 0], f["T_F"], p.front),
            df.lock_rate(x["z_lock"][..., 1], f["dw"][..., 1], f["T_R"], p.rear),
            df.lock_rate(x["z_lock"][..., 2], f["dw"][..., 2], f["T_s"], p.centre),
        ],
        axis=-1,
    )
    return {
        "omega_e": (f["T_e"] - f["M_cl"]) / eng.J,
        "q_idle": en.idle_integral_rate(x["omega_e"], x["q_idle"], eng),
        "z_cl": f["contact"].rate(x["z_cl"], f["v_cl"], f["cap"]),
        "omega_c": (f["T_out"] - f["T_s"]) / gb.input_inertia(x["gear"], gbx),
        "gear": dg,
        "shift": dq,
        "theta": f["dtheta"],
        "z_lock": dz_lock,
    }


def driveline_outputs(
    x: Mapping[str, Any], u: Mapping[str, Any], p: DrivelineParams
) -> dict[str, Any]:
    """Outputs: ``M_drive`` (4,) [N m] wheel torques, ``omega_e`` [rad/s], ``n_e`` [rpm],
    ``gear`` [-], ``T_e`` [N m] engine torque, ``M_cl`` [N m] clutch torque, ``slip_cl``
    [rad/s] clutch slip, ``T_s`` [N m] shaft torque, ``P_e`` [W] engine power, ``P_loss`` [W]
    driveline losses (clutch slip, gearbox efficiency, compliance damping, locking torques;
    the contacts' relaxation losses are part of ``P_loss`` via the clutch slip power)."""
    f = _forces(x, u, p)
    om = jnp.asarray(u["omega"])
    P_e = f["T_e"] * x["omega_e"]
    # coupling: clutch friction power (stick: elastic power of the contact); converter: fluid
    # loss M_p omega_p - M_t omega_t plus the lock-up clutch's friction power
    P_cl = f["P_c"]
    P_gb = f["M_in"] * f["omega_in"] - f["T_out"] * x["omega_c"]
    P_d = p.d * f["dtheta"] ** 2
    P_lock = jnp.sum(f["M_lock"] * f["dw"], axis=-1)
    return {
        "M_drive": f["M_drive"],
        "omega_e": x["omega_e"],
        "n_e": x["omega_e"] * 30.0 / jnp.pi,
        "gear": x["gear"],
        "T_e": f["T_e"],
        "M_cl": f["M_cl"],
        "M_in": f["M_in"],
        "slip_cl": f["v_cl"],
        "nu": f["omega_in"] / jnp.maximum(x["omega_e"], 1.0),
        "T_s": f["T_s"],
        "P_e": P_e,
        "P_wheels": jnp.sum(f["M_drive"] * om, axis=-1),
        "P_loss": P_cl + P_gb + P_d + P_lock,
    }


def driveline_initial_state(
    p: DrivelineParams, *, omega_e: float | None = None, gear: float = 1.0, omega_c: float = 0.0
) -> dict[str, Any]:
    """Engine at idle (or ``omega_e``), clutch and compliance unloaded, in ``gear``, the carrier
    at ``omega_c`` [rad/s]."""
    return {
        "omega_e": float(p.engine.omega_idle) if omega_e is None else omega_e,
        "q_idle": 0.0,
        "z_cl": 0.0,
        "omega_c": omega_c,
        "gear": gear,
        "shift": 0.0,
        "theta": 0.0,
        "z_lock": jnp.zeros(3),
    }
