"""Demo: step steer of the single-track model with tire lag (the foundation's reference model)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehdyn.core.inputs import StepInput
from vehdyn.core.simulate import simulate
from vehdyn.io.config import load_preset
from vehdyn.models.single_track_lag import MODEL, SingleTrackLagParams
from vehdyn.plot.style import save

TITLE = "step steer, single-track model with tire lag"
ORDER = 10


def run(out_dir: Path) -> list[str]:
    p = load_preset(SingleTrackLagParams, "single_track_lag", "compact_car")
    res = simulate(
        MODEL,
        p,
        np.zeros(4),
        {"delta": StepInput(0.5, 0.0, np.deg2rad(2.0))},
        t_end=5.0,
        dt=1e-3,
        save_every=10,
        strict=True,
    )
    res.save(out_dir / "step_steer.csv")
    save(res.plot(["delta", "v_y", "r", "a_y"], title=TITLE), out_dir / "step_steer.png")
    r_end = float(res["r"][-1])
    a_end = float(res["a_y"][-1])
    return [
        (
            f"steady yaw rate {r_end:.4f} rad/s, lateral acceleration {a_end:.3f} m/s^2 "
            f"at v = {float(p.v):.1f} m/s, delta = 2 deg"
        ),
        f"files: {out_dir / 'step_steer.csv'}, {out_dir / 'step_steer.png'}",
    ]
