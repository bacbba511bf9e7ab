"""Corner kinematics and force laws of the four corners, written once on ``(4,)`` arrays.

Kinematics (the contract of :mod:`vehdyn.kinematics.axle_table`): for wheel travels ``s``
(``(4,)``, + = jounce) and rack travel ``u`` [m], :func:`geometry` returns a
:class:`CornerGeometry`: the wheel-centre displacement ``r`` (4, 3) from its design position,
the wheel-carrier rotation ``rot`` (4, 3, 3) (carrier -> chassis axes, design toe and camber
included, right side mirrored), the lengths of spring and damper (relative to the design
lengths), the anti-roll-bar lever angle and ``in_range``.  The partial velocities of the
dynamics are the derivatives of these functions (``jax.jacfwd``/``jax.jvp``), as in the planar
model of section 3.4 (Eq. (3.44) with the kinematics of Eq. (3.37)).

This module has the straight-strut corner (:class:`~vehdyn.models.vehicle.params.StrutKinematics`):
the ``VerticalStrut`` corner of the ``lfdm_sedan`` preset (``k_y = 0``: purely vertical travel) or
an inclined strut that sets a roll centre.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn import tire
from vehdyn.core.errors import ParameterError
from vehdyn.models.vehicle.chassis import vee
from vehdyn.models.vehicle.params import BrakeParams, StrutKinematics, VehicleData, per_corner

__all__ = [
    "SIDE",
    "AxleMotion",
    "CornerGeometry",
    "axle_geometry",
    "axle_motion",
    "brake_torque",
    "design_positions",
    "design_toe",
    "geometry",
    "half_track",
    "static_tire_loads",
    "static_wheel_loads",
    "travel_range",
]

SIDE = jnp.array([1.0, -1.0, 1.0, -1.0])
"""+1 on the left corners, -1 on the right (mirror of the left-side data)."""


class CornerGeometry(NamedTuple):
    """Kinematic state of the four corners (leading axis: ``CORNERS``)."""

    r: Any
    rot: Any
    spring_length: Any
    damper_length: Any
    arb_angle: Any
    in_range: Any


def _rz(a: Any) -> Any:
    c, s = jnp.cos(a), jnp.sin(a)
    o, z = jnp.ones_like(a), jnp.zeros_like(a)
    return jnp.stack(
        [jnp.stack([c, -s, z], -1), jnp.stack([s, c, z], -1), jnp.stack([z, z, o], -1)], -2
    )


def _rx(a: Any) -> Any:
    c, s = jnp.cos(a), jnp.sin(a)
    o, z = jnp.ones_like(a), jnp.zeros_like(a)
    return jnp.stack(
        [jnp.stack([o, z, z], -1), jnp.stack([z, c, -s], -1), jnp.stack([z, s, c], -1)], -2
    )


def _strut_axle(k: StrutKinematics, s: Any, u: Any) -> CornerGeometry:
    """Straight strut, both corners of one axle (``s`` (2,) = left, right)."""
    side = SIDE[:2]
    z = jnp.zeros_like(s)
    r = jnp.stack([z, side * k.k_y * s, s], axis=-1)
    delta = k.steer_gain * u
    rz, rx = _rz(delta - side * k.toe), _rx(-side * k.camber)
    rot = jnp.sum(rz[..., :, :, None] * rx[..., None, :, :], axis=-2)  # no dot kernel
    return CornerGeometry(
        r=r,
        rot=rot,
        spring_length=-k.i_spring * s,
        damper_length=-k.i_damper * s,
        arb_angle=s / k.l_arb,
        in_range=(s >= k.s_min) & (s <= k.s_max),
    )


def axle_geometry(kin: Any, s: Any, u: Any) -> CornerGeometry:
    """Geometry of one axle's two corners: a straight strut or a 2-D axle table.

    An :class:`vehdyn.kinematics.axle_table.AxleTable` (any suspension of
    :mod:`vehdyn.kinematics`, solid axles with coupled travels) is evaluated by
    :func:`~vehdyn.kinematics.axle_table.evaluate_axle`; the dispatch is on the static type.
    """
    if isinstance(kin, StrutKinematics):
        return _strut_axle(kin, s, u)
    from vehdyn.kinematics.axle_table import AxleTable, evaluate_axle

    if isinstance(kin, AxleTable):
        # vehdyn's rack travel is + = left turn; a table's rack axis is + = inner joints to +y,
        # which turns left or right depending on the linkage: orient it by the table itself
        if kin.steered:
            h = 1e-3
            probe = evaluate_axle(kin, jnp.zeros(2), h).rot[0]
            turn = probe[1, 0] - evaluate_axle(kin, jnp.zeros(2), 0.0).rot[0][1, 0]
            sgn = jnp.where(turn >= 0.0, 1.0, -1.0)  # heading of the left wheel turns left
            u = sgn * u
        g = evaluate_axle(kin, s, u)
        return CornerGeometry(*g)
    raise ParameterError(
        f"axle kinematics of type {type(kin).__name__}: expected StrutKinematics or AxleTable"
    )


class AxleMotion(NamedTuple):
    """Geometry of an axle's two corners with its partial derivatives and rates.

    Leading axis: the corners (left, right); ``j`` the axle's two travels.  Chassis axes.
    """

    geo: CornerGeometry
    D: Any  # (2, 3, 2) dr_c/ds_j
    W: Any  # (2, 3, 2) partial angular velocities vee(dR_c/ds_j R_c^T); None where zero
    v_rel: Any  # (2, 3) dr_c/dt along (s', u')
    w_rel: Any  # (2, 3) carrier angular velocity relative to the chassis
    a_rel: Any  # (2, 3) d/dt|_z v_rel (second derivative along (s', u'))
    al_rel: Any  # (2, 3) d/dt|_z w_rel: vee(d2R/dt2 R^T)
    dspring: Any  # (2, 2) dl_spring_c/ds_j
    ddamper: Any  # (2, 2)
    darb: Any  # (2, 2)
    spring_rate: Any  # (2,) dl_spring/dt
    damper_rate: Any  # (2,)


def _strut_motion(k: StrutKinematics, s: Any, u: Any, sd: Any, ud: Any) -> AxleMotion:
    """Closed-form derivatives of :func:`_strut_axle` (linear in ``s``, a rotation about z in
    ``u``): ``dr/ds = (0, k_y, 1)`` on its own corner, ``dR/ds = 0``, ``dR/du R^T =
    steer_gain [e_z]x``; the second derivatives along the motion vanish (``r`` is linear and
    ``d2R/dt2 R^T = (steer_gain u')^2 [e_z]x^2`` is symmetric, its ``vee`` zero)."""
    geo = _strut_axle(k, s, u)
    side = SIDE[:2]
    z2 = jnp.zeros(2)
    col = jnp.stack([z2, side * k.k_y, jnp.ones(2)], axis=-1)  # (2, 3)
    eye2 = jnp.eye(2)
    z23 = jnp.zeros((2, 3))
    wz = k.steer_gain * ud
    return AxleMotion(
        geo=geo,
        D=col[:, :, None] * eye2[:, None, :],
        W=None,  # the carrier does not turn with the travel
        v_rel=col * sd[:, None],
        w_rel=jnp.stack([z2, z2, jnp.broadcast_to(wz, (2,))], axis=-1),
        a_rel=z23,
        al_rel=z23,
        dspring=-k.i_spring * eye2,
        ddamper=-k.i_damper * eye2,
        darb=eye2 / k.l_arb,
        spring_rate=-k.i_spring * sd,
        damper_rate=-k.i_damper * sd,
    )


def _jvp_motion(kin: Any, s: Any, u: Any, sd: Any, ud: Any) -> AxleMotion:
    """Derivatives of any :func:`axle_geometry` by forward-mode AD over ``(s_l, s_r, u)``."""
    q = jnp.concatenate([s, jnp.reshape(u, (1,))])
    qd = jnp.concatenate([sd, jnp.reshape(ud, (1,))])

    def g(qq: Any) -> Any:
        geo = axle_geometry(kin, qq[:2], qq[2])
        return geo._replace(in_range=jnp.zeros(2))  # a bool has no derivative

    geo = axle_geometry(kin, s, u)
    # one jvp per coordinate; every field gets a trailing axis of 3
    cols = jax.vmap(lambda e: jax.jvp(g, (q,), (e,))[1])(jnp.eye(3))
    jac = jax.tree_util.tree_map(lambda a: jnp.moveaxis(a, 0, -1), cols)
    _, second = jax.jvp(lambda qq: jax.jvp(g, (qq,), (qd,))[1], (q,), (qd,))
    Rt = jnp.swapaxes(geo.rot, -1, -2)
    # vee(dR/dq_k R^T) for every coordinate k: (2, 3, 3)
    dRRt = jnp.sum(jac.rot[:, :, :, None, :] * Rt[:, None, :, :, None], axis=2)
    W = vee(jnp.moveaxis(dRRt, -1, 1)).swapaxes(1, 2)
    rates = lambda f: jnp.sum(f * qd, axis=-1)  # noqa: E731
    return AxleMotion(
        geo=geo,
        D=jac.r[..., :2],
        W=W[..., :2],
        v_rel=rates(jac.r),
        w_rel=rates(W),
        a_rel=second.r,  # rack acceleration neglected (u'' = 0 along the motion)
        al_rel=vee(jnp.sum(second.rot[..., :, :, None] * Rt[..., None, :, :], axis=-2)),
        dspring=jac.spring_length[..., :2],
        ddamper=jac.damper_length[..., :2],
        darb=jac.arb_angle[..., :2],
        spring_rate=rates(jac.spring_length),
        damper_rate=rates(jac.damper_length),
    )


def axle_motion(kin: Any, s: Any, u: Any, sd: Any, ud: Any) -> AxleMotion:
    """Geometry of one axle's corners, its partial derivatives and its rates along ``(s', u')``.

    The straight strut in closed form (:func:`_strut_motion`), any other kinematics (axle
    tables) by forward-mode AD of :func:`axle_geometry` (:func:`_jvp_motion`).  ``s``, ``sd``
    (2,) [m, m/s] travels and rates of the left and right corner, ``u``, ``ud`` rack travel and
    rate [m, m/s] (0 for an unsteered axle).
    """
    if isinstance(kin, StrutKinematics):
        return _strut_motion(kin, s, u, sd, ud)
    return _jvp_motion(kin, s, u, sd, ud)


def geometry(data: VehicleData, s: Any, u: Any) -> CornerGeometry:
    """Corner geometry at the travels ``s`` (4,) [m] and the rack travel ``u`` [m].

    Straight strut (left corner; the right one mirrored in y): ``r = s (0, k_y, 1)``; carrier
    rotation ``R_z(delta) R_z(-toe) R_x(-camber)`` on the left (``delta = steer_gain u``, a
    vertical kingpin through the wheel centre, the same angle on both sides), spring and damper
    lengths ``-i s`` relative to the design length, anti-roll-bar lever angle ``s / l_arb``.
    An axle table gives all of these from the suspension's kinematics (:func:`axle_geometry`).
    The rear axle is not steered (its rack input is 0).
    """
    f = axle_geometry(data.front.kin, s[:2], u)
    r = axle_geometry(data.rear.kin, s[2:], jnp.zeros_like(u))
    return CornerGeometry(*(jnp.concatenate([a, b], axis=0) for a, b in zip(f, r, strict=True)))


def half_track(kin: Any) -> Any:
    """Half track width [m] of an axle's design wheel centres."""
    if isinstance(kin, StrutKinematics):
        return kin.half_track
    return jnp.abs(jnp.asarray(kin.design_r)[1])


def travel_range(kin: Any) -> tuple[float, float]:
    """Valid wheel-travel range ``(s_min, s_max)`` [m] of an axle's kinematics."""
    if isinstance(kin, StrutKinematics):
        return float(kin.s_min), float(kin.s_max)
    n_s = int(np.shape(kin.data)[0])
    return float(kin.s0), float(kin.s0) + (n_s - 1) * float(kin.ds)


def design_toe(kin: Any) -> Any:
    """Design toe-in angle [rad] of the left corner (removed from the ``steer`` output)."""
    if isinstance(kin, StrutKinematics):
        return kin.toe
    R0 = jnp.asarray(kin.design_rot)
    return -jnp.arctan2(R0[1, 0], R0[0, 0])


def static_wheel_loads(data: VehicleData) -> Any:
    """Static wheel loads ``F_z`` (4,) [N] on a level road: statics of the rigid vehicle.

    Moment balance about the contact points (Eq. (3.54) in 3-D): the sprung weight at the CG,
    the unsprung weights at the wheel centres, the axle loads at the contact points; each axle's
    sprung load is split left/right by the lateral CG offset (``(Y + y_cg)/(2 Y)`` on the left,
    ``Y`` the contact half track), the unsprung weights half and half.  Without toe and camber
    the contact points lie below the wheel centres and this is the lever rule
    ``m g a2/(a1+a2)``, ``m g a1/(a1+a2)``; a toed and cambered wheel touches the road a little
    off its centre (``P - M = -r_S e_zR``, Eqs. (2.14)-(2.20)), which depends on the load
    through ``r_S``: two fixed-point passes settle it to round-off.
    (presets engineer: contact points of the axle-table corners.)
    """
    c = data.chassis
    g = data.g
    m_u = per_corner(data.front.m_u, data.rear.m_u)
    ht = per_corner(half_track(data.front.kin), half_track(data.rear.kin))
    x_M = jnp.stack([c.a1, c.a1, -c.a2, -c.a2])
    W_s, W_u = c.m * g, m_u * g
    off = jnp.zeros((4, 3))
    Fz = None
    for _ in range(3):
        X = x_M + off[:, 0]
        Xf, Xr = 0.5 * (X[0] + X[1]), 0.5 * (X[2] + X[3])
        Wuf, Wur = W_u[0] + W_u[1], W_u[2] + W_u[3]
        Ff = (W_s * (0.0 - Xr) + Wuf * (c.a1 - Xr) + Wur * (-c.a2 - Xr)) / (Xf - Xr)
        Fr = W_s + Wuf + Wur - Ff
        sprung = jnp.stack([Ff - Wuf, Ff - Wuf, Fr - Wur, Fr - Wur])
        Y = ht + SIDE * off[:, 1]
        share = (Y + SIDE * c.y_cg) / (2.0 * Y)
        Fz = sprung * share + W_u
        off = _contact_offsets(data, Fz)
    return Fz


def _contact_offsets(data: VehicleData, Fz: Any) -> Any:
    """Contact point minus wheel centre (4, 3) [m] in the design position for the loads ``Fz``."""
    tp = per_corner(data.front.tire, data.rear.tire)
    n = per_corner(float(data.front.tires), float(data.rear.tires))
    rot0 = geometry(data, jnp.zeros(4), jnp.zeros(())).rot
    e_y = rot0[:, :, 1]
    e_x = jnp.cross(e_y, jnp.array([0.0, 0.0, 1.0]))
    e_x = e_x / jnp.linalg.norm(e_x, axis=-1, keepdims=True)
    e_zR = jnp.cross(e_x, e_y)
    e_zR = e_zR / jnp.linalg.norm(e_zR, axis=-1, keepdims=True)
    r_S = tp.r0 - tire.static_deflection(Fz / n, tp) / e_zR[:, 2]
    return -r_S[:, None] * e_zR


def design_positions(data: VehicleData) -> Any:
    """Design wheel-centre positions relative to the sprung CG, chassis axes, (4, 3) [m].

    The wheel centres stand at the loaded tire radius ``r0 - dz_static`` above the ground in the
    design position (static deflection at the static tire load, Eq. (2.36) inverted).
    """
    c = data.chassis
    x = jnp.stack([c.a1, c.a1, -c.a2, -c.a2])
    ht = per_corner(half_track(data.front.kin), half_track(data.rear.kin))
    tp = per_corner(data.front.tire, data.rear.tire)
    # presets engineer: a cambered wheel (design camber of a table) touches the ground with
    # r_S = r_w / cos(gamma); its deflection (r0 - r_S) cos(gamma) is the static one for
    # r_w = r0 cos(gamma) - dz_static (Eqs. (2.18)-(2.20); 1 for the upright strut corners)
    rot0 = geometry(data, jnp.zeros(4), jnp.zeros(())).rot
    cos_g = jnp.sqrt(1.0 - rot0[:, 2, 1] ** 2)
    r_w = tp.r0 * cos_g - tire.static_deflection(static_tire_loads(data), tp)
    return jnp.stack([x, SIDE * ht - c.y_cg, r_w - c.h_cg], axis=-1)


def static_tire_loads(data: VehicleData) -> Any:
    """Static load (4,) [N] of one tire: the wheel load shared by the twin tires of a corner.

    (presets engineer: twin tires, :mod:`vehdyn.models.vehicle.twin`.)
    """
    n = per_corner(float(data.front.tires), float(data.rear.tires))
    return static_wheel_loads(data) / n


def brake_torque(twist: Any, omega_rel: Any, demand: Any, bp: BrakeParams) -> tuple[Any, Any]:
    """Brake torque on the wheel (against its spin) and the rate of the brake twist state.

    Elasto-plastic stick-slip law: trial torque ``T* = c theta + d Omega`` of the sticking
    brake (``theta`` the twist of the pad/calliper spring, ``Omega`` the wheel spin relative to
    the carrier); the torque is ``T = clip(T*, -M_B, M_B)`` with the demand ``M_B >= 0``, and
    ``theta' = Omega - (T* - T)/(c tau)``: while ``|T*| < M_B`` the brake sticks (``theta`` follows
    the wheel exactly, no creep); beyond the limit the anchor slides and ``T = +-M_B``.  Written
    here because ``vehdyn.elements`` has no stick-slip friction element yet.
    """
    m_b = jnp.maximum(demand, 0.0)
    trial = bp.c * twist + bp.d * omega_rel
    T = jnp.clip(trial, -m_b, m_b)
    rate = omega_rel - (trial - T) / (bp.c * bp.tau)
    return T, rate
