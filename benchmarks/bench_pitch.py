"""Planar pitch model (7 DOF, 18 states: brake contacts and tread deflections, two TMeasy axles):
10 s at 1 ms with RK4.

Scenario: braking with constant torques (1400 / 600 N m) from 30 m/s, so that the car stays
above 10 m/s for the whole 10 s.  The assembled model (partial-velocity assembler, 7 x 7 unrolled
Cholesky in the loop) against the hand-derived closed form (reduced 5 x 5 solve) in the same
process: both speeds, their ratio, and their agreement (right-hand sides at random states and the
10 s trajectories).  Also the closed loop with the ABS, and a batch over the road friction.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from common import best_cpu_time, metric_row, simulation_row
from vehdyn import simulate, simulate_batch, vary
from vehdyn.analysis.pitch import equilibrium, rolling_state
from vehdyn.control import abs as cabs
from vehdyn.core.model import Model
from vehdyn.io.config import load_preset
from vehdyn.models import pitch_plane as pp
from vehdyn.models.pitch_plane import MODEL, PitchPlaneParams

#: the hand-derived equations (reduced 5 x 5 solve) as a model: the reference of the assembler
CLOSED_FORM = Model(
    name="pitch_plane_closed_form",
    states=pp.STATES,
    inputs=pp.INPUTS,
    output_layout=pp.OUTPUTS,
    params_type=PitchPlaneParams,
    rhs=pp.rhs_closed_form,
    output_fn=pp.outputs,
)


def _rhs_agreement(p: PitchPlaneParams, n: int = 200) -> float:
    """max |rhs - rhs_closed_form| / max |rhs_closed_form| over ``n`` random states and inputs
    (speeds 10-30 m/s, slips, travels, brake and tread deflections near their limits)."""
    import jax
    import jax.numpy as jnp

    rng = np.random.default_rng(0)
    scale = np.array(
        [10, 0.02, 0.02, 0.04, 3, 0.04, 3, 5, 0.2, 0.2, 0.4, 20, 0.4, 20, 2e-3, 2e-3, 3e-3, 3e-3]
    )
    x = rng.normal(size=(n, len(pp.STATES))) * scale
    x[:, pp.STATES.index("z_A")] -= 0.018  # tires loaded
    x[:, pp.STATES.index("xd_A")] += 20.0
    x[:, pp.STATES.index("phid_R1")] += 66.0
    x[:, pp.STATES.index("phid_R2")] += 66.0
    u = rng.uniform(0.0, 1500.0, size=(n, len(pp.INPUTS)))
    both = jax.jit(jax.vmap(lambda x, u: (pp.rhs(0.0, x, u, p), pp.rhs_closed_form(0.0, x, u, p))))
    a, b = (np.asarray(v) for v in both(jnp.asarray(x), jnp.asarray(u)))
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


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

    rows = [
        simulation_row(
            model="pitch_plane 7-DOF, 2 TMeasy axles, assembled (RK4)",
            states=len(pp.STATES),
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
            batch=batch,
            batch_size=n_batch,
            target_rtf=2000,
        ),
        simulation_row(
            model="pitch_plane, hand-derived closed form (reference of the assembler)",
            states=len(pp.STATES),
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
    ratio = rows[0]["warm_s"] / rows[1]["warm_s"]
    # the same in CPU time of the process (not stretched by other processes on a loaded machine)
    cpu_asm, cpu_cf = best_cpu_time(single), best_cpu_time(single_closed_form)
    # per state, relative to the state's largest magnitude over the run (after the timings:
    # the rows time the first call as the compile)
    x_asm, x_cf = np.asarray(single()), np.asarray(single_closed_form())
    traj = float(np.max(np.max(np.abs(x_asm - x_cf), axis=0) / np.max(np.abs(x_cf), axis=0)))
    return [
        *rows,
        metric_row("pitch", "warm time assembled / closed form (wall)", ratio, "-"),
        metric_row("pitch", "10 s run, assembled, CPU time", 1e3 * cpu_asm, "ms"),
        metric_row("pitch", "10 s run, closed form, CPU time", 1e3 * cpu_cf, "ms"),
        metric_row("pitch", "CPU time assembled / closed form", cpu_asm / cpu_cf, "-"),
        metric_row(
            "pitch",
            "rhs agreement assembled vs closed form, 200 states (rel.)",
            _rhs_agreement(p),
            "-",
            "<= 1e-10",
        ),
        metric_row(
            "pitch",
            "10 s trajectory agreement assembled vs closed form (rel.)",
            traj,
            "-",
            "<= 1e-10",
        ),
    ]
