"""Definitions of section 1.4 on constructed orientations, rotation helpers, Ackermann (4.4)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.core.frames import (
    cardan_from_matrix,
    matrix_from_cardan,
    rot_x,
    rot_z,
    rotation_from_vector,
    skew,
    unskew,
)
from vehdyn.kinematics import geometry as geo
from vehdyn.kinematics.suspensions import design_axis

angles = st.floats(-0.3, 0.3)


@settings(max_examples=30, deadline=None)
@given(a=angles, b=angles, c=angles)
def test_cardan_round_trip_and_orthonormal(a: float, b: float, c: float) -> None:
    m = matrix_from_cardan(a, b, c)
    np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(m), 1.0, atol=1e-14)
    np.testing.assert_allclose(cardan_from_matrix(m), [a, b, c], atol=1e-13)


def test_skew_and_rodrigues() -> None:
    v, w = jnp.array([0.3, -1.2, 0.7]), jnp.array([2.0, 0.1, -0.4])
    np.testing.assert_allclose(skew(v) @ w, jnp.cross(v, w), atol=1e-15)
    np.testing.assert_allclose(unskew(skew(v)), v, atol=1e-15)
    # rotation vector along z equals rot_z; tiny vectors are accurate (series branch)
    np.testing.assert_allclose(rotation_from_vector(jnp.array([0, 0, 0.4])), rot_z(0.4), atol=1e-15)
    t = jnp.array([1e-5, -2e-5, 3e-5])
    np.testing.assert_allclose(
        rotation_from_vector(t), jnp.eye(3) + skew(t) + 0.5 * skew(t) @ skew(t), atol=1e-15
    )
    # the derivative at zero is finite and equals the skew generator
    d = jax.jit(jax.jacfwd(rotation_from_vector))(jnp.zeros(3))
    assert np.all(np.isfinite(d))
    np.testing.assert_allclose(d[:, :, 0], skew(jnp.array([1.0, 0, 0])), atol=1e-15)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_toe_camber_of_constructed_wheel(side: float) -> None:
    """Wheel tilted top-out by γ, then turned toe-in by δ about z: Eqs. (1.2), (1.4) give δ, γ."""
    delta, gamma = 0.05, 0.03
    # top outwards: rotation about x, negative for the left wheel; toe-in of the left wheel:
    # front towards the centre plane = clockwise about z = rotation by -δ
    e = rot_z(-side * delta) @ rot_x(-side * gamma) @ jnp.array([0.0, 1.0, 0.0])
    assert float(geo.toe_angle(e, side)) == pytest.approx(delta, rel=1e-12)
    assert float(geo.camber_angle(e, side)) == pytest.approx(gamma, rel=1e-12)
    # design_axis is the exact inverse of (1.2)/(1.4)
    e2 = design_axis(delta, gamma, side)
    assert float(geo.toe_angle(e2, side)) == pytest.approx(delta, rel=1e-13)
    assert float(geo.camber_angle(e2, side)) == pytest.approx(gamma, rel=1e-13)
    # real camber (1.3) equals (1.4) on a flat road and differs on a banked one
    flat = geo.camber_angle(e2, side, e_n=jnp.array([0, 0, 1.0]))
    assert float(flat) == pytest.approx(gamma, rel=1e-13)
    bank = 0.1
    banked = geo.camber_angle(e2, side, e_n=rot_x(bank) @ jnp.array([0, 0, 1.0]))
    assert float(banked) == pytest.approx(gamma + side * bank, abs=2e-3)


def test_caster_kingpin_from_axis() -> None:
    """Eq. (1.5) on an axis inclined back by ν and inwards by σ (left wheel)."""
    nu, sigma = 0.1, 0.2
    e = jnp.array([-np.tan(nu), -np.tan(sigma), 1.0])
    e = e / jnp.linalg.norm(e)
    assert float(geo.caster_angle(e)) == pytest.approx(nu, rel=1e-13)
    assert float(geo.kingpin_inclination(e, 1.0)) == pytest.approx(sigma, rel=1e-13)
    e_r = e * jnp.array([1, -1, 1])  # mirrored axis of the right wheel
    assert float(geo.kingpin_inclination(e_r, -1.0)) == pytest.approx(sigma, rel=1e-13)


def test_offsets_of_constructed_kingpin() -> None:
    """Fig. 1.15 with a kingpin through (n, y_P - r_S, 0), inclined in y-z only: d, n_K, r_S exact."""
    r, y_p, n_k, r_s, sigma = 0.3, 0.75, 0.02, 0.05, 0.15
    m = jnp.array([0.0, y_p, r])
    e_yr = jnp.array([0.0, 1.0, 0.0])
    s_pt = jnp.array([n_k, y_p - r_s, 0.0])
    e_s = jnp.array([0.0, -np.sin(sigma), np.cos(sigma)])
    out = geo.steering_offsets(s_pt + 0.2 * e_s, e_s, m, e_yr, r, 1.0)
    assert float(out["n_K"]) == pytest.approx(n_k, rel=1e-12)
    assert float(out["r_S"]) == pytest.approx(r_s, rel=1e-12)
    rel = m - s_pt
    d_exp = np.linalg.norm(rel - np.dot(rel, e_s) * e_s)
    assert float(out["d"]) == pytest.approx(d_exp, rel=1e-12)
    # mirrored right wheel: same offsets with side = -1
    mir = jnp.array([1.0, -1.0, 1.0])
    out_r = geo.steering_offsets((s_pt + 0.2 * e_s) * mir, e_s * mir, m * mir, e_yr, r, -1.0)
    assert float(out_r["r_S"]) == pytest.approx(r_s, rel=1e-12)
    assert float(out_r["n_K"]) == pytest.approx(n_k, rel=1e-12)


def test_screw_axis_of_constructed_rotation() -> None:
    """A body turning about the axis through a with direction e: the screw axis is recovered."""
    a, e = jnp.array([0.1, 0.6, 0.2]), jnp.array([0.1, -0.2, 1.0])
    e = e / jnp.linalg.norm(e)
    ref = jnp.array([0.0, 0.78, 0.3])
    w = 2.5 * e
    v = jnp.cross(w, ref - a)
    pt, d = geo.screw_axis(v, w, ref)
    np.testing.assert_allclose(d, e, atol=1e-14)
    np.testing.assert_allclose(jnp.cross(pt - a, e), 0.0, atol=1e-14)  # pt lies on the axis


def test_side_view_pole_of_trailing_arm() -> None:
    piv = jnp.array([0.4, 0.0, 0.35])
    c = jnp.array([0.0, 0.0, 0.3])
    w = jnp.array([0.0, 1.7, 0.0])
    v = jnp.cross(w, c - piv)
    np.testing.assert_allclose(geo.side_view_pole(c, v, w[1]), [0.4, 0.35], atol=1e-14)


@settings(max_examples=30, deadline=None)
@given(d2=st.floats(0.01, 0.9), a=st.floats(2.0, 6.0), b=st.floats(1.2, 2.2))
def test_ackermann_equation(d2: float, a: float, b: float) -> None:
    """(4.4) is equivalent to cot δ1 − cot δ2 = b/a ((4.2) and (4.3) with R = a cot δ2)."""
    d1 = float(geo.ackermann_outer_angle(d2, a, b))
    assert 1 / np.tan(d1) - 1 / np.tan(d2) == pytest.approx(b / a, rel=1e-10)
    assert float(geo.ackermann_outer_angle(-d2, a, b)) == pytest.approx(-d1, rel=1e-14)
    assert float(geo.ackermann_deviation(d1, d2, a, b)) == pytest.approx(0.0, abs=1e-14)


def test_roll_center_of_constructed_swing() -> None:
    """Contact point turning about a pole at (y=0, z=h): the roll-centre construction gives h."""
    h, y_p = 0.12, 0.75
    # velocity of Q = (y_p, 0) for a rotation about (0, h): perpendicular to (y_p, -h)
    dy, dz = h, y_p
    assert float(geo.roll_center_height(y_p, 0.0, dy, dz)) == pytest.approx(h, rel=1e-14)


def test_anti_pitch_percent() -> None:
    # 100 % when tan θ = h / l for the full brake force on the axle
    assert float(geo.anti_pitch_percent(0.55 / 2.7, 2.7, 0.55, 1.0)) == pytest.approx(100.0)
