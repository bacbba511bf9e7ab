"""Parking on a 20 % grade (stick-slip brakes) and gradients through a lane change."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.core.errors import SimulationError
from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh
from vehdyn.models.vehicle.checks import check_travel_range
from vehdyn.road.analytic import InclinedPlane

MODEL = veh.MODEL
DATA = veh.load_vehicle("lfdm_sedan")


@pytest.mark.slow
def test_park_on_20_percent_grade_drifts_less_than_1_mm_in_60_s():
    p = veh.vehicle_params(DATA, road=InclinedPlane(z0=0.0, grade=0.2, cross_slope=0.0, mu=1.0))
    eq = veh.static_equilibrium(MODEL, p, inputs={"M_brake": 2000.0})
    # 1 ms steps: the drift is then the creep of the regularised tire, c_x x_e v_N / G
    # (~0.66 mm/min at v_N = 1 mm/s); at 2 ms and more the RK4 stages make the wheel spin
    # oscillate about zero by more than v_N / r and the rectified |Omega| in the transport
    # velocity creeps 7x (2 ms) to 85x (5 ms) faster (measured)
    run = jax.jit(make_simulator(MODEL, t_end=60.0, dt=1e-3, save_every=1000))
    tr = run(p, eq["x0"], veh.input_table(MODEL, [0.0, 100.0], M_brake=2000.0))
    assert int(tr.fail_step) < 0
    x = np.asarray(tr.y[:, MODEL.output_layout.index("x")])
    y = np.asarray(tr.y[:, MODEL.output_layout.index("y")])
    assert np.max(np.abs(x - x[0])) < 1e-3
    assert np.max(np.abs(y)) < 1e-6


def test_travel_out_of_range_names_the_corner():
    t = np.array([0.0, 0.1, 0.2])
    s = np.zeros((3, 4))
    s[2, 3] = 0.2
    with pytest.raises(SimulationError, match=r"corner rr: wheel travel 0.2 m .* t = 0.2 s"):
        check_travel_range(DATA, t, s)


# lane change: 0.5 s at 2 ms (250 RK4 steps; the tire and suspension modes, ~1-15 Hz, are
# resolved: the 2 ms run stays within 1e-4 of the 1 ms one in yaw rate and roll)
T_LC, DT = 0.5, 2e-3
LC = jax.jit(make_simulator(MODEL, t_end=T_LC, dt=DT, save_every=25))


def _cost(theta, eq):
    c_f, d_f, cs = theta
    fr = DATA.front
    fr = fr.replace(
        spring=fr.spring.replace(F_R=c_f),
        damper=fr.damper.replace(p1=d_f, p3=d_f),
        tire=fr.tire.replace(dF0y_N=cs),
    )  # validation is skipped for traced values
    d = DATA.replace(front=fr)
    p = veh.vehicle_params(d)
    t = np.linspace(0.0, T_LC, 11)
    src = veh.input_table(MODEL, t, delta_sw=15 * 0.03 * np.sin(2 * np.pi * t / T_LC))
    tr = LC(p, eq["x0"], src)
    yr = tr.y[:, MODEL.output_layout.index("yaw_rate")]
    roll = tr.y[:, MODEL.output_layout.index("roll")]
    return jnp.mean(yr**2) + 100.0 * jnp.mean(roll**2)


def _theta():
    return jnp.array(
        [float(DATA.front.spring.F_R), float(DATA.front.damper.p1), float(DATA.front.tire.dF0y_N)]
    )


def _check_against_fd(g, theta, eq, f):
    assert np.all(np.isfinite(g))
    assert np.all(g != 0.0)  # every parameter moves the cost
    for i in range(3):
        h = 1e-4 * float(theta[i])
        e = jnp.zeros(3).at[i].set(h)
        fd = (float(f(theta + e, eq)) - float(f(theta - e, eq))) / (2 * h)
        # central differences of a smooth cost: truncation ~(h/theta)^2 = 1e-8 relative,
        # round-off ~1e-16 |cost| / h; 1e-5 relative leaves room for both
        assert abs(g[i] - fd) <= 1e-5 * abs(fd) + 1e-14, (i, g[i], fd)


@pytest.mark.slow
def test_forward_gradient_of_lane_change_cost_matches_finite_differences():
    # forward mode (jax.jacfwd: three tangents carried through the step loop): for three
    # parameters it costs ~4 primal runs, stores no trajectory and compiles like the primal
    # loop with tangents; reverse mode gives the same numbers (test below) but its compile
    # (the transposed 250-step loop with the stored residuals) takes minutes
    eq = veh.static_equilibrium(MODEL, veh.vehicle_params(DATA), v=20.0)
    theta = _theta()

    def cost_and_cost(th, eq):
        c = _cost(th, eq)
        return c, c

    # one compiled function gives the gradient and (as aux) the cost for the differences
    grad_and_cost = jax.jit(jax.jacfwd(cost_and_cost, has_aux=True))
    g = np.asarray(grad_and_cost(theta, eq)[0])
    _check_against_fd(g, theta, eq, lambda th, eq: grad_and_cost(th, eq)[1])


# reverse mode through the same loop: its compile did not finish within 10 minutes on the loaded
# 2-core machine (4.8 GB of memory): outside make test (pytest -m manual)
@pytest.mark.manual
def test_grad_of_lane_change_cost_matches_finite_differences():
    eq = veh.static_equilibrium(MODEL, veh.vehicle_params(DATA), v=20.0)
    theta = _theta()
    _check_against_fd(np.asarray(jax.jit(jax.grad(_cost))(theta, eq)), theta, eq, jax.jit(_cost))
