"""Brake hydraulics, installed distribution and the per-wheel ABS on the straight-line rig."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn import ParameterError
from vehdyn.control.brake_balance import brake_balance, installed_distribution
from vehdyn.control.wheel_abs import (
    WheelAbsParams,
    wheel_abs_initial_state,
    wheel_abs_outputs,
    wheel_abs_rhs,
)
from vehdyn.io.config import load_preset
from vehdyn.powertrain import brakes as bk

from . import rig

B = load_preset(bk.BrakeSystemParams, "brakes", "midsize")
A = load_preset(WheelAbsParams, "wheel_abs", "midsize")
V0 = 100 / 3.6
G = 9.81


def test_booster_master_cylinder_and_callipers():
    # 200 N foot force: 800 N push rod, x6 booster = 4800 N < run-out, / 4.45 cm^2 = 10.8 MPa
    assert float(bk.booster_force(200.0, B)) == pytest.approx(4800.0)
    # beyond run-out (7000 N at 1167 N input) only the foot force adds
    assert float(bk.booster_force(500.0, B)) == pytest.approx(7000.0 + 2000.0 - 7000.0 / 6.0)
    p = 4800.0 / 4.45e-4
    M = np.asarray(bk.wheel_torque_demand(p, B))
    assert M[0] == pytest.approx(2 * 0.4 * 2.55e-3 * 0.125 * p)  # 2 mu A p r_eff
    # proportioning valve: rear pressure 3 MPa + 0.3 (p - 3 MPa)
    assert M[2] == pytest.approx(2 * 0.4 * 1.134e-3 * 0.11 * (3e6 + 0.3 * (p - 3e6)))
    # first-order build-up: 63 % of the target after tau_p
    assert float(bk.master_cylinder_rate(0.0, 200.0, B)) == pytest.approx(p / 0.08)
    assert np.asarray(bk.parking_torque(1.0, B)) == pytest.approx([0, 0, 800.0, 800.0])


def test_installed_distribution_against_the_ideal():
    car = {"m": 1500.0, "r": 0.3, "a1": 1.1, "a2": 1.6, "h": 0.55, "g": G}
    d = installed_distribution(B, m=car["m"], r=car["r"], g=G)
    assert float(d.k1) == pytest.approx(1.134 * 0.11 / (2.55 * 0.125))  # C_r / C_f
    bal = brake_balance(B, **car)
    # the front axle locks first on every road (stable), at up to 85 .. 98 % of mu
    assert np.all(bal["front_first"] == 1.0)
    assert np.all((bal["utilisation"] > 0.8) & (bal["utilisation"] <= 1.0))


def test_negative_brake_data_refused():
    with pytest.raises(ParameterError, match=r"^BrakeSystemParams.A_piston_r = -0.001 .*> 0$"):
        B.replace(A_piston_r=-1e-3)
    with pytest.raises(ParameterError, match=r"^BrakeSystemParams.k_valve = 1.5 .*<= 1$"):
        B.replace(k_valve=1.5)


def _braking_rhs(abs_params):
    def rhs(t, X):
        F_p = 500.0 * jnp.clip(t / 0.1, 0.0, 1.0)  # panic stop: 500 N within 0.1 s
        D = bk.wheel_torque_demand(X["p"], B)
        u = {"omega": X["car"]["omega"], "yaw_rate": 0.0, "beta": 0.0, "steer": jnp.zeros(4),
             "M_demand": D, "M_esc": jnp.zeros(4)}  # fmt: skip
        oa = wheel_abs_outputs(X["abs"], u, abs_params)
        dc, oc = rig.car_rhs(X["car"], jnp.zeros(4), oa["M_brake"], X["mu"])
        d = {
            "p": bk.master_cylinder_rate(X["p"], F_p, B),
            "abs": wheel_abs_rhs(X["abs"], u, abs_params),
            "car": dc,
            "mu": 0.0 * X["mu"],
        }
        return d, {**oa, **oc}  # fmt: skip

    return rhs


def _stops(abs_params, mus, t_end):
    one = {"p": jnp.asarray(0.0), "abs": wheel_abs_initial_state(abs_params, V0),
           "car": rig.car_state(V0)}  # fmt: skip
    x0 = jax.tree.map(lambda a: jnp.stack([a] * len(mus)), one)
    x0["mu"] = jnp.asarray(mus)
    return rig.run(_braking_rhs(abs_params), x0, t_end, every=10, batch=True)


@pytest.fixture(scope="module")
def abs_stops():
    return _stops(A, [1.0, 0.5, 0.1], 30.0)


@pytest.mark.parametrize(("k", "mu"), [(0, 1.0), (1, 0.5), (2, 0.1)])
def test_abs_stopping_distance_within_15_percent(abs_stops, k, mu):
    _ts, xs, _o = abs_stops
    v, x = xs["car"]["v"][k], xs["car"]["x"][k]
    stop = np.argmax(v < 0.05)
    assert v[stop] < 0.05  # it stops
    bound = V0**2 / (2 * mu * G)
    # issue 14: within 15 % of v^2 / (2 mu g) (the tire's peak friction is 1.12 mu, so it may
    # also stop shorter); panic demand 500 N ramped in 0.1 s, pressure lag 80 ms included
    assert x[stop] == pytest.approx(bound, rel=0.15)
    # no wheel locked above the ABS cut-off speed v_min (wheel speed < 5 % of the car's)
    fast = v > float(A.law.v_min)
    vw = xs["car"]["omega"][k] * 0.3
    assert not np.any((vw < 0.05 * v[:, None])[fast])


def test_without_abs_the_wheels_lock():
    _ts, xs, _o = _stops(A.replace(law=A.law.replace(enabled=False)), [0.5], 4.0)
    v = xs["car"]["v"][0]
    vw = xs["car"]["omega"][0] * 0.3
    fast = v > 5.0
    # the front wheels lock (the distribution is front-biased) within 0.5 s of the stop
    assert np.mean((vw[:, 0] < 0.05 * v)[fast]) > 0.7
