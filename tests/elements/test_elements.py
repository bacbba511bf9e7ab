"""Force-element laws: closed forms of the notes, sign convention, smoothness, bad input."""

from __future__ import annotations

import jax
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import ParameterError
from vehdyn.elements import (
    BumpStop,
    DigressiveDamper,
    DryFriction,
    HydroMount,
    LinearDamper,
    LinearSpring,
    MountedDamper,
    ProgressiveSpring,
    clearance_force,
    notes_hydromount,
)

# bus, fully loaded (table 5.2): preload M g, operating point (0.1 m, 40 kN)
MG = 11_000.0 * 9.81


def test_linear_spring_and_damper_sign_convention():
    s = LinearSpring(c=4e5, F_0=MG)
    assert float(s.force(0.01)) == pytest.approx(MG + 4e3, rel=1e-15)
    assert float(s.force(-0.01)) < MG  # extension lowers the force
    d = LinearDamper(d=2e4)
    assert float(d.force(0.0, 0.5)) == pytest.approx(1e4)  # compression rate -> push apart
    assert float(d.force(0.0, -0.5)) == pytest.approx(-1e4)


@settings(max_examples=30, deadline=None)
@given(p5=st.floats(0.0, 0.98))
def test_progressive_spring_passes_operating_point(p5):
    """Eq. (5.32): every characteristic runs through (x_R, F_R) above the preload."""
    s = ProgressiveSpring(F_0=MG, F_R=4e4, x_R=0.1, p5=p5)
    assert float(s.force(0.1)) - MG == pytest.approx(4e4, rel=1e-12)
    assert float(s.force(-0.1)) - MG == pytest.approx(-4e4, rel=1e-12)  # odd about the preload
    assert float(s.force(0.0)) == pytest.approx(MG, rel=1e-15)


def test_progressive_spring_linear_case_and_rate():
    lin = ProgressiveSpring(F_0=0.0, F_R=4e4, x_R=0.1, p5=0.0)
    u = np.linspace(-0.09, 0.09, 7)
    np.testing.assert_allclose(lin.force(u), 4e5 * u, rtol=1e-14)
    s = ProgressiveSpring(F_0=0.0, F_R=4e4, x_R=0.1, p5=0.7)
    # rate(0) = c (1 - p5); rate() equals the derivative of force() (automatic differentiation)
    assert float(s.rate(0.0)) == pytest.approx(4e5 * 0.3, rel=1e-14)
    g = jax.vmap(jax.grad(lambda x: s.force(x)))(u)
    np.testing.assert_allclose(g, s.rate(u), rtol=1e-12)
    # progressive: the rate grows with |u|
    assert np.all(np.diff(np.asarray(s.rate(np.linspace(0, 0.12, 20)))) > 0)
    # beyond the block |u| >= x_R / p5 the law is undefined -> NaN, never a sign flip
    assert np.isnan(float(s.force(0.1 / 0.7 + 1e-6)))


@pytest.mark.parametrize(
    ("kwargs", "field", "expect"),
    [
        ({"p5": 1.0}, "p5", "< 1"),
        ({"p5": -0.1}, "p5", ">= 0"),
        ({"x_R": 0.0}, "x_R", "> 0"),
        ({"x_R": -0.1}, "x_R", "> 0"),
        ({"F_R": -1.0}, "F_R", "> 0"),
    ],
)
def test_progressive_spring_bad_input(kwargs, field, expect):
    base = {"F_0": MG, "F_R": 4e4, "x_R": 0.1, "p5": 0.5}
    with pytest.raises(ParameterError, match=rf"ProgressiveSpring\.{field} = .*expected {expect}"):
        ProgressiveSpring(**{**base, **kwargs})


def test_digressive_damper_eq_5_31():
    d = DigressiveDamper(p1=5e4, p2=2.0, p3=3e4, p4=1.0)
    for v in (0.3, 1.2):
        assert float(d.force(0.0, v)) == pytest.approx(5e4 * v / (1 + 2.0 * v), rel=1e-14)
        assert float(d.force(0.0, -v)) == pytest.approx(3e4 * -v / (1 - 1.0 * -v), rel=1e-14)
    lin = DigressiveDamper(p1=2e4, p2=0.0, p3=2e4, p4=0.0)  # linear damper as in the notes
    v = np.linspace(-2, 2, 9)
    np.testing.assert_allclose(lin.force(0.0, v), 2e4 * v, rtol=1e-14)
    # digressive: force grows monotonically but slower than linearly
    vv = np.linspace(0, 3, 30)
    F = np.asarray(d.force(0.0, vv))
    assert np.all(np.diff(F) > 0)
    assert np.all(F[1:] < 5e4 * vv[1:])
    with pytest.raises(ParameterError, match=r"DigressiveDamper\.p2 = -1"):
        DigressiveDamper(p1=5e4, p2=-1.0, p3=3e4, p4=1.0)


def test_dry_friction_bounded_and_odd():
    f = DryFriction(F_c=200.0, v_eps=1e-3)
    v = np.linspace(-1, 1, 41)
    F = np.asarray(f.force(0.0, v))
    assert np.all(np.abs(F) <= 200.0)
    np.testing.assert_allclose(F, -F[::-1], atol=1e-12)
    assert float(f.force(0.0, 0.05)) == pytest.approx(200.0, rel=1e-12)  # 50 v_eps: saturated


def test_bump_stop_continuous_rate():
    b = BumpStop(c=1e6, s_0=0.05, w=0.01)
    assert float(b.force(0.04)) == 0.0
    df = jax.grad(lambda u: b.force(u))
    # force and slope continuous where the parabola meets the line
    e = 1e-9
    assert float(b.force(0.06 - e)) == pytest.approx(float(b.force(0.06 + e)), abs=1e-2)
    assert float(df(0.06 - e)) == pytest.approx(float(df(0.06 + e)), rel=1e-6)
    assert float(df(0.08)) == pytest.approx(1e6)


def test_mounted_damper_carries_the_same_force():
    md = MountedDamper(d=1e3, c_M=1e5)
    s = np.array([0.002])
    u = 0.005
    F = float(md.force(u, 0.0, s))
    assert pytest.approx(1e5 * 0.003) == F
    # the damper in series carries the mount force: d du_D/dt = F
    assert float(md.state_rate(u, 0.0, s)[0]) * 1e3 == pytest.approx(F)


def test_hydromount_clearance_smoothing_is_c1():
    c, s = 1e5, 2e-4
    f = lambda e: clearance_force(e, c, s)  # noqa: E731
    df = jax.grad(f)
    for e0 in (2 * s, -2 * s):
        lo, hi = e0 - 1e-12, e0 + 1e-12
        assert float(f(lo)) == pytest.approx(float(f(hi)), abs=1e-5)
        assert float(df(lo)) == pytest.approx(float(df(hi)), rel=1e-6)
    # outside: the straight branches of (5.59); inside: zero force and slope at e = 0
    assert float(f(5 * s)) == pytest.approx(c * 4 * s)
    assert float(f(-5 * s)) == pytest.approx(-c * 4 * s)
    assert float(f(0.0)) == 0.0
    assert float(df(0.0)) == 0.0


def test_hydromount_fluid_mass_is_stable():
    """With the sign of (5.61) read as m_F u'' = +F_F - d_F u', a displaced fluid mass returns."""
    hm = notes_hydromount()
    s = np.array([2e-3, 0.0])  # u_F = 2 mm, far outside the clearance, x_e = 0
    a = float(hm.state_rate(0.0, 0.0, s)[1])
    assert a < 0  # pushed back towards the housing
    assert a == pytest.approx(-1e5 * (2e-3 - 2e-4) / 25.0)


def test_hydromount_bad_input():
    with pytest.raises(ParameterError, match=r"HydroMount\.m_F = -25 \[kg\]: expected > 0"):
        HydroMount(m_F=-25.0, c_T=1.25e5, d_F=750.0, c_F=1e5, s_F=2e-4)
