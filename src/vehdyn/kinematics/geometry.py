"""Wheel and steering geometry of the notes, section 1.4 (pure JAX).

Every function works on vectors given in the vehicle-fixed frame F (x_F forward, y_F left,
z_F up).  ``side`` is ``+1`` for a left wheel and ``-1`` for a right wheel: the notes define
toe (1.2), camber (1.4) and the kingpin inclination (1.5) for the left wheel; the right wheel
uses the mirrored definitions so that toe-in, positive camber (top outwards) and positive
kingpin inclination (top inwards) have the same sign on both sides (DIN 70 000).  The wheel
rotation axis ``e_yR`` always points to the vehicle's left (+y_F) in the design position of
either wheel.
"""

from __future__ import annotations

import jax.numpy as jnp
from jax import Array
from jax.typing import ArrayLike

__all__ = [
    "ackermann_deviation",
    "ackermann_outer_angle",
    "anti_pitch_percent",
    "camber_angle",
    "caster_angle",
    "contact_point",
    "kingpin_inclination",
    "roll_center_height",
    "screw_axis",
    "side_view_pole",
    "steering_offsets",
    "toe_angle",
    "unit",
]


def unit(v: Array) -> Array:
    """``v / |v|``."""
    return v / jnp.linalg.norm(v)


def toe_angle(e_yR: Array, side: Array | float = 1.0) -> Array:
    """Toe angle δ [rad] from the wheel rotation axis, Eqs. (1.1), (1.2).

    ``tan δ = e_yR^(1) / e_yR^(2)`` for the left wheel (evaluated with ``arctan2``); positive
    toe (toe-in) turns the front of the wheel towards the vehicle centre plane (Fig. 1.9).
    """
    return side * jnp.arctan2(e_yR[0], e_yR[1])


def camber_angle(e_yR: Array, side: Array | float = 1.0, e_n: Array | None = None) -> Array:
    """Camber angle γ [rad], Eq. (1.4) ``sin γ = -e_yR^(3)`` (left wheel).

    With a track normal ``e_n`` the real camber angle of Eq. (1.3), ``sin γ = -e_n^T e_yR``, is
    returned; on a flat horizontal road (``e_n = e_z``) both agree.  Positive camber inclines the
    top of the wheel outwards (Fig. 1.10).
    """
    e_yR = unit(e_yR)
    proj = e_yR[2] if e_n is None else jnp.dot(unit(e_n), e_yR)
    return -side * jnp.arcsin(jnp.clip(proj, -1.0, 1.0))


def caster_angle(e_S: Array) -> Array:
    """Caster angle ν [rad], Eq. (1.5) ``tan ν = -e_S^(1)/e_S^(3)``; ``e_S`` points upwards.

    Positive caster: the kingpin is inclined backwards at its top (Fig. 1.14).
    """
    return jnp.arctan2(-e_S[0], e_S[2])


def kingpin_inclination(e_S: Array, side: Array | float = 1.0) -> Array:
    """Kingpin inclination σ [rad], Eq. (1.5) ``tan σ = -e_S^(2)/e_S^(3)`` (left wheel).

    Positive σ: the top of the kingpin leans towards the vehicle centre plane.
    """
    return side * jnp.arctan2(-e_S[1], e_S[2])


def contact_point(
    wheel_centre: Array, e_yR: Array, radius: Array, e_n: Array | None = None
) -> tuple[Array, Array, Array]:
    """Contact point P of a rigid disc wheel on a flat track, notes Fig. 1.8 / section 2.2.

    ``e_x = unit(e_yR × e_n)`` is the longitudinal direction in the track plane, ``e_zR =
    e_x × e_yR`` the radial direction in the wheel plane; ``P = M - r e_zR``.

    Returns
    -------
    P, e_x, e_y
        Contact point [m], longitudinal and lateral unit vectors of the contact geometry (``e_y
        = e_n × e_x`` points to the left).
    """
    e_n = jnp.array([0.0, 0.0, 1.0]) if e_n is None else unit(e_n)
    e_yR = unit(e_yR)
    e_x = unit(jnp.cross(e_yR, e_n))
    e_zR = jnp.cross(e_x, e_yR)
    p = wheel_centre - radius * e_zR
    e_y = jnp.cross(e_n, e_x)
    return p, e_x, e_y


def steering_offsets(
    axis_point: Array,
    e_S: Array,
    wheel_centre: Array,
    e_yR: Array,
    radius: Array,
    side: Array | float = 1.0,
    track_height: Array | float = 0.0,
) -> dict[str, Array]:
    """Disturbing-force lever d, kinematic kingpin offset n_K and caster offset r_S (Fig. 1.15).

    The kingpin (real or virtual, see :func:`screw_axis`) passes through ``axis_point`` with
    direction ``e_S``; it pierces the horizontal track plane ``z = track_height`` in S.

    * ``d``: distance of the wheel centre from the kingpin axis [m];
    * ``n_K``: distance of S in front of the contact point P along e_x, positive if the kingpin
      penetrates the track plane before the contact point [m];
    * ``r_S``: lateral distance of P outside S along e_y, positive if P lies outwards of S [m]
      (outwards is +e_y for the left wheel, -e_y for the right one).

    The contact point is taken on the plane through the wheel's lowest point (``P`` of
    :func:`contact_point`); for a wheel standing on the track ``P_z = track_height``.
    """
    e_S = unit(e_S)
    rel = wheel_centre - axis_point
    d = jnp.linalg.norm(rel - jnp.dot(rel, e_S) * e_S)
    p, e_x, e_y = contact_point(wheel_centre, e_yR, radius)
    lam = (track_height - axis_point[2]) / e_S[2]
    s_pt = axis_point + lam * e_S
    n_K = jnp.dot(s_pt - p, e_x)
    r_S = side * jnp.dot(p - s_pt, e_y)
    return {"d": d, "n_K": n_K, "r_S": r_S, "S": s_pt, "P": p}


def screw_axis(v_ref: Array, omega: Array, ref: Array) -> tuple[Array, Array]:
    """Instantaneous screw axis of a rigid-body motion (virtual kingpin, section 1.4.3.2).

    Parameters
    ----------
    v_ref
        Velocity (or derivative with respect to any motion parameter) of the body point ``ref``.
    omega
        Angular velocity (same parametrisation) [rad per unit].
    ref
        The reference point [m].

    Returns
    -------
    point, direction
        The point of the axis closest to ``ref`` and the unit direction, oriented upwards
        (``e_S^(3) > 0``) so that it can be used in Eq. (1.5).
    """
    w2 = jnp.dot(omega, omega)
    point = ref + jnp.cross(omega, v_ref) / w2
    e = omega / jnp.sqrt(w2)
    e = jnp.where(e[2] < 0.0, -e, e)
    return point, e


def side_view_pole(point: Array, v_point: Array, omega_y: Array) -> Array:
    """Side-view (x-z) instantaneous centre of a carrier (pitch pole, section 3.4.5) [m].

    From the velocity ``v_point`` of a carrier point and the carrier's angular velocity about
    y: ``x = x_P + v_z/ω_y``, ``z = z_P - v_x/ω_y``.  Infinite for a carrier that does not
    pitch (ω_y = 0), e.g. a swing axle.
    """
    return jnp.array([point[0] + v_point[2] / omega_y, point[2] - v_point[0] / omega_y])


def anti_pitch_percent(
    tan_theta: ArrayLike, wheelbase: ArrayLike, h_cg: ArrayLike, force_fraction: ArrayLike
) -> Array:
    """Anti-dive / anti-lift / anti-squat [%] from the side-view support angle θ.

    ``tan θ`` is the slope of the line from the force's point of reaction to the pitch pole
    (Fig. 3.9): for brakes on the wheel carrier the contact-point velocity gives ``tan θ =
    ±dx_P/dz_P`` (tables: ``tan_pitch_P``), for inboard brakes or drives with half-shafts the
    wheel-centre velocity (``tan_pitch_C``).  100 % means the axle's share
    ``force_fraction`` of the braking (driving) force produces no suspension travel:
    ``anti = tan θ · (l / h) · fraction · 100``.  Signs: with the slope ``dx/dz`` of the point's
    path (jounce positive), ``tan θ = +dx/dz`` on a front axle and ``−dx/dz`` on a rear axle
    (derivation in :func:`vehdyn.kinematics.sweep.with_anti_pitch`, which applies them).
    """
    return 100.0 * jnp.asarray(tan_theta) * wheelbase / h_cg * force_fraction


def roll_center_height(p_y: Array, p_z: Array, dp_y: Array, dp_z: Array) -> Array:
    """Roll-center height [m] of a symmetric axle from the contact-point path (section 4.2.3).

    The contact point Q of the left wheel at ``(p_y > 0, p_z)`` moves with ``(dp_y, dp_z)`` per
    unit wheel travel; its instantaneous pole lies on the normal to this motion, and the normals
    of both wheels meet in the vehicle centre plane at ``z = p_z + p_y dp_y / dp_z``.
    """
    return p_z + p_y * dp_y / dp_z


def ackermann_outer_angle(delta_inner: ArrayLike, wheelbase: ArrayLike, track: ArrayLike) -> Array:
    """Ackermann angle of the outer wheel, Eq. (4.4): ``tan δ1 = tan δ2 / (1 + b/a tan δ2)``.

    ``delta_inner`` is δ2 (inner wheel) [rad]; odd in δ2 (turns either way).
    """
    d2 = jnp.asarray(delta_inner)
    t2 = jnp.tan(jnp.abs(d2))
    return jnp.sign(d2) * jnp.arctan(t2 / (1.0 + jnp.asarray(track) / jnp.asarray(wheelbase) * t2))


def ackermann_deviation(
    delta_outer: ArrayLike, delta_inner: ArrayLike, wheelbase: ArrayLike, track: ArrayLike
) -> Array:
    """Ackermann deviation Δδ1 = δ1^a − δ1^A [rad] (section 4.1.2) of the outer wheel."""
    return jnp.asarray(delta_outer) - ackermann_outer_angle(delta_inner, wheelbase, track)
