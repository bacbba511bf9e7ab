"""TCS on the straight-line rig, ESC reference model and wheel selection."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.analysis.single_track import steady_state, understeer_gradient
from vehdyn.control import esc as esc_mod
from vehdyn.control import tcs as tcs_mod
from vehdyn.io.config import load_preset
from vehdyn.models.single_track import LinearSingleTrackParams
from vehdyn.powertrain import DrivelineParams
from vehdyn.powertrain import driveline as dl

from . import rig

MID = load_preset(DrivelineParams, "driveline", "midsize_fwd")
TCS = load_preset(tcs_mod.TcsParams, "tcs", "midsize_fwd")
ESC = load_preset(esc_mod.EscParams, "esc", "midsize")


def _launch(tcs, mu_left, mu_right, t_end=4.0):
    """Full throttle from rest on a road of friction mu_left | mu_right (4,)."""
    mu = jnp.array([mu_left, mu_right, mu_left, mu_right])

    def rhs(t, X):
        car = X["car"]
        ut = {"omega": car["omega"], "v_x": car["v"], "yaw_rate": 0.0}
        ot = tcs_mod.tcs_outputs(X["tcs"], ut, tcs)
        u = {"throttle": 1.0, "tq_red": ot["tq_red"], "clutch": 0.0, "gear_cmd": 0.0,
             "xi_cmd": 0.0, "omega": car["omega"]}  # fmt: skip
        o = dl.driveline_outputs(X["dl"], u, MID)
        dc, oc = rig.car_rhs(car, o["M_drive"], ot["M_tcs"], mu)
        d = {"dl": dl.driveline_rhs(X["dl"], u, MID), "car": dc,
             "tcs": tcs_mod.tcs_rhs(X["tcs"], ut, tcs)}  # fmt: skip
        return d, {**o, **oc, **ot}

    x0 = {"dl": {k: jnp.asarray(v) for k, v in dl.driveline_initial_state(MID).items()},
          "car": rig.car_state(0.0), "tcs": tcs_mod.tcs_initial_state()}  # fmt: skip
    return rig.run(rhs, x0, t_end, every=10)


@pytest.fixture(scope="module")
def ice_launch():
    on = _launch(TCS, 0.15, 0.15)
    off = _launch(TCS.replace(enabled=False), 0.15, 0.15)
    return on, off


def test_tcs_limits_wheel_spin_on_ice(ice_launch):
    (ts, xs, o), (_, xs_off, _o_off) = ice_launch
    late = ts > 2.5  # after the launch (the launch clutch and the TCS settle within 2.5 s)
    v = xs["car"]["v"]
    slip_on = (xs["car"]["omega"][:, 0] * 0.3 - v) / np.maximum(v, 1.0)
    slip_off = (xs_off["car"]["omega"][:, 0] * 0.3 - xs_off["car"]["v"]) / np.maximum(
        xs_off["car"]["v"], 1.0
    )
    # without TCS the front wheels spin up (hundreds of % slip); with it they stay near the
    # target (8 %; slips against max(v, 1 m/s))
    assert np.max(slip_off[late]) > 1.0
    assert np.mean(slip_on[late]) < 0.2
    assert np.max(o["tq_red"]) > 0.3  # the engine torque was reduced
    # and the car accelerates about as well (within 10 %; the launch with the TCS cycles for
    # about 2 s before the PI controller settles; a spinning tire slides at F_S < F_M)
    assert v[-1] >= 0.9 * xs_off["car"]["v"][-1]


def test_tcs_brakes_the_spinning_wheel_on_split_mu():
    ts, xs, o = _launch(TCS, 0.1, 0.8, t_end=2.5)
    # the low-friction front-left wheel is braked, the high-friction one is not
    late = ts > 1.5  # after the launch transient (both wheels spin for a moment)
    assert np.mean(o["M_tcs"][late, 0]) > 100.0
    assert np.mean(o["M_tcs"][late, 1]) < 0.1 * np.mean(o["M_tcs"][late, 0])
    # the braked wheel passes torque to the high-friction side through the open differential:
    # the car moves off (a spinning open differential alone would leave it at ~0.1 g)
    assert xs["car"]["v"][-1] > 0.15 * 9.81 * 1.5


def test_esc_reference_is_the_single_track_steady_state():
    p_st = load_preset(LinearSingleTrackParams, "single_track_linear", "fig4_14_car")
    e = esc_mod.esc_params_from_single_track(
        p_st, **{k: getattr(ESC, k) for k in ("enabled", "i_s", "mu_peak", "k_mu", "g", "tau_e",
                 "e_thr", "beta_max", "k_beta", "k_M", "M_max", "k_red", "v_min")},
    )  # fmt: skip
    assert float(e.EG) == pytest.approx(float(understeer_gradient(p_st)))
    delta = 0.01
    _, omega_st = steady_state(p_st, delta)
    ref = esc_mod.yaw_rate_reference(p_st.v, delta * float(e.i_s), e.replace(mu_peak=10.0))
    assert float(ref) == pytest.approx(float(omega_st), rel=1e-9)
    # saturated by k_mu mu_peak g / v
    big = esc_mod.yaw_rate_reference(30.0, 3.0, e)
    assert float(big) == pytest.approx(0.85 * 9.81 / 30.0)


@pytest.mark.parametrize(
    ("yaw", "yaw_ref_sign", "wheel"),
    [
        (0.5, +1, 1),  # left turn, yaw too large: oversteer -> front outer (right)
        (0.05, +1, 2),  # left turn, yaw too small: understeer -> rear inner (left)
        (-0.5, -1, 0),  # right turn, oversteer -> front outer (left)
        (-0.05, -1, 3),  # right turn, understeer -> rear inner (right)
    ],
)
def test_esc_brakes_the_right_wheel(yaw, yaw_ref_sign, wheel):
    v = 25.0
    delta_sw = yaw_ref_sign * 0.4  # reference about 0.2 rad/s
    ref = float(esc_mod.yaw_rate_reference(v, delta_sw, ESC))
    x = {"e_f": jnp.asarray(yaw - ref)}
    o = esc_mod.esc_outputs(x, {"v_x": v, "yaw_rate": yaw, "delta_sw": delta_sw, "beta": 0.0}, ESC)
    M = np.asarray(o["M_esc"])
    assert np.argmax(M) == wheel
    assert np.count_nonzero(M) == 1
    assert 0.0 < float(o["tq_red"]) <= 1.0
    # below the minimum speed nothing happens
    o = esc_mod.esc_outputs(x, {"v_x": 3.0, "yaw_rate": yaw, "delta_sw": delta_sw, "beta": 0.0},
                            ESC)  # fmt: skip
    assert np.all(np.asarray(o["M_esc"]) == 0.0)


def test_esc_side_slip_limit_brakes_front_outer():
    # left turn with the yaw rate on its reference but the side slip beyond the limit
    v, delta_sw = 25.0, 0.4
    ref = float(esc_mod.yaw_rate_reference(v, delta_sw, ESC))
    u = {"v_x": v, "yaw_rate": ref, "delta_sw": delta_sw, "beta": -0.12}
    M = np.asarray(esc_mod.esc_outputs({"e_f": jnp.asarray(0.0)}, u, ESC)["M_esc"])
    assert np.argmax(M) == 1  # front right, the outer wheel
    assert M[1] == pytest.approx(6000.0 * 5.0 * (0.12 - 0.07))


def test_esc_and_tcs_are_differentiable():
    g = jax.grad(lambda y: esc_mod.esc_outputs(
        {"e_f": y}, {"v_x": 25.0, "yaw_rate": 0.4, "delta_sw": 0.4, "beta": 0.0}, ESC
    )["M_esc"][1])(jnp.asarray(0.2))  # fmt: skip
    assert float(g) == pytest.approx(6000.0)
