"""Sect. 4.2.4-4.2.5: cornering resistance and drive force; wheel loads."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import ParameterError
from vehdyn.analysis import cornering as co
from vehdyn.analysis.ackermann import ackermann_sideslip
from vehdyn.core.units import G_NOTES

CAR = {"a1": 1.2, "a2": 1.3, "m": 1200.0, "v": 20.0, "R": 80.0}


@settings(max_examples=40, deadline=None)
@given(
    beta=st.floats(-0.1, 0.1),
    delta=st.floats(-0.3, 0.3),
    k=st.floats(0.0, 1.0),
)
def test_forces_satisfy_4_64_to_4_66(beta, delta, k):
    f = {n: float(x) for n, x in co.cornering_forces(beta, delta, k=k, **CAR).items()}
    m, v, R, a1, a2 = CAR["m"], CAR["v"], CAR["R"], CAR["a1"], CAR["a2"]
    sd, cd = np.sin(delta), np.cos(delta)
    scale = m * v**2 / R
    # relative to the centrifugal force (rounding of the closed form)
    assert f["F_x1"] * cd - f["F_y1"] * sd + f["F_x2"] == pytest.approx(
        -scale * np.sin(beta), abs=1e-10 * scale
    )
    assert f["F_x1"] * sd + f["F_y1"] * cd + f["F_y2"] == pytest.approx(
        scale * np.cos(beta), abs=1e-10 * scale
    )
    assert a1 * (f["F_x1"] * sd + f["F_y1"] * cd) - a2 * f["F_y2"] == pytest.approx(
        0.0, abs=1e-10 * scale
    )


@pytest.mark.parametrize("k", [0.0, 0.5, 1.0], ids=["RWD", "AWD", "FWD"])
def test_drive_force_vanishes_at_ackermann_sideslip(k):
    delta = 0.05
    beta = float(ackermann_sideslip(delta, CAR["a1"], CAR["a2"]))  # (4.70)
    assert float(co.drive_force(beta, delta, k=k, **CAR)) == pytest.approx(0.0, abs=1e-9)
    # a smaller side-slip angle (real driving) needs a positive drive force
    assert float(co.drive_force(0.5 * beta, delta, k=k, **CAR)) > 0.0


def test_front_drive_needs_less_drive_force_than_rear_drive():
    # with delta > 0 the front drive force helps turning: F_D(FWD) < F_D(AWD) < F_D(RWD)
    F = [float(co.drive_force(0.0, 0.05, k=k, **CAR)) for k in (0.0, 0.5, 1.0)]
    assert F[0] > F[1] > F[2] > 0.0


WL = {
    "m": 1400.0,
    "a1": 1.1,
    "a2": 1.5,
    "h": 0.55,
    "s1": 1.5,
    "s2": 1.45,
    "h_R1": 0.05,
    "h_R2": 0.15,
}


@pytest.mark.parametrize("rigid", [True, False])
def test_wheel_loads_balance(rigid):
    ay = 6.0
    w = {
        n: float(x) for n, x in co.wheel_loads(ay, **WL, c_W1=60e3, c_W2=30e3, rigid=rigid).items()
    }
    total = w["F_z1L"] + w["F_z1R"] + w["F_z2L"] + w["F_z2R"]
    assert total == pytest.approx(WL["m"] * G_NOTES)
    # roll moment balance about the ground: sum dF_i s_i = m a_y h
    assert w["dF_z1"] * WL["s1"] + w["dF_z2"] * WL["s2"] == pytest.approx(WL["m"] * ay * WL["h"])


def test_roll_stiffness_moves_load_transfer_on_a_rigid_chassis():
    stiff_front = co.wheel_loads(6.0, **WL, c_W1=80e3, c_W2=20e3)
    stiff_rear = co.wheel_loads(6.0, **WL, c_W1=20e3, c_W2=80e3)
    assert float(stiff_front["dF_z1"]) > float(stiff_rear["dF_z1"])
    flexible = [co.wheel_loads(6.0, **WL, c_W1=c, c_W2=30e3, rigid=False) for c in (20e3, 80e3)]
    assert float(flexible[0]["dF_z1"]) == pytest.approx(float(flexible[1]["dF_z1"]))


def test_bad_input():
    with pytest.raises(ParameterError, match=r"drive_force: k = 1.5 \[-\]: expected <= 1"):
        co.drive_force(0.0, 0.05, k=1.5, **CAR)
    with pytest.raises(ParameterError, match=r"drive_force: R = 0 \[m\]: expected != 0"):
        co.drive_force(0.0, 0.05, k=0.0, **{**CAR, "R": 0.0})


def test_steady_drive_force_of_the_single_track_model():
    from vehdyn import vary
    from vehdyn.models.single_track import LinearSingleTrackParams

    p = LinearSingleTrackParams(m=700.0, Theta=1000.0, a1=1.2, a2=1.3, c_S1=8e4, c_S2=1.1e5, v=10.0)
    d0 = 0.025
    out = co.steady_drive_force(vary(p, v=np.array([0.05, 5.0, 15.0, 30.0])), d0, 0.0)
    rel = np.asarray(out["F_D_rel"])
    # v -> 0: the linear kinematic beta = a2/L delta0 differs from (4.70) only by O(delta^3)
    assert abs(rel[0]) < d0**3
    # small angles: F_D/(m v^2/R) = a2/L delta0 - beta_st, positive and growing with speed
    np.testing.assert_allclose(rel, 1.3 / 2.5 * d0 - np.asarray(out["beta"]), atol=d0**3)
    assert np.all(np.diff(rel) > 0)
    with pytest.raises(ParameterError, match=r"steady_drive_force: v = -10 \[m/s\]: expected > 0"):
        co.steady_drive_force(p.replace(v=-10.0), d0, 0.0)
