"""Planar nonlinear single-track model with position, heading and variable speed.

A small test vehicle for drivers and manoeuvres (the full vehicle is :mod:`vehdyn.models.vehicle`):
six states ``x_E``, ``y_E`` (centre of gravity in the earth frame), ``yaw``, ``u_x``, ``u_y``
(vehicle axes) and ``r`` (output again as ``x, y, psi, v_x, v_y, yaw_rate``); inputs the steering-wheel angle ``delta_sw`` and the
total drive and brake force demands at the wheels ``F_drive``, ``F_brake`` (>= 0).

* Kinematics: ``dx/dt = v_x cos psi - v_y sin psi``, ``dy/dt = v_x sin psi + v_y cos psi``,
  ``dpsi/dt = yaw_rate`` (cf. Eqs. (4.17), (4.25)).
* Steering: road-wheel angle ``delta = delta_sw / i_s`` (constant overall steering ratio).
* Slip angles at the axles (exact kinematics, the nonlinear form of Eqs. (4.80)-(4.86)):
  ``alpha_1 = delta - atan((v_y + a1 r) / v_x)``, ``alpha_2 = -atan((v_y - a2 r) / v_x)``.
* Axle loads with the quasi-static longitudinal load transfer of the demanded forces
  (``F_z1 = m (g a2 - a_x h) / L`` with ``a_x`` the demanded longitudinal acceleration: no
  algebraic loop, no lateral transfer -- a single-track model has none).
* Axle lateral force: the saturating law ``F_y = F_max tanh(c_S alpha / F_max)`` (initial slope
  the cornering stiffness ``c_S``, limit ``F_max = sqrt((mu F_z)^2 - F_x^2)``, the friction circle
  of the axle with its longitudinal force).
* Longitudinal: drive force split by ``drive_front`` (0 = rear-wheel drive), brake force by
  ``brake_front``; the brake force fades out below 0.1 m/s (``tanh(v_x / 0.1)``) so that the car
  stops and stays; rolling resistance ``f_R m g`` and air drag ``c_d v_x |v_x|``.
* Newton-Euler in vehicle axes: ``m (dv_x/dt - v_y r) = F_x1 cos delta - F_y1 sin delta + F_x2 -
  F_road``, ``m (dv_y/dt + v_x r) = F_x1 sin delta + F_y1 cos delta + F_y2``,
  ``Theta dr/dt = a1 (F_x1 sin delta + F_y1 cos delta) - a2 F_y2``.

In the linear range (small angles, constant speed, ``F_max`` large) it reduces to the linear
single-track model of section 4.3 (:mod:`vehdyn.models.single_track`) with ``delta = delta_sw /
i_s``; the tests use that.  Singular at ``v_x = 0`` (slip angles); keep ``v_x`` above ~1 m/s
except at the end of a stop.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.model import Model
from vehdyn.core.params import param, parameters
from vehdyn.core.signals import SignalLayout
from vehdyn.core.units import G_NOTES

__all__ = ["FEEDTHROUGH", "MODEL", "PlanarSingleTrackParams", "linear_equivalent"]


@parameters
class PlanarSingleTrackParams:
    """Parameters of the planar single-track model."""

    m: float = param("kg", "vehicle mass", gt=0)
    Theta: float = param("kg m^2", "yaw moment of inertia", gt=0)
    a1: float = param("m", "centre of gravity - front axle", gt=0)
    a2: float = param("m", "centre of gravity - rear axle", gt=0)
    h: float = param("m", "height of the centre of gravity", ge=0)
    width: float = param("m", "vehicle body width (cone courses)", gt=0)
    i_s: float = param("-", "overall steering ratio delta_sw / delta", gt=0)
    c_S1: float = param("N/rad", "front axle cornering stiffness", gt=0)
    c_S2: float = param("N/rad", "rear axle cornering stiffness", gt=0)
    mu: float = param(
        "-",
        "road friction relative to the axle's Coulomb limit F_z (the peak coefficient; "
        "docs/conventions.md)",
        gt=0,
    )
    drive_front: float = param("-", "front share of the drive force", ge=0, le=1)
    brake_front: float = param("-", "front share of the brake force", ge=0, le=1)
    f_R: float = param("-", "rolling resistance coefficient", ge=0)
    c_d: float = param("N s^2/m^2", "air drag constant rho c_w A / 2", ge=0)


STATES = SignalLayout.of(
    "PlanarSingleTrackState",
    ("x_E", "m", "centre of gravity, earth x"),
    ("y_E", "m", "centre of gravity, earth y"),
    ("yaw", "rad", "yaw angle"),
    ("u_x", "m/s", "longitudinal velocity (vehicle axes)"),
    ("u_y", "m/s", "lateral velocity (vehicle axes)"),
    ("r", "rad/s", "yaw rate"),
)
"""States under their own names; the outputs repeat them under the standard channel names
(``x, y, psi, v_x, v_y, yaw_rate``), which the drivers read."""
INPUTS = SignalLayout.of(
    "PlanarSingleTrackInput",
    ("delta_sw", "rad", "steering-wheel angle (+ = left)"),
    ("F_drive", "N", "total drive force demand at the wheels (>= 0)"),
    ("F_brake", "N", "total brake force demand at the wheels (>= 0)"),
)
OUTPUTS = SignalLayout.of(
    "PlanarSingleTrackOutput",
    ("x", "m", "centre of gravity, earth x"),
    ("y", "m", "centre of gravity, earth y"),
    ("psi", "rad", "yaw angle"),
    ("v_x", "m/s", "longitudinal velocity (vehicle axes)"),
    ("v_y", "m/s", "lateral velocity (vehicle axes)"),
    ("yaw_rate", "rad/s", "yaw rate"),
    ("v", "m/s", "speed of the centre of gravity"),
    ("beta", "rad", "side-slip angle at the centre of gravity"),
    ("a_x", "m/s^2", "longitudinal acceleration (vehicle axes)"),
    ("a_y", "m/s^2", "lateral acceleration (vehicle axes)"),
    ("delta", "rad", "road-wheel steering angle"),
    ("alpha_1", "rad", "front slip angle"),
    ("alpha_2", "rad", "rear slip angle"),
    ("F_y1", "N", "front axle lateral force"),
    ("F_y2", "N", "rear axle lateral force"),
    ("F_z1", "N", "front axle load"),
    ("F_z2", "N", "rear axle load"),
)


def _forces(x: Any, u: Any, p: PlanarSingleTrackParams) -> dict[str, Any]:
    s = STATES.unpack(x)
    i = INPUTS.unpack(u)
    L = p.a1 + p.a2
    delta = i.delta_sw / p.i_s
    fade = jnp.tanh(s.u_x / 0.1)
    F_x1 = p.drive_front * i.F_drive - p.brake_front * i.F_brake * fade
    F_x2 = (1.0 - p.drive_front) * i.F_drive - (1.0 - p.brake_front) * i.F_brake * fade
    a_x_dem = (F_x1 + F_x2) / p.m
    F_z1 = p.m * (G_NOTES * p.a2 - a_x_dem * p.h) / L
    F_z2 = p.m * (G_NOTES * p.a1 + a_x_dem * p.h) / L
    alpha_1 = delta - jnp.arctan2(s.u_y + p.a1 * s.r, s.u_x)
    alpha_2 = -jnp.arctan2(s.u_y - p.a2 * s.r, s.u_x)
    eps = 1e-3 * p.m * G_NOTES  # keeps the friction-circle root differentiable at saturation
    F_max1 = jnp.sqrt(jnp.maximum((p.mu * F_z1) ** 2 - F_x1**2, 0.0) + eps**2)
    F_max2 = jnp.sqrt(jnp.maximum((p.mu * F_z2) ** 2 - F_x2**2, 0.0) + eps**2)
    F_y1 = F_max1 * jnp.tanh(p.c_S1 * alpha_1 / F_max1)
    F_y2 = F_max2 * jnp.tanh(p.c_S2 * alpha_2 / F_max2)
    F_road = p.f_R * p.m * G_NOTES * jnp.tanh(s.u_x / 0.1) + p.c_d * s.u_x * jnp.abs(s.u_x)
    c, sn = jnp.cos(delta), jnp.sin(delta)
    F_xv = F_x1 * c - F_y1 * sn + F_x2 - F_road
    F_yv = F_x1 * sn + F_y1 * c + F_y2
    M_z = p.a1 * (F_x1 * sn + F_y1 * c) - p.a2 * F_y2
    return {
        "delta": delta,
        "alpha_1": alpha_1,
        "alpha_2": alpha_2,
        "F_y1": F_y1,
        "F_y2": F_y2,
        "F_z1": F_z1,
        "F_z2": F_z2,
        "a_x": F_xv / p.m,
        "a_y": F_yv / p.m,
        "M_z": M_z,
    }


def rhs(t: Any, x: Any, u: Any, p: PlanarSingleTrackParams) -> Any:
    """State derivative (module docstring)."""
    s = STATES.unpack(x)
    f = _forces(x, u, p)
    c, sn = jnp.cos(s.yaw), jnp.sin(s.yaw)
    return STATES.pack(
        x_E=s.u_x * c - s.u_y * sn,
        y_E=s.u_x * sn + s.u_y * c,
        yaw=s.r,
        u_x=f["a_x"] + s.u_y * s.r,
        u_y=f["a_y"] - s.u_x * s.r,
        r=f["M_z"] / p.Theta,
    )


def outputs(t: Any, x: Any, u: Any, p: PlanarSingleTrackParams) -> dict[str, Any]:
    s = STATES.unpack(x)
    f = _forces(x, u, p)
    f.pop("M_z")
    return {
        "x": s.x_E,
        "y": s.y_E,
        "psi": s.yaw,
        "v_x": s.u_x,
        "v_y": s.u_y,
        "yaw_rate": s.r,
        "v": jnp.hypot(s.u_x, s.u_y),
        "beta": jnp.arctan2(s.u_y, s.u_x),
        **f,
    }


FEEDTHROUGH = dict.fromkeys(
    ("a_x", "a_y", "delta", "alpha_1", "F_y1", "F_y2", "F_z1", "F_z2"),
    ("delta_sw", "F_drive", "F_brake"),
)
"""Outputs that depend directly on the inputs (for the block form); the others are states."""


MODEL = Model(
    name="planar_single_track",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=PlanarSingleTrackParams,
    rhs=rhs,
    output_fn=outputs,
    description="planar nonlinear single-track model with x, y, psi and variable speed (6 states)",
)


def linear_equivalent(p: PlanarSingleTrackParams, v: float) -> Any:
    """The linear single-track model's parameters (section 4.3) at speed ``v`` [m/s]."""
    from vehdyn.models.single_track import LinearSingleTrackParams

    return LinearSingleTrackParams(
        m=p.m, Theta=p.Theta, a1=p.a1, a2=p.a2, c_S1=p.c_S1, c_S2=p.c_S2, v=v
    )
