"""Foundation benchmark: 4-state nonlinear single-track model, 10 s at 1 ms with RK4."""

from __future__ import annotations

from typing import Any

import numpy as np

from common import simulation_row
from vehdyn import simulate, simulate_batch, vary
from vehdyn.core.inputs import StepInput
from vehdyn.io.config import load_preset
from vehdyn.models.single_track_lag import MODEL, SingleTrackLagParams


def run(quick: bool) -> list[dict[str, Any]]:
    p = load_preset(SingleTrackLagParams, "single_track_lag", "compact_car")
    x0 = np.zeros(4)
    steer = {"delta": StepInput(0.5, 0.0, 0.02)}
    t_end, dt = 10.0, 1e-3
    n_batch = 100 if quick else 1000
    speeds = np.linspace(10.0, 40.0, n_batch)
    pb = vary(p, v=speeds)
    kw = {"t_end": t_end, "dt": dt, "save_every": 100}

    def single() -> Any:
        return simulate(MODEL, p, x0, steer, **kw).x

    def batch() -> Any:
        return simulate_batch(MODEL, pb, x0, steer, batch_params=True, **kw).x

    return [
        simulation_row(
            model="single_track_lag (RK4)",
            states=4,
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
            batch=batch,
            batch_size=n_batch,
            target_rtf=3000,
            target_batch=1e7,
        )
    ]
