"""The 1-D TMeasy characteristic (Fig. 2.7): closed-form points, symmetry, C¹, bounds."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.tire import characteristic, global_slope

_F = jax.jit(characteristic)
_dF = jax.jit(jax.vmap(jax.grad(characteristic), in_axes=(0, None, None, None, None, None)))


@st.composite
def curves(draw: st.DrawFn) -> tuple[float, float, float, float, float]:
    FM = draw(st.floats(100.0, 5.0e4))
    sM = draw(st.floats(0.02, 0.5))
    a = draw(st.floats(1.05, 3.85))  # shape factor dF0 sM / FM, validated < 3.9
    sS = sM * draw(st.floats(1.2, 10.0))
    FS = FM * draw(st.floats(0.3, 1.0))
    return a * FM / sM, sM, FM, sS, FS


@settings(max_examples=40, deadline=None)
@given(curves(), st.floats(-3.0, 3.0))
def test_odd_and_zero(c: tuple[float, ...], s: float) -> None:
    assert float(_F(0.0, *c)) == 0.0
    # odd symmetry holds bit for bit: F(s) = s G(|s|)
    assert float(_F(-s, *c)) == -float(_F(s, *c))


@settings(max_examples=40, deadline=None)
@given(curves())
def test_slope_maximum_sliding_and_c1(c: tuple[float, ...]) -> None:
    dF0, sM, FM, sS, FS = c
    d = _dF(
        jnp.array([0.0, sM * (1 - 1e-7), sM * (1 + 1e-7), sS * (1 - 1e-7), sS * (1 + 1e-7)]), *c
    )
    # exact slope dF0 at s = 0 (automatic differentiation of the rational branch)
    np.testing.assert_allclose(d[0], dF0, rtol=1e-12)
    # C¹: both one-sided slopes vanish at sM and sS.  At offset h the slope is at most
    # h max|F''|, with |F''| = 2 dF0 / (a^2 sM) at the end of the adhesion branch and
    # <= 6 (FM - FS) / (sS - sM)^2 on the cubic transition (factor 2 margin)
    a = dF0 * sM / FM
    curv = 2.0 * dF0 / (a * a * sM) + 6.0 * (FM - FS) / (sS - sM) ** 2
    np.testing.assert_allclose(d[1:], 0.0, atol=2.0 * 1e-7 * sS * curv)
    np.testing.assert_allclose(_F(sM, *c), FM, rtol=1e-13)
    np.testing.assert_allclose(_F(jnp.array([sS, 1.5 * sS, 10.0]), *c), FS, rtol=1e-13)


@settings(max_examples=30, deadline=None)
@given(curves())
def test_bounds_and_monotone_adhesion(c: tuple[float, ...]) -> None:
    dF0, sM, FM, sS, _FS = c
    s = jnp.linspace(0.0, 2.0 * sS, 401)
    F = np.asarray(_F(s, *c))
    assert np.all(F >= 0.0)
    assert np.all(F <= FM * (1 + 1e-12))
    adh = np.asarray(s) <= sM
    assert np.all(np.diff(F[adh]) >= 0.0)  # rises to the maximum
    assert np.all(np.diff(F[~adh]) <= 1e-9 * FM)  # then falls to the sliding value
    # the secant never exceeds the initial slope for shape factors a >= 2 (the adhesion
    # denominator 1 + sigma (sigma + a - 2) >= 1); for a < 2 it starts above dF0
    G = np.asarray(global_slope(s, *c))
    a = dF0 * sM / FM
    if a >= 2.0:
        assert np.all(dF0 * (1 + 1e-12) >= G)
    elif a < 1.99:
        assert float(global_slope(sM * (2.0 - a) / 2.0, *c)) > dF0


def test_closed_form_point() -> None:
    # sigma = 1/2, a = 3: F = dF0 (sM/2) / (1 + 0.5 (0.5 + 3 - 2)) = dF0 sM / 3.5
    dF0, sM, FM, sS, FS = 3000.0 / 0.1, 0.1, 1000.0, 0.5, 800.0
    np.testing.assert_allclose(_F(0.05, dF0, sM, FM, sS, FS), dF0 * sM / 3.5, rtol=1e-14)
    # lam = 1/2 in the transition: F = FM - (FM - FS)/2
    np.testing.assert_allclose(_F(0.3, dF0, sM, FM, sS, FS), 900.0, rtol=1e-14)
    # global slope at 0 equals dF0, also for a lifted wheel the slope is 0 (no NaN)
    np.testing.assert_allclose(global_slope(0.0, dF0, sM, FM, sS, FS), dF0, rtol=1e-15)
    assert float(global_slope(0.2, 0.0, sM, 0.0, sS, 0.0)) == 0.0
