"""Speed of single runs against a bare ``lax.scan`` of the same physics (issue 12).

For ``single_track_lag``, the nonlinear quarter car and the pitch plane model, the reference is a
bare ``jax.lax.scan`` RK4 loop of the model's own right-hand side with the parameters and inputs
folded in as compile-time constants, returning the final state only (what XLA:CPU can do for
the physics).  ``vehdyn.simulate`` is timed in the same process on the same problem (saving every
100th sample and evaluating the outputs); the ratio is the package's overhead.  Also: cost
against ```t_end`` (10 s, 100 s, 1000 s), per-call overhead of a 10-step run, real-time factors of
the pitch model with ABS and the tire rig, and batch throughput (wall clock).

Single runs are timed in CPU time of the process (``common.best_cpu_time``): on the project's
shared 2-core machine (load averages of 10-15 while other engineers work) a wall-clock minimum
of a call longer than a scheduler time slice grows with the call's length, which made 100 s
runs look 3x slower per step than 10 s runs even for the bare loop.
"""

from __future__ import annotations

import itertools
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from common import best_cpu_time, best_time, block, compile_time, metric_row
from vehdyn import simulate, simulate_batch, vary
from vehdyn.core.inputs import StepInput, as_input_source
from vehdyn.core.integrators import rk4_step


def bare_rk4(model: Any, p: Any, source: Any, dt: float, n: int, *, constants: bool = True) -> Any:
    """Jitted ``x0 -> x_n``: RK4 on ``lax.scan`` of ``model.rhs``.

    ``constants=True``: parameters and inputs folded in as compile-time constants (the issue's
    reference); ``False``: passed as arguments (no hoisting either), as a second reference for
    models where constant folding makes XLA's loop slower (the pitch model).
    """

    def loop(x0: Any, p: Any, source: Any) -> Any:
        def f(t: Any, x: Any) -> Any:
            return model.rhs(t, x, source(t), p)

        def step(c: tuple, _: Any) -> tuple[tuple, None]:
            x, k = c
            return (rk4_step(f, k * dt, x, dt), k + 1), None

        return jax.lax.scan(step, (x0, 0), None, length=n)[0][0]

    if constants:
        return jax.jit(lambda x0: loop(x0, p, source))
    jitted = jax.jit(loop)
    return lambda x0: jitted(x0, p, source)


def _problems(quick: bool) -> list[dict[str, Any]]:
    from vehdyn.analysis.pitch import equilibrium, rolling_state
    from vehdyn.io.config import load_preset
    from vehdyn.models import pitch_plane, quarter_car, single_track_lag
    from vehdyn.road.obstacle_track import notes_track

    stl = single_track_lag.MODEL
    p_stl = load_preset(single_track_lag.SingleTrackLagParams, "single_track_lag", "compact_car")
    qc = quarter_car.MODEL
    p_qc = quarter_car.bus("loaded").replace(p1=5e4, p2=1.0, p3=6e4, p4=1.0, p5=0.5)
    pp = load_preset(pitch_plane.PitchPlaneParams, "pitch_plane", "compact_car")
    x_pp = np.asarray(rolling_state(pp, 30.0, equilibrium(pp)))
    u_pp = {"M_A1": 0.0, "M_A2": 0.0, "M_B1": 1400.0, "M_B2": 600.0}
    return [
        {
            "name": "single_track_lag",
            "model": stl,
            "p": p_stl,
            "x0": np.zeros(4),
            "inputs": {"delta": StepInput(0.5, 0.0, 0.02)},
            "t_end": 10.0,
            "dt": 1e-3,
            "target_rtf": 2e4,
        },
        {
            "name": "quarter_car (obstacle track 2, 20 m/s)",
            "model": qc,
            "p": p_qc,
            "x0": np.zeros(4),
            "inputs": quarter_car.TrackInput(notes_track(2), 20.0),
            "t_end": 8.0,
            "dt": 5e-4,
            "target_rtf": 1e4,
        },
        {
            "name": "pitch_plane (braking from 30 m/s)",
            "model": pitch_plane.MODEL,
            "p": pp,
            "x0": x_pp,
            "inputs": u_pp,
            "t_end": 10.0,
            "dt": 1e-3,
            "target_rtf": 2500,
        },
    ]


def run(quick: bool) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    for pr in _problems(quick):
        model, p, x0, t_end, dt = pr["model"], pr["p"], pr["x0"], pr["t_end"], pr["dt"]
        n = round(t_end / dt)
        src = as_input_source(model.inputs, pr["inputs"])
        xj = jnp.asarray(x0)
        t_bares = []
        for constants in (True, False):
            bare = bare_rk4(model, p, src, dt, n, constants=constants)
            compile_time(lambda bare=bare, xj=xj: bare(xj))
            t_bares.append(best_cpu_time(lambda bare=bare, xj=xj: bare(xj)))
        t_bare = min(t_bares)
        which = "constants" if t_bares[0] <= t_bares[1] else "arguments"
        kw = {"t_end": t_end, "dt": dt, "save_every": 100}

        def single(model=model, p=p, x0=x0, kw=kw, u=pr["inputs"]) -> Any:
            return simulate(model, p, x0, u, **kw).x

        compile_time(single)
        t_sim = best_cpu_time(single)
        # same final state (the bare loop is the same arithmetic up to constant folding)
        np.testing.assert_allclose(single()[-1], np.asarray(bare(xj)), rtol=1e-9, atol=1e-9)
        rows += [
            metric_row("speed", f"{pr['name']}: simulate / bare lax.scan ({which})", t_sim / t_bare, "x", "<= 1.3"),
            metric_row("speed", f"{pr['name']}: bare lax.scan, constants, {n} RK4 steps", t_bares[0] * 1e3, "ms CPU"),
            metric_row("speed", f"{pr['name']}: bare lax.scan, arguments, {n} RK4 steps", t_bares[1] * 1e3, "ms CPU"),
            metric_row("speed", f"{pr['name']}: simulate", t_sim * 1e3, "ms CPU"),
            metric_row(
                "speed", f"{pr['name']}: simulate RTF ({t_end:g} s at {dt * 1e3:g} ms, CPU time)",
                t_end / t_sim, "-", f">= {pr['target_rtf']:g}",
            ),
        ]  # fmt: skip

    # cost against t_end (single_track_lag, saving every 100th step)
    pr = _problems(quick)[0]
    costs = {}
    for t_end in (10.0, 100.0) if quick else (10.0, 100.0, 1000.0):
        kw = {"t_end": t_end, "dt": 1e-3, "save_every": 100}

        def call(kw=kw) -> Any:
            return simulate(pr["model"], pr["p"], pr["x0"], pr["inputs"], **kw).x

        compile_time(call)
        costs[t_end] = best_cpu_time(call, repeat=3, min_time=0.0)
    ts = sorted(costs)
    for a, b in itertools.pairwise(ts):
        rows.append(
            metric_row(
                "speed", f"single_track_lag: cost({b:g} s) / cost({a:g} s)",
                costs[b] / costs[a], "x", "<= 13 (10x longer, within 1.3x of linear)",
            )
        )  # fmt: skip

    # per-call overhead: a 10-step run (the compiled loop itself is ~2 us of it)
    kw = {"t_end": 0.01, "dt": 1e-3}

    def tiny() -> Any:
        return simulate(pr["model"], pr["p"], pr["x0"], pr["inputs"], **kw).x

    compile_time(tiny)
    rows.append(
        metric_row("speed", "single_track_lag: whole simulate() call, 10 steps", best_cpu_time(tiny) * 1e3, "ms CPU", "< 0.2")
    )  # fmt: skip

    # closed-loop ABS and tire rig (RTF)
    from vehdyn.analysis.pitch import equilibrium
    from vehdyn.control import abs as cabs
    from vehdyn.io.config import load_preset
    from vehdyn.models.pitch_plane import PitchPlaneParams
    from vehdyn.models.tire_rig import MODEL as RIG
    from vehdyn.models.tire_rig import TireRigParams
    from vehdyn.tire import TMeasyParams

    pp = load_preset(PitchPlaneParams, "pitch_plane", "compact_car")
    pa = cabs.braking_params(pp, load_preset(cabs.AbsParams, "abs", "basic"))
    xa = cabs.initial_state(pa, 30.0, equilibrium(pp))

    def abs_run() -> Any:
        u = {"M_B": 2000.0, "vehicle.M_A1": 0.0, "vehicle.M_A2": 0.0}  # braking, no drive torque
        return simulate(cabs.MODEL, pa, xa, u, t_end=10.0, dt=1e-3, save_every=100).x

    compile_time(abs_run)
    rows.append(
        metric_row(
            "speed",
            "pitch_plane + ABS RTF (10 s at 1 ms, CPU time)",
            10.0 / best_cpu_time(abs_run),
            "-",
            ">= 1500",
        )
    )
    tire = load_preset(TMeasyParams, "tire", "passenger_car_205_55R16")
    rig = TireRigParams(tire=tire, v=20.0, mu=1.0)
    u = {"alpha": (np.array([0.0, 2.0]), np.deg2rad([-10.0, 10.0])), "kappa": 0.0, "gamma": 0.0}
    u["F_z"] = float(tire.Fz_N)

    def rig_run() -> Any:
        return simulate(
            RIG,
            rig,
            np.zeros(2),
            u,
            t_end=2.0,
            dt=1e-3,
            method="semi_implicit_euler",
            save_every=10,
        ).x

    compile_time(rig_run)
    rows.append(
        metric_row(
            "speed",
            "tire_rig RTF (semi-implicit Euler, 2 s at 1 ms, CPU time)",
            2.0 / best_cpu_time(rig_run),
            "-",
            ">= 5000",
        )
    )

    # batch throughput
    batches = [
        (pr, 100 if quick else 1000, "v", np.linspace(10.0, 40.0, 100 if quick else 1000), 1.3e7)
    ]
    qc = _problems(quick)[1]
    nq = 32 if quick else 256
    batches.append((qc, nq, "p1", np.linspace(2e4, 2e5, nq), 2.1e7))
    for prb, nb, field, values, target in batches:
        pb = vary(prb["p"], **{field: values})
        kw = {"t_end": prb["t_end"], "dt": prb["dt"], "save_every": 100}

        def batch(prb=prb, pb=pb, kw=kw) -> Any:
            return simulate_batch(
                prb["model"], pb, prb["x0"], prb["inputs"], batch_params=True, **kw
            ).x

        block(batch())
        tb = best_time(batch, repeat=3, min_time=0.0)
        steps = round(prb["t_end"] / prb["dt"])
        rows.append(
            metric_row("speed", f"{prb['name']}: batch of {nb}", nb * steps / tb, "vehicle-steps/s", f">= {target:g}")
        )  # fmt: skip
    return rows
