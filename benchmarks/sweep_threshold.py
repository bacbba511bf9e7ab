"""Choose ``vehdyn._xla.THRESHOLD``: step loops at several XLA:CPU loop byte thresholds.

Run ``python benchmarks/sweep_threshold.py [--cases=single,batch,vehicle] [N ...]``: one child process per threshold (the option
must be set before JAX starts), each timing single runs (CPU time of the process) and batches
(wall clock) of single_track_lag, the quarter car, the pitch plane and the vehicle, and reporting
whether each step loop was hoisted into one kernel (every ``while`` of the compiled module inside
an ``xla_cpu_small_call``).  Not part of ``make bench`` (it takes minutes).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def child(cases: str) -> None:
    import re

    import jax
    import numpy as np

    sys.path.insert(0, str(HERE))
    from bench_speed import _problems
    from common import best_cpu_time, best_time, block
    from vehdyn import vary
    from vehdyn.core.inputs import as_input_source
    from vehdyn.core.simulate import make_simulator
    from vehdyn.models import vehicle as veh

    def hoisted(compiled) -> str:
        txt = compiled.as_text()
        n_while = len(re.findall(r" while\(", txt))
        n_small = txt.count('small_call="true"')
        return f"{min(n_small, n_while)}/{n_while}"

    rows = []

    def timed(name, fn, args, *, cpu, n_steps, batch=1):
        c = jax.jit(fn).lower(*args).compile()
        block(c(*args))
        t = (best_cpu_time if cpu else best_time)(lambda: c(*args), repeat=3, min_time=0.0)
        row = {"case": name, "ms": 1e3 * t, "steps_per_s": batch * n_steps / t,
               "hoisted": hoisted(c)}  # fmt: skip
        if not cpu:  # batches: also the CPU time of all threads (throughput of a busy machine)
            row["cpu_ms"] = 1e3 * best_cpu_time(lambda: c(*args), repeat=3, min_time=0.0)
        rows.append(row)
        print(json.dumps(row), flush=True)

    probs = {p["name"].split(" ")[0]: p for p in _problems(False)}
    for key, prb in probs.items():
        if "single" not in cases:
            break
        src = as_input_source(prb["model"].inputs, prb["inputs"])
        n = round(prb["t_end"] / prb["dt"])
        sim = make_simulator(prb["model"], t_end=prb["t_end"], dt=prb["dt"], save_every=100)
        timed(f"{key} single", sim, (prb["p"], np.asarray(prb["x0"], float), src), cpu=True,
              n_steps=n)  # fmt: skip
    stl = probs["single_track_lag"]
    src = as_input_source(stl["model"].inputs, stl["inputs"])
    sim1 = make_simulator(stl["model"], t_end=1.0, dt=1e-3, save_every=100)
    for nb in (1, 10, 100, 1000):
        if "batch" not in cases:
            break
        pb = vary(stl["p"], v=np.linspace(10.0, 40.0, nb))
        x0 = np.zeros((nb, 4))
        timed(f"single_track_lag batch {nb} (1 s)", jax.vmap(sim1, in_axes=(0, 0, None)),
              (pb, x0, src), cpu=False, n_steps=1000, batch=nb)  # fmt: skip
    if "vehicle" not in cases:
        return
    m = veh.MODEL
    p = veh.vehicle_params("lfdm_sedan")
    eq = veh.static_equilibrium(m, p, v=20.0)
    vsrc = veh.input_table(m, [0.0, 100.0], M_drive=22.0)
    simv = make_simulator(m, t_end=2.0, dt=1e-3, save_every=100)
    timed("vehicle single (2 s)", simv, (p, np.asarray(eq["x0"]), vsrc), cpu=True, n_steps=2000)
    for nb in (10, 100):
        pb = jax.tree_util.tree_map(
            lambda a, nb=nb: np.broadcast_to(np.asarray(a), (nb, *np.shape(a))).copy(), p
        )
        x0 = np.broadcast_to(np.asarray(eq["x0"]), (nb, len(m.states))).copy()
        simb = make_simulator(m, t_end=0.2, dt=1e-3, save_every=100)
        timed(f"vehicle batch {nb} (0.2 s)", jax.vmap(simb, in_axes=(0, 0, None)),
              (pb, x0, vsrc), cpu=False, n_steps=200, batch=nb)  # fmt: skip


def main() -> None:
    if os.environ.get("_SWEEP_CHILD"):
        child(os.environ["_SWEEP_CHILD"])
        return
    args = sys.argv[1:]
    cases = "single,batch,vehicle"
    if args and args[0].startswith("--cases="):
        cases, args = args[0].split("=", 1)[1], args[1:]
    thresholds = [int(float(a)) for a in args] or [65536, 1 << 20, 4 << 20, 10**8]
    for th in thresholds:
        env = dict(os.environ, _SWEEP_CHILD=cases,
                   XLA_FLAGS=f"--xla_backend_extra_options=xla_cpu_small_while_loop_byte_threshold={th}")  # fmt: skip
        print(f"## threshold {th}", flush=True)
        subprocess.run([sys.executable, __file__], env=env, check=True)


if __name__ == "__main__":
    main()
