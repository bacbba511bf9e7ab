"""Sect. 4.2.1: overturning limit of a truck axle; the printed truck example."""

import numpy as np
import pytest

from vehdyn import ParameterError
from vehdyn.analysis import overturning as ov
from vehdyn.core.units import G_NOTES

TRUCK = {"m": 13000.0, "c_R": 2 * 800000.0, "s": 2.0, "h1": 0.8, "h2": 1.0}  # twin tires per side


def test_truck_example_rigid_suspension():
    r = ov.overturning_limit(**TRUCK, c_W_star=np.inf)
    # notes: "a_y about 0.5 g"; one printed digit -> +-0.05
    assert float(r["ay_g"]) == pytest.approx(0.5, abs=0.05)
    assert float(r["alpha2"]) == 0.0  # the roll angle results solely from tire deflection


def test_truck_example_soft_suspension():
    rigid = ov.overturning_limit(**TRUCK, c_W_star=np.inf)
    r = ov.overturning_limit(**TRUCK, c_W_star=5.0)
    assert float(r["ay_g"]) == pytest.approx(0.45, abs=0.005)  # printed 0.45
    # "reaches already 90 % of the maximum" (0.45/0.5 with the printed, rounded maximum; with
    # the unrounded maximum 0.516 it is 87 %) -> within 4 points
    assert float(r["ay_g"] / rigid["ay_g"]) == pytest.approx(0.9, abs=0.04)
    # "turns over at a roll angle of about 10 deg" (9.3 deg)
    assert np.rad2deg(float(r["alpha"])) == pytest.approx(10.0, abs=1.0)


def test_notes_literal_formula_does_not_reproduce_the_example():
    # the printed (4.51) with 1/c_R* gives 0.41 g at c_W* = 5, not the printed 0.45 g
    lit = float(ov.overturning_limit_notes_literal(**TRUCK, c_W_star=5.0))
    assert lit == pytest.approx(0.408, abs=0.001)
    assert abs(lit - 0.45) > 0.03


def test_limit_is_where_inner_wheel_lifts():
    for cw in (1.5, 3.0, 5.0, 50.0):
        lim = ov.overturning_limit(**TRUCK, c_W_star=cw)
        r = ov.roll_angles(lim["ay_g"], **TRUCK, c_W_star=cw)
        # dF_z = m g / 2 (4.44): the inner tire carries nothing
        assert float(r["dF_z"]) == pytest.approx(TRUCK["m"] * G_NOTES / 2, rel=1e-12)
        assert float(r["alpha2"]) == pytest.approx(float(lim["alpha2"]), rel=1e-12)


def test_torque_balances_4_38_and_4_47():
    m, _c_R, s, h1, h2 = (TRUCK[k] for k in ("m", "c_R", "s", "h1", "h2"))
    cw = 4.0
    ay = 0.3
    r = ov.roll_angles(ay, **TRUCK, c_W_star=cw)
    a1, a2 = float(r["alpha1"]), float(r["alpha2"])
    mg = m * G_NOTES
    dF = 2 * float(r["dF_z"])  # F_zL - F_zR
    assert dF * s / 2 == pytest.approx(mg * ay * (h1 + h2) + mg * ((h1 + h2) * a1 + h2 * a2))
    assert cw * mg * h2 * a2 == pytest.approx(mg * ay * h2 + mg * h2 * (a1 + a2))


def test_limit_increases_with_roll_stiffness():
    cw = np.array([1.2, 2.0, 5.0, 20.0, 1e6])
    ay = np.asarray(ov.overturning_limit(**TRUCK, c_W_star=cw)["ay_g"])
    assert np.all(np.diff(ay) > 0)
    assert ay[-1] < TRUCK["s"] / 2 / (TRUCK["h1"] + TRUCK["h2"])  # below the rigid-vehicle value


def test_bad_input():
    with pytest.raises(ParameterError, match=r"c_W_star = 1 \[-\]: expected > 1"):
        ov.overturning_limit(**TRUCK, c_W_star=1.0)
    with pytest.raises(ParameterError, match=r"s = -2 \[m\]: expected > 0"):
        ov.overturning_limit(**{**TRUCK, "s": -2.0}, c_W_star=5.0)
