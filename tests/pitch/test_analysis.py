"""Equilibrium (3.54), steady pitch (3.58)-(3.62) against the dynamic model, anti-dive, pitch pole."""

from __future__ import annotations

import numpy as np
import pytest

import vehdyn
from vehdyn.analysis import pitch as ap
from vehdyn.core.errors import ParameterError
from vehdyn.models import pitch_plane as pp

BRAKE = {"M_A1": 0.0, "M_A2": 0.0, "M_B1": 1400.0, "M_B2": 600.0}


def test_equilibrium_wheel_loads_eq_3_54(car, car_eq):
    ref = pp.static_loads(car)
    for key in ("F_z1", "F_z2", "F_F1", "F_F2"):
        np.testing.assert_allclose(car_eq[key], ref[key], rtol=1e-12)
    assert car_eq["F_x1"] == 0.0
    assert car_eq["F_x2"] == 0.0
    # preloads of the preset are the static values: springs stay at z_i = 0
    assert abs(car_eq["z_1"]) < 1e-12
    assert abs(car_eq["z_2"]) < 1e-12


def test_equilibrium_with_other_preloads(car):
    """Wrong preloads move the wheels, never the loads: (3.54) holds for any preload."""
    p = car.replace(F_F1_0=5000.0, F_F2_0=6000.0)
    eq = ap.equilibrium(p)
    ref = pp.static_loads(p)
    for key in ("F_z1", "F_z2", "F_F1", "F_F2"):
        np.testing.assert_allclose(eq[key], ref[key], rtol=1e-12)
    np.testing.assert_allclose(eq["z_1"], (ref["F_F1"] - 5000.0) / 40000.0, rtol=1e-10)
    np.testing.assert_allclose(eq["z_2"], (ref["F_F2"] - 6000.0) / 42000.0, rtol=1e-10)


def test_steady_pitch_balances(car, car_eq):
    st = ap.steady_pitch(car, eq=car_eq, **{k: BRAKE[k] for k in ("M_B1", "M_B2")})
    m_G = 1360.0
    # (3.58): Newton, no net wheel load change, and the brake pitch is nose down
    np.testing.assert_allclose(m_G * st["a_x"], st["F_x1"] + st["F_x2"], rtol=1e-12)
    np.testing.assert_allclose(st["F_z1"], -st["F_z2"], rtol=1e-12)
    assert st["a_x"] < 0
    assert st["beta_A"] > 0
    assert st["z_1"] > 0 > st["z_2"]
    # without kinematics the springs carry the load transfer (3.59), (3.60) without wheel masses
    np.testing.assert_allclose(st["F_F1"], st["F_z1"], rtol=1e-12)
    # massless-wheel check of the load transfer: F_z1^a ~ -m a h / l (wheels are 12 % of mass)
    approx = -m_G * st["a_x"] * 0.55 / 2.6
    assert abs(st["F_z1"] - approx) < 0.15 * approx


@pytest.fixture(scope="module")
def braking_run(car, car_eq):
    x0 = ap.rolling_state(car, 20.0, car_eq)
    return vehdyn.simulate(pp.MODEL, car, x0, BRAKE, t_end=3.0, dt=1e-3, save_every=100)


def test_steady_pitch_equals_dynamic_end_state(car, car_eq, braking_run):
    """After 3 s of constant brake torques the oscillations (~1.3 Hz, 35 % damping) have died
    out; the dynamic model (with tire slip ~4 % instead of pure rolling) agrees with the
    linear solution to 0.5 % in pitch and acceleration."""
    st = ap.steady_pitch(car, eq=car_eq, M_B1=BRAKE["M_B1"], M_B2=BRAKE["M_B2"])
    res = braking_run
    assert res.success
    end = {k: float(res[k][-1]) for k in ("beta_A", "z_1", "z_2", "z_A", "a_x")}
    np.testing.assert_allclose(end["a_x"], st["a_x"], rtol=5e-3)
    np.testing.assert_allclose(end["beta_A"] - car_eq["beta_A"], st["beta_A"], rtol=5e-3)
    np.testing.assert_allclose(end["z_1"] - car_eq["z_1"], st["z_1"], rtol=5e-3)
    np.testing.assert_allclose(end["z_2"] - car_eq["z_2"], st["z_2"], rtol=5e-3)


def test_full_anti_dive_unloads_springs(car, car_eq):
    nu = 0.7
    s1, s2 = ap.full_anti_dive_slopes(car, nu)
    assert s1 > 0 > s2  # front wheel forward in jounce, rear wheel backward
    pad = car.replace(kin1=pp.linear_kinematics(s1, 0.0), kin2=pp.linear_kinematics(s2, 0.0))
    M1, M2 = ap.brake_split(2000.0, nu)
    st0 = ap.steady_pitch(car, M_B1=M1, M_B2=M2, eq=car_eq)
    st = ap.steady_pitch(pad, M_B1=M1, M_B2=M2)
    assert abs(st["F_F1"]) < 1e-9 * abs(st0["F_F1"]) + 1e-9
    assert abs(st["F_F2"]) < 1e-9 * abs(st0["F_F2"]) + 1e-9
    assert abs(st["beta_susp"]) < 1e-12
    # what is left is the pitch from the tire deflections
    assert 0 < st["beta_A"] < 0.15 * st0["beta_A"]
    ad = ap.anti_dive(pad, nu)
    assert ad["front"] == pytest.approx(1.0)
    assert ad["rear"] == pytest.approx(1.0)
    assert ap.anti_dive(car, nu)["front"] == pytest.approx(0.0, abs=1e-12)


def test_higher_pitch_pole_less_pitch(car, car_eq):
    """Section 3.4.5: raising the brake pitch pole decreases the brake pitch angle."""
    nu = 0.7
    s1, s2 = ap.full_anti_dive_slopes(car, nu)
    M1, M2 = ap.brake_split(2000.0, nu)
    poles, pitch = [], []
    for lam in (0.0, 0.25, 0.5, 0.75, 1.0):
        p = car.replace(
            kin1=pp.linear_kinematics(lam * s1, 0.0), kin2=pp.linear_kinematics(lam * s2, 0.0)
        )
        poles.append(ap.pitch_pole(p, eq=car_eq)["h_P"] if lam > 0 else 0.0)
        pitch.append(ap.steady_pitch(p, M_B1=M1, M_B2=M2, eq=car_eq)["beta_A"])
    assert np.all(np.diff(poles) > 0)
    assert np.all(np.diff(pitch) < 0)


def test_pitch_pole_at_cg_height_for_massless_wheels(car):
    """Classical result: with massless wheels, 100 % anti-dive/anti-lift puts the brake pitch pole
    at the height h = h_R + R of the centre of gravity (Eq. (3.49)) and at x = a1 - nu l."""
    tiny = dict.fromkeys(("m_RK1", "m_R1", "m_RK2", "m_R2", "Theta_R1", "Theta_R2"), 1e-6)
    p = car.replace(**tiny)
    nu = 0.65
    s1, s2 = ap.full_anti_dive_slopes(p, nu)
    p = p.replace(kin1=pp.linear_kinematics(s1, 0.0), kin2=pp.linear_kinematics(s2, 0.0))
    pole = ap.pitch_pole(p)
    np.testing.assert_allclose(pole["h_P"], 0.55, rtol=1e-6)
    np.testing.assert_allclose(pole["x_P"], 1.2 - nu * 2.6, rtol=1e-6)


def test_brake_pole_uses_contact_point_motion(car):
    # a wheel-body rotation moves the contact point by -R dbeta/dz; the drive pole ignores it
    p = car.replace(kin1=pp.linear_kinematics(0.1, 0.5), kin2=pp.linear_kinematics(-0.2, -0.3))
    br, dr = ap.pitch_pole(p, mode="brake"), ap.pitch_pole(p, mode="drive")
    assert br["t1"] == pytest.approx(0.1 - 0.3 * 0.5)
    assert dr["t1"] == pytest.approx(0.1)
    assert ap.pitch_pole(car)["h_P"] == float("inf")  # no kinematics: parallel paths


def test_brake_split_validation():
    assert ap.brake_split(100.0, 0.7) == pytest.approx((70.0, 30.0))
    with pytest.raises(
        ParameterError, match=r"brake distribution nu = 1.2 \[-\]: expected in \[0, 1\]"
    ):
        ap.brake_split(100.0, 1.2)
    with pytest.raises(ParameterError, match=r"nu = -0.1"):
        ap.brake_split(100.0, -0.1)


def test_drive_pitch_and_anti_squat(car, car_eq):
    """Rear drive squats the car (nose up, beta < 0); without kinematics the springs take the
    whole load transfer, so the pitch per acceleration equals the brake value with the opposite
    sign.  A rear wheel centre moving backwards in jounce (dx_2/dz_2 < 0) supports the drive
    force against the jounce: anti-squat, less pitch."""
    dr = ap.steady_pitch(car, M_A2=1500.0, eq=car_eq)
    br = ap.steady_pitch(car, M_B1=1050.0, M_B2=450.0, eq=car_eq)
    assert dr["a_x"] > 0
    assert dr["beta_A"] < 0
    np.testing.assert_allclose(dr["pitch_per_accel"], br["pitch_per_accel"], rtol=1e-9)
    squat = car.replace(kin2=pp.linear_kinematics(-0.3, 0.0))
    ds = ap.steady_pitch(squat, M_A2=1500.0)
    assert 0 > ds["beta_A"] > dr["beta_A"]
    assert ap.anti_dive(squat, 0.0, drive=True)["rear"] > 0.1
    # the drive pole uses the wheel-centre path, ignoring the wheel-body rotation
    assert ap.pitch_pole(squat, mode="drive")["t2"] == pytest.approx(-0.3)
