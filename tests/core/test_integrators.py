"""Measured convergence orders and stiff stability of the fixed-step methods."""

from __future__ import annotations

import numpy as np
import pytest

from tests.core.models import DECAY, OSCILLATOR, DecayParams, OscParams
from vehdyn import SimulationError, simulate


def _osc_exact(t: np.ndarray, omega: float) -> np.ndarray:
    return np.cos(omega * t)


def _order_rk4_oscillator(dts: list[float]) -> float:
    p = OscParams(m=1.0, c=4.0 * np.pi**2, d=0.0)  # omega = 2 pi: one period per second
    errs = []
    for dt in dts:
        res = simulate(OSCILLATOR, p, {"z": 1.0, "v": 0.0}, {"F": 0.0}, t_end=1.0, dt=dt)
        # max error over the run: the phase error (order 4) dominates; the end point alone sits
        # on a peak of cos where the phase error cancels to first order
        errs.append(np.max(np.abs(np.asarray(res["z"]) - _osc_exact(np.asarray(res.t), 2 * np.pi))))
    slopes = np.diff(np.log(errs)) / np.diff(np.log(dts))
    return float(np.mean(slopes))


def test_rk4_is_fourth_order() -> None:
    # dt small enough for the asymptotic range, large enough to stay above round-off (~1e-13)
    order = _order_rk4_oscillator([1 / 50, 1 / 100, 1 / 200, 1 / 400])
    assert abs(order - 4.0) < 0.2


def _order_method(method: str, dts: list[float]) -> float:
    p = DecayParams(lam=-2.0)
    errs = []
    for dt in dts:
        res = simulate(DECAY, p, [1.0], None, t_end=1.0, dt=dt, method=method)
        errs.append(abs(float(res["y"][-1]) - np.exp(-2.0)))
    return float(np.mean(np.diff(np.log(errs)) / np.diff(np.log(dts))))


@pytest.mark.parametrize("method", ["semi_implicit_euler", "euler"])
def test_first_order_methods(method: str) -> None:
    # the leading error term dominates below dt ~ 1e-2 for lambda = -2
    order = _order_method(method, [1 / 200, 1 / 400, 1 / 800, 1 / 1600])
    assert abs(order - 1.0) < 0.1


def test_rk4_order_on_decay_too() -> None:
    order = _order_method("rk4", [1 / 10, 1 / 20, 1 / 40])
    assert abs(order - 4.0) < 0.2


def test_stiff_problem_semi_implicit_stable_rk4_not() -> None:
    p = DecayParams(lam=-1.0e4)
    kw = {"t_end": 0.1, "dt": 1e-3}
    semi = simulate(DECAY, p, [1.0], None, method="semi_implicit_euler", **kw)
    assert semi.success
    y = np.abs(np.asarray(semi["y"]))
    assert np.all(np.diff(y) <= 0)  # monotone decay, as the exact solution
    assert y[-1] < 1e-100
    rk4 = simulate(DECAY, p, [1.0], None, method="rk4", **kw)
    # h*lambda = -10 is outside RK4's stability region (|R(-10)| = 291): it blows up
    assert (not rk4.success) or abs(float(rk4["y"][-1])) > 1e10
    # RK4 needs h*|lambda| < 2.785 to be stable
    rk4_small = simulate(DECAY, p, [1.0], None, method="rk4", t_end=0.1, dt=2.5e-4)
    assert rk4_small.success
    assert abs(float(rk4_small["y"][-1])) < 1e-10


def test_partitioned_semi_implicit_euler() -> None:
    from tests.core.models import OSCILLATOR, OscParams

    # stiff damping: d/m = 1e4 1/s -> explicit Euler on v is unstable at dt = 1e-3
    p = OscParams(m=1.0, c=100.0, d=1.0e4)
    kw = {"t_end": 0.5, "dt": 1e-3, "method": "semi_implicit_euler"}
    part = simulate(OSCILLATOR, p, [0.01, 0.0], {"F": 0.0}, stiff_states=["v"], **kw)
    full = simulate(OSCILLATOR, p, [0.01, 0.0], {"F": 0.0}, **kw)
    assert part.success
    assert full.success
    # over-damped creep z' ~ -(c/d) z: both give exp(-0.01 t) within the O(h) error of Euler
    np.testing.assert_allclose(part["z"][-1], 0.01 * np.exp(-0.005), rtol=1e-3)
    np.testing.assert_allclose(full["z"][-1], 0.01 * np.exp(-0.005), rtol=1e-3)
    expl = simulate(OSCILLATOR, p, [0.01, 0.0], {"F": 0.0}, t_end=0.5, dt=1e-3, method="euler")
    assert (not expl.success) or abs(float(expl["z"][-1])) > 1.0
    with pytest.raises(SimulationError, match="stiff_states given with method = 'rk4'"):
        simulate(OSCILLATOR, p, [0.01, 0.0], {"F": 0.0}, t_end=0.5, dt=1e-3, stiff_states=["v"])


def test_unrolled_lu_matches_lapack_with_pivoting() -> None:
    import jax.numpy as jnp

    from vehdyn.core.integrators import solve_lu_small

    rng = np.random.default_rng(3)
    for n in (1, 2, 5, 9):
        a = rng.normal(size=(n, n))
        if n > 1:
            a[0, 0] = 0.0  # a zero leading pivot needs the row exchange
        b = rng.normal(size=n)
        # condition numbers here are < 1e4: agreement to 1e-10 relative is round-off only
        np.testing.assert_allclose(
            solve_lu_small(jnp.asarray(a), jnp.asarray(b)), np.linalg.solve(a, b), rtol=1e-10
        )


def test_rolled_rk4_equals_the_unrolled_steps() -> None:
    import jax
    import jax.numpy as jnp

    from vehdyn.core.integrators import ROLL_MIN_STATES, rk4_step, rk4_step_rolled
    from vehdyn.core.solvers import RK4

    # a nonlinear, time-dependent, coupled right-hand side (every stage argument matters)
    a = jnp.asarray(np.random.default_rng(3).normal(size=(5, 5)))

    def f(t, x):
        return jnp.tanh(a @ x) * jnp.cos(3.0 * t) - 0.1 * x**3

    x0 = jnp.asarray(np.linspace(-1.0, 1.0, 5))

    def run(step):
        return jax.jit(
            lambda x: jax.lax.fori_loop(0, 200, lambda k, y: step(f, 0.01 * k, y, 0.01), x)
        )

    xr, xu = np.asarray(run(rk4_step_rolled)(x0)), np.asarray(run(rk4_step)(x0))
    # the same operations in the same order; the two compiled programs may round differently
    # (XLA's fusion choices): ~1e-16 per step, 200 steps of a contracting system
    np.testing.assert_allclose(xr, xu, rtol=1e-13, atol=1e-15)
    assert not np.allclose(xr, x0, atol=1e-3)  # it moved
    big = type("Big", (), {"n_states": ROLL_MIN_STATES})()
    small = type("Small", (), {"n_states": ROLL_MIN_STATES - 1})()
    assert RK4().stepper(big) is rk4_step_rolled
    assert RK4().stepper(small) is rk4_step
