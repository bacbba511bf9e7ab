"""Dynamic tire (deflection states), the test rig, and the full wheel evaluation."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.models.tire_rig import TireRigParams, steady_state_curve, sweep
from vehdyn.road.base import FlatRoad
from vehdyn.tire import (
    TMeasyParams,
    combined_forces,
    dynamic_forces,
    slips,
    static_deflection,
    wheel_forces,
)


@pytest.fixture(scope="module")
def rig(car: TMeasyParams) -> TireRigParams:
    return TireRigParams(tire=car, v=20.0, mu=1.0)


def test_steady_state_fixed_point(car: TMeasyParams) -> None:
    # at x_e = F_x^S / c_x the deflection rate vanishes and the force is the steady force
    sx, sy, Fz = 0.04, -0.03, 4200.0
    f = combined_forces(sx, sy, Fz, car)
    d = dynamic_forces(f.F_x / car.c_x, f.F_y / car.c_y, sx, sy, 60.0, 0.31, Fz, car)
    np.testing.assert_allclose([d.dx_e, d.dy_e], 0.0, atol=1e-15)
    np.testing.assert_allclose([d.F_x, d.F_y], [f.F_x, f.F_y], rtol=1e-14)


def test_rig_converges_to_steady_state_curves(rig: TireRigParams, car: TMeasyParams) -> None:
    alpha = np.deg2rad(np.array([-10.0, -4.0, 0.0, 1.0, 4.0, 10.0]))
    kappa = np.array([0.0, 0.0, 0.1, -0.05, 0.02, -0.3])
    o = steady_state_curve(rig, alpha=alpha, kappa=kappa, gamma=0.01, F_z=5000.0)
    # 0.5 s are about 20 time constants (d + G/v_T)/c of the slowest point: settled to 1e-3 N
    assert o["settled"].max() < 1e-3
    # the rig's slips: kappa exactly; s_y = v sin(a) (1 - kappa) / (v cos(a) + v_N), which is
    # tan(alpha) for a freely rolling tire at speed
    np.testing.assert_allclose(o["s_x"], kappa, atol=1e-14)
    s_y = 20.0 * np.sin(alpha) * (1 - kappa) / (20.0 * np.cos(alpha) + float(car.v_N))
    np.testing.assert_allclose(o["s_y"], s_y, rtol=1e-13, atol=1e-16)


def test_step_in_slip_angle_builds_up_with_relaxation(
    rig: TireRigParams, car: TMeasyParams
) -> None:
    a = np.deg2rad(1.0)
    r = sweep(
        rig,
        alpha=(np.array([0.0, 0.05, 0.0500001, 1.0]), np.array([0.0, 0.0, a, a])),
        t_end=0.3,
        save_every=1,
    )
    Fy = np.asarray(r["F_y"])
    t = np.asarray(r.t)
    Fss = float(np.asarray(r["F_y_ss"])[-1])
    after = t > 0.051
    # monotone first-order build-up to the steady value, no overshoot
    assert np.all(np.diff(Fy[after]) >= -1e-9)
    assert np.all(Fy[after] <= Fss * (1 + 1e-9))
    # 0.25 s after the step are 10 time constants: exp(-10) of the remaining 55 %
    np.testing.assert_allclose(Fy[-1], Fss, rtol=1e-4)
    # time constant of the linear range: (d_y + dF0y / v_T) / c_y
    tau = (float(car.d_y) + float(r["F_y_ss"][-1]) / np.tan(a) / 20.0) / float(car.c_y)
    k = np.searchsorted(t, 0.05 + 3 * tau)
    jump = float(car.d_y) / (float(car.d_y) + Fss / np.tan(a) / 20.0)  # instantaneous damper part
    expected = 1.0 - (1.0 - jump) * np.exp(-(t[k] - 0.0500001) / tau)
    # 2 % covers the semi-implicit Euler error at dt/tau ~ 1/20 and the interpolated input ramp
    np.testing.assert_allclose(Fy[k] / Fss, expected, rtol=0.02)


def test_standstill_no_drift(rig: TireRigParams, car: TMeasyParams) -> None:
    for Fz in (float(car.Fz_N), 0.0):
        # same time grid and input structure as the step test: one compilation
        r = sweep(
            rig.replace(v=0.0),
            alpha=(np.array([0.0, 0.05, 0.0500001, 1.0]), np.zeros(4)),
            F_z=Fz,
            t_end=0.3,
            save_every=1,
        )
        assert r.success
        assert float(np.max(np.abs(np.asarray(r.x)))) == 0.0
        assert np.all(np.isfinite(np.asarray(r.y)))


@jax.jit
def _locked(F_ext, car):
    """A braked wheel (Omega = 0) carrying 500 kg, pushed by F_ext at standstill, 20 s at 1 ms."""
    m, dt, r_D = 500.0, 1e-3, 0.3

    def step(x, _):
        v, x_e, pos = x
        sx, sy = slips(v, 0.0, 0.0, r_D, car)
        d = dynamic_forces(x_e, 0.0, sx, sy, 0.0, r_D, car.Fz_N, car)
        # semi-implicit in the stiff deflection state: freeze the force law, step linearly
        k_x = car.c_x / (car.d_x + d.steady.G_x / car.v_N)
        x_e_new = (x_e + dt * (d.dx_e + k_x * x_e)) / (1.0 + dt * k_x)
        v_new = v + dt * (F_ext + d.F_x) / m
        return (v_new, x_e_new, pos + dt * v_new), v_new

    (v, x_e, pos), vs = jax.lax.scan(step, (0.0, 0.0, 0.0), None, length=20000)
    return v, x_e, pos, vs


def test_locked_wheel_holds_below_friction(car: TMeasyParams) -> None:
    v, x_e, pos, vs = _locked(500.0, car)
    assert np.all(np.isfinite(np.asarray(vs)))
    # the tread spring carries the push: x_e -> -F_ext / c_x
    np.testing.assert_allclose(x_e, -500.0 / float(car.c_x), rtol=1e-2)
    # the only motion left is the regularisation creep v = F v_N / dF0x (documented)
    np.testing.assert_allclose(v, 500.0 * float(car.v_N) / float(car.dF0x_N), rtol=0.05)
    # after the tread-spring oscillation (damping ratio ~0.07, 27 decay times in 20 s) the
    # wheel creeps at that speed: the mean over the last 10 s (5 %: the remaining ripple)
    np.testing.assert_allclose(
        np.mean(np.asarray(vs)[10000:]), 500.0 * float(car.v_N) / float(car.dF0x_N), rtol=0.05
    )
    assert abs(float(pos)) < 1e-2


EY, EX, EZ = jnp.array([0.0, 1.0, 0.0]), jnp.array([1.0, 0.0, 0.0]), jnp.array([0.0, 0.0, 1.0])


@jax.jit
def _wheel(r_M, v_M, omega, car):
    road = FlatRoad(mu=1.0)
    w = wheel_forces(road, r_M, v_M, EY, EX, EZ, jnp.zeros(3), omega, car)
    wd = wheel_forces(road, r_M, v_M, EY, EX, EZ, jnp.zeros(3), omega, car, deflection=(0.0, 0.0))

    def fz(z):
        return wheel_forces(
            road, r_M.at[2].set(z), v_M, EY, EX, EZ, jnp.zeros(3), omega, car
        ).force[2]

    return w, wd, jax.grad(fz)(r_M[2])


def test_wheel_forces_on_flat_road(car: TMeasyParams) -> None:
    dz = float(static_deflection(car.Fz_N, car))
    r_M = jnp.array([0.0, 0.0, float(car.r0) - dz])
    r_D = float(car.r0) - dz / 3.0
    v = 20.0
    w, _, kz = _wheel(r_M, jnp.array([v, -1.0, 0.0]), v / r_D, car)
    np.testing.assert_allclose(w.F_z, car.Fz_N, rtol=1e-12)
    np.testing.assert_allclose(-kz, car.cz_N, rtol=1e-9)  # radial stiffness at F_z^N, (2.37)
    np.testing.assert_allclose(w.s_x, 0.0, atol=1e-12)
    np.testing.assert_allclose(w.s_y, 1.0 / (v + float(car.v_N)), rtol=1e-12)
    np.testing.assert_allclose(w.force, [w.F_x, w.F_y, w.F_z], atol=1e-9)
    assert float(w.F_y) > 0.0  # the tire slides to the right (v_y < 0): the road pushes left
    assert float(w.M_z) < 0.0  # aligning: turns the wheel towards its velocity
    assert float(w.M_y) < 0.0  # rolling resistance opposes the spin
    # lifted wheel at rest: no forces, finite gradient
    lift = r_M + jnp.array([0.0, 0.0, 0.1])
    w, wd, kz = _wheel(lift, jnp.zeros(3), 0.0, car)
    assert np.isfinite(float(kz))
    assert float(jnp.max(jnp.abs(w.force))) == 0.0
    assert float(jnp.max(jnp.abs(wd.force))) == 0.0
    assert float(jnp.max(jnp.abs(wd.d_deflection))) == 0.0


@jax.jit
def _standstill_grads(car):
    def chain(a):
        v_x, v_y, om, x_e, y_e, Fz = a
        r_D = 0.3
        sx, sy = slips(v_x, v_y, om, r_D, car)
        d = dynamic_forces(x_e, y_e, sx, sy, om, r_D, Fz, car)
        return jnp.stack([d.F_x, d.F_y, d.dx_e, d.dy_e])

    at_rest = jnp.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]) * car.Fz_N
    lifted = jnp.zeros(6)
    return jax.jacfwd(chain)(at_rest), jax.jacfwd(chain)(lifted), chain(at_rest)


def test_gradients_finite_at_standstill(car: TMeasyParams) -> None:
    j_rest, j_lift, val = _standstill_grads(car)
    assert np.all(np.isfinite(np.asarray(j_rest)))
    assert np.all(np.isfinite(np.asarray(j_lift)))
    np.testing.assert_allclose(val, 0.0, atol=0.0)
    # at rest the patch sticks: a small sliding speed only moves the deflection state,
    # d(x_e')/d(v_x) -> -1 (up to d_x v_N / dF0x ~ 2e-4)
    np.testing.assert_allclose(j_rest[2, 0], -1.0, rtol=1e-3)
