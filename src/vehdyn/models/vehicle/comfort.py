"""Comfort sub-systems wired into the vehicle's corners (notes section 5.5.1: "nonlinear elastic
kinematics of the wheel suspensions, friction-affected and elastically suspended dampers").

The per-corner physics is that of :mod:`vehdyn.models.comfort_corner` (comfort bushings: a
longitudinal wheel-carrier compliance; the damper strut with seal friction and an elastic top
mount, :class:`~vehdyn.elements.strut.ElasticStrut`); this module puts it into the equations of
motion of :mod:`.dynamics` (partial velocities, section 5.5 / Eqs. (3.45)-(3.47)).  The vehicle
block with these states is ``vehicle_block(..., comfort=True)`` (:mod:`.model`); its
parameters are :class:`ComfortVehicleParams` (the vehicle's plus :class:`VehicleComfort`).

Switches (values in ``[0, 1]``, so that variants batch in one compiled model and a switched-off
part runs through exactly the same code): ``bushing.on = 0`` rigid guidance, ``friction.F_c = 0``
no seal friction, ``top_mount = 0`` rigid top mount; with all three off the comfort vehicle is
exactly the plain vehicle (``tests/comfort/test_vehicle_comfort.py``, to 1e-12).

**Damper strut.**  The damper's compression ``u_D`` and rate ``v = -dl_D/dt`` come from the
corner kinematics as for the plain damper; the strut force replaces ``F_D(v)`` on the same
partial velocities ``dl_D/ds`` (virtual work, ``Q_s += F dl/ds``).  Its states ``(u_T, z)``
(top-mount compression, friction deflection) follow :meth:`ElasticStrut.state_rate`.

**Comfort bushings.**  A point mass ``m_c`` of the unsprung body (carrier, brake, wheel: the
part that moves with the compliance; ``m_c <= m_u``) moves by ``x_B`` along the chassis ``x``
axis relative to its kinematic position, guided by ``F_el = k_x x_B + d_x x_B'``.  With the
extra speeds ``x_B'`` the Kane/Jourdain equations of the ten speeds ``z`` and the four
bushing equations are

    ``M z' = Q - sum_i m_c J_x,i^T (x_B,i'' + x_B,i' (w_b x e_x))``,
    ``m_c (J_x,i z' + a_x,i^R + x_B,i'') = F_x,i + m_c g_x - F_el,i``,

(``J_x,i`` the row ``e_x^T (dv_i/dz)`` of the corner's partial velocities, ``a^R`` its velocity
remainder, ``F_x`` the chassis-x component of the tire force, ``g_x`` of gravity).  Eliminating
``x_B''`` gives the ten-speed system with the carriers' longitudinal mass taken out,
``(M - sum_i m_c J_x,i^T J_x,i) z' = Q'``, and ``Q'`` the generalised forces of the body seeing
the bushing force ``F_el`` instead of the tire's ``F_x`` (:func:`carrier_force_correction`);
``x_B''`` then follows from the bushing equation (the hook's ``corner_comfort_rates`` with
``a_x = J_x z' + a_x^R - g_x``).  The tire sees the wheel centre moving at ``v_M + x_B' e_x``
(slip, Eqs. (2.70)-(2.72)): this is what changes the longitudinal harshness on obstacles.
Small-displacement approximation: ``x_B`` (a few mm) shifts neither the lever arms nor the
contact point.

**Drive-torque reaction.**  The plain vehicle reacts the drive torques on the chassis (a
chassis-mounted final drive).  With the powertrain on mounts (:mod:`vehdyn.models.engine_mounts`)
the housing takes them: ``chassis_reaction = 0`` moves the reaction about chassis ``y`` off the
chassis and the output ``M_react = (1 - chassis_reaction) sum_i M_drive,i e_y,i . e_y`` feeds
``engine.M_react`` (``e_M = (0, -1, 0)``); the unit passes it to the chassis through its mounts.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import param, parameters
from vehdyn.core.signals import Signal
from vehdyn.elements.friction import StickSlipFriction
from vehdyn.elements.strut import ElasticStrut, damper_seal_friction
from vehdyn.models.comfort_corner import (
    ComfortBushing,
    CornerComfort,
    CornerComfortState,
    corner_comfort_rates,
    midsize_bushing,
)
from vehdyn.models.vehicle.params import CORNERS, VehicleParams

__all__ = [
    "COMFORT_OUTPUTS",
    "COMFORT_STATES",
    "ComfortVehicleParams",
    "VehicleComfort",
    "comfort_params",
    "midsize_comfort",
]


@parameters
class VehicleComfort:
    """The comfort sub-systems of the four corners (fields scalar or (4,), corner order
    ``CORNERS``) and the drive-torque reaction share (module docstring)."""

    bushing: ComfortBushing = param("", "comfort bushings (longitudinal carrier compliance)")
    friction: StickSlipFriction = param("", "damper seal friction (F_c = 0: none; d = 0)")
    k_T: Any = param("N/m", "damper top-mount stiffness", gt=0)
    d_T: Any = param("N s/m", "damper top-mount damping", gt=0)
    top_mount: Any = param("-", "1: elastic top mount, 0: rigid", ge=0, le=1)
    chassis_reaction: float = param(
        "-",
        "share of the drive torques reacted on the chassis (1: chassis-mounted final drive; "
        "0: the powertrain on mounts takes them through the output M_react)",
        ge=0,
        le=1,
    )


@parameters
class ComfortVehicleParams(VehicleParams):
    """Parameters of the comfort vehicle block: the vehicle's and its comfort sub-systems.

    ``attach_points`` is a leaf here, an array (n, 3) (static metadata in
    :class:`VehicleParams`): the variants of a comfort study move the CG (a powertrain or an
    occupant merged rigidly or not), so their attachment points differ, and they still batch in
    one compiled model."""

    attach_points: Any = param(
        "m",
        "attachment points of sub-systems (n, 3) in chassis axes relative to the CG (one row per "
        "label of vehicle_block(attach=...); a leaf: variants batch)",
        empty_ok=True,
    )
    comfort: VehicleComfort = param("", "corner comfort sub-systems")

    def _validate(self) -> None:
        pts = np.asarray(self.attach_points)
        if not (pts.size == 0 or (pts.ndim == 2 and pts.shape[1] == 3)):
            self._fail("attach_points", "an array (n, 3) of (x, y, z) points", pts)


def midsize_comfort(
    *,
    friction: bool = True,
    bushings: bool = True,
    top_mount: bool = True,
    chassis_reaction: float = 1.0,
) -> VehicleComfort:
    """Comfort sub-systems of a mid-size car (estimates, see
    :func:`~vehdyn.models.comfort_corner.midsize_bushing` and
    :func:`~vehdyn.elements.strut.midsize_strut`): 1.5 MN/m bushings with a 45 kg carrier
    (29 Hz), 120 N seal friction, 800 kN/m / 300 N s/m top mounts."""
    return VehicleComfort(
        bushing=midsize_bushing(on=bushings),
        friction=damper_seal_friction(120.0 if friction else 0.0),
        k_T=8.0e5,
        d_T=300.0,
        top_mount=1.0 if top_mount else 0.0,
        chassis_reaction=float(chassis_reaction),
    )


def comfort_params(vp: VehicleParams, comfort: VehicleComfort) -> ComfortVehicleParams:
    """The comfort block's parameters from a plain :class:`VehicleParams` and ``comfort``."""
    return ComfortVehicleParams(
        vehicle=vp.vehicle, road=vp.road, attach_points=vp.attach_points, comfort=comfort
    )


COMFORT_STATES = (
    Signal("bushing_x", "m", "comfort-bushing travel of the carrier (chassis x, + forward)",
           (4,), (CORNERS,)),
    Signal("bushing_v", "m/s", "comfort-bushing travel rate", (4,), (CORNERS,)),
    Signal("strut", "m", "damper strut: top-mount compression u_T, seal-friction deflection z",
           (4, 2), (CORNERS, ("u_T", "z"))),
)  # fmt: skip
"""Extra states of the comfort vehicle (16)."""

COMFORT_OUTPUTS = (
    Signal("F_bushing", "N", "longitudinal force of the carrier on the body (chassis x)",
           (4,), (CORNERS,)),
    Signal("M_react", "N m", "drive-torque reaction left to the powertrain (about chassis -y)"),
)  # fmt: skip
"""Extra outputs of the comfort vehicle."""


def corner_comfort(c: VehicleComfort, damper: Any) -> CornerComfort:
    """The hook's parameters with the vehicle's per-corner damper law."""
    strut = ElasticStrut(
        damper=damper, friction=c.friction, k_T=c.k_T, d_T=c.d_T, top_mount=c.top_mount
    )
    return CornerComfort(bushing=c.bushing, strut=strut)


def state(x: Any) -> CornerComfortState:
    return CornerComfortState(x_B=x.bushing_x, v_B=x.bushing_v, strut=x.strut)


def wheel_centre_velocity(x: Any, c: VehicleComfort, v_M: Any) -> Any:
    """Wheel-centre velocities (4, 3), chassis axes: the carriers' plus ``on x_B'`` along x."""
    dv = c.bushing.on * x.bushing_v
    return v_M.at[:, 0].add(dv)


def carrier_force_correction(
    x: Any, c: VehicleComfort, F_t: Any, g_b: Any, a_rem: Any, w_b: Any
) -> Any:
    """Force (4, 3) to add to the unsprung bodies' loads (chassis axes): their generalised
    forces become the body's with the bushing force instead of the tire's ``F_x`` (module
    docstring; ``-c_i e_x`` and the Coriolis term of the moving carrier mass)."""
    b = c.bushing
    on_m = b.on * b.m_c
    F_el = b.k_x * x.bushing_x + b.d_x * x.bushing_v
    c_i = b.on * (F_t[:, 0] - F_el) + on_m * (g_b[0] - a_rem[:, 0])
    e_x = jnp.array([1.0, 0.0, 0.0])
    cor = (on_m * x.bushing_v)[:, None] * jnp.cross(w_b, e_x)
    return -c_i[:, None] * e_x - cor


def longitudinal_rows(p_i: Any, D: Any) -> Any:
    """``J_x`` (4, 10): chassis-x rows of the corners' partial velocities ``[I, -[p]x, D]``."""
    n = p_i.shape[0]
    one = jnp.ones((n, 1))
    zero = jnp.zeros((n, 1))
    # e_x . (w x p) = w . (p x e_x),  p x e_x = (0, p_z, -p_y)
    return jnp.concatenate([one, zero, zero, zero, p_i[:, 2:3], -p_i[:, 1:2], D[:, 0, :]], axis=1)


def mass_correction(M: Any, c: VehicleComfort, J_x: Any) -> Any:
    """``M - sum_i on m_c J_x,i^T J_x,i``: the carriers' longitudinal mass moves to the
    bushing coordinates (broadcast sums: no dot kernel in the step loop)."""
    m = c.bushing.on * c.bushing.m_c * jnp.ones(J_x.shape[0])
    return M - jnp.sum(m[:, None, None] * J_x[:, :, None] * J_x[:, None, :], axis=0)


def rates(
    x: Any,
    c: VehicleComfort,
    cc: CornerComfort,
    u_D: Any,
    v_D: Any,
    F_t: Any,
    g_b: Any,
    a_corner: Any,
) -> dict[str, Any]:
    """Derivatives of the comfort states; ``a_corner`` (4,) = ``J_x z' + a_x^R``."""
    d = corner_comfort_rates(state(x), u_D, v_D, F_t[:, 0], a_corner - g_b[0], cc)
    return {"bushing_x": d.x_B, "bushing_v": d.v_B, "strut": d.strut}


def drive_reaction(c: VehicleComfort, M_drive: Any, e_y: Any) -> tuple[Any, Any]:
    """``(dT_c, M_react)``: the torque (3,) to add to the chassis (the reaction about chassis
    ``y`` that the powertrain takes instead) and the output ``M_react`` [N m]."""
    M_react = (1.0 - c.chassis_reaction) * jnp.sum(M_drive * e_y[:, 1])
    return jnp.array([0.0, 1.0, 0.0]) * M_react, M_react


def energy(
    x: Any,
    c: VehicleComfort,
    cc: CornerComfort,
    v_M: Any,
    Jz: Any,
    A: Any,
    g: Any,
    u_D: Any,
    v_D: Any,
    F_strut: Any,
) -> dict[str, Any]:
    """Energy terms of the comfort states and the powers of their elements.

    ``E``: the carriers' kinetic energy beyond ``z^T M' z / 2`` with the reduced mass matrix
    ``M'`` of :func:`mass_correction` (``m_c (J_x z)^2 / 2`` back, the cross term with the
    corner speed ``v_M,x`` and ``m_c x_B'^2 / 2``), bushing and strut potentials, the carriers'
    gravity along the shifted x; ``P_in``: power into the struts and the bushing dampers (what
    the vehicle's dissipation term becomes); ``P_diss_strut`` (4,): ``F v - dE_strut/dt >= 0``,
    the struts' dissipation (passivity).
    """
    b = c.bushing
    on_m = b.on * b.m_c
    xb, vb = x.bushing_x, x.bushing_v
    E_kin = jnp.sum(on_m * (0.5 * Jz**2 + v_M[:, 0] * vb + 0.5 * vb**2))
    E_b = jnp.sum(b.on * 0.5 * b.k_x * xb**2) + jnp.sum(on_m * g * A[2, 0] * xb)
    strut = cc.strut
    s = x.strut
    ds = strut.state_rate(u_D, v_D, s)
    E_s, dE_s = jax.jvp(strut.energy, (s,), (ds,))
    P_in = jnp.sum(F_strut * v_D) + jnp.sum(b.on * b.d_x * vb**2)
    return {
        "E": E_kin + E_b + jnp.sum(E_s),
        "P_in": P_in,
        "P_diss_strut": F_strut * v_D - dE_s,
    }
