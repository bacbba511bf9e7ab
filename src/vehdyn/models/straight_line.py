"""Straight-line vehicle: a point mass on four spinning wheels (drag strip and braking rig).

For powertrain and brake studies on a straight, flat road: the chassis is a point mass ``m``
with static axle loads (no pitch, no load transfer), aerodynamic drag ``cwA rho v^2 / 2``; each
wheel spins with the inertia ``J_w`` under the drive torque, the brake (the stick-slip contact of
:class:`vehdyn.elements.FrictionContact`, so a held brake holds at standstill) and the dynamic
TMeasy longitudinal tire force (tread deflection ``x_e``, notes section 5.5, so the model runs
with RK4 through standstill), with rolling resistance.  Road friction per wheel ``mu`` (4,)
(mu-split).

The block :data:`STRAIGHT_LINE` has the full vehicle's signal names for the signals it shares
(``omega``, ``v_x``, ``yaw_rate`` = 0, ``M_drive``, ``M_brake``), so the powertrain and brake
blocks connect to it as to :mod:`vehdyn.models.vehicle`.  States: ``dist`` (distance),
``speed``, ``spin`` (4,) (wheel spin rates), ``x_e`` (4,) (tread deflections), ``z_b`` (4,)
(brake contact deflections); the outputs ``x``, ``v_x``, ``omega`` report them under the
vehicle's names.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.block import Block
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import CORNERS, Signal, SignalLayout
from vehdyn.elements.friction import FrictionContact
from vehdyn.tire.dynamics import dynamic_forces
from vehdyn.tire.forces import rolling_resistance_torque, slips
from vehdyn.tire.params import TMeasyParams

__all__ = ["STRAIGHT_LINE", "StraightLineParams", "initial_state", "wheel_loads"]


@parameters
class StraightLineParams(ParamsBase):
    """Point-mass car on four wheels (module docstring)."""

    m: float = param("kg", "vehicle mass", gt=0)
    a1: float = param("m", "distance CG - front axle", gt=0)
    a2: float = param("m", "distance CG - rear axle", gt=0)
    J_w: float = param("kg m^2", "spin inertia of one wheel", gt=0)
    r: float = param("m", "rolling radius", gt=0)
    cwA: float = param("m^2", "drag area c_w A", ge=0)
    rho: float = param("kg/m^3", "air density", gt=0)
    g: float = param("m/s^2", "gravitational acceleration", gt=0)
    mu: Any = param("-", "road friction at each wheel (4,), relative to the tire's reference", gt=0)
    tire: TMeasyParams = param("", "tire (all four)")
    brake: FrictionContact = param("", "stick-slip law of the brake contact")


def _c(name: str, unit: str, doc: str) -> Signal:
    return Signal(name, unit, doc, shape=(4,), labels=(CORNERS,))


def wheel_loads(p: StraightLineParams) -> Any:
    """Static wheel loads (4,) [N]."""
    L = p.a1 + p.a2
    f = 0.5 * p.m * p.g * p.a2 / L
    r = 0.5 * p.m * p.g * p.a1 / L
    return jnp.stack([f, f, r, r])


def _forces(x: Any, u: Any, p: StraightLineParams) -> dict[str, Any]:
    Fz = wheel_loads(p)
    s_x, s_y = slips(x.speed, 0.0, x.spin, p.r, p.tire)
    dyn = dynamic_forces(x.x_e, 0.0, s_x, s_y, x.spin, p.r, Fz, p.tire, p.mu)
    M_b = p.brake.force(x.z_b, x.spin, jnp.maximum(u.M_brake, 0.0))
    M_rr = rolling_resistance_torque(Fz, p.r, x.spin, p.r, p.tire)
    F_aero = 0.5 * p.rho * p.cwA * x.speed * jnp.abs(x.speed)
    a_x = (jnp.sum(dyn.F_x) - F_aero) / p.m
    return {
        "Fz": Fz,
        "s_x": s_x,
        "dyn": dyn,
        "M_b": M_b,
        "M_rr": M_rr,
        "F_aero": F_aero,
        "a_x": a_x,
    }


def _rhs(t: Any, x: Any, u: Any, p: StraightLineParams) -> dict[str, Any]:
    f = _forces(x, u, p)
    dom = (u.M_drive - f["M_b"] - p.r * f["dyn"].F_x + f["M_rr"]) / p.J_w
    return {
        "dist": x.speed,
        "speed": f["a_x"],
        "spin": dom,
        "x_e": f["dyn"].dx_e,
        "z_b": p.brake.rate(x.z_b, x.spin, jnp.maximum(u.M_brake, 0.0)),
    }


def _out(t: Any, x: Any, u: Any, p: StraightLineParams) -> dict[str, Any]:
    f = _forces(x, u, p)
    return {
        "x": x.dist, "v_x": x.speed, "v": jnp.abs(x.speed), "yaw_rate": 0.0 * x.speed,
        "beta": 0.0 * x.speed, "a_x": f["a_x"], "omega": x.spin, "F_x": f["dyn"].F_x, "F_z": f["Fz"],
        "slip_x": f["s_x"], "M_b": f["M_b"], "P_aero": f["F_aero"] * x.speed,
    }  # fmt: skip


STRAIGHT_LINE = Block(
    name="straight_line",
    states=SignalLayout.of(
        "StraightLineState",
        ("dist", "m", "distance travelled"),
        ("speed", "m/s", "speed"),
        _c("spin", "rad/s", "wheel spin rates"),
        _c("x_e", "m", "longitudinal tread deflections"),
        _c("z_b", "rad", "brake contact deflections"),
    ),
    inputs=SignalLayout.of(
        "StraightLineInput",
        _c("M_drive", "N m", "drive torques"),
        _c("M_brake", "N m", "brake torque limits (>= 0)"),
    ),
    outputs=SignalLayout.of(
        "StraightLineOutput",
        ("x", "m", "distance travelled"),
        ("v_x", "m/s", "speed"),
        ("v", "m/s", "speed magnitude"),
        ("yaw_rate", "rad/s", "yaw rate (0 on the straight)"),
        ("beta", "rad", "side slip (0 on the straight)"),
        ("a_x", "m/s^2", "acceleration"),
        _c("omega", "rad/s", "wheel spin rates"),
        _c("F_x", "N", "longitudinal tire forces"),
        _c("F_z", "N", "wheel loads"),
        _c("slip_x", "-", "longitudinal slips"),
        _c("M_b", "N m", "brake torques acting (stick-slip)"),
        ("P_aero", "W", "aerodynamic drag power"),
    ),
    params_type=StraightLineParams,
    rhs=_rhs,
    output_fn=_out,
    feedthrough={"a_x": ("M_brake",), "M_b": ("M_brake",)},
    description="point-mass car on four spinning wheels with dynamic TMeasy tires and brakes",
)


def initial_state(p: StraightLineParams, v0: float) -> dict[str, Any]:
    """Rolling freely at ``v0`` [m/s] (tread and brakes unloaded)."""
    return {"dist": 0.0, "speed": v0, "spin": jnp.full(4, v0 / float(p.r)),
            "x_e": jnp.zeros(4), "z_b": jnp.zeros(4)}  # fmt: skip
