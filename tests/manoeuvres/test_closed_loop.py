"""Closed loop: driver blocks with the planar test vehicle (compositions of the block API).

Validation of the issue: the driver follows a circle with < 5 cm error in steady state; the
understeer gradient from ISO 4138 (both methods) agrees with Eqs. (4.122)/(4.123) within 5 %;
ISO 3888-2: the highest passing speed by batched bisection, consistent with single runs.
"""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn.analysis import single_track as st
from vehdyn.control.driver import constant_speed
from vehdyn.control.driver_blocks import LATERAL_DRIVER, LONGITUDINAL_DRIVER
from vehdyn.core.block import check_feedthrough
from vehdyn.manoeuvres import iso3888, iso4138
from vehdyn.manoeuvres.closed_loop import closed_loop, lateral_driver_for, speed_driver_for
from vehdyn.manoeuvres.vehicle import get_vehicle
from vehdyn.models import planar_single_track as pst
from vehdyn.road.paths import circle


@pytest.fixture(scope="module")
def veh():
    return get_vehicle("midsize_planar")


@pytest.fixture(scope="module")
def radius_run(veh):
    return iso4138.constant_radius(veh)


def test_feedthrough_declarations(veh) -> None:
    lat = lateral_driver_for(veh, circle(50.0))
    lon = speed_driver_for(veh, constant_speed(20.0))
    check_feedthrough(
        LATERAL_DRIVER,
        0.0,
        np.array([3.0, 0.0, 0.01, 0.02]),
        np.array([1.0, 0.5, 0.05, 20.0, 0.01]),
        lat,
    )
    check_feedthrough(LONGITUDINAL_DRIVER, 0.0, np.array([0.1, 300.0]), np.array([19.0]), lon)
    x = veh.model.state_vector({"x_E": 0, "y_E": 0, "yaw": 0.1, "u_x": 20, "u_y": 0.3, "r": 0.1})
    check_feedthrough(veh.block, 0.0, x, np.array([0.3, 500.0, 100.0]), veh.params)


def test_circle_following_under_5cm(radius_run) -> None:
    # steady state on the circle in the linear range (the speed rises only 0.4 m/s^2)
    ch = radius_run.runs["constant_radius"]
    steady = (ch["t"] > 15.0) & (np.abs(ch["a_y"]) < 3.0)
    assert steady.sum() > 100
    assert np.max(np.abs(ch["e_lat"][steady])) < 0.05


def test_understeer_gradient_vs_4_122(veh, radius_run) -> None:
    EG = float(st.understeer_gradient(pst.linear_equivalent(veh.params, 20.0)))  # (4.123)
    # 5 %: the bound; the tanh axle law makes the planar model 2-3 % more understeering
    # in 0.5 ... 2 m/s^2
    assert radius_run.metrics["understeer_gradient"] == pytest.approx(EG, rel=0.05)
    assert radius_run.metrics["characteristic_speed"] == pytest.approx(
        float(st.characteristic_speed(pst.linear_equivalent(veh.params, 20.0))), rel=0.05
    )
    assert radius_run.metrics["limit_reached"]
    assert 0.75 * 9.81 < radius_run.metrics["a_y_max"] <= 1.0 * 9.81  # mu = 1
    r2 = iso4138.constant_speed(veh, t_end=30.0)
    assert r2.metrics["understeer_gradient"] == pytest.approx(EG, rel=0.05)


def test_iso3888_2_highest_speed_batched(veh) -> None:
    # from 40 km/h: below it the line (built for a body yawing with it) does not allow for the
    # car's kinematic side slip a2 kappa, which turns the rear 0.1 m out (measured: 30 km/h fails)
    r = iso3888.highest_passing_speed(veh, part=2, v_min=40 / 3.6, v_max=70 / 3.6, n=16, rounds=1)
    rows = r.table
    assert len(rows) == 16
    v_pass, v_fail = r.metrics["v_pass"], r.metrics["v_fail"]
    assert v_pass is not None
    assert v_fail is not None
    # the anticipating driver on the minimum-curvature line: passes up to 54 km/h (measured;
    # the pure pursuit on cosine transitions passed 49.9 km/h), the line needs 6.7 m/s^2 at
    # 60 km/h and the driver's error outgrows the 0.1 m margin above 55 km/h
    assert 52 / 3.6 <= v_pass < 60 / 3.6
    by_v = {round(x["v_set"], 9): x for x in rows}
    assert by_v[round(v_pass, 9)]["passed"]
    assert not by_v[round(v_fail, 9)]["passed"]
    assert all(x["passed"] for x in rows if x["v_set"] <= v_pass)  # monotone below the limit
    assert all(x["completed"] for x in rows)
    for x in rows:
        assert x["v_entry"] == pytest.approx(x["v_set"], rel=0.01)  # speed held to the entry
        assert x["v_exit"] < x["v_entry"]  # throttle released at the entry (coasting)


def test_composition_is_cached(veh) -> None:
    assert closed_loop(veh).model is closed_loop(veh).model
