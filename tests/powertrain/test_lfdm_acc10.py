"""The peer's acc10 driver input (shared/reference/lfdm_sedan.md) with the lfdm_sedan
driveline on the straight-line rig: 0-100 km/h time, shift times, distance after 10 s."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import vehdyn
from vehdyn.control import blocks as cb
from vehdyn.core.block import compose
from vehdyn.io.config import load_preset
from vehdyn.models import straight_line as sl
from vehdyn.powertrain import DrivelineParams
from vehdyn.powertrain import blocks as pb
from vehdyn.powertrain import driveline as dl
from vehdyn.powertrain.brakes import BrakeSystemParams

ACC10_T = np.array([0.0, 1.0, 1.5, 7.5, 8.5, 10.0])
ACC10_THROTTLE = np.array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0])

RIG = compose(
    "straight_line_powertrain",
    blocks={"vehicle": sl.STRAIGHT_LINE, "driveline": pb.DRIVELINE, "brakes": pb.BRAKES},
    connections=cb.chassis_connections(abs_=None, tcs=None, esc=None),
    description="straight-line car with driveline and brakes",
)


def acc10_metrics(res):
    """0-100 km/h time (from the throttle tip-in at 1.0 s and absolute), upshift times (gear
    state leaving each integer), distance after 10 s."""
    t = np.asarray(res.t)
    v = np.asarray(res["vehicle.v_x"])
    x = np.asarray(res["vehicle.x"])
    g = np.asarray(res["driveline.gear"])
    k = np.argmax(v >= 100 / 3.6)
    shifts = [float(t[np.argmax(g > n + 0.05)]) for n in range(1, int(np.floor(g.max() + 0.5)))]
    return {
        "t_100": float(t[k]) if v.max() >= 100 / 3.6 else float("nan"),
        "t_0_100": float(t[k] - 1.0) if v.max() >= 100 / 3.6 else float("nan"),
        "shifts": shifts,
        "x_10": float(x[-1] - x[0]),
        "v_10": float(v[-1]),
        "v_max": float(v.max()),
    }


def run_acc10():
    """The acc10 run on the rig: ``(result, metrics)``."""
    p_dl = load_preset(DrivelineParams, "driveline", "lfdm_sedan")
    p_car = load_preset(sl.StraightLineParams, "straight_line", "lfdm_sedan")
    p = RIG.params_type(vehicle=p_car, driveline=p_dl,
                        brakes=load_preset(BrakeSystemParams, "brakes", "midsize"))  # fmt: skip
    x0 = RIG.join_states({"vehicle": sl.initial_state(p_car, 0.0),
                          "driveline": dl.driveline_initial_state(p_dl),
                          "brakes": {"p_mc": 0.0}})  # fmt: skip
    names = RIG.inputs.flat_names

    def inputs(t):
        thr = jnp.interp(t, jnp.asarray(ACC10_T), jnp.asarray(ACC10_THROTTLE))
        vals = {"driveline.throttle": thr}
        return jnp.stack([vals.get(n, 0.0 * t) for n in names])

    res = vehdyn.simulate(RIG, p, x0, inputs, t_end=10.0, dt=1e-3, save_every=5)
    return res, acc10_metrics(res)


@pytest.fixture(scope="module")
def acc10():
    return run_acc10()


def test_acc10_runs_end_to_end(acc10):
    res, m = acc10
    assert res.success
    # 198 kW, 1889 kg, 4WD: 0-100 km/h in 5..8 s from the tip-in (the rig: no load transfer,
    # no aerodynamics, as LFDM; launch clutch and 0.2 s shifts, which LFDM does not have)
    assert 5.0 < m["t_0_100"] < 8.0
    # upshifts at 4500 rpm, in order; 1 -> 2 before 100 km/h
    assert len(m["shifts"]) >= 2
    assert np.all(np.diff(m["shifts"]) > 0.5)
    assert m["shifts"][0] < m["t_100"]
    assert m["x_10"] > 100.0
