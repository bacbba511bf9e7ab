"""Standstill of the pitch model (issue 19): held brakes and tread dynamics hold a parked car.

The brakes are stick-slip contacts (:class:`vehdyn.elements.FrictionContact`), the tires the
dynamic TMeasy tire (tread deflection states ``x_e1``, ``x_e2``): at rest the contact patch
sticks and the tire is the spring ``c_x``, so a braked car creeps only with ``v_N F_x / G_x``.
All runs at the explicit RK4 step of 1 ms, one compiled simulator (same horizon, step, sampling
and input-table sizes): 2 s for the tires and brakes to take up the load, 60 s held, released by
a 0.5 s ramp, 3.5 s rolling.
"""

from __future__ import annotations

import numpy as np
import pytest

import vehdyn
from vehdyn.analysis.pitch import rolling_state
from vehdyn.models import pitch_plane as pp

# ~45 s for the module (three 66 s runs at 1 ms and their one compilation) on the loaded VM
pytestmark = pytest.mark.slow

DT, T_END, SAVE = 1e-3, 66.0, 10  # 1 ms steps (the issue's), 10 ms samples (jerk resolved)
T_HOLD = (2.0, 62.0)  # the 60 s measured: after 2 s in which the compliance takes up the load
T_REL = (62.0, 62.5)  # brake released by a ramp
_T = np.array([0.0, 1.0, T_REL[0], T_REL[1], T_END])


def _table(*values: float) -> tuple[np.ndarray, np.ndarray]:
    return _T, np.array(values, dtype=float)


def _run(p, x0, **u):
    inputs = {name: u.get(name, _table(0, 0, 0, 0, 0)) for name in pp.INPUTS.names}
    res = vehdyn.simulate(pp.MODEL, p, x0, inputs, t_end=T_END, dt=DT, save_every=SAVE)
    assert res.success
    return res


def _drift(res) -> float:
    t, x = np.asarray(res.t), np.asarray(res["x_A"])
    i0, i1 = (int(np.argmin(np.abs(t - s))) for s in T_HOLD)
    return float(np.max(np.abs(x[i0 : i1 + 1] - x[i0])))


def _release_jerk(res) -> float:
    """Largest |da_x/dt| from the start of the release ramp on (10 ms differences).  The start
    of a run is not a release: the car is placed at the flat road's rest state and caught by
    the tread springs and brake contacts (a jerk of ~30 m/s^3 at t = 0.05 s on the grade)."""
    t, a = np.asarray(res.t), np.asarray(res["a_x"])
    after = t >= T_REL[0]
    return float(np.max(np.abs(np.diff(a[after]) / (DT * SAVE))))


@pytest.fixture(scope="module")
def grade_run(car, car_eq):
    """Parked on a 20 % grade (nose uphill), 1500 N m on each axle (a parking hold: the
    downhill force m g sin(alpha) = 1360 kg x 1.92 m/s^2 = 2616 N needs 785 N m at the
    wheels), then released: the car rolls back."""
    p = car.replace(grade=0.2)
    hold = _table(1500, 1500, 1500, 0, 0)
    return p, _run(p, rolling_state(p, 0.0, car_eq), M_B1=hold, M_B2=hold)


@pytest.fixture(scope="module")
def push_run(car, car_eq):
    """Issue 19's case on the flat road: 3000 N m of front brake, pushed by 1667 N (500 N m of
    rear drive torque at R = 0.3 m, ramped in over 1 s), the brake released after 62 s."""
    return _run(
        car,
        rolling_state(car, 0.0, car_eq),
        M_B1=_table(3000, 3000, 3000, 0, 0),
        M_A2=_table(0, 500, 500, 500, 500),
    )


def test_parked_on_20_percent_grade_moves_less_than_1_mm_in_60_s(grade_run):
    p, res = grade_run
    # measured 0.70 mm (the tread creep v_N F_x / G_x at v_N = 1 mm/s: 1e-3 m/s x 654 N per
    # tire / dF0x ~ 7.1e4 N = 9e-6 m/s, 0.55 mm in 60 s); the steady-state tire
    # of before (v_N = 0.5 m/s) crept ~5 cm/s here
    assert _drift(res) < 1e-3, _drift(res)
    # taking up the load is a static compliance, not a creep: measured 14.2 mm at 2 s (after
    # an overshoot to 16.6 mm), of which the tread springs (2616 N over 4 tires of c_x =
    # 1.9e5 N/m: 3.4 mm), the brake contacts (1.95 mrad at R: 0.6 mm) and the body pitching by
    # 0.011 rad about the contact patches with the braked wheels (0.55 m x 0.011: 6 mm) explain
    # 10 mm; the remaining ~4 mm are not decomposed.  The steady-state tire of before crept
    # ~10 cm in these 2 s.
    t, x = np.asarray(res.t), np.asarray(res["x_A"])
    assert abs(float(x[t <= T_HOLD[0]][-1] - x[0])) < 0.02
    # the held load: tire forces balance the downhill weight, Eq. (3.7) with v' = 0
    held = (t >= T_HOLD[0]) & (t <= T_HOLD[1])
    m_G = float(p.m_A + p.m_RK1 + p.m_R1 + p.m_RK2 + p.m_R2)
    g_x, _ = (float(v) for v in pp.gravity(p))
    F = np.asarray(res["F_x1"]) + np.asarray(res["F_x2"])
    # quasi-static (creep ~1e-6 m/s) once the fore-aft oscillation of the car on its tread
    # springs (3.7 Hz, ~8 % of critical damping) has decayed: 0.6 % at 2 s, < 1e-4 from 3.4 s
    late = held & (t >= 10.0)
    np.testing.assert_allclose(F[late], m_G * g_x, rtol=1e-4)


def test_grade_axle_loads_follow_eqs_3_8_3_9(grade_run):
    """Static axle loads on the grade, Eqs. (3.8), (3.9) with v' = 0, for the five bodies: the
    moment balance about the front contact point (chassis centre of gravity at h_R + R, the
    wheel bodies and wheels at R above the road; small deflections neglected: 1e-3)."""
    p, res = grade_run
    t = np.asarray(res.t)
    i = int(np.argmin(np.abs(t - 30.0)))
    g_x, g_z = (float(v) for v in pp.gravity(p))
    m1, m2, mA = float(p.m_RK1 + p.m_R1), float(p.m_RK2 + p.m_R2), float(p.m_A)
    L, a1, R, hR = float(p.a1 + p.a2), float(p.a1), float(p.R), float(p.h_R)
    F_z2 = ((mA * a1 + m2 * L) * g_z + (mA * (hR + R) + (m1 + m2) * R) * g_x) / L
    F_z1 = (mA + m1 + m2) * g_z - F_z2
    np.testing.assert_allclose(float(np.asarray(res["F_z1"])[i]), F_z1, rtol=1e-3)
    np.testing.assert_allclose(float(np.asarray(res["F_z2"])[i]), F_z2, rtol=1e-3)


def test_grade_release_without_a_jerk(grade_run):
    p, res = grade_run
    t, a = np.asarray(res.t), np.asarray(res["a_x"])
    g_x, _ = (float(v) for v in pp.gravity(p))
    after = t > T_REL[0]
    # rolls back (downhill, -x) and accelerates at most with g sin(alpha) (no stored energy
    # released beyond it)
    assert float(np.asarray(res["xd_A"])[-1]) < -1.0
    assert np.max(np.abs(a[after])) <= g_x * (1 + 1e-3)
    # the brakes slip once their ramped limit falls below the held ~390 N m per axle: the
    # acceleration rises to g sin(alpha) = 1.92 m/s^2 within the last 0.5 s x 390 / 1500 =
    # 0.13 s of the ramp, 14.8 m/s^3 on average (measured peak 16.9); 20 m/s^3 allows that
    # and no step in a_x
    assert _release_jerk(res) < 20.0, _release_jerk(res)


def test_pushed_car_held_by_its_front_brake(push_run, car):
    """The pushed car stands (< 1 mm in 60 s, measured 0.92 mm: the tread creep of the two
    front tires under 833 N each; 2.9 m before the tread states) and its front
    wheels stand on their wheel bodies; released, it rolls off without a jerk."""
    res = push_run
    assert _drift(res) < 1e-3, _drift(res)
    t = np.asarray(res.t)
    held = (t >= T_HOLD[0]) & (t <= T_HOLD[1])
    # the wheel stands on its wheel body: it turns by less than 0.1 mm at the rim over the 60 s
    # (the brake contact's deflection follows the decaying fore-aft oscillation of the car on
    # its tread springs after the push ramp: 0.15 mm/s at 2 s), and < 1 um/s from 10 s on
    phi = np.asarray(res["phi_R1"])[held]
    assert float(car.R) * float(np.ptp(phi)) < 1e-4, float(car.R) * float(np.ptp(phi))
    w1 = float(car.R) * np.asarray(res["phid_R1"])
    assert np.max(np.abs(w1[held & (t >= 10.0)])) < 1e-6
    assert np.max(np.abs(np.asarray(res["T_B1"])[held])) <= 3000.0 * (1 + 1e-9)
    # the push alone gives 1667 N / 1360 kg ~ 1.2 m/s^2
    assert np.max(np.abs(np.asarray(res["a_x"]))) < 2.0
    # released: 1.2 m/s^2 over the part of the 0.5 s ramp below the held torque (~500 N m
    # of 3000: 0.08 s): ~15 m/s^3 on average (measured peak 17.4)
    assert _release_jerk(res) < 20.0, _release_jerk(res)
    assert float(np.asarray(res["xd_A"])[-1]) > 0.5  # rolling off after the release


def test_hard_stop_to_standstill_stable_at_1_ms(car, car_eq):
    """From 20 m/s with 3000 N m on each axle (both axles lock), to rest and held, at 1 ms:
    the sliding tire (transport velocity v_N alone), the stop and the stick all stable.  The
    stop lies between the peak-friction bound v^2 / (2 g) (peak coefficient 1) and that of a
    coefficient 0.7 (the locked tires slide at FSx / Fz ~ 0.78 of the preset)."""
    hold = _table(3000, 3000, 3000, 3000, 3000)
    res = _run(car, rolling_state(car, 20.0, car_eq), M_B1=hold, M_B2=hold)
    t, v, x = np.asarray(res.t), np.asarray(res["xd_A"]), np.asarray(res["x_A"])
    assert np.all(np.isfinite(np.asarray(res.x)))
    stopped = t > 10.0  # the stop takes ~2.6 s
    assert np.max(np.abs(v[stopped])) < 1e-5
    assert float(np.ptp(x[stopped])) < 1e-3  # stands, no creep
    x_stop = float(x[stopped][0] - x[0])
    assert 20.0**2 / (2 * 9.81) < x_stop < 20.0**2 / (2 * 0.7 * 9.81), x_stop
