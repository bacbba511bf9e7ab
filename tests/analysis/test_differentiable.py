"""The closed forms are pure JAX: they run under jit and their gradients match the analytic ones."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.analysis import longitudinal as lo
from vehdyn.analysis import overturning as ov
from vehdyn.analysis import single_track as st
from vehdyn.models import roll_plane as rp
from vehdyn.models.single_track import LinearSingleTrackParams


def test_grad_of_rwd_limit():
    q, r = 0.5, 0.55 / 2.5
    g = jax.grad(lambda mu: lo.max_acceleration_rwd(mu, 1.25, 1.25, 0.55))(0.8)
    assert float(g) == pytest.approx(q / (1 - 0.8 * r) ** 2, rel=1e-12)


def test_jit_and_grad_of_overturning_limit():
    f = jax.jit(lambda cw: ov.overturning_limit(13000.0, 1.6e6, 2.0, 0.8, 1.0, cw)["ay_g"])
    cw = 5.0
    assert float(f(cw)) == pytest.approx(
        float(ov.overturning_limit(13000.0, 1.6e6, 2.0, 0.8, 1.0, cw)["ay_g"])
    )
    # d/dcw of (s/2)/(h1 + h2 + h2/(cw-1)) = (s/2) h2/(cw-1)^2 / H^2
    H = 1.8 + 1.0 / (cw - 1)
    assert float(jax.grad(f)(cw)) == pytest.approx(1.0 * 1.0 / (cw - 1) ** 2 / H**2, rel=1e-12)


def test_grad_of_characteristic_speed():
    p = LinearSingleTrackParams(m=700.0, Theta=1000.0, a1=1.2, a2=1.3, c_S1=8e4, c_S2=1.1e5, v=20.0)

    def vch(cS1):
        return st.characteristic_speed(p.replace(c_S1=cS1))  # tracers skip validation

    h = 1.0
    fd = (float(vch(8e4 + h)) - float(vch(8e4 - h))) / (2 * h)
    assert float(jax.grad(vch)(8e4)) == pytest.approx(fd, rel=1e-6)  # central difference O(h^2)


def test_roll_model_jit_and_stiffer_bar_rolls_less():
    p = rp.RollPlaneParams(
        m_A=700.0,
        m_R=40.0,
        h0=0.55,
        r0=0.3,
        b=1.5,
        c_A=2.5e4,
        c_S=1e4,
        c_Q=1e5,
        c_R=2e5,
        dy_dz=0.0,
        dalpha_dz=0.0,
    )
    roll = jax.jit(lambda q: rp.solve(q, 5.0)["alpha_A"])
    assert float(roll(p)) == pytest.approx(float(rp.solve(p, 5.0)["alpha_A"]), rel=1e-14)
    g = jax.grad(lambda q: rp.solve(q, 5.0)["alpha_A"])(p)
    assert float(g.c_S) < 0.0
    assert np.isfinite(float(jnp.asarray(g.c_A)))
