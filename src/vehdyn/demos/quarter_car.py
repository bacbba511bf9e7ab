"""Demo: the bus quarter car of chapter 5 -- closed-form tuning, linear optimal damper, hydro-mount."""

from __future__ import annotations

from pathlib import Path

import numpy as np

TITLE = "quarter car of a bus: optimal dampers (chapter 5) and a hydro-mount"
ORDER = 50


def run(out_dir: Path) -> list[str]:
    from vehdyn.analysis.damper_optimisation import optimise, with_characteristics
    from vehdyn.analysis.frequency import stepped_sine
    from vehdyn.analysis.vertical import optimal_dampers
    from vehdyn.core.simulate import simulate
    from vehdyn.elements import notes_hydromount
    from vehdyn.models.quarter_car import MODEL, TrackInput, bus
    from vehdyn.plot.style import save
    from vehdyn.plot.vertical import dynamic_stiffness_figure, time_history_figure
    from vehdyn.road.obstacle_track import notes_track

    lines = []
    curves = []
    for load in ("loaded", "unloaded"):
        p = bus(load)
        c_S = float(p.F_R / p.x_R)
        opt = optimal_dampers(float(p.M), float(p.m), c_S, float(p.c_T))
        res = optimise(p, notes_track(1), criterion="G_K1", linear=True, start=3e4)
        lines.append(
            f"{load}: closed forms opt1..opt4 = "
            + ", ".join(f"{opt[k]:.0f}" for k in ("opt1", "opt2", "opt3", "opt4"))
            + f" N s/m; G_K1-optimal linear damper on track 1: {res.p['p1']:.0f} N s/m "
            f"(notes table 5.3: {35766 if load == 'loaded' else 20298})"
        )
        r = simulate(
            MODEL,
            with_characteristics(p, res.row()),
            np.zeros(4),
            TrackInput(notes_track(1), 20.0),
            t_end=8.0,
            dt=1e-3,
            save_every=2,
            strict=True,
        )
        curves.append((load, r["a_B"], "-" if load == "loaded" else ":"))
        r.save(out_dir / f"quarter_car_{load}.csv")
    fig = time_history_figure(
        r.t, curves, ylabel="body acceleration [m/s^2]", title="bus on track 1, optimal dampers"
    )
    save(fig, out_dir / "quarter_car_body_acceleration.png")
    resp = stepped_sine(
        notes_hydromount(),
        np.linspace(2.0, 40.0, 20),
        np.array([0.1, 0.5, 2.0]) * 1e-3,
        max_dt=2e-3,
    )
    save(dynamic_stiffness_figure(resp), out_dir / "hydromount.png")
    lines.append(
        f"hydro-mount: peak dissipation angle {resp.psi_deg.max():.1f} deg, dynamic stiffness "
        f"{resp.c_dyn.min() / 1e3:.0f}..{resp.c_dyn.max() / 1e3:.0f} N/mm"
    )
    lines.append(f"files in {out_dir}")
    return lines
