"""Steering systems: rack and pinion on the built-in axles, steering trapezoid, Ackermann."""

from __future__ import annotations

import jax
import numpy as np
import pytest

from tests.kinematics.conftest import TRAVEL, builtin
from vehdyn.kinematics import (
    LeverArmParams,
    RackPinionParams,
    TrapezoidParams,
    lever_arm_steering,
    rack_and_pinion,
    trapezoid_steering,
)
from vehdyn.kinematics.geometry import ackermann_outer_angle
from vehdyn.kinematics.steering import lever_arm_angles


@pytest.fixture(scope="module")
def rack():
    p = RackPinionParams(rack_gain=0.008, rack_stroke=0.07, wheelbase=2.8)
    return rack_and_pinion(builtin("midsize_front_double_wishbone"), p, n=TRAVEL.size)


def test_rack_steering_is_mirror_symmetric(rack) -> None:
    # the right wheel at rack +u is the mirror image of the left wheel at rack -u
    np.testing.assert_allclose(rack.delta_right, -rack.delta_left[::-1], atol=1e-12)
    i0 = TRAVEL.size // 2
    assert rack.delta_left[i0] == pytest.approx(0.0, abs=1e-15)
    assert rack.ackermann_deviation[i0] == pytest.approx(0.0, abs=1e-15)
    # δ_L > 0 steers left; the left wheel is then the inner (larger) one
    left = rack.delta_L > 0
    assert np.all(rack.delta_left[left] + rack.delta_right[left] > 0)
    assert np.all(rack.delta_inner[left] >= rack.delta_outer[left])
    # overall steering ratio of a passenger car: 12 ... 20
    assert 12.0 < rack.ratio[i0] < 20.0
    assert rack.track == pytest.approx(2 * 0.7827, abs=2e-3)


def test_ackermann_reference(rack) -> None:
    """Δδ1 = δ1^a − δ1^A with δ1^A from (4.4) of the actual inner angle."""
    exp = rack.delta_outer - ackermann_outer_angle(rack.delta_inner, 2.8, rack.track)
    np.testing.assert_allclose(rack.ackermann_deviation, exp, atol=1e-15)


def _trapezoid(arm_angle: float) -> TrapezoidParams:
    return TrapezoidParams(
        kingpin_track=1.7,
        arm_length=0.25,
        arm_angle=arm_angle,
        wheelbase=4.0,
        track=1.7,  # Ackermann reference with the kingpin track (planar linkage)
        steering_ratio=20.0,
    )


def test_parallel_arms_steer_equally() -> None:
    """Arms parallel to x (a parallelogram): both wheels turn by the same angle."""
    res = trapezoid_steering(_trapezoid(0.0), np.radians(40.0), n=TRAVEL.size)
    np.testing.assert_allclose(res.delta_right, res.delta_left, atol=1e-12)


def test_trapezoid_symmetry_and_ackermann_rule() -> None:
    """Arms aimed at the rear-axle centre (tan λ = k / 2a, Jeantaud's rule): closer to Ackermann
    than parallel steering; (δ1, δ2) -> (-δ2, -δ1) maps solutions to solutions."""
    lam = np.arctan(0.85 / 4.0)
    res = trapezoid_steering(_trapezoid(lam), np.radians(40.0), n=TRAVEL.size)
    i0 = TRAVEL.size // 2
    assert res.delta_right[i0] == pytest.approx(0.0, abs=1e-14)
    # symmetric linkage: the curve δ_right(δ_left) is its own reflection
    inside = np.abs(res.delta_right) < np.radians(35.0)  # reflected points inside the grid
    rev = np.interp(-res.delta_right[inside], res.delta_left, res.delta_right)
    # linear interpolation on a 2.5-deg grid: error ~ h^2 |f''| / 8 < 1e-3 rad
    np.testing.assert_allclose(rev, -res.delta_left[inside], atol=1e-3)
    par = trapezoid_steering(_trapezoid(0.0), np.radians(40.0), n=TRAVEL.size)
    k = i0 + 4  # 10 deg to the left
    # Jeantaud's rule is exact only for arms short compared with the kingpin track (here
    # l/k = 0.15): the planar linkage halves the deviation of parallel steering at 10 deg
    # (0.30 vs 0.68 deg with these dimensions), it does not remove it
    assert 0.0 < res.ackermann_deviation[k] < 0.5 * par.ackermann_deviation[k]


def test_trapezoid_validation() -> None:
    from vehdyn.core.errors import ParameterError

    with pytest.raises(ParameterError, match=r"TrapezoidParams\.arm_length"):
        TrapezoidParams(
            kingpin_track=0.4,
            arm_length=0.5,
            arm_angle=0.7,
            wheelbase=4.0,
            track=1.9,
            steering_ratio=20.0,
        )


def _lever() -> LeverArmParams:
    return LeverArmParams(
        kingpin_track=1.8,
        arm_length=0.25,
        arm_angle=np.arctan(0.9 / 4.5),
        lever_x=-0.25,
        lever_y=0.45,
        lever_length=0.25,
        lever_angle=0.0,
        steering_ratio=20.0,
        wheelbase=4.5,
        track=1.8,
    )


def test_lever_arm_steering_symmetry_and_transmission() -> None:
    """Mirror symmetry, and the small-angle transmission of the drag-link four-bar:
    c·(dA/dδ) dδ = c·(dG/dδ_G) dδ_G with c the drag-link vector (virtual power of the link)."""
    p = _lever()
    res = lever_arm_steering(p, np.radians(40.0), n=TRAVEL.size)
    np.testing.assert_allclose(res.delta_right, -res.delta_left[::-1], atol=1e-12)
    k, arm, lam = 1.8, 0.25, float(p.arm_angle)
    a = np.array([-arm * np.cos(lam), 0.5 * k - arm * np.sin(lam)])
    g = np.array([-0.25 - 0.25, 0.45])
    c = a - g
    da = np.array([arm * np.sin(lam), -arm * np.cos(lam)])  # d(arm end)/dδ, left side
    dg = np.array([0.0, -0.25])  # d(lever end)/dδ_G
    expected = np.dot(c, dg) / np.dot(c, da)
    got = float(jax.jit(jax.jacfwd(lambda d: lever_arm_angles(p, d)[0]))(0.0))
    assert got == pytest.approx(expected, rel=1e-10)
