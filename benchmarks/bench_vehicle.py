"""Full 3-D vehicle (issue 13), preset ``lfdm_sedan``: 10 s at 1 ms with RK4 on a flat road.

Straight run from the static equilibrium at 20 m/s (drive torque balancing the rolling
resistance), timed in CPU time of the process (``common.best_cpu_time``; one thread when the
loop is one kernel).  Also: the compiled step loop (fusions, custom calls: there must be none,
whether every ``while`` was hoisted into one kernel), the cost of one right-hand side
(``cost_analysis`` with the parameter-only work hoisted, as in the simulator), a batch of
variants (front spring rate; wall clock) by ``jax.vmap`` and, for comparison, by ``lax.map``
(one variant after the other, each loop one kernel), and the compile time cold and from JAX's
persistent cache (two child processes sharing a fresh cache folder).  Last, the mid-size
car (``midsize_fwd``: axle tables, dynamic tires) 10 s on two random tracks (:func:`midsize_rows`).
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import jax
import numpy as np

from common import best_cpu_time, best_time, block, metric_row
from vehdyn.core.hoist import hoist_invariants
from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh


def _setup() -> tuple[Any, Any, Any, Any]:
    m = veh.MODEL
    p = veh.vehicle_params("lfdm_sedan")
    eq = veh.static_equilibrium(m, p, v=20.0)
    src = veh.input_table(m, [0.0, 100.0], M_drive=22.0)
    return m, p, np.asarray(eq["x0"]), src


def _setup_midsize(t_end: float) -> tuple[Any, Any, Any, Any]:
    """``midsize_fwd`` (axle tables, dynamic TMeasy tires) straight ahead at 20 m/s on two
    coherent random tracks of ISO 8608 class B (Eq. (6.9), w = 2), the roughness faded in over
    the first 30 m; front drive torque ~ the rolling resistance."""
    from vehdyn.models.vehicle.corner import half_track
    from vehdyn.road.psd import RoughnessPSD
    from vehdyn.road.random import random_parallel_tracks

    m = veh.MODEL
    data = veh.load_vehicle("midsize_fwd")
    track = float(half_track(data.front.kin) + half_track(data.rear.kin))
    lead, v = 20.0, 20.0
    r = random_parallel_tracks(RoughnessPSD.from_iso("B"), length=v * t_end + 60.0 + lead,
                               spacing=0.1, track_width=track, seed=8608)  # fmt: skip
    x = np.arange(np.size(r.z_left)) * 0.1
    fade = np.clip(x / 30.0, 0.0, 1.0) ** 2 * (3.0 - 2.0 * np.clip(x / 30.0, 0.0, 1.0))
    road = r.replace(x0=-lead, z_left=np.asarray(r.z_left) * fade,
                     z_right=np.asarray(r.z_right) * fade)  # fmt: skip
    p = veh.vehicle_params(data, road=road)
    drive = np.array([45.0, 45.0, 0.0, 0.0])
    eq = veh.static_equilibrium(m, p, v=v, inputs={"M_drive": drive})
    src = veh.input_table(m, [0.0, 100.0], M_drive=drive)
    return m, p, np.asarray(eq["x0"]), src


def midsize_rows(quick: bool) -> list[dict[str, Any]]:
    """RTF of the mid-size car on the random tracks (issue 13: >= 500), CPU time."""
    t_end = 2.0 if quick else 10.0
    m, p, x0, src = _setup_midsize(t_end)
    sim = jax.jit(make_simulator(m, t_end=t_end, dt=1e-3, save_every=100))
    t0 = time.perf_counter()
    compiled = sim.lower(p, x0, src).compile()
    t_compile = time.perf_counter() - t0
    res = block(compiled(p, x0, src))
    if not bool(np.all(np.isfinite(np.asarray(res.x)))):
        raise RuntimeError("bench_vehicle: the mid-size car diverged on the random road")
    warm = best_cpu_time(lambda: compiled(p, x0, src).x, repeat=3, min_time=0.0)
    return [
        {
            "kind": "simulation",
            "model": "vehicle midsize_fwd 3-D, axle tables, ISO 8608 class B tracks (RK4)",
            "states": len(m.states),
            "steps": round(t_end / 1e-3),
            "compile_s": t_compile,
            "warm_s": warm,
            "rtf": t_end / warm,
            "target_rtf": 500,
            "batch": 0,
            "batch_steps_per_s": None,
            "target_batch": None,
        }
    ]


def loop_report(compiled: Any) -> dict[str, Any]:
    """Fusions, custom calls and hoisted loops of a compiled simulator."""
    txt = compiled.as_text()
    n_while = len(re.findall(r" while\(", txt))
    return {
        "fusions": len(re.findall(r"= \S+ fusion\(", txt)),
        "custom_calls": len(re.findall(r"custom-call\(", txt)),
        "while": n_while,
        "hoisted": min(txt.count('small_call="true"'), n_while),
    }


def rhs_cost(m: Any, p: Any, x0: Any) -> dict[str, float]:
    """``cost_analysis`` of one right-hand side, parameter-only work hoisted as in the loop."""
    leaves, tree = jax.tree_util.tree_flatten(p)
    u0 = np.zeros(len(m.inputs))

    def fn(x: Any, u: Any, *lv: Any) -> Any:
        return m.rhs(0.0, x, u, jax.tree_util.tree_unflatten(tree, lv))

    def outer(x: Any, u: Any, lv: Any) -> Any:
        return hoist_invariants(fn, (x, u), lv)(x, u)

    c = jax.jit(outer).lower(x0, u0, leaves).compile()
    ca = c.cost_analysis()
    ca = ca[0] if isinstance(ca, list) else ca
    txt = c.as_text()
    return {
        "flops": float(ca.get("flops", 0.0)),
        "transcendentals": float(ca.get("transcendentals", 0.0)),
        "bytes": float(ca.get("bytes accessed", 0.0)),
        "fusions": float(len(re.findall(r"= \S+ fusion\(", txt))),
    }


def _cache_child() -> None:
    from vehdyn.cache import enable_compilation_cache

    enable_compilation_cache(os.environ["_BENCH_VEHICLE_CACHE"])
    m, p, x0, src = _setup()
    sim = jax.jit(make_simulator(m, t_end=10.0, dt=1e-3, save_every=100))
    t0 = time.perf_counter()
    c = sim.lower(p, x0, src).compile()
    t = time.perf_counter() - t0
    block(c(p, x0, src).x)
    print(json.dumps({"compile_s": t}))


def cache_times() -> tuple[float, float]:
    """Compile time [s] of the 10 s simulator: cold, then from the persistent cache."""
    out = []
    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, _BENCH_VEHICLE_CACHE=d)
        for _ in range(2):
            r = subprocess.run(
                [sys.executable, __file__], env=env, capture_output=True, text=True, check=True
            )
            out.append(json.loads(r.stdout.strip().splitlines()[-1])["compile_s"])
    return out[0], out[1]


def run(quick: bool) -> list[dict[str, Any]]:
    m, p, x0, src = _setup()
    t_end, dt = (2.0 if quick else 10.0), 1e-3
    sim = jax.jit(make_simulator(m, t_end=t_end, dt=dt, save_every=100))
    t0 = time.perf_counter()
    compiled = sim.lower(p, x0, src).compile()
    t_compile = time.perf_counter() - t0
    block(compiled(p, x0, src).x)
    warm = best_cpu_time(lambda: compiled(p, x0, src).x, repeat=3, min_time=0.0)
    rep = loop_report(compiled)
    cost = rhs_cost(m, p, x0)

    n_batch = 16 if quick else 1000
    t_b = 0.05 if quick else 0.1
    pb = jax.tree_util.tree_map(
        lambda a: np.broadcast_to(np.asarray(a), (n_batch, *np.shape(a))).copy(), p
    )
    pb = _with_front_rate(pb, np.linspace(4e5, 6e5, n_batch) * 0.1)
    xb = np.broadcast_to(x0, (n_batch, len(m.states))).copy()
    simb = jax.jit(
        jax.vmap(make_simulator(m, t_end=t_b, dt=dt, save_every=50), in_axes=(0, 0, None))
    )
    block(simb(pb, xb, src).x)
    wb = best_time(lambda: simb(pb, xb, src).x, repeat=2, min_time=0.0)
    # the same variants one after the other (lax.map): each run's loop stays one kernel
    one = make_simulator(m, t_end=t_b, dt=dt, save_every=50)
    simm = jax.jit(lambda pb, xb: jax.lax.map(lambda a: one(a[0], a[1], src).x, (pb, xb)))
    block(simm(pb, xb))
    wm = best_time(lambda: simm(pb, xb), repeat=2, min_time=0.0)
    row = {
        "kind": "simulation",
        "model": "vehicle lfdm_sedan 3-D, 4 dynamic TMeasy wheels (RK4)",
        "states": len(m.states),
        "steps": round(t_end / dt),
        "compile_s": t_compile,
        "warm_s": warm,
        "rtf": t_end / warm,
        "target_rtf": 1200,
        "batch": n_batch,
        "batch_steps_per_s": n_batch * round(t_b / dt) / wb,
        "target_batch": 8e6,
    }
    rows = [
        row,
        metric_row("vehicle", "fusions in the compiled module (4 RHS per RK4 step)",
                   rep["fusions"], "-"),
        metric_row("vehicle", "custom calls (LAPACK etc.) in the compiled module",
                   rep["custom_calls"], "-", "0"),
        metric_row("vehicle", f"while loops hoisted into one kernel (of {rep['while']})",
                   rep["hoisted"], "-", str(rep["while"])),
        metric_row("vehicle", f"batch of {n_batch} by lax.map over variants (not vmap), wall",
                   n_batch * round(t_b / dt) / wm, "vehicle-steps/s", ">= 8e6"),
        metric_row("vehicle", "flops per right-hand side", cost["flops"], "-"),
        metric_row("vehicle", "bytes accessed per right-hand side", cost["bytes"], "B"),
        metric_row("vehicle", "fusions per right-hand side", cost["fusions"], "-"),
    ]  # fmt: skip
    rows += midsize_rows(quick)
    if not quick:
        cold, cached = cache_times()
        rows += [
            metric_row("vehicle", "compile 10 s simulator, cold (child process)", cold, "s",
                       "<= 15"),
            metric_row("vehicle", "compile 10 s simulator, from the persistent cache", cached,
                       "s", "<= 2"),
        ]  # fmt: skip
    return rows


def _with_front_rate(pb: Any, rates: Any) -> Any:
    leaves, tree = jax.tree_util.tree_flatten_with_path(pb)
    out = []
    for path, leaf in leaves:
        key = jax.tree_util.keystr(path)
        out.append(rates if key.endswith(".vehicle.front.spring.F_R") else leaf)
    return jax.tree_util.tree_unflatten(tree, out)


if __name__ == "__main__":
    if os.environ.get("_BENCH_VEHICLE_CACHE"):
        import vehdyn  # noqa: F401  (XLA option, float64)

        sys.path.insert(0, str(Path(__file__).resolve().parent))
        _cache_child()
