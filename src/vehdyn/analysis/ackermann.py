"""Kinematic steering: Ackermann geometry, steering error of a linkage, space requirement.

Sections 4.1.2 and 4.1.3 of the notes (kinematic tire model: no lateral slip, Eq. (4.1)).

Notation of Fig. 4.1: ``a`` wheelbase, ``b`` track width, ``δ2`` steering angle of the inner
front wheel (on the radius ``R`` of the inner rear wheel), ``δ1`` that of the outer front wheel.
Angles in radians, lengths in metres.  Turning to the left is positive; the functions are odd in
the steering angle, so right turns follow by symmetry.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.analysis._checks import check
from vehdyn.core.params import param, parameters

__all__ = [
    "VehicleOutline",
    "ackermann_outer_angle",
    "ackermann_sideslip",
    "max_radius",
    "space_requirement",
    "steering_error",
    "trapezoid_outer_angle",
    "turn_radius",
]


def turn_radius(delta2: Any, a: Any) -> Any:
    """Radius ``R = a / tan δ2`` [m] of the inner rear wheel, Eq. (4.2)."""
    check("turn_radius", "a", a, "m", gt=0.0)
    check("turn_radius", "delta2", delta2, "rad", ne=0.0)
    return a / jnp.tan(delta2)


def ackermann_outer_angle(delta2: Any, a: Any, b: Any) -> Any:
    """Ackermann steering angle of the outer wheel ``δ1^A`` [rad], Eq. (4.4).

    ``tan δ1 = tan δ2 / (1 + b/a tan δ2)`` for the inner angle ``δ2`` (left turn, ``δ2 >= 0``).
    Written in the odd form ``tan δ2 / (1 + b/a |tan δ2|)`` so that right turns are mirrored.
    """
    check("ackermann_outer_angle", "a", a, "m", gt=0.0)
    check("ackermann_outer_angle", "b", b, "m", gt=0.0)
    t = jnp.tan(delta2)
    return jnp.arctan(t / (1.0 + b / a * jnp.abs(t)))


def steering_error(delta2: Any, delta1_actual: Any, a: Any, b: Any) -> Any:
    """Steering error ``Δδ1 = δ1^a - δ1^A`` [rad] of a linkage (Sect. 4.1.2).

    ``delta1_actual`` is the outer-wheel angle the linkage delivers at the inner angle ``delta2``
    (e.g. from :func:`trapezoid_outer_angle` or a measured characteristic).
    """
    return delta1_actual - ackermann_outer_angle(delta2, a, b)


def trapezoid_outer_angle(delta2: Any, s: Any, l_arm: Any, lam: Any) -> Any:
    """Outer-wheel angle [rad] of a planar steering trapezoid (one-piece tie rod behind the axle).

    A characteristic for :func:`steering_error` (not in the notes, which leave the linkage open).
    Kingpins at ``y = ±s/2``; steering arms of length ``l_arm`` point rearwards and inwards at the
    angle ``lam`` to the vehicle's longitudinal axis; the tie rod of length
    ``s - 2 l_arm sin(lam)`` joins their tips.  The inner (left) wheel is turned by ``delta2``;
    the outer angle follows from the tie-rod length (intersection of two circles, the branch
    through straight ahead).  ``tan(lam) = s / (2 a)`` is the classic Ackermann approximation
    (arms aimed at the rear-axle centre).
    """
    check("trapezoid_outer_angle", "s", s, "m", gt=0.0)
    check("trapezoid_outer_angle", "l_arm", l_arm, "m", gt=0.0)
    check("trapezoid_outer_angle", "lam", lam, "rad", ge=0.0, lt=jnp.pi / 2)
    d = s - 2.0 * l_arm * jnp.sin(lam)
    # tip of the inner (left) arm, kingpin at (0, s/2); arm vector (-l cos lam, -l sin lam)
    ax, ay = -l_arm * jnp.cos(lam), -l_arm * jnp.sin(lam)
    c, sn = jnp.cos(delta2), jnp.sin(delta2)
    px, py = ax * c - ay * sn, s / 2.0 + ax * sn + ay * c
    # outer (right) kingpin K = (0, -s/2); find the tip Q on |Q - K| = l, |Q - P| = d
    kx, ky = 0.0, -s / 2.0
    dx, dy = px - kx, py - ky
    dist = jnp.sqrt(dx**2 + dy**2)
    along = (l_arm**2 - d**2 + dist**2) / (2.0 * dist)
    across = jnp.sqrt(jnp.maximum(l_arm**2 - along**2, 0.0))
    ux, uy = dx / dist, dy / dist
    # the branch with the tip behind the axle (x < 0): (ux, uy) turned counter-clockwise
    qx = kx + along * ux - across * uy
    qy = ky + along * uy + across * ux
    phi = jnp.arctan2(qy - ky, qx - kx)
    phi0 = jnp.arctan2(l_arm * jnp.sin(lam), -l_arm * jnp.cos(lam))
    return jnp.arctan2(jnp.sin(phi - phi0), jnp.cos(phi - phi0))


def ackermann_sideslip(delta: Any, a1: Any, a2: Any) -> Any:
    """Kinematic side-slip angle at the centre of gravity, ``tan β = a2/(a1+a2) tan δ``, Eq. (4.70)."""
    check("ackermann_sideslip", "a1", a1, "m", gt=0.0)
    check("ackermann_sideslip", "a2", a2, "m", gt=0.0)
    return jnp.arctan(a2 / (a1 + a2) * jnp.tan(delta))


@parameters
class VehicleOutline:
    """Plan-view dimensions for the space requirement, Fig. 4.2."""

    a: float = param("m", "wheelbase", gt=0)
    b: float = param("m", "vehicle width", gt=0)
    f: float = param("m", "front overhang: vehicle front to front axle", ge=0)


def max_radius(R_min: Any, a: Any, b: Any, f: Any) -> Any:
    """Radius ``R_max`` [m] of the outer front corner, Eq. (4.5)."""
    check("max_radius", "R_min", R_min, "m", ge=0.0)
    check("max_radius", "a", a, "m", gt=0.0)
    check("max_radius", "b", b, "m", gt=0.0)
    check("max_radius", "f", f, "m", ge=0.0)
    return jnp.sqrt((R_min + b) ** 2 + (a + f) ** 2)


def space_requirement(R_min: Any, outline: VehicleOutline) -> Any:
    """Space requirement ``ΔR = R_max - R_min`` [m] at the inner radius ``R_min``, Eq. (4.6)."""
    return max_radius(R_min, outline.a, outline.b, outline.f) - R_min
