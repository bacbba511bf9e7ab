"""Contact geometry and contact-point velocity (notes, sections 2.2.2-2.2.4).

Given the rim centre ``M`` and the wheel rotation axis ``e_yR``, :func:`contact_geometry` finds
the local track plane from three road points (Eqs. (2.21)-(2.23)), the contact frame ``e_x``,
``e_y``, ``e_n`` (2.14), the camber angle (2.15), ``e_zR`` (2.17), the static radius and the
deflection (2.18), (2.19) and the contact point ``P`` (2.20).  Because the plane is a plane, no
iteration is needed (end of section 2.2.2): the result is exact on flat and inclined roads and an
average over the contact patch on uneven ones (a step gives a tilted normal, not a jump).

:func:`contact_velocity` gives the deflection rate and the contact-point velocity
(Eqs. (2.24)-(2.33)).

Note on Eq. (2.31): the notes print ``Δṙ = -e_n^T (v_0M + r_S ω* × e_zR) / (e_n^T e_zR)``;
inserting (2.29) into the condition (2.30) gives a *minus* in front of ``r_S ω* × e_zR``.
vehdyn uses the form consistent with (2.29)/(2.30) (checked against a finite difference of the
geometry in ``tests/tire/test_contact.py``).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax.numpy as jnp

from vehdyn.tire.forces import contact_length, static_deflection
from vehdyn.tire.params import TMeasyParams

__all__ = [
    "Contact",
    "ContactVelocity",
    "contact_geometry",
    "contact_velocity",
    "nominal_contact_length",
]


class Contact(NamedTuple):
    """Contact geometry of one wheel (all vectors in the ground frame, shape ``(..., 3)``).

    Attributes
    ----------
    P
        Contact point [m], Eq. (2.20).
    e_x, e_y, e_n
        Longitudinal, lateral and normal unit vectors of the contact frame, Eq. (2.14), (2.23).
    e_zR
        Unit vector in the rim plane perpendicular to ``e_x`` and ``e_yR``, Eq. (2.17).
    gamma
        Camber angle ``arcsin(e_yR^T e_n)`` [rad], Eq. (2.15).
    r_S
        Static (loaded) tire radius [m], Eq. (2.18).
    dr
        Tire deflection ``Δr = r0 - r_S`` [m], Eq. (2.19) (negative: no contact).
    dz
        Normal tire deflection ``Δz = e_n^T Δr e_zR`` [m] (the argument of the wheel load).
    mu
        Road friction at ``P`` relative to the tire's reference [-].
    """

    P: Any
    e_x: Any
    e_y: Any
    e_n: Any
    e_zR: Any
    gamma: Any
    r_S: Any
    dr: Any
    dz: Any
    mu: Any


class ContactVelocity(NamedTuple):
    """Velocities at the contact point (Eqs. (2.29)-(2.33)).

    Attributes
    ----------
    v_x, v_y
        Contact-point velocity along ``e_x`` and ``e_y`` [m/s].
    dr_dot
        Deflection rate ``Δṙ`` [m/s] (positive: compressing), Eq. (2.31) (sign, see module).
    dz_dot
        Normal deflection rate ``Δż = e_n^T Δṙ e_zR`` [m/s].
    """

    v_x: Any
    v_y: Any
    dr_dot: Any
    dz_dot: Any


def _unit(v: Any) -> Any:
    return v / jnp.linalg.norm(v, axis=-1, keepdims=True)


def _dot(a: Any, b: Any) -> Any:
    return jnp.sum(a * b, axis=-1)


def nominal_contact_length(p: TMeasyParams) -> Any:
    """Contact length ``L_N`` [m] at the nominal load (Eq. (2.47) at the static deflection)."""
    return contact_length(static_deflection(p.Fz_N, p), p.r0)


def _on_road(road: Any, pt: Any) -> Any:
    z = road.height(pt[..., 0], pt[..., 1])
    return jnp.stack([pt[..., 0], pt[..., 1], z], axis=-1)


def contact_geometry(
    road: Any,
    r_M: Any,
    e_yR: Any,
    e_xB: Any,
    e_zB: Any,
    p: TMeasyParams,
) -> Contact:
    """Contact geometry of a wheel on a road surface (module docstring).

    Parameters
    ----------
    road
        A :class:`vehdyn.road.base.RoadSurface` (``height``, ``friction``).
    r_M
        Rim centre position [m], shape ``(..., 3)``.
    e_yR
        Unit vector of the wheel rotation axis (pointing left for a forward-rolling wheel).
    e_xB, e_zB
        Longitudinal and vertical unit vectors of the vehicle body (or of the wheel carrier);
        they only place the three road points of Eq. (2.21).
    p
        Tire parameters (``r0``, ``b``, and the nominal contact length from ``Fz_N``).
    """
    r_M = jnp.asarray(r_M, dtype=float)
    e_yR = _unit(jnp.asarray(e_yR, dtype=float))
    e_xB = jnp.asarray(e_xB, dtype=float)
    e_zB = jnp.asarray(e_zB, dtype=float)
    below = r_M - p.r0 * e_zB
    half_b = 0.5 * p.b
    half_L = 0.5 * nominal_contact_length(p)
    # Eq. (2.21) with (2.13): points left, right and ahead of the point below the rim centre
    L = _on_road(road, below + half_b * e_yR)
    R = _on_road(road, below - half_b * e_yR)
    F = _on_road(road, below + half_L * e_xB)
    # Eqs. (2.22), (2.23): averaged track normal
    e_n = _unit(jnp.cross(F - R, L - R))
    P0 = 0.5 * (L + R)  # the track point below the rim centre, on the local plane
    # Eqs. (2.14), (2.15), (2.17)
    e_x = _unit(jnp.cross(e_yR, e_n))
    e_y = jnp.cross(e_n, e_x)
    gamma = jnp.arcsin(jnp.clip(_dot(e_yR, e_n), -1.0, 1.0))
    e_zR = _unit(jnp.cross(e_x, e_yR))
    # Eqs. (2.18)-(2.20)
    cos_n = _dot(e_n, e_zR)
    r_S = -_dot(e_n, P0 - r_M) / cos_n
    dr = p.r0 - r_S
    P = r_M - r_S[..., None] * e_zR
    mu = road.friction(P[..., 0], P[..., 1])
    return Contact(
        P=P,
        e_x=e_x,
        e_y=e_y,
        e_n=e_n,
        e_zR=e_zR,
        gamma=gamma,
        r_S=r_S,
        dr=dr,
        dz=dr * cos_n,
        mu=mu,
    )


def contact_velocity(c: Contact, v_M: Any, omega_star: Any) -> ContactVelocity:
    """Contact-point velocity and deflection rate, Eqs. (2.24)-(2.33).

    Parameters
    ----------
    c
        The contact geometry (:func:`contact_geometry`).
    v_M
        Velocity of the rim centre [m/s], shape ``(..., 3)``.
    omega_star
        Angular velocity of the rim without its component about ``e_yR`` [rad/s], ``(..., 3)``
        (e.g. the wheel carrier's angular velocity; a component about ``e_yR`` is removed).
    """
    v_M = jnp.asarray(v_M, dtype=float)
    w = jnp.asarray(omega_star, dtype=float)
    e_yR = jnp.cross(c.e_zR, c.e_x)  # (e_x, e_yR, e_zR) is right-handed, Eq. (2.17)
    w = w - _dot(w, e_yR)[..., None] * e_yR  # drop any spin component about e_yR
    rot = jnp.cross(w, c.e_zR)  # ė_zR, Eq. (2.27)
    cos_n = _dot(c.e_n, c.e_zR)
    rs = c.r_S[..., None]
    dr_dot = -_dot(c.e_n, v_M - rs * rot) / cos_n  # (2.30) with (2.29); see module note
    v_P = v_M + dr_dot[..., None] * c.e_zR - rs * rot  # (2.29)
    return ContactVelocity(
        v_x=_dot(c.e_x, v_P),
        v_y=_dot(c.e_y, v_P),
        dr_dot=dr_dot,
        dz_dot=dr_dot * cos_n,
    )
