"""ABS law of section 3.3.5 and straight braking with the pitch model."""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn import tire
from vehdyn.control import abs as cabs
from vehdyn.core.errors import ParameterError
from vehdyn.io.config import load_preset

V0 = 100 / 3.6
# N m total, the same panic demand on every road: it over-brakes the front axle on the dry road
# by ~30 % and the wheels of both axles on wet and icy roads many times over
M_DEMAND = 5000.0
MUS = (1.0, 0.5, 0.1)


@pytest.fixture(scope="module")
def abs_p():
    return load_preset(cabs.AbsParams, "abs", "basic")


# ------------------------------------------------------------------ the law
def test_eqs_3_35_3_36():
    np.testing.assert_allclose(cabs.rolling_wheel_acceleration(-9.81, 0.3), -9.81 / 0.3)
    np.testing.assert_allclose(cabs.wheel_deceleration_limit(1.0, 0.3), 9.81 / 0.3)
    np.testing.assert_allclose(cabs.wheel_deceleration_limit(0.1, 0.3), 0.981 / 0.3)


def test_valve_logic(abs_p):
    dv = -5.0  # reference slope [m/s^2]
    a_mu = float(abs_p.a_max)  # dry-road friction estimate: thresholds s_hold, s_dec

    def vm(s, a, v=20.0, a_mu=a_mu):
        return float(cabs.valve_mode(s, a, v, dv, a_mu, abs_p))

    a_dec = float(abs_p.a_dec)
    assert vm(-0.01, -5.0) == 1.0  # rolling with the reference: increase
    assert vm(-0.01, dv - a_dec - 1.0) == 0.0  # -a crossed, small slip: hold
    assert vm(-0.11, dv - a_dec - 1.0) == -1.0  # -a crossed beyond the hold slip: decrease
    assert vm(-0.11, -5.0) == 0.0  # beyond the hold slip, with the reference: hold
    assert vm(-0.15, -5.0) == -1.0  # beyond the decrease slip: decrease ...
    assert vm(-0.15, dv + float(abs_p.a_acc) + 1.0) == 0.0  # ... until it re-accelerates (+a)
    assert vm(-0.01, dv + float(abs_p.a_acc) + 1.0) == 0.0  # +a: hold
    # on ice (friction estimate 1 m/s^2) the thresholds shrink with it: 5 % slip is deep
    assert vm(-0.05, -5.0, a_mu=1.0) == -1.0
    assert vm(-0.5, -50.0, v=1.0) == 1.0  # below v_min: no control
    off = abs_p.replace(enabled=False)
    assert float(cabs.valve_mode(-0.5, -50.0, 20.0, dv, a_mu, off)) == 1.0


def test_slip_thresholds(abs_p):
    s_h, s_d = (float(x) for x in cabs.slip_thresholds(float(abs_p.a_max), abs_p))
    assert (s_h, s_d) == pytest.approx((float(abs_p.s_hold), float(abs_p.s_dec)))
    s_h, s_d = (float(x) for x in cabs.slip_thresholds(0.1 * float(abs_p.a_max), abs_p))
    assert s_h == pytest.approx(
        0.1 * float(abs_p.s_hold)
    )  # scaled with the estimate (TMeasy s_M ~ mu)
    assert s_d / s_h == pytest.approx(float(abs_p.s_dec) / float(abs_p.s_hold))
    s_h, _ = cabs.slip_thresholds(0.0, abs_p)
    assert float(s_h) == pytest.approx(float(abs_p.s_min))  # floor


def test_brake_torque_rates(abs_p):
    a_max = float(abs_p.a_max)

    def r(mode, M, D, cycle=0.0, a_mu=a_max):
        return float(cabs.brake_torque_rate(mode, M, D, cycle, a_mu, abs_p))

    assert r(1.0, 0.0, 3000.0) == pytest.approx(float(abs_p.rate_inc))  # first build-up
    assert r(1.0, 0.0, 3000.0, cycle=1.0) == pytest.approx(float(abs_p.rate_pulse))  # pulsed
    assert r(1.0, 0.0, 3000.0, 1.0, 0.1 * a_max) == pytest.approx(0.1 * float(abs_p.rate_pulse))
    assert r(1.0, 2999.0, 3000.0) == pytest.approx(1.0 / 0.02)  # follows the demand, no overshoot
    assert r(0.0, 1000.0, 3000.0) == 0.0  # hold
    assert r(-1.0, 1000.0, 3000.0) == pytest.approx(-float(abs_p.rate_dec))
    assert -r(-1.0, 1000.0, 3000.0) < r(1.0, 0.0, 3000.0)  # decrement slower than increment
    assert r(1.0, 2000.0, 500.0) < -float(abs_p.rate_dec)  # driver releases: fast
    assert r(-1.0, 1.0, 3000.0) >= -1.0 / 0.02  # soft floor at zero torque
    assert float(cabs.cycle_rate(0.0, -1.0, abs_p)) == pytest.approx(1.0 / float(abs_p.tau_c))
    assert float(cabs.cycle_rate(0.0, 0.0, abs_p)) == 0.0


def test_reference_speed(abs_p):
    # follows the fastest wheel up, falls at most with the deceleration estimate
    assert float(cabs.reference_speed_rate(20.0, np.array([20.5, 19.0]), 9.0, abs_p)) > 0
    for a_est in (9.0, 1.0):
        fall = float(cabs.reference_speed_rate(20.0, np.array([5.0, 4.0]), a_est, abs_p))
        bound = a_est * (1 + float(abs_p.a_margin)) + float(abs_p.a_min)
        assert fall == pytest.approx(-bound)
    np.testing.assert_allclose(cabs.reference_slip(18.0, 20.0), -0.1)


def test_torque_balance_deceleration():
    # closed form: two axles, 1000 + 500 N m, wheels decelerating 10 m/s^2 (Theta 2.4, r 0.3):
    # road forces (1000 - 80) / 0.3 and (500 - 80) / 0.3, over 1360 kg
    a = cabs.torque_balance_deceleration(
        np.array([1000.0, 500.0]), np.array([-10.0, -10.0]), np.array([2.4, 2.4]), 0.3, 1360.0
    )
    np.testing.assert_allclose(a, (920.0 + 420.0) / 0.3 / 1360.0, rtol=1e-12)


def test_friction_estimate(abs_p):
    tau_a, tau_mu = float(abs_p.tau_a), float(abs_p.tau_mu)
    fe = lambda a_obs, mode: float(cabs.friction_estimate_rate(5.0, a_obs, np.array(mode), abs_p))  # noqa: E731
    assert fe(8.0, [1.0, 1.0]) == pytest.approx(3.0 / tau_a)  # more friction proven: rise
    assert fe(2.0, [1.0, 0.0]) == 0.0  # gentle braking, stable wheels: keep
    assert fe(2.0, [1.0, -1.0]) == pytest.approx(-3.0 / tau_mu)  # a wheel released: fall
    de = float(cabs.deceleration_estimate_rate(5.0, 50.0, abs_p))  # clipped to a_max
    assert de == pytest.approx((float(abs_p.a_max) - 5.0) / tau_a)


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
    """The three roads with the ABS and the dry road without, the same demand, one t_end (one
    compilation): 30 s covers the stop on ice (mean deceleration ~0.98 m/s^2: 28.5 s)."""
    out = {}
    for mu, enabled in [(mu, True) for mu in MUS] + [(1.0, False)]:
        mu_rel = float(tire.relative_friction(mu, car.tire1))  # MUS are peak coefficients
        p = cabs.braking_params(car.replace(mu=mu_rel), abs_p.replace(enabled=enabled))
        out[mu, enabled] = cabs.braking_test(p, v0=V0, M_B=M_DEMAND, t_end=30.0, eq=car_eq)
    return out


def test_stopping_distance_bound(runs):
    """No run stops shorter than v^2/(2 mu g) (mu is the tires' peak coefficient; the peak
    coefficient of the load-degressive tire rises only ~2 % on the unloaded rear axle, and the
    axles never reach their peaks together with a fixed distribution)."""
    for (mu, enabled), (res, m) in runs.items():
        assert res.success
        assert m["stopped"], (mu, enabled)
        assert m["x_stop"] >= m["x_bound"], (mu, enabled, m)


@pytest.mark.parametrize("mu", MUS)
def test_abs_never_locks(runs, mu):
    """No wheel below 5 % of the vehicle speed while the vehicle is faster than v_min."""
    assert runs[mu, True][1]["locked_share"] == 0.0


# measured 1.116 (dry), 1.040 (wet), 1.019 (ice) times v^2/(2 mu g) (with the tread states); the
# limits: the 15 % on the dry road, 6 % on the others (about 2 % over the measured values)
STOP_LIMIT = {1.0: 1.15, 0.5: 1.06, 0.1: 1.06}


@pytest.mark.parametrize("mu", MUS)
def test_abs_stopping_distance(runs, mu):
    m = runs[mu, True][1]
    assert m["x_stop"] <= STOP_LIMIT[mu] * m["x_bound"]


@pytest.mark.parametrize("mu", MUS)
def test_abs_slip_below_peak(runs, mu):
    """The mean brake slip of both axles stays on the stable side of the force peak (measured
    -0.094 / -0.093 against -0.132 dry, -0.058 / -0.056 against -0.071 wet, -0.0144 / -0.0142
    against -0.0149 on ice: there the margin is only 4 %)."""
    m = runs[mu, True][1]
    assert m["kappa_peak"] < m["kappa1_mean"] < 0
    assert m["kappa_peak"] < m["kappa2_mean"] < 0


def test_runs_end_at_standstill(runs):
    """The stop is an event (issue 17): located within the step where the speed crosses v_stop,
    the run ends there -- no samples of a stopped car creeping on or rolling back."""
    for key, (res, m) in runs.items():
        assert int(res.status) == 1, key
        n = int(res.n_valid)
        v = np.asarray(res["vehicle.xd_A"])
        assert np.all(v[:n] >= 0.05), key  # up to the event: still moving forward
        assert m["t_stop"] == pytest.approx(float(np.asarray(res.t_event)[0]), abs=0.0)
        assert m["t_stop"] < 30.0, key  # before t_end
        # samples after the event hold the state at the event (speed = v_stop to the solver's
        # bisection precision), never negative
        assert np.all(np.abs(v[n:] - 0.05) < 1e-6), key


def test_without_abs_wheels_lock(runs):
    _, m = runs[1.0, True]
    _, m_off = runs[1.0, False]
    # without ABS the over-braked wheels lock and the car needs longer
    assert m_off["locked_share"] > 0.5
    assert m_off["x_stop"] > m["x_stop"]


def test_brake_pitch_with_abs(runs):
    # nose-down pitch while braking; larger on the dry road (larger deceleration)
    b = [runs[mu, True][1]["beta_max"] for mu in MUS]
    assert b[0] > b[1] > b[2] > 0


# Stopping distances of the hand-written closed loop this composition replaced (commit 04888c0,
# `vehdyn.control.abs` before the block API), on the plant of then (steady-state tires, v_N =
# 0.5 m/s, regularised brakes, absolute friction): the composition reproduced them to the last
# digit (issue 11's 0.1 %) before the plant changed.
HAND_WRITTEN_X_STOP = {
    (1.0, True): 43.88239944597863,
    (0.5, True): 81.96596820279456,
    (0.1, True): 401.41128337608285,
    (1.0, False): 50.58182203422297,
}


def test_plant_changes_keep_the_stopping_distances(runs):
    """The stops of the hand-written loop (values above, at the first saved sample below
    v_stop) after the plant's changes since: the relative friction convention (docs/conventions
    .md; the peak coefficients MUS converted by ``tire.relative_friction``) moved them by
    < 1e-13 and the located stop by < 6e-6; the stick-slip brake (same friction limit, a locked
    wheel stands instead of creeping at 0.77 km/h) by +5.9e-5 (dry, ABS), +1.2e-6 (wet), -4e-8
    (ice), +1.6e-5 (dry, no ABS); the tread states of the dynamic tire (force lag of a
    relaxation length ~0.4-0.6 m, ~20 ms at 28 m/s) with v_N = 1 mm/s by +2.5e-4, -2.1e-3,
    -1.4e-3, +1.7e-3 (measured; v_N = 0.5 m/s with the tread states: +5.4e-3, -7.4e-4,
    +3.7e-3).  3e-3 allows that; the ABS's margins are checked on their own above."""
    for key, x_stop in HAND_WRITTEN_X_STOP.items():
        assert runs[key][1]["x_stop"] == pytest.approx(x_stop, rel=3e-3), key
        assert runs[key][1]["x_bound"] == pytest.approx(V0**2 / (2 * key[0] * 9.81), rel=1e-12)


def test_locked_wheels_stand_while_sliding(runs, car):
    """Issue 17: without ABS the over-braked wheels lock; with the stick-slip brake they stand
    (|R phid| below 0.01 km/h while the car slides faster than 2 m/s after 1 s; measured 0.0024
    km/h, the stick oscillation), where the regularised brake let them creep at 0.77 (front) and
    0.86 km/h (rear)."""
    res, _ = runs[1.0, False]
    n = int(res.n_valid)
    t = np.asarray(res.t)[:n]
    v = np.asarray(res["vehicle.xd_A"])[:n]
    sel = (t > 1.0) & (v > 2.0)
    assert sel.sum() > 10
    for name in ("phid_R1", "phid_R2"):
        w = float(car.R) * np.asarray(res[f"vehicle.{name}"])[:n]
        assert np.max(np.abs(w[sel])) * 3.6 < 0.01, (name, np.max(np.abs(w[sel])) * 3.6)
