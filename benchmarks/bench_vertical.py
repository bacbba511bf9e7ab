"""Vertical dynamics (chapter 5): quarter car RTF, one optimisation row, tables 5.3-5.6.

Targets of issue 6: quarter car 8 s at 0.5 ms, warm RTF >= 1e4 (one run is one sequential
``lax.scan``, i.e. one core); one full optimisation row (5 parameters, 8 s) < 10 s; all 24
optimisations of tables 5.3-5.6 < 3 min on the 2-core machine.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from common import metric_row, simulation_row
from vehdyn import simulate, simulate_batch, vary
from vehdyn.analysis.damper_optimisation import _objective, notes_tables, optimise
from vehdyn.models.quarter_car import MODEL, TrackInput, bus
from vehdyn.road.obstacle_track import notes_track


def run(quick: bool) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    p = bus("loaded").replace(p1=5e4, p2=1.0, p3=6e4, p4=1.0, p5=0.5)
    src = TrackInput(notes_track(2), 20.0)
    t_end, dt = 8.0, 5e-4
    n_batch = 32 if quick else 256
    pb = vary(p, p1=np.linspace(2e4, 2e5, n_batch))
    kw = {"t_end": t_end, "dt": dt, "save_every": 20}

    def single() -> Any:
        return simulate(MODEL, p, np.zeros(4), src, **kw).x

    def batch() -> Any:
        return simulate_batch(MODEL, pb, np.zeros(4), src, batch_params=True, **kw).x

    rows.append(
        simulation_row(
            model="quarter_car nonlinear (RK4, 0.5 ms, obstacle track)",
            states=4,
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
            batch=batch,
            batch_size=n_batch,
            target_rtf=1e4,
        )
    )

    # value-and-gradient of G_K2 through the 8 s simulation (5 parameters, dt = 1 ms)
    obj = _objective(False, 8.0, 1e-3)
    import jax
    import jax.numpy as jnp

    y = jnp.array([5.0, 1.0, 6.0, 1.0, 0.5])
    args = (bus("loaded"), notes_track(1), jnp.asarray(20.0), jnp.asarray(1.0), jnp.asarray(1.0))
    for mode in ("reverse", "forward"):
        jax.block_until_ready(obj[mode](y, *args))
        t0 = time.perf_counter()
        for _ in range(5):
            jax.block_until_ready(obj[mode](y, *args))
        rows.append(
            metric_row(
                "vertical",
                f"value + gradient of G_K2, 8 s at 1 ms ({mode} mode)",
                (time.perf_counter() - t0) / 5,
                "s",
            )
        )

    # one full row: table 5.6, track 1, loaded, from the linear G_K2 optimum (warm: compiled)
    lin = optimise(bus("loaded"), notes_track(1), criterion="G_K2", linear=True, start=3e4)
    for mode in ("reverse", "forward"):
        t0 = time.perf_counter()
        r = optimise(
            bus("loaded"),
            notes_track(1),
            criterion="G_K2",
            linear=False,
            start=lin.row(),
            p5_max=0.6,
            gradient=mode,
        )
        rows.append(
            metric_row(
                "vertical",
                f"one optimisation row (table 5.6, road 1, loaded, {mode}; "
                f"{r.n_evaluations} evaluations)",
                time.perf_counter() - t0,
                "s",
                "< 10",
            )
        )
    if not quick:
        for mode in ("reverse", "forward"):
            t0 = time.perf_counter()
            out = notes_tables(strict=False, gradient=mode)
            n = sum(len(v) for v in out.values())
            rows.append(
                metric_row(
                    "vertical",
                    f"tables 5.3-5.6: {n} optimisations ({mode}, incl. compilation)",
                    time.perf_counter() - t0,
                    "s",
                    "< 180",
                )
            )
    return rows
