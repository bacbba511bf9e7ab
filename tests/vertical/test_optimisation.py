"""Damper/spring optimisation of section 5.3.5 on a short, cheap case (full tables: benchmarks)."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn import ParameterError
from vehdyn.analysis.damper_optimisation import (
    OptimisationError,
    _objective,
    criteria_function,
    optimise,
)
from vehdyn.models.quarter_car import bus
from vehdyn.road.obstacle_track import notes_track

# short case: 2 s over track 2 (obstacles from 2 m on), RK4 at 2 ms (wheel mode omega dt = 0.13)
T_END, DT = 2.0, 2e-3
KW = {"t_end": T_END, "dt": DT}


@pytest.fixture(scope="module")
def case():
    return bus("loaded"), notes_track(2)


def test_gradient_matches_finite_differences(case):
    vehicle, track = case
    obj = _objective(False, T_END, DT)
    y = jnp.array([3.0, 0.8, 4.0, 0.5, 0.4])  # p1 = 3e4, p2, p3 = 4e4, p4, p5 (scaled)
    args = (vehicle, track, jnp.asarray(20.0), jnp.asarray(1.0), jnp.asarray(1.0))
    val, g = obj["reverse"](y, *args)
    val_f, g_f = obj["forward"](y, *args)
    assert float(val_f) == float(val)
    np.testing.assert_allclose(g_f, g, rtol=1e-9)  # forward and reverse mode agree
    fd = np.empty(5)
    for i in range(5):
        h = 1e-5 * max(1.0, abs(float(y[i])))
        e = jnp.zeros(5).at[i].set(h)
        fd[i] = (float(obj["value"](y + e, *args)) - float(obj["value"](y - e, *args))) / (2 * h)
    # central differences: truncation ~h^2 f''' and round-off ~1e-16 |f| / h -> ~1e-6 relative
    np.testing.assert_allclose(g, fd, rtol=2e-5, atol=1e-9 * float(np.max(np.abs(fd))))


def test_lbfgsb_and_powell_reach_the_same_optimum(case):
    vehicle, track = case
    a = optimise(vehicle, track, criterion="G_K1", linear=True, start=30_000.0, **KW)
    b = optimise(
        vehicle, track, criterion="G_K1", linear=True, start=30_000.0, method="Powell", **KW
    )
    assert a.converged
    assert b.converged
    assert a.p["p1"] == a.p["p3"]
    assert a.p["p2"] == a.p["p4"] == a.p["p5"] == 0.0
    assert b.p["p1"] == pytest.approx(a.p["p1"], rel=0.01)  # the 1 % agreement
    assert a.value <= b.value * (1 + 1e-6)
    # the optimum is a minimum of the criterion along d
    f = criteria_function(T_END, DT)

    def gk1(d):
        c, s, _ = f(jnp.array([d, 0.0, d, 0.0, 0.0]), vehicle, track, 20.0)
        return float(c + s)

    d = a.p["p1"]
    assert gk1(d) < gk1(0.9 * d)
    assert gk1(d) < gk1(1.1 * d)
    assert a.value == pytest.approx(gk1(d), rel=1e-12)


def test_nonconvergence_is_reported(case, caplog):
    vehicle, track = case
    with pytest.raises(OptimisationError, match=r"no convergence after 1 iterations"):
        optimise(vehicle, track, criterion="G_K2", linear=True, start=1e4, maxiter=1, **KW)
    r = optimise(
        vehicle, track, criterion="G_K2", linear=True, start=1e4, maxiter=1, strict=False, **KW
    )
    assert not r.converged
    assert "no convergence" in caplog.text


def test_bad_optimiser_input(case):
    vehicle, track = case
    with pytest.raises(ParameterError, match=r"optimise.start.d = 50: .*bounds \[100, 2e\+06\]"):
        optimise(vehicle, track, criterion="G_K1", linear=True, start=50.0, **KW)
    with pytest.raises(ParameterError, match=r"optimise.start.p5 = 0.7: expected inside"):
        optimise(
            vehicle,
            track,
            criterion="G_K2",
            linear=False,
            start=[3e4, 0.0, 3e4, 0.0, 0.7],
            p5_max=0.6,
            **KW,
        )
    with pytest.raises(ParameterError, match=r"optimise\.criterion = 'G_K3'"):
        optimise(vehicle, track, criterion="G_K3", linear=True, start=3e4, **KW)
    with pytest.raises(ParameterError, match=r"optimise\.gradient = 'central'"):
        optimise(vehicle, track, criterion="G_K1", linear=True, start=3e4, gradient="central", **KW)


def test_step_size_of_the_optimiser_is_converged(case):
    """dt = 1 ms (the optimiser's default) and 0.5 ms give the same criteria (docstring)."""
    vehicle, track = case
    p = jnp.array([3.5e4, 0.5, 4e4, 0.3, 0.5])
    a = np.array(criteria_function(T_END, 1e-3)(p, vehicle, track, 20.0))
    b = np.array(criteria_function(T_END, 5e-4)(p, vehicle, track, 20.0))
    # the damper law has a kink at v = 0 (p1 != p3) and lowers RK4's order locally: 1e-5
    np.testing.assert_allclose(a, b, rtol=1e-5)
