"""Stick-slip friction (vehdyn.elements.friction): hold without creep, slip, release, no chatter at
1 ms with RK4, never creating energy."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import ParameterError
from vehdyn.core.integrators import rk4_step
from vehdyn.elements import FrictionContact, StickSlipFriction
from vehdyn.elements.friction import friction_energy, saturated_spring_force

# brake on a wheel: 1e5 N m/rad, damping ratio ~0.7 on a 1 kg m^2 wheel, 5 % blend, 1 ms
# relaxation (RK4 stable for dt < 2.78 tau)
BRAKE = FrictionContact(c=1.0e5, d=450.0, w=0.05, tau=1e-3)
DT = 1e-3

# A car of 1500 kg on a 20 % grade, held by a brake on a rolling wheel (r = 0.3 m, no tire slip):
# the equivalent inertia at the wheel is m r^2 + J, the downhill torque m g sin(atan 0.2) r.
M, R, J, G = 1500.0, 0.3, 4.0, 9.81
I_EQ = M * R**2 + J
M_GRADE = M * G * np.sin(np.arctan(0.2)) * R  # 866 N m


def _run(rhs, x0, n, dt=DT):
    """RK4 at ``dt``; returns the states at every step (n + 1 rows)."""

    def step(x, k):
        xn = rk4_step(rhs, k * dt, x, dt)
        return xn, xn

    _, xs = jax.lax.scan(step, jnp.asarray(x0), jnp.arange(n))
    return np.vstack([np.asarray(x0)[None], np.asarray(xs)])


def _grade_rhs(limit_of_t, M_ext=M_GRADE, law=BRAKE, t_load=0.0):
    def rhs(t, x):
        _, om, z = x  # wheel angle, spin rate, contact deflection
        F = law.force(z, om, limit_of_t(t))
        load = M_ext * jnp.clip(t / t_load, 0.0, 1.0) if t_load > 0 else M_ext
        return jnp.stack([om, (load - F) / I_EQ, law.rate(z, om, limit_of_t(t))])

    return rhs


@pytest.fixture(scope="module")
def held():
    """61 s on the grade, limit 1.4 x the downhill torque; the driver's foot leaves the
    service brake within 0.5 s (the grade torque loads the holding brake within 0.5 s)."""
    return _run(_grade_rhs(lambda t: 1.4 * M_GRADE, t_load=0.5), [0.0, 0.0, 0.0], 61_000)


def test_held_on_grade_does_not_creep(held):
    x_wheel = R * held[:, 0]
    # the contact never slides: the wheel angle is the contact deflection at every step ...
    assert np.max(np.abs(held[:, 0] - held[:, 2])) < 1e-12
    # ... which ends at the elastic deflection M / c = 8.7 mrad (2.6 mm at the road; c is the
    # pad and calliper compliance, the tire's own deflection belongs to the tire model)
    assert held[-1, 2] == pytest.approx(M_GRADE / BRAKE.c, rel=1e-6)
    # < 1 mm in the 60 s after loading: it moves 0.02 mm (the loading rings out, 27 rad/s at a
    # damping ratio of 0.06 on the car's inertia) and nothing more once it has rung out
    assert abs(x_wheel[-1] - x_wheel[1000]) < 1e-4
    assert abs(x_wheel[-1] - x_wheel[20_000]) < 1e-7
    assert np.max(np.abs(held[40_000:, 1])) < 1e-9  # at rest, no chatter


def test_slips_above_the_limit():
    F = 0.8 * M_GRADE
    xs = _run(_grade_rhs(lambda t: F), [0.0, 0.0, 0.0], 3000)
    t = np.arange(len(xs)) * DT
    # after the contact has deflected to its limit, the wheel accelerates as (M - F_max) / I
    a = np.gradient(xs[:, 1], t)
    assert a[2000] == pytest.approx((M_GRADE - F) / I_EQ, rel=1e-3)
    assert xs[-1, 0] * R > 0.1  # it rolls away: > 10 cm in 3 s


def test_release_without_jerk():
    # held at rest (contact deflected by M / c), then the limit falls linearly from 1.4 M to 0
    # within 0.2 s (hydraulic release)
    t0, T = 0.1, 0.2
    lim = lambda t: 1.4 * M_GRADE * jnp.clip(1.0 - (t - t0) / T, 0.0, 1.0)  # noqa: E731
    xs = _run(_grade_rhs(lim), [0.0, 0.0, M_GRADE / BRAKE.c], 1000)
    assert np.max(np.abs(xs[:100, 1])) < 1e-12  # at rest before
    a = np.diff(xs[:, 1]) / DT
    jerk = np.diff(a) / DT
    # the friction torque cannot fall faster than the limit (1.4 M / 0.2 s); 10 % for the
    # blend and the damping term, which both act while the contact starts to slip
    assert np.max(np.abs(jerk)) < 1.1 * 1.4 * M_GRADE / T / I_EQ
    assert a[-1] == pytest.approx(M_GRADE / I_EQ, rel=1e-6)  # fully released


def test_stops_a_spinning_wheel_without_chatter():
    # free wheel J = 1 kg m^2 at 90 rad/s (100 km/h), 1500 N m brake, a 300 N m drive torque:
    # decelerates at 1200 rad/s^2, stops, then holds the 300 N m -- at 1 ms
    Jw = 1.0

    def rhs(t, x):
        om, z = x
        F = BRAKE.force(z, om, 1500.0)
        return jnp.stack([(300.0 - F) / Jw, BRAKE.rate(z, om, 1500.0)])

    xs = _run(rhs, [90.0, 0.0], 1000)
    om = xs[:, 0]
    assert np.all(np.isfinite(xs))
    k_stop = int(np.argmax(om < 1e-3))
    assert k_stop * DT == pytest.approx(90.0 / 1200.0, abs=2e-3)  # ~1 ms of contact lag
    # the contact springs back elastically from the sliding limit to the held 300 N m: the
    # wheel turns back by (1500 - 300) / c = 12 mrad plus the damped overshoot; bound 2x
    phi = np.cumsum(om) * DT
    assert np.min(phi[k_stop:]) - phi[k_stop] > -2.0 * 1200.0 / BRAKE.c
    assert np.max(np.abs(om[k_stop + 100 :])) < 1e-6  # the spring-back rings out in 0.1 s
    F = np.asarray(BRAKE.force(xs[:, 1], om, 1500.0))
    assert F[-1] == pytest.approx(300.0, rel=1e-6)  # holds the drive torque
    # no chatter: the contact never slides again after the stop (stays within the blend)
    f = BRAKE.c * xs[k_stop + 20 :, 1]
    assert np.max(np.abs(f)) < (1.0 + BRAKE.w) * 1500.0


def test_rk4_converges_across_the_stick_slip_transition():
    # same stop at 1 ms and 0.25 ms: the stopping angle agrees to 0.1 %
    def rhs(t, x):
        om, z, _phi = x
        F = BRAKE.force(z, om, 1500.0)
        return jnp.stack([(300.0 - F) / 1.0, BRAKE.rate(z, om, 1500.0), om])

    a = _run(rhs, [90.0, 0.0, 0.0], 200)[-1]
    b = _run(rhs, [90.0, 0.0, 0.0], 800, dt=DT / 4)[-1]
    assert a[2] == pytest.approx(b[2], rel=1e-3)


def test_energy_is_never_created():
    # stick-slip oscillator: wheel on a torsion spring, driven by a sine torque through the
    # friction limit; total energy (kinetic + spring + contact) may only fall by dissipation
    k, F_lim = 2.0e3, 400.0

    def rhs(t, x):
        phi, om, z, _W = x  # W: work done by the drive torque
        M_d = 900.0 * jnp.sin(2.0 * jnp.pi * 1.3 * t)
        F = BRAKE.force(z, om, F_lim)
        return jnp.stack([om, (M_d - k * phi - F) / 1.0, BRAKE.rate(z, om, F_lim), M_d * om])

    xs = _run(rhs, [0.0, 0.0, 0.0, 0.0], 4000)
    phi, om, z, W = xs.T
    E = 0.5 * om**2 + 0.5 * k * phi**2 + np.asarray(friction_energy(z, F_lim, BRAKE.c, BRAKE.w))
    dissipated = W - E  # >= 0 and never decreasing
    # tolerance: RK4 energy error at 1 ms, 1e-6 of the energy scale (F_lim * 1 rad)
    assert np.min(np.diff(dissipated)) > -1e-6 * F_lim
    assert dissipated[-1] > 0.0
    # the motion sticks and slips (both phases present): contact in its linear range / beyond
    f = BRAKE.c * z
    stuck = np.abs(f) < (1.0 - BRAKE.w) * F_lim
    slipping = np.abs(f) > (1.0 + BRAKE.w) * F_lim
    assert np.mean(stuck) > 0.1
    assert np.mean(slipping) > 0.1


@settings(max_examples=60, deadline=None)
@given(
    z=st.floats(-0.1, 0.1),
    v=st.floats(-100.0, 100.0),
    F=st.floats(0.0, 5000.0),
)
def test_bounded_dissipative_and_odd(z, v, F):
    f = BRAKE.force(z, v, F)
    assert abs(float(f)) <= F * (1 + 1e-12) + 1e-12  # |F| <= F_max
    # F v >= dE/dt: power dissipated is non-negative at a constant limit
    dz = BRAKE.rate(z, v, F)
    Fs = saturated_spring_force(BRAKE.c * z, F, BRAKE.w)
    assert float(f * v - Fs * dz) >= -1e-9 * (1.0 + abs(float(f * v)))
    assert float(BRAKE.force(-z, -v, F)) == pytest.approx(-float(f), abs=1e-9)


def test_differentiable_and_continuous_slope():
    F = 1000.0
    grad = jax.grad(lambda z: saturated_spring_force(BRAKE.c * z, F, BRAKE.w))
    # slope c inside, 0 beyond, continuous at both ends of the blend
    for r in (0.95, 1.05):
        z = r * F / BRAKE.c
        assert float(grad(z - 1e-9)) == pytest.approx(float(grad(z + 1e-9)), abs=1e-3 * BRAKE.c)
    assert float(grad(0.5 * F / BRAKE.c)) == pytest.approx(BRAKE.c)
    g = jax.grad(lambda F: BRAKE.force(0.02, 1.0, F))(1500.0)
    assert np.isfinite(float(g))
    # zero limit: no force, no NaN in value or gradient
    assert float(BRAKE.force(0.01, 5.0, 0.0)) == 0.0
    assert np.isfinite(float(jax.grad(lambda z: BRAKE.force(z, 5.0, 0.0))(0.01)))


def test_element_form_and_bad_input():
    seal = StickSlipFriction(F_c=150.0, c=1e6, d=2e3, w=0.05, tau=2e-3)
    s = seal.initial_state()
    assert s.shape == (1,)
    assert float(seal.state_rate(0.0, 0.1, s)[0]) == pytest.approx(0.1)  # stick: dz/dt = v
    assert float(seal.force(0.0, 0.1, jnp.array([1.0]))) == pytest.approx(150.0)  # sliding
    with pytest.raises(ParameterError, match=r"FrictionContact.tau = -1"):
        FrictionContact(c=1e5, d=450.0, w=0.05, tau=-1.0)
    with pytest.raises(ParameterError, match=r"StickSlipFriction.w = 1"):
        StickSlipFriction(F_c=150.0, c=1e6, d=2e3, w=1.0, tau=2e-3)


def test_derivatives_finite_with_an_unloaded_released_contact():
    """``F_max = 0``, ``z = 0``, ``v = 0`` (a released, unloaded brake -- every car at rest
    without brake demand): forward and reverse derivatives are finite (were NaN: sqrt at 0)."""
    import jax
    import jax.numpy as jnp

    from vehdyn.elements.friction import friction_force

    def f(x):
        return friction_force(x[0], x[1], x[2], 1e5, 450.0, 0.05)

    x0 = jnp.zeros(3)
    assert np.all(np.isfinite(np.asarray(jax.jacfwd(f)(x0))))
    assert np.all(np.isfinite(np.asarray(jax.grad(f)(x0))))
    assert float(f(x0)) == 0.0
