"""Demo: first estimates of chapters 3 and 4 -- acceleration/braking limits, truck overturning,
and the linear single-track model's stability and steady state over speed."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehdyn.analysis import longitudinal as lo
from vehdyn.analysis import overturning as ov
from vehdyn.analysis import single_track as st
from vehdyn.io.config import load_preset
from vehdyn.models.single_track import LinearSingleTrackParams
from vehdyn.plot import chapter3, chapter4
from vehdyn.plot.style import save

TITLE = "limits and handling: single-axle drive/braking, truck overturning, single-track model"
ORDER = 30


def run(out_dir: Path) -> list[str]:
    mu, h, L = 1.0, 0.55, 2.5
    a1, a2 = 0.5 * L, 0.5 * L
    rwd = float(lo.max_acceleration_rwd(mu, a1, a2, h))
    fwd = float(lo.max_acceleration_fwd(mu, a1, a2, h))
    files = [out_dir / "fig3_4_single_axle_drive.png", out_dir / "fig4_7_overturning_limit.png"]
    save(chapter3.fig_single_axle_drive(mu, h, L), files[0])
    truck = {"m": 13000.0, "c_R": 1.6e6, "s": 2.0, "h1": 0.8, "h2": 1.0}
    limit = ov.overturning_limit(**truck, c_W_star=5.0)
    save(chapter4.fig_overturning(**truck), files[1])
    p = load_preset(LinearSingleTrackParams, "single_track_linear", "fig4_14_car")
    delta0 = float(np.arctan(float(p.a1 + p.a2) / 100.0))
    files += [out_dir / "fig4_14_steady_state.png", out_dir / "eigenvalues_over_speed.png"]
    save(chapter4.fig_steady_state(p, delta0), files[2])
    save(chapter4.fig_eigenvalues(p), files[3])
    return [
        f"mu = 1, h = 0.55 m, 50/50 load: RWD {rwd:.2f} g, FWD {fwd:.2f} g (Eqs. 3.20, 3.21)",
        (
            f"truck (13 t, twin tires, c_W* = 5): overturns at {float(limit['ay_g']):.2f} g, "
            f"roll {np.rad2deg(float(limit['alpha'])):.1f} deg (Eq. 4.51)"
        ),
        (
            f"single-track car: {st.steering_tendency(p)}, v_ch = "
            f"{float(st.characteristic_speed(p)):.1f} m/s, unstable backwards beyond it"
        ),
        "files: " + ", ".join(str(f) for f in files),
    ]
