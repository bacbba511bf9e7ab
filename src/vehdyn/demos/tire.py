"""Demo: the TMeasy passenger-car tire: characteristics and a slip-angle step on the test rig."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehdyn.io.config import load_preset
from vehdyn.models.tire_rig import TireRigParams, sweep
from vehdyn.plot.style import save
from vehdyn.plot.tire import plot_rig_transient, plot_tire_overview
from vehdyn.tire import TMeasyParams, combined_forces

TITLE = "TMeasy tire: characteristics and test-rig step (passenger car 205/55 R16)"
ORDER = 20

PRESET = "passenger_car_205_55R16"


def run(out_dir: Path) -> list[str]:
    p = load_preset(TMeasyParams, "tire", PRESET)
    save(plot_tire_overview(p, name=f"TMeasy tire {PRESET}"), out_dir / "tire_overview.png")
    rig = TireRigParams(tire=p, v=20.0, mu=1.0)
    a = np.deg2rad(4.0)
    t = np.array([0.0, 0.05, 0.0500001, 0.4])
    res = sweep(rig, alpha=(t, np.array([0.0, 0.0, a, a])), t_end=0.4, save_every=1)
    res.raise_if_failed()
    res.save(out_dir / "tire_rig_step")
    save(plot_rig_transient(res), out_dir / "tire_rig_step.png")
    fy = np.asarray(res["F_y"])
    fss = float(np.asarray(res["F_y_ss"])[-1])
    t_arr = np.asarray(res.t)
    k63 = int(np.argmax(fy >= fss * (1 - np.exp(-1.0))))
    fzn = float(np.asarray(p.Fz_N))
    fmx = float(combined_forces(float(np.asarray(p.sMx_N)), 0.0, fzn, p).F_x)
    return [
        f"F_z^N = {fzn:.0f} N: F_x^M = {fmx:.0f} N at s_x = {float(np.asarray(p.sMx_N)):.2f}",
        (
            f"4 deg slip-angle step at 20 m/s: F_y -> {fss:.0f} N, 63 % reached after "
            f"{(t_arr[k63] - 0.05) * 1e3:.0f} ms ({(t_arr[k63] - 0.05) * 20.0:.2f} m travelled)"
        ),
        (
            f"files: {out_dir / 'tire_overview.png'}, {out_dir / 'tire_rig_step.png'}, "
            f"{out_dir / 'tire_rig_step.csv'}"
        ),
    ]
