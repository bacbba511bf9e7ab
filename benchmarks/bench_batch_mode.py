"""``simulate_batch`` side by side (``batch_mode="vmap"``) against one after the other
(``"map"``, ``lax.map``) for models of 4 to 37 states: the measurements behind the ``"auto"``
rule (:func:`vehdyn.core.simulate.batch_mode_for`, ``MAP_MIN_STATES``).

Both modes in the same process, back to back; wall clock of the fastest of two warm calls
(a batch may use both cores).  Rows: vehicle-steps/s of each mode, compile + first call of each.
"""

from __future__ import annotations

import functools
import time
from typing import Any

import numpy as np

from common import best_time, block, metric_row
from vehdyn import simulate_batch, vary
from vehdyn.core.inputs import StepInput
from vehdyn.core.simulate import batch_mode_for


def _cases(quick: bool) -> list[tuple[str, Any, Any, Any, Any, dict[str, Any], int, float]]:
    from vehdyn.analysis.pitch import equilibrium, rolling_state
    from vehdyn.control import abs as cabs
    from vehdyn.io.config import load_preset
    from vehdyn.models import pitch_plane as pp
    from vehdyn.models import single_track_lag as stl
    from vehdyn.models import vehicle as veh

    out = []
    n = 100 if quick else 1000
    p = load_preset(stl.SingleTrackLagParams, "single_track_lag", "compact_car")
    out.append(("single_track_lag", stl.MODEL, vary(p, v=np.linspace(10.0, 40.0, n)),
                np.zeros(4), {"delta": StepInput(0.5, 0.0, 0.02)}, {"batch_params": True}, n,
                2.0))  # fmt: skip
    n = 16 if quick else 128
    p = load_preset(pp.PitchPlaneParams, "pitch_plane", "compact_car")
    eq = equilibrium(p)
    x0 = np.asarray(rolling_state(p, 30.0, eq))
    u = {"M_A1": 0.0, "M_A2": 0.0, "M_B1": 1400.0, "M_B2": 600.0}
    out.append(("pitch_plane", pp.MODEL, vary(p, mu=np.linspace(0.3, 1.0, n)), x0, u,
                {"batch_params": True}, n, 2.0))  # fmt: skip
    pa = cabs.braking_params(p, load_preset(cabs.AbsParams, "abs", "basic"))
    xa = np.stack([np.asarray(cabs.initial_state(pa, v, eq)) for v in np.linspace(25, 35, n)])
    ua = {"M_B": 2000.0, "vehicle.M_A1": 0.0, "vehicle.M_A2": 0.0}
    out.append(("pitch_plane_abs", cabs.MODEL, pa, xa, ua, {"batch_x0": True}, n, 2.0))
    n = 16 if quick else 1000
    m = veh.MODEL
    pv = veh.vehicle_params("lfdm_sedan")
    xv = np.asarray(veh.static_equilibrium(m, pv, v=20.0)["x0"])
    pvb = vary(pv, **{"vehicle.front.spring.F_R": np.linspace(4e4, 6e4, n)})
    src = veh.input_table(m, [0.0, 100.0], M_drive=22.0)
    out.append(("vehicle lfdm_sedan", m, pvb, xv, src, {"batch_params": True}, n, 0.1))
    return out


def _batch_x(model: Any, p: Any, x0: Any, u: Any, t_end: float, flags: dict[str, Any],
             mode: str) -> Any:  # fmt: skip
    return simulate_batch(model, p, x0, u, t_end=t_end, dt=1e-3, save_every=50,
                          batch_mode=mode, **flags).x  # fmt: skip


def run(quick: bool) -> list[dict[str, Any]]:
    rows = []
    for name, model, p, x0, u, flags, n, t_end in _cases(quick):
        dt = 1e-3
        steps = n * round(t_end / dt)
        res = {}
        for mode in ("vmap", "map"):
            call = functools.partial(_batch_x, model, p, x0, u, t_end, flags, mode)

            t0 = time.perf_counter()
            res[mode] = np.asarray(block(call()))
            t_first = time.perf_counter() - t0
            w = best_time(call, repeat=2, min_time=0.0)
            rows.append(metric_row("batch_mode", f"{name} ({model.n_states} states), batch {n}, "
                                   f"{mode}: vehicle-steps/s", steps / w, "1/s"))  # fmt: skip
            rows.append(metric_row("batch_mode", f"{name}, {mode}: compile + first call",
                                   t_first, "s"))  # fmt: skip
        # per-state scale as in the vehicle's golden test: the largest magnitude over the
        # batch and run, floored at 1e-3 of the unit where a state stays near zero
        scale = np.maximum(np.max(np.abs(res["vmap"]), axis=(0, 1)), 1e-3)
        dev = float(np.max(np.abs(res["map"] - res["vmap"]) / scale))
        rows.append(metric_row("batch_mode", f"{name}: max |map - vmap| / state scale", dev, "-"))
        rows.append(metric_row("batch_mode", f"{name}: auto chooses", 0.0,
                               batch_mode_for(model)))  # fmt: skip
        print(rows[-6:], flush=True)
    return rows
