"""Sect. 4.1.2-4.1.3: Ackermann geometry, steering error of a trapezoid, space requirement."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import ParameterError
from vehdyn.analysis import ackermann as ak
from vehdyn.io.config import load_preset


def test_ackermann_angles_share_one_turning_centre():
    a, b = 2.5, 1.5
    d2 = np.deg2rad(np.linspace(1.0, 40.0, 20))
    d1 = np.asarray(ak.ackermann_outer_angle(d2, a, b))
    R = np.asarray(ak.turn_radius(d2, a))
    np.testing.assert_allclose(np.tan(d1), a / (R + b), rtol=1e-13)  # (4.3)
    assert np.all(d1 < d2)  # the outer wheel steers less


def test_ackermann_is_odd():
    a, b = 2.5, 1.5
    d = np.deg2rad(np.array([-30.0, -5.0, 5.0, 30.0]))
    out = np.asarray(ak.ackermann_outer_angle(d, a, b))
    np.testing.assert_allclose(out, -out[::-1], atol=1e-15)


def test_trapezoid_characteristic():
    s, l_arm, a = 1.4, 0.15, 2.6
    lam = np.arctan(s / (2 * a))
    # straight ahead maps to straight ahead, and small angles are Ackermann to first order
    assert float(ak.trapezoid_outer_angle(0.0, s, l_arm, lam)) == pytest.approx(0.0, abs=1e-14)

    def err(d2):
        return float(ak.steering_error(d2, ak.trapezoid_outer_angle(d2, s, l_arm, lam), a, s))

    # both characteristics start with slope 1, so the error is O(delta2^2): halving the angle
    # quarters it (5 % allows for the cubic term at 1 deg)
    d2 = np.deg2rad(1.0)
    assert err(d2) / err(d2 / 2) == pytest.approx(4.0, rel=0.05)
    # a parallel linkage (lam = 0) gives equal angles, i.e. error = delta2 - delta1^A > 0 ... < 0
    d2 = np.deg2rad(20.0)
    par = float(ak.trapezoid_outer_angle(d2, s, l_arm, 0.0))
    assert par == pytest.approx(d2, rel=1e-12)
    # the tie rod keeps its length (the constraint the characteristic solves)
    d1 = float(ak.trapezoid_outer_angle(d2, s, l_arm, lam))

    def rot(v, t):
        return np.array([v[0] * np.cos(t) - v[1] * np.sin(t), v[0] * np.sin(t) + v[1] * np.cos(t)])

    P = np.array([0.0, s / 2]) + rot(np.array([-l_arm * np.cos(lam), -l_arm * np.sin(lam)]), d2)
    Q = np.array([0.0, -s / 2]) + rot(np.array([-l_arm * np.cos(lam), l_arm * np.sin(lam)]), d1)
    assert np.linalg.norm(P - Q) == pytest.approx(s - 2 * l_arm * np.sin(lam), rel=1e-12)


def test_space_requirement_formula_and_notes_statement():
    o = ak.VehicleOutline(a=2.5, b=1.8, f=1.0)
    assert float(ak.space_requirement(5.0, o)) == pytest.approx(np.hypot(6.8, 3.5) - 5.0)
    car = load_preset(ak.VehicleOutline, "vehicle_outline", "passenger_car")
    bus = load_preset(ak.VehicleOutline, "vehicle_outline", "bus")
    # "at R_min = 5 m a bus requires 2.5 times its width, a passenger car only 1.5 times";
    # the notes give one significant figure beyond the point, hence +-0.05
    assert float(ak.space_requirement(5.0, bus) / bus.b) == pytest.approx(2.5, abs=0.05)
    assert float(ak.space_requirement(5.0, car) / car.b) == pytest.approx(1.5, abs=0.05)


@settings(max_examples=30, deadline=None)
@given(R=st.floats(0.0, 100.0), a=st.floats(1.0, 8.0), b=st.floats(1.0, 3.0), f=st.floats(0.0, 3.0))
def test_space_requirement_bounds(R, a, b, f):
    dR = float(ak.space_requirement(R, ak.VehicleOutline(a=a, b=b, f=f)))
    # never less than the width, never more than width + wheelbase + overhang
    assert b - 1e-12 <= dR <= b + a + f + 1e-12


def test_ackermann_sideslip():
    assert float(ak.ackermann_sideslip(0.1, 1.2, 1.3)) == pytest.approx(
        np.arctan(1.3 / 2.5 * np.tan(0.1))
    )


def test_bad_input():
    with pytest.raises(ParameterError, match=r"turn_radius: a = -2.5 \[m\]: expected > 0"):
        ak.turn_radius(0.1, -2.5)
    with pytest.raises(ParameterError, match=r"turn_radius: delta2 = 0 \[rad\]: expected != 0"):
        ak.turn_radius(0.0, 2.5)
    with pytest.raises(ParameterError, match=r"VehicleOutline.b = 0 \[m\]: expected > 0"):
        ak.VehicleOutline(a=2.5, b=0.0, f=1.0)
