"""The powertrain, brake and controller blocks: feed-through declarations, composition with the
straight-line vehicle (launch and ABS stop through vehdyn.simulate)."""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import vehdyn
from vehdyn.control import blocks as cb
from vehdyn.control.esc import EscParams
from vehdyn.control.tcs import TcsParams
from vehdyn.control.wheel_abs import WheelAbsParams, wheel_abs_initial_state
from vehdyn.core.block import check_feedthrough, compose
from vehdyn.io.config import load_preset
from vehdyn.models import straight_line as sl
from vehdyn.powertrain import DrivelineParams
from vehdyn.powertrain import blocks as pb
from vehdyn.powertrain import driveline as dl
from vehdyn.powertrain.brakes import BrakeSystemParams

P_DL = load_preset(DrivelineParams, "driveline", "midsize_fwd")
P_BK = load_preset(BrakeSystemParams, "brakes", "midsize")
P_ABS = load_preset(WheelAbsParams, "wheel_abs", "midsize")
P_TCS = load_preset(TcsParams, "tcs", "midsize_fwd")
P_ESC = load_preset(EscParams, "esc", "midsize")
P_CAR = load_preset(sl.StraightLineParams, "straight_line", "midsize")


def _point(block, rng):
    return rng.normal(size=len(block.states)) * 0.3 + 1.0, rng.normal(size=len(block.inputs))


@pytest.mark.parametrize(
    ("block", "p"),
    [
        (pb.DRIVELINE, P_DL),
        (pb.BRAKES, P_BK),
        (cb.WHEEL_ABS, P_ABS),
        (cb.TCS, P_TCS),
        (cb.ESC, P_ESC),
        (sl.STRAIGHT_LINE, P_CAR),
    ],
    ids=lambda b: getattr(b, "name", ""),
)
def test_feedthrough_declarations_hold(block, p):
    x, u = _point(block, np.random.default_rng(1))
    if block is pb.DRIVELINE:
        x[block.states.slice("gear")] = 2.0
        x[block.states.slice("omega_e")] = 200.0
        u[block.inputs.slice("throttle")] = 0.5
    # check_feedthrough differentiates op by op (eagerly); the same check on a jitted block
    # (identical outputs, compiled once) keeps the test fast
    fast = dataclasses.replace(block, output_fn=_jitted(block), vector_io=True)
    check_feedthrough(fast, 0.0, x, u, p)


def _jitted(block):
    f = jax.jit(lambda t, x, u, p: block.outputs.unpack(block.flat_outputs(t, x, u, p))._asdict())
    return lambda t, x, u, p: f(t, x, u, p)


CAR = compose(
    "straight_line_chassis",
    blocks={
        "vehicle": sl.STRAIGHT_LINE,
        "driveline": pb.DRIVELINE,
        "brakes": pb.BRAKES,
        "abs": cb.WHEEL_ABS,
        "tcs": cb.TCS,
    },
    connections=cb.chassis_connections(esc=None),
    description="straight-line car with driveline, brakes, ABS and TCS (tests, benchmarks)",
)


def _params(**over):
    return CAR.params_type(
        vehicle=over.get("vehicle", P_CAR), driveline=P_DL, brakes=P_BK,
        abs=over.get("abs", P_ABS), tcs=P_TCS,
    )  # fmt: skip


def _x0(v0):
    return CAR.join_states({
        "vehicle": sl.initial_state(P_CAR, v0),
        "driveline": dl.driveline_initial_state(
            P_DL, omega_c=v0 / 0.3, gear=1.0,
            ),
        "brakes": {"p_mc": 0.0},
        "abs": wheel_abs_initial_state(P_ABS, v0),
        "tcs": {"s_f": jnp.zeros(4), "r": 0.0},
    })  # fmt: skip


def test_composition_inputs_are_the_driver_signals():
    assert set(CAR.inputs.names) == {
        "driveline.throttle", "driveline.clutch", "driveline.gear_cmd", "driveline.xi_cmd",
        "brakes.F_pedal", "brakes.park",
        # the rig has no road-wheel angles and no ESC: the ABS's inputs for them stay open (zero)
        "abs.steer", "abs.M_esc",
    }  # fmt: skip


def test_launch_and_stop_through_simulate():
    # full throttle for 6 s, then a 500 N panic stop: one run through the composition
    def inputs(t):
        vals = {
            "driveline.throttle": jnp.where(t < 6.0, 1.0, 0.0),
            "brakes.F_pedal": 500.0 * jnp.clip((t - 6.0) / 0.1, 0.0, 1.0),
        }
        return jnp.stack([vals.get(n, 0.0 * t) for n in CAR.inputs.flat_names])

    res = vehdyn.simulate(CAR, _params(), _x0(0.0), inputs, t_end=12.0, dt=1e-3,
                          save_every=10)  # fmt: skip
    v = np.asarray(res["vehicle.v_x"])
    t = np.asarray(res.t)
    assert res.success
    assert v[np.argmax(t >= 6.0)] > 20.0  # > 72 km/h after 6 s (TCS on at the launch)
    assert np.asarray(res["driveline.gear"])[np.argmax(t >= 6.0)] >= 2.0
    assert v[-1] < 0.05  # stopped
    om = np.asarray(res["vehicle.omega"])
    fast = v > float(P_ABS.law.v_min)
    assert not np.any((om * 0.3 < 0.05 * v[:, None])[fast & (t > 6.0)])  # ABS: no lock
