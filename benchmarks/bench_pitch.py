"""Planar pitch model (7 DOF, 16 states with the brake contacts, two TMeasy axles): 10 s at 1 ms with RK4.

Scenario: braking with constant torques (1400 / 600 N m) from 30 m/s, so that the car stays
above 10 m/s for the whole 10 s (no standstill stiffness).  Also the closed loop with the ABS
(23 states), and a batch over the road friction.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from common import simulation_row
from vehdyn import simulate, simulate_batch, vary
from vehdyn.analysis.pitch import equilibrium, rolling_state
from vehdyn.control import abs as cabs
from vehdyn.core.model import Model
from vehdyn.io.config import load_preset
from vehdyn.models import pitch_plane as pp
from vehdyn.models.pitch_plane import MODEL, PitchPlaneParams


def _closed_form_rhs(t: Any, x: Any, u: Any, p: PitchPlaneParams) -> Any:
    import jax.numpy as jnp

    zdot, _ = pp.dynamics_closed_form(x, u, p)
    return jnp.concatenate([pp.kinematic_rates(x), zdot])


#: the hand-derived equations (reduced 5 x 5 solve) as a model: the reference of the assembler
CLOSED_FORM = Model(
    name="pitch_plane_closed_form",
    states=pp.STATES,
    inputs=pp.INPUTS,
    output_layout=pp.OUTPUTS,
    params_type=PitchPlaneParams,
    rhs=_closed_form_rhs,
    output_fn=pp.outputs,
)


def run(quick: bool) -> list[dict[str, Any]]:
    p = load_preset(PitchPlaneParams, "pitch_plane", "compact_car")
    eq = equilibrium(p)
    x0 = np.asarray(rolling_state(p, 30.0, eq))
    u = {"M_A1": 0.0, "M_A2": 0.0, "M_B1": 1400.0, "M_B2": 600.0}
    t_end, dt = 10.0, 1e-3
    kw = {"t_end": t_end, "dt": dt, "save_every": 100}
    n_batch = 16 if quick else 128
    pb = vary(p, mu=np.linspace(0.3, 1.0, n_batch))

    def single() -> Any:
        return simulate(MODEL, p, x0, u, **kw).x

    def batch() -> Any:
        return simulate_batch(MODEL, pb, x0, u, batch_params=True, **kw).x

    def single_closed_form() -> Any:
        return simulate(CLOSED_FORM, p, x0, u, **kw).x

    ab = load_preset(cabs.AbsParams, "abs", "basic")
    pa = cabs.braking_params(p, ab)
    xa = cabs.initial_state(pa, 30.0, eq)

    def single_abs() -> Any:
        return simulate(
            cabs.MODEL, pa, xa, {"M_B": 2000.0, "vehicle.M_A1": 0.0, "vehicle.M_A2": 0.0}, **kw
        ).x

    return [
        simulation_row(
            model="pitch_plane 7-DOF, 2 TMeasy axles (RK4)",
            states=14,
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
            batch=batch,
            batch_size=n_batch,
            target_rtf=2000,
        ),
        simulation_row(
            model="pitch_plane, hand-derived closed form (reference of the assembler)",
            states=14,
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single_closed_form,
        ),
        simulation_row(
            model="pitch_plane_abs (RK4)",
            states=len(cabs.MODEL.states),
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single_abs,
        ),
    ]
