"""Sect. 4.1.4: kinematic vehicle with single-axle trailer."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn import ParameterError, simulate
from vehdyn.models.trailer import MODEL, STATES, TrailerParams, clothoid_entry, steady_circle

P = TrailerParams(a=2.7, b=1.0, c=3.0)


def _run(p, v, delta, x0=None, t_end=20.0, dt=0.01):
    x0 = np.zeros(4) if x0 is None else x0
    return simulate(
        MODEL, p, x0, {"v_x2": v, "delta": delta}, t_end=t_end, dt=dt, save_every=10, strict=True
    )


def test_clothoid_entry_matches_fresnel_solution():
    v, k_C, T = 10.0, 1.0 / 50.0, 10.0
    a = float(P.a)
    res = _run(P, v, lambda t: jnp.arctan(a * k_C * t / T), t_end=T)
    ref = clothoid_entry(np.asarray(res.t), v, k_C, T, a)
    # RK4, dt = 10 ms: errors ~ 1e-10 m on a 100 m course (smooth rhs)
    np.testing.assert_allclose(res["gamma"], ref["gamma"], atol=1e-10)
    np.testing.assert_allclose(res["x_F"], ref["x_F"], atol=1e-8)
    np.testing.assert_allclose(res["y_F"], ref["y_F"], atol=1e-8)
    # (4.29): the small-angle steering differs from arctan by ~ (a k)^3/3
    d = ref["delta"][-1]
    assert ref["delta_small"][-1] - d == pytest.approx((a * k_C) ** 3 / 3, rel=0.01)


def test_kinematic_constraints_hold_along_the_course():
    """Velocities of the axle centres by differentiating the position outputs (jvp along dx/dt):
    no lateral component at the front axle (4.21) and the trailer axle (4.35)."""
    x = jnp.array([3.0, -1.0, 0.4, -0.3])
    for v, delta in ((8.0, 0.25), (-4.0, -0.2), (12.0, 0.0)):
        u = jnp.array([v, delta])
        xdot = MODEL.rhs(0.0, x, u, P)

        def pos(x_, u=u):
            y = MODEL.output_fn(0.0, x_, u, P)
            return jnp.array([y["x_1"], y["y_1"], y["x_3"], y["y_3"]])

        _, vel = jax.jvp(pos, (x,), (xdot,))
        y = MODEL.output_fn(0.0, x, u, P)
        h1 = x[2] + delta  # front wheel heading
        h3 = y["gamma_3"]  # trailer heading
        assert float(-jnp.sin(h1) * vel[0] + jnp.cos(h1) * vel[1]) == pytest.approx(0.0, abs=1e-13)
        assert float(-jnp.sin(h3) * vel[2] + jnp.cos(h3) * vel[3]) == pytest.approx(0.0, abs=1e-13)
        # longitudinal speeds (4.22), (4.36)
        assert float(jnp.cos(h1) * vel[0] + jnp.sin(h1) * vel[1]) == pytest.approx(float(y["v_x1"]))
        assert float(jnp.cos(h3) * vel[2] + jnp.sin(h3) * vel[3]) == pytest.approx(float(y["v_x3"]))
    # drawbar length: trailer axle to coupling point stays c
    res = _run(P, 8.0, lambda t: 0.3 * jnp.sin(0.4 * t), t_end=20.0)
    dK = np.hypot(np.asarray(res["x_3"]) - res["x_K"], np.asarray(res["y_3"]) - res["y_K"])
    np.testing.assert_allclose(dK, float(P.c), rtol=1e-12)


def test_steady_circle_and_off_tracking():
    delta = 0.15
    res = _run(P, 5.0, delta, t_end=60.0)
    ss = steady_circle(P, delta)
    assert float(res["kappa"][-1]) == pytest.approx(float(ss["kappa"]), abs=1e-8)
    # the trailer axle ends on the radius R_3 about the turning centre
    R2 = float(ss["R_2"])
    g = float(res["gamma"][-1])
    cx = float(res["x_F"][-1]) - R2 * np.sin(g)
    cy = float(res["y_F"][-1]) + R2 * np.cos(g)
    r3 = np.hypot(float(res["x_3"][-1]) - cx, float(res["y_3"][-1]) - cy)
    assert r3 == pytest.approx(float(ss["R_3"]), rel=1e-7)
    assert float(ss["off_tracking"]) > 0  # c > b: trailer cuts the corner


def test_reversing_jackknifes_forward_straightens():
    x0 = STATES.pack(x_F=0.0, y_F=0.0, gamma=0.0, kappa=0.05)
    fwd = _run(P, 3.0, 0.0, x0=x0, t_end=10.0)
    back = _run(P, -3.0, 0.0, x0=x0, t_end=10.0)
    assert abs(float(fwd["kappa"][-1])) < 0.05 * np.exp(-3.0 * 10.0 / float(P.c)) * 1.01 + 1e-12
    # linearised: d kappa/dt = -(v/c) kappa -> e^{+10} growth backwards, saturating at pi
    assert abs(float(back["kappa"][-1])) > 1.0


def test_bad_parameters():
    with pytest.raises(ParameterError, match=r"TrailerParams.a = -2.7 \[m\]: expected > 0"):
        TrailerParams(a=-2.7, b=1.0, c=3.0)
    with pytest.raises(ParameterError, match=r"TrailerParams.c = 0 \[m\]: expected > 0"):
        TrailerParams(a=2.7, b=1.0, c=0.0)


def test_bad_arguments_of_the_closed_forms():
    with pytest.raises(ParameterError, match=r"steady_circle: delta = 0 \[rad\]: expected > 0"):
        steady_circle(P, 0.0)
    with pytest.raises(ParameterError, match=r"clothoid_entry: T = 0 \[s\]: expected > 0"):
        clothoid_entry([0.0, 1.0], 10.0, 0.02, 0.0, 2.7)
