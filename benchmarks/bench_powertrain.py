"""Powertrain, brakes, ABS and TCS (issue 14) on the straight-line car: 10 s at 1 ms with RK4.

Scenario: full throttle from 20 m/s for 5 s (upshifts), then a panic stop with ABS (500 N on
the pedal).  Reference in the same process: the bare straight-line car (same tire and brake
physics, no powertrain, no controllers) on the same inputs as torques, so the ratio is the cost
of the driveline, hydraulics and controller blocks.  When the full vehicle is available
(:mod:`vehdyn.models.vehicle`), the same blocks on it as well.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from common import simulation_row
from vehdyn import simulate
from vehdyn.control import blocks as cb
from vehdyn.control.tcs import TcsParams, tcs_initial_state
from vehdyn.control.wheel_abs import WheelAbsParams, wheel_abs_initial_state
from vehdyn.core.block import compose
from vehdyn.io.config import load_preset
from vehdyn.models import straight_line as sl
from vehdyn.powertrain import DrivelineParams
from vehdyn.powertrain import blocks as pb
from vehdyn.powertrain import driveline as dl
from vehdyn.powertrain.brakes import BrakeSystemParams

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


def run(quick: bool) -> list[dict[str, Any]]:
    p_car = load_preset(sl.StraightLineParams, "straight_line", "midsize")
    p_dl = load_preset(DrivelineParams, "driveline", "midsize_fwd")
    p_abs = load_preset(WheelAbsParams, "wheel_abs", "midsize")
    p = CAR.params_type(
        vehicle=p_car,
        driveline=p_dl,
        brakes=load_preset(BrakeSystemParams, "brakes", "midsize"),
        abs=p_abs,
        tcs=load_preset(TcsParams, "tcs", "midsize_fwd"),
    )
    v0 = 20.0
    from vehdyn.powertrain import gearbox as gb

    w_c = v0 / float(p_car.r)
    x0 = CAR.join_states(
        {
            "vehicle": sl.initial_state(p_car, v0),
            "driveline": dl.driveline_initial_state(
                p_dl, omega_e=w_c * float(gb.ratio(2.0, p_dl.gearbox)), gear=2.0, omega_c=w_c
            ),
            "brakes": {"p_mc": 0.0},
            "abs": wheel_abs_initial_state(p_abs, v0),
            "tcs": tcs_initial_state(),
        }
    )
    names = CAR.inputs.flat_names

    def inputs(t: Any) -> Any:
        vals = {
            "driveline.throttle": jnp.where(t < 5.0, 1.0, 0.0),
            "brakes.F_pedal": 500.0 * jnp.clip((t - 5.0) / 0.1, 0.0, 1.0),
        }
        return jnp.stack([vals.get(n, 0.0 * t) for n in names])

    def bare_inputs(t: Any) -> Any:
        drive = jnp.where(t < 5.0, 1500.0, 0.0) * jnp.array([1.0, 1.0, 0.0, 0.0])
        brake = jnp.where(t < 5.0, 0.0, 1200.0) * jnp.array([1.0, 1.0, 0.6, 0.6])
        return jnp.concatenate([drive, brake])

    bare = sl.STRAIGHT_LINE.as_model()
    xb = bare.states.pack(sl.initial_state(p_car, v0))
    t_end, dt = 10.0, 1e-3
    kw = {"t_end": t_end, "dt": dt, "save_every": 100}

    def single() -> Any:
        return simulate(CAR, p, x0, inputs, **kw).x

    def single_bare() -> Any:
        return simulate(bare, p_car, xb, bare_inputs, **kw).x

    return [
        simulation_row(
            model="straight_line car alone (reference)",
            states=len(bare.states),
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single_bare,
        ),
        simulation_row(
            model="straight_line + driveline + brakes + ABS + TCS (RK4)",
            states=len(CAR.states),
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
        ),
    ]
