"""ABS law of section 3.3.5 and straight braking with the pitch model."""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn.control import abs as cabs
from vehdyn.core.errors import ParameterError
from vehdyn.io.config import load_preset

V0 = 100 / 3.6
# N m total: 5000 N m over-brakes the front axle on the dry road (panic stop); on the wet road
# half of it still over-brakes the front axle by 40 % (with the full 5000 N m the slow release
# cannot keep up and the wheels lock: reported in docs/pitch.md)
M_DEMAND = {1.0: 5000.0, 0.5: 2500.0}


@pytest.fixture(scope="module")
def abs_p():
    return load_preset(cabs.AbsParams, "abs", "basic")


# ------------------------------------------------------------------ the law
def test_eqs_3_35_3_36():
    np.testing.assert_allclose(cabs.rolling_wheel_acceleration(-9.81, 0.3), -9.81 / 0.3)
    np.testing.assert_allclose(cabs.wheel_deceleration_limit(1.0, 0.3), 9.81 / 0.3)
    np.testing.assert_allclose(cabs.wheel_deceleration_limit(0.1, 0.3), 0.981 / 0.3)


def test_valve_logic(abs_p):
    dv = -5.0
    vm = lambda s, a, v=20.0: float(cabs.valve_mode(s, a, v, dv, abs_p))  # noqa: E731
    assert vm(-0.01, -5.0) == 1.0  # rolling: increase
    assert vm(-0.01, -20.0) == -1.0  # wheel decelerates beyond a_dec, Eq. (3.36): decrease
    assert vm(-0.10, -5.0) == -1.0  # slip beyond s_dec: decrease
    assert vm(-0.05, -5.0) == 0.0  # in the slip band, as fast as the reference: hold
    assert vm(-0.05, -7.0) == -1.0  # in the band but sinking deeper: decrease
    assert vm(-0.01, 15.0) == 0.0  # strongly re-accelerating: hold
    assert vm(-0.5, -50.0, v=1.0) == 1.0  # below v_min: no control
    assert float(cabs.valve_mode(-0.5, -50.0, 20.0, dv, abs_p.replace(enabled=False))) == 1.0


def test_brake_torque_rates(abs_p):
    r = lambda mode, M, D: float(cabs.brake_torque_rate(mode, M, D, abs_p))  # noqa: E731
    assert r(1.0, 0.0, 3000.0) == pytest.approx(float(abs_p.rate_inc))  # rate-limited rise
    assert r(1.0, 2999.0, 3000.0) == pytest.approx(1.0 / 0.02)  # follows the demand, no overshoot
    assert r(0.0, 1000.0, 3000.0) == 0.0  # hold
    assert r(-1.0, 1000.0, 3000.0) == pytest.approx(-float(abs_p.rate_dec))
    assert -r(-1.0, 1000.0, 3000.0) < r(1.0, 0.0, 3000.0)  # decrement slower than increment
    assert r(1.0, 2000.0, 500.0) < -float(abs_p.rate_dec)  # driver releases: fast
    assert r(-1.0, 1.0, 3000.0) >= -1.0 / 0.02  # soft floor at zero torque


def test_reference_speed(abs_p):
    # follows the fastest wheel up, falls at most with a_ref
    assert float(cabs.reference_speed_rate(20.0, np.array([20.5, 19.0]), abs_p)) > 0
    fall = float(cabs.reference_speed_rate(20.0, np.array([5.0, 4.0]), abs_p))
    assert fall == pytest.approx(-float(abs_p.a_ref))
    np.testing.assert_allclose(cabs.reference_slip(18.0, 20.0), -0.1)


def test_abs_parameter_validation(abs_p):
    with pytest.raises(ParameterError, match=r"AbsParams.nu = 1.2 \[-\]: expected <= 1"):
        abs_p.replace(nu=1.2)
    with pytest.raises(ParameterError, match=r"AbsParams.nu = -0.2 \[-\]: expected >= 0"):
        abs_p.replace(nu=-0.2)
    with pytest.raises(ParameterError, match=r"AbsParams.rate_dec .*slower than the increment"):
        abs_p.replace(rate_dec=60000.0)
    with pytest.raises(ParameterError, match=r"AbsParams.s_dec .*> s_hold"):
        abs_p.replace(s_dec=0.02)


# ------------------------------------------------------------------ braking runs
@pytest.fixture(scope="module")
def runs(car, car_eq, abs_p):
    out = {}
    for mu, enabled in ((1.0, True), (1.0, False), (0.5, True)):
        p = cabs.AbsBrakingParams(vehicle=car.replace(mu=mu), abs=abs_p.replace(enabled=enabled))
        # one t_end for all runs: one compilation
        out[mu, enabled] = cabs.braking_test(p, v0=V0, M_B=M_DEMAND[mu], t_end=8.0, eq=car_eq)
    return out


def test_stopping_distance_bound(runs):
    """No run stops shorter than v^2/(2 mu g) (mu is the tires' peak coefficient; the peak
    coefficient of the load-degressive tire rises only ~2 % on the unloaded rear axle, and the
    axles never reach their peaks together with a fixed distribution)."""
    for (mu, enabled), (res, m) in runs.items():
        assert res.success
        assert m["stopped"], (mu, enabled)
        assert m["x_stop"] >= m["x_bound"], (mu, enabled, m)


def test_abs_on_dry_road(runs):
    _, m = runs[1.0, True]
    _, m_off = runs[1.0, False]
    # within 15 % of the ideal stopping distance (issue 7), never a locked wheel above v_min
    assert m["x_stop"] <= 1.15 * m["x_bound"]
    assert m["locked_share"] == 0.0
    # the brake slip stays on the stable side of the force peak on average
    assert m["kappa_peak"] < m["kappa1_mean"] < 0
    assert m["kappa_peak"] < m["kappa2_mean"] < 0
    # without ABS the over-braked wheels lock and the car needs longer
    assert m_off["locked_share"] > 0.5
    assert m_off["x_stop"] > m["x_stop"]


def test_abs_on_wet_road(runs):
    _, m = runs[0.5, True]
    assert m["locked_share"] == 0.0
    assert m["x_stop"] <= 1.15 * m["x_bound"]
    # rear axle (lighter braked) below the peak slip on average; the front axle exceeds it on
    # this road with the fixed, dry-tuned slip band (reported in docs/pitch.md)
    assert m["kappa_peak"] < m["kappa2_mean"] < 0


def test_brake_pitch_with_abs(runs):
    # nose-down pitch while braking; larger on the dry road (larger deceleration)
    assert runs[1.0, True][1]["beta_max"] > runs[0.5, True][1]["beta_max"] > 0
