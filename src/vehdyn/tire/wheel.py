"""One tire on a road, from the wheel's motion to forces and torques (sections 2.2-2.8).

:func:`wheel_forces` chains contact geometry, wheel load, rolling radius, slips, camber slip,
combined forces (steady-state or dynamic), self-aligning, bore, rolling-resistance and tilting
torques, and returns the resultant force and torque at the contact point ``P`` in the ground
frame, ready for a vehicle model.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax.numpy as jnp

from vehdyn.tire.contact import Contact, ContactVelocity, contact_geometry, contact_velocity
from vehdyn.tire.dynamics import dynamic_forces
from vehdyn.tire.forces import (
    CombinedForces,
    bore_torque,
    camber_slip,
    combined_forces,
    contact_length,
    low_speed_blend,
    rolling_radius,
    rolling_resistance_torque,
    self_aligning_torque,
    slips,
    tilting_torque,
    wheel_load,
)
from vehdyn.tire.params import TMeasyParams

__all__ = ["WheelForces", "wheel_forces"]


class WheelForces(NamedTuple):
    """Everything :func:`wheel_forces` computes (ground-frame vectors shape ``(..., 3)``).

    Attributes
    ----------
    contact, velocity
        Geometry and contact-point velocities.
    F_z, r_D, L
        Wheel load [N], dynamic rolling radius [m], contact length [m].
    s_x, s_y, s_y_gamma
        Slips and equivalent camber slip [-].
    steady
        Steady-state :class:`CombinedForces`.
    F_x, F_y
        Longitudinal and lateral force used (dynamic if deflection states are given) [N].
    M_x, M_y, M_z
        Tilting, rolling-resistance and vertical torque ``M_z = M_S + M_B`` (2.1) [N m]
        (``M_y`` about ``e_yR``, the others about ``e_x``, ``e_n``).
    force, torque
        Resultant force ``F_x e_x + F_y e_y + F_z e_n`` [N] and torque about ``P``
        ``M_x e_x + M_y e_yR + M_z e_n`` [N m] on the wheel, ground frame.
    d_deflection
        Rates ``(ẋ_e, ẏ_e)`` of the deflection states [m/s] (zeros for the steady-state tire).
    """

    contact: Contact
    velocity: ContactVelocity
    F_z: Any
    r_D: Any
    L: Any
    s_x: Any
    s_y: Any
    s_y_gamma: Any
    steady: CombinedForces
    F_x: Any
    F_y: Any
    M_x: Any
    M_y: Any
    M_z: Any
    force: Any
    torque: Any
    d_deflection: Any


def wheel_forces(
    road: Any,
    r_M: Any,
    v_M: Any,
    e_yR: Any,
    e_xB: Any,
    e_zB: Any,
    omega_star: Any,
    omega: Any,
    p: TMeasyParams,
    deflection: Any = None,
) -> WheelForces:
    """Forces and torques of one tire (module docstring).

    Parameters
    ----------
    road
        Road surface (``height``, ``friction``).
    r_M, v_M
        Rim-centre position [m] and velocity [m/s], ``(..., 3)``.
    e_yR
        Wheel rotation axis (unit vector), ``(..., 3)``.
    e_xB, e_zB
        Body (or carrier) longitudinal and vertical unit vectors (three-point plane, Eq. (2.21)).
    omega_star
        Angular velocity of the wheel carrier [rad/s], ``(..., 3)`` (spin about ``e_yR``
        removed); its component about ``e_n`` drives the bore torque, Eq. (2.69).
    omega
        Wheel spin ``Omega`` relative to the carrier [rad/s].
    p
        Tire parameters.
    deflection
        ``(x_e, y_e)`` states of the dynamic tire [m] or ``None`` for the steady-state tire.
    """
    c = contact_geometry(road, r_M, e_yR, e_xB, e_zB, p)
    vel = contact_velocity(c, v_M, omega_star)
    F_z = wheel_load(c.dz, vel.dz_dot, p)
    r_D = rolling_radius(c.dr, p)
    L = contact_length(c.dr, p.r0)
    s_x, s_y = slips(vel.v_x, vel.v_y, omega, r_D, p)
    s_g = camber_slip(omega, c.gamma, r_D, L, p)
    if deflection is None:
        steady = combined_forces(s_x, s_y, F_z, p, c.mu, s_g)
        # the low-speed option of the steady-state tire (p.low_speed; unchanged by default)
        F_x, F_y = low_speed_blend(
            steady.F_x, steady.F_y, vel.v_x, vel.v_x - r_D * omega, vel.v_y, F_z, p, c.mu
        )
        d_def = jnp.stack([jnp.zeros_like(F_x), jnp.zeros_like(F_y)], axis=-1)
    else:
        x_e, y_e = deflection
        dyn = dynamic_forces(x_e, y_e, s_x, s_y, omega, r_D, F_z, p, c.mu, s_g)
        steady = dyn.steady
        F_x, F_y = dyn.F_x, dyn.F_y
        d_def = jnp.stack([dyn.dx_e, dyn.dy_e], axis=-1)
    e_yR_n = jnp.cross(c.e_zR, c.e_x)
    w = jnp.asarray(omega_star, dtype=float)
    # Eq. (2.69): omega_n = e_n^T (omega* + Omega e_yR) (= Omega sin(gamma) + e_n^T omega*)
    omega_n = jnp.sum(c.e_n * w, axis=-1) + omega * jnp.sum(c.e_n * e_yR_n, axis=-1)
    M_B = bore_torque(omega_n, omega, r_D, steady, p)
    # the trail of the slip state acts on the (dynamic) side force, Eq. (2.55)
    M_S = self_aligning_torque(steady._replace(F_y=F_y), L)
    M_z = M_S + M_B
    M_x = tilting_torque(F_z, F_y, p)
    M_y = rolling_resistance_torque(F_z, c.r_S, omega, r_D, p)
    force = F_x[..., None] * c.e_x + F_y[..., None] * c.e_y + F_z[..., None] * c.e_n
    torque = M_x[..., None] * c.e_x + M_y[..., None] * e_yR_n + M_z[..., None] * c.e_n
    return WheelForces(
        contact=c,
        velocity=vel,
        F_z=F_z,
        r_D=r_D,
        L=L,
        s_x=s_x,
        s_y=s_y,
        s_y_gamma=s_g,
        steady=steady,
        F_x=F_x,
        F_y=F_y,
        M_x=M_x,
        M_y=M_y,
        M_z=M_z,
        force=force,
        torque=torque,
        d_deflection=d_def,
    )
