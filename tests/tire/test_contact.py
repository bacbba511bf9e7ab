"""Contact geometry (Eqs. (2.11)-(2.23)) and contact-point velocity (Eqs. (2.24)-(2.33))."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.tire.roads import InclinedPlane, Step
from vehdyn.road.base import FlatRoad
from vehdyn.tire import (
    TMeasyParams,
    contact_geometry,
    contact_velocity,
    nominal_contact_length,
)

EX = jnp.array([1.0, 0.0, 0.0])
EZ = jnp.array([0.0, 0.0, 1.0])


def _axis(gamma: float, yaw: float = 0.0) -> jnp.ndarray:
    """Wheel axis turned by yaw about z and tilted by gamma (top to the right for gamma > 0)."""
    return jnp.array([-np.sin(yaw) * np.cos(gamma), np.cos(yaw) * np.cos(gamma), np.sin(gamma)])


@jax.jit
def _geom(road, r_M, e_yR, e_xB, e_zB, p):
    return contact_geometry(road, r_M, e_yR, e_xB, e_zB, p)


@settings(max_examples=25, deadline=None)
@given(
    st.floats(-0.3, 0.3),
    st.floats(-0.3, 0.3),
    st.floats(0.25, 0.32),
    st.floats(-0.2, 0.2),
    st.floats(-1.0, 1.0),
)
def test_inclined_plane_is_analytic(
    car: TMeasyParams, tx: float, ty: float, H: float, gam: float, yaw: float
) -> None:
    road = InclinedPlane(z0=0.1, tan_x=tx, tan_y=ty, mu=0.8)
    r_M = jnp.array([1.0, -2.0, 0.1 + tx * 1.0 - ty * 2.0 + H])  # H above the plane, vertically
    e_yR = _axis(gam, yaw)
    c = _geom(road, r_M, e_yR, EX, EZ, car)
    n = np.array([-tx, -ty, 1.0]) / np.sqrt(1 + tx * tx + ty * ty)
    np.testing.assert_allclose(c.e_n, n, atol=1e-14)
    # camber (2.15) and the contact frame (2.14), (2.17)
    np.testing.assert_allclose(c.gamma, np.arcsin(np.dot(np.asarray(e_yR), n)), atol=1e-14)
    np.testing.assert_allclose(np.dot(c.e_x, n), 0.0, atol=1e-14)
    np.testing.assert_allclose(np.dot(c.e_x, np.asarray(e_yR)), 0.0, atol=1e-14)
    np.testing.assert_allclose(np.cross(c.e_x, c.e_y), n, atol=1e-14)
    # P lies on the plane and in the rim plane; r_S is |M P|
    P = np.asarray(c.P)
    np.testing.assert_allclose(P[2], 0.1 + tx * P[0] + ty * P[1], atol=1e-14)
    np.testing.assert_allclose(np.dot(P - np.asarray(r_M), np.asarray(e_yR)), 0.0, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(P - np.asarray(r_M)), c.r_S, rtol=1e-14)
    # distance of M from the plane = r_S (e_n . e_zR), Eq. (2.18); deflection (2.19)
    dist = H / np.sqrt(1 + tx * tx + ty * ty)
    np.testing.assert_allclose(c.r_S * np.dot(n, c.e_zR), dist, rtol=1e-13)
    np.testing.assert_allclose(c.dr, car.r0 - c.r_S, rtol=1e-14)
    np.testing.assert_allclose(c.dz, c.dr * np.dot(n, c.e_zR), rtol=1e-14)
    np.testing.assert_allclose(c.mu, 0.8)


def test_banked_road_upright_wheel(car: TMeasyParams) -> None:
    # bank z = y tan(th), wheel upright: camber -th, r_S = vertical height above the plane at y=0
    th = np.deg2rad(10.0)
    road = InclinedPlane(z0=0.0, tan_x=0.0, tan_y=np.tan(th), mu=1.0)
    c = _geom(road, jnp.array([0.0, 0.0, 0.3]), _axis(0.0), EX, EZ, car)
    np.testing.assert_allclose(c.gamma, -th, atol=1e-14)
    np.testing.assert_allclose(c.r_S, 0.3, rtol=1e-14)
    np.testing.assert_allclose(c.dz, (float(car.r0) - 0.3) * np.cos(th), rtol=1e-13)
    np.testing.assert_allclose(c.P, [0.0, 0.0, 0.0], atol=1e-15)


def test_step_gives_averaged_normal(car: TMeasyParams) -> None:
    # the front point is on top of a 2 cm step, left and right below it: tilted normal (2.23)
    h = 0.02
    road = Step(x0=0.01, h=h)
    c = _geom(road, jnp.array([0.0, 0.0, 0.3]), _axis(0.0), EX, EZ, car)
    LN2 = 0.5 * float(nominal_contact_length(car))
    n = np.array([-h, 0.0, LN2]) / np.hypot(h, LN2)
    np.testing.assert_allclose(c.e_n, n, atol=1e-14)
    assert np.all(np.isfinite(np.asarray(c.r_S)))


def test_flat_road_batch(car: TMeasyParams) -> None:
    r_M = jnp.array([[0.0, 0.0, 0.3], [5.0, 1.0, 0.29], [2.0, 3.0, 0.35]])
    e = jnp.stack([_axis(0.0), _axis(0.05), _axis(-0.1, 0.3)])
    c = _geom(
        FlatRoad(mu=1.0), r_M, e, jnp.broadcast_to(EX, (3, 3)), jnp.broadcast_to(EZ, (3, 3)), car
    )
    assert c.r_S.shape == (3,)
    # no contact: the deflection is negative (the wheel load function returns 0 there)
    assert float(c.dr[2]) < 0.0


@settings(max_examples=20, deadline=None)
@given(
    st.floats(-0.2, 0.2),
    st.floats(-0.2, 0.2),
    st.floats(-0.25, 0.25),
    st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3),
    st.lists(st.floats(-2.0, 2.0), min_size=3, max_size=3),
)
def test_deflection_rate_matches_geometry(
    car: TMeasyParams, tx: float, ty: float, gam: float, v: list[float], w: list[float]
) -> None:
    """Δṙ of Eq. (2.31) (sign as derived from (2.29), (2.30)) equals -d r_S/dt of the geometry."""
    road = InclinedPlane(z0=0.0, tan_x=tx, tan_y=ty, mu=1.0)
    e0 = _axis(gam, 0.2)
    w_ = jnp.array(w)
    w_ = w_ - jnp.dot(w_, e0) * e0  # omega* has no component about e_yR
    dr_dot, fd, vn, vx, vx_ref = _rates(
        road, jnp.array([0.3, -0.2, 0.3]), e0, jnp.array(v), w_, car
    )
    np.testing.assert_allclose(dr_dot, fd, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(vn, 0.0, atol=1e-12)  # the contact point stays on the road (2.30)
    np.testing.assert_allclose(vx, vx_ref, atol=1e-12)


@jax.jit
def _rates(road, r_M0, e0, v_M, w_, car):
    def r_S(t):
        # rim moves with v_M and its axis turns with omega*: first order in t is enough for the
        # derivative at t = 0
        e = e0 + t * jnp.cross(w_, e0)
        e = e / jnp.linalg.norm(e)
        return contact_geometry(road, r_M0 + v_M * t, e, EX, EZ, car).r_S

    c = contact_geometry(road, r_M0, e0, EX, EZ, car)
    vel = contact_velocity(c, v_M, w_)
    v_P = v_M + vel.dr_dot * c.e_zR - c.r_S * jnp.cross(w_, c.e_zR)
    return vel.dr_dot, -jax.grad(r_S)(0.0), jnp.dot(c.e_n, v_P), vel.v_x, jnp.dot(c.e_x, v_P)
