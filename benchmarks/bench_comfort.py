"""Cost of the comfort corner (issue 16): ``vehicle_model(comfort=True)`` against the plain
vehicle, ``lfdm_sedan``, 10 s at 1 ms with RK4, straight at 20 m/s from ``static_equilibrium``
(drive torque balancing the rolling resistance), saved every 100 steps.

Both simulators are compiled and timed in the same process, alternately (plain, comfort, plain,
comfort), each in CPU time of the process (``common.best_cpu_time``): the ratio is what counts
on a shared machine.  The comfort vehicle runs with all sub-systems on (bushings, seal friction,
elastic top mounts; 16 more states) and with all off (the same code path, the plain vehicle's
trajectory): the sub-systems are switched by parameters, so both cost the same.
"""

from __future__ import annotations

import time
from typing import Any

import jax
import numpy as np

from common import best_cpu_time, block, metric_row
from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh
from vehdyn.models.vehicle import comfort as vc


def _case(comfort: bool, on: bool = True) -> tuple[Any, Any, Any, Any]:
    m = veh.vehicle_model((), comfort=comfort)
    p = veh.vehicle_params("lfdm_sedan")
    if comfort:
        c = vc.midsize_comfort(friction=on, bushings=on, top_mount=on)
        p = vc.comfort_params(p, c)
    eq = veh.static_equilibrium(m, p, v=20.0)
    src = veh.input_table(m, [0.0, 100.0], M_drive=22.0)
    return m, p, np.asarray(eq["x0"]), src


def run(quick: bool) -> list[dict[str, Any]]:
    t_end, dt = (2.0 if quick else 10.0), 1e-3
    cases = {"plain": _case(False), "comfort": _case(True), "comfort_off": _case(True, False)}
    compiled, t_compile = {}, {}
    for name in ("plain", "comfort"):
        m, p, x0, src = cases[name]
        sim = jax.jit(make_simulator(m, t_end=t_end, dt=dt, save_every=100))
        t0 = time.perf_counter()
        compiled[name] = sim.lower(p, x0, src).compile()
        t_compile[name] = time.perf_counter() - t0
        block(compiled[name](p, x0, src).x)
    compiled["comfort_off"] = compiled["comfort"]
    best = dict.fromkeys(cases, float("inf"))
    for _ in range(1 if quick else 2):  # alternate: the same load for each
        for name, (_, p, x0, src) in cases.items():
            f = compiled[name]
            t = best_cpu_time(lambda f=f, p=p, x0=x0, src=src: f(p, x0, src).x, repeat=3)
            best[name] = min(best[name], t)
    rows: list[dict[str, Any]] = []
    labels = {
        "plain": "vehicle lfdm_sedan 3-D, plain corner (RK4)",
        "comfort": "vehicle lfdm_sedan 3-D, comfort corner all on (RK4)",
        "comfort_off": "vehicle lfdm_sedan 3-D, comfort corner all off (RK4)",
    }
    for name, (m, *_rest) in cases.items():
        rows.append(
            {
                "kind": "simulation",
                "model": labels[name],
                "states": len(m.states),
                "steps": round(t_end / dt),
                "compile_s": t_compile["plain" if name == "plain" else "comfort"],
                "warm_s": best[name],
                "rtf": t_end / best[name],
                "target_rtf": 300 if name == "comfort" else None,
                "batch": None,
                "batch_steps_per_s": None,
                "target_batch": None,
            }
        )
    rows += [
        metric_row("comfort", "RTF comfort (all on) / RTF plain, same process",
                   best["plain"] / best["comfort"], "-"),
        metric_row("comfort", "RTF comfort (all off) / RTF plain, same process",
                   best["plain"] / best["comfort_off"], "-"),
        metric_row("comfort", "compile comfort / compile plain",
                   t_compile["comfort"] / t_compile["plain"], "-"),
    ]  # fmt: skip
    return rows


if __name__ == "__main__":  # pragma: no cover - manual run
    import vehdyn  # noqa: F401  (float64)

    for r in run(quick=False):
        print(r)
