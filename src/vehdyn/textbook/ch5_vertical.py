"""Chapter 5 of the notes: vertical dynamics.

Reproduces table 5.1 and the optimal dampers (5.15)-(5.26) for the bus of table 5.2, the
free vibration (Fig. 5.2), the criteria (5.21)/(5.22) against numerical integration, vehdyn's
random track (Fig. 5.4), the optimisations of tables 5.3-5.6 with Figs. 5.5-5.8 and a
derivative-free cross-check, the sweep-sine constants (5.55)/(5.56) and the hydro-mount of
Fig. 5.10.  The optimisations (24 runs) take one to three minutes on two cores.
"""

from __future__ import annotations

import logging
from typing import Any

import numpy as np

CHAPTER = 5
TITLE = "vertical dynamics: quarter car, optimal characteristics, hydro-mount"

NOT_REPRODUCED = (
    (
        "Fig. 5.4: the notes' track profile 1 (not printed); vehdyn's track is its own draw, so "
        "the values of tables 5.3-5.6 and Figs. 5.5-5.8 are recomputed on another road and differ"
    ),
    (
        "Fig. 5.10: curves only (no numbers printed); the hydro-mount data of 5.4.2.2 are echoed "
        "(input rows)"
    ),
    "Figs. 5.1, 5.3, 5.9: sketches",
)
"""Printed figures and numbers of sections 5.1-5.4 that vehdyn does not reproduce."""

log = logging.getLogger(__name__)

# Tables 5.3-5.6 as printed: (road, load, p1..p5, comfort, safety[, spring travel])
NOTES_TABLES: dict[str, list[tuple[Any, ...]]] = {
    "5.3": [
        (1, "+", 35766, 0, 35766, 0, 0, 0.002886, 0.002669),
        (2, "+", 35763, 0, 35763, 0, 0, 0.025972, 0.024013),
        (3, "+", 35762, 0, 35762, 0, 0, 0.072143, 0.066701),
        (1, "-", 20298, 0, 20298, 0, 0, 0.003321, 0.003961),
        (2, "-", 20300, 0, 20300, 0, 0, 0.029889, 0.035641),
        (3, "-", 19974, 0, 19974, 0, 0, 0.083040, 0.098385),
    ],
    "5.4": [
        (1, "+", 16182, 0.000, 20028, 1.316, 0.9671, 0.000265, 0.001104),
        (2, "+", 52170, 2.689, 57892, 1.175, 0.6983, 0.009060, 0.012764),
        (3, "+", 1875, 3.048, 311773, 4.295, 0.0000, 0.040813, 0.050069),
        (1, "-", 13961, 0.000, 17255, 0.337, 0.9203, 0.000819, 0.003414),
        (2, "-", 16081, 0.808, 27703, 0.454, 0.6567, 0.012947, 0.031285),
        (3, "-", 9942, 0.227, 64345, 0.714, 0.0000, 0.060992, 0.090250),
    ],
    "5.5": [
        (1, "+", 68727, 0, 68727, 0, 0, 0.003854, 0.003673, 0.006339),
        (2, "+", 68666, 0, 68666, 0, 0, 0.034657, 0.033025, 0.057097),
        (3, "+", 72882, 0, 72882, 0, 0, 0.098961, 0.094431, 0.148757),
        (1, "-", 35332, 0, 35332, 0, 0, 0.004417, 0.004701, 0.006638),
        (2, "-", 35656, 0, 35656, 0, 0, 0.040049, 0.042507, 0.059162),
        (3, "-", 37480, 0, 37480, 0, 0, 0.112143, 0.116722, 0.155290),
    ],
    "5.6": [
        (1, "+", 175530, 12.89, 102997, 3.437, 0.4722, 0.001747, 0.002044, 0.005769),
        (2, "+", 204674, 5.505, 107498, 1.234, 0.6000, 0.015877, 0.018500, 0.050073),
        (3, "+", 327864, 4.844, 152732, 1.165, 0.5140, 0.064980, 0.068329, 0.116555),
        (1, "-", 66391, 5.244, 50353, 2.082, 0.5841, 0.002380, 0.003943, 0.005597),
        (2, "-", 37246, 0.601, 37392, 0.101, 0.5459, 0.024524, 0.033156, 0.059717),
        (3, "-", 89007, 1.668, 68917, 0.643, 0.3614, 0.085001, 0.102876, 0.125042),
    ],
}
TABLE_TITLES = {
    "5.3": "Table 5.3: linear spring and damper parameters optimised via G_K1",
    "5.4": "Table 5.4: nonlinear spring and damper characteristics optimised via G_K1",
    "5.5": "Table 5.5: linear spring and damper characteristics optimised via G_K2",
    "5.6": "Table 5.6: nonlinear spring and damper characteristics optimised via G_K2 (p5 <= 0.6)",
}
PARAM_UNITS = {"p1": "N s/m", "p2": "s/m", "p3": "N s/m", "p4": "s/m", "p5": "-"}

# Fig. 5.10: amplitudes [m] and frequencies [Hz] (the notes do not print them)
HYDRO_AMPLITUDES = np.array([0.1, 0.2, 0.5, 1.0, 2.0]) * 1e-3
HYDRO_FREQUENCIES = np.linspace(1.0, 50.0, 50)
SWEEP_F0, SWEEP_FE, SWEEP_N = 1.0, 50.0, 200


def reproduce(rep: Any) -> None:
    _basic_tuning(rep)
    _track(rep)
    results = _optimisation(rep)
    _optimisation_figures(rep, results)
    _cross_check(rep, results)
    _frequency(rep)


# -- 5.2 ------------------------------------------------------------------------------------------


def _basic_tuning(rep: Any) -> None:
    from vehdyn.analysis.vertical import (
        body_constants,
        comfort_integral,
        integral_criteria,
        optimal_dampers,
        safety_integral,
        wheel_constants,
    )
    from vehdyn.core.simulate import simulate
    from vehdyn.models.quarter_car import (
        BODY_MODEL,
        WHEEL_MODEL,
        BodyOscillatorParams,
        WheelOscillatorParams,
        bus,
    )
    from vehdyn.plot.vertical import free_vibration_figure

    src = "table 5.2, after table 5.3"
    for load, ref_c, d_ref in (("loaded", 400_000.0, 35766.0), ("unloaded", 225_000.0, 20298.0)):
        p = bus(load)
        c_S = float(p.F_R / p.x_R)
        rep.add(
            f"spring rate c = F_R/x_R, {load}",
            computed=c_S,
            unit="N/m",
            kind="derived",
            source=src,
            reference=ref_c,
        )
        M, m, c_T = float(p.M), float(p.m), float(p.c_T)
        dB, wB = body_constants(M, c_S, d_ref)
        dW, wW = wheel_constants(m, c_S, c_T, d_ref)
        s51 = f"table 5.1 with table 5.2 ({load}), d = {d_ref:g} N s/m of table 5.3"
        rep.add(f"delta_B, {load}", computed=dB, unit="1/s", kind="computed", source=s51)
        rep.add(f"omega_B0, {load}", computed=wB, unit="rad/s", kind="computed", source=s51)
        rep.add(f"delta_W, {load}", computed=dW, unit="1/s", kind="computed", source=s51)
        rep.add(f"omega_W0, {load}", computed=wW, unit="rad/s", kind="computed", source=s51)
        for key, eq in zip(
            ("opt1", "opt2", "opt3", "opt4"), ("5.15", "5.16", "5.24", "5.26"), strict=True
        ):
            rep.add(
                f"(d_S)_{key}, {load}",
                computed=optimal_dampers(M, m, c_S, c_T)[key],
                unit="N s/m",
                kind="computed",
                source=f"Eq. ({eq}) with table 5.2 ({load})",
            )

    # Fig. 5.2 and (5.21)/(5.22) against numerical integration (loaded bus)
    p = bus("loaded")
    M, m, c_S, c_T = float(p.M), float(p.m), float(p.F_R / p.x_R), float(p.c_T)
    opt = optimal_dampers(M, m, c_S, c_T)
    road = {"z_R": 0.0, "zd_R": 0.0}
    curves = []
    for factor in (0.25, 0.5, 1.0, 2.0, 4.0):
        d = factor * opt["opt1"]
        r = simulate(
            BODY_MODEL,
            BodyOscillatorParams(M=M, c_S=c_S, d_S=d),
            {"z_B": 1.0, "v_B": 0.0},
            road,
            t_end=60.0,
            dt=2e-3,
            strict=True,
        )
        err2 = float(integral_criteria(r.t, r["z_B"] ** 2))
        sel = r.t <= 5.0
        curves.append((f"delta/omega_0 = {factor:g}, eps_G^2 = {err2:.3f} s", r["z_B"][sel]))
        num = float(integral_criteria(r.t, ((c_S * r["z_B"]) ** 2 + (M * r["a_B"]) ** 2) / M**2))
        rep.add(
            f"comfort integral (5.21), z_B0 = 1 m, d = {factor:g} (d_S)_opt1",
            computed=num,
            reference=comfort_integral(1.0, M, c_S, d),
            unit="m^2/s^3",
            kind="computed",
            source="Eq. (5.21) (reference: closed form; computed: RK4 2 ms, t_E = 60 s)",
        )
        rw = simulate(
            WHEEL_MODEL,
            WheelOscillatorParams(m=m, c_S=c_S, d_S=factor * opt["opt4"], c_T=c_T),
            {"z_W": 0.01, "v_W": 0.0},
            road,
            t_end=4.0,
            dt=2e-4,
            strict=True,
        )
        rep.add(
            f"safety integral (5.22), z_W0 = 0.01 m, d = {factor:g} (d_S)_opt4",
            computed=float(integral_criteria(rw.t, rw["F_zD"] ** 2)),
            reference=safety_integral(0.01, m, c_S, c_T, factor * opt["opt4"]),
            unit="N^2 s",
            kind="computed",
            source="Eq. (5.22) (reference: closed form; computed: RK4 0.2 ms, t_E = 4 s)",
        )
    t = r.t[sel]
    rep.save_figure(
        free_vibration_figure(t, curves, title="Fig. 5.2: damped vibration (bus body, loaded)"),
        "fig_5_2_free_vibration",
    )


def _track(rep: Any) -> None:
    from vehdyn.plot.vertical import track_figure
    from vehdyn.road.obstacle_track import notes_track

    tr = notes_track(1)
    s = np.linspace(0.0, 160.0, 8001)
    z = np.asarray(tr.z(s))
    rep.save_figure(track_figure(s, z, title="Fig. 5.4: vehdyn's track profile 1"), "fig_5_4_track")
    rep.add(
        "track 1: largest |z_R| over 160 m",
        computed=float(np.max(np.abs(z))),
        unit="m",
        kind="computed",
        source="section 5.3.2 (vehdyn's random draw, docs/vertical.md)",
    )
    rep.add(
        "track 1: rms z_R over 160 m",
        computed=float(np.sqrt(np.mean(z**2))),
        unit="m",
        kind="computed",
        source="section 5.3.2 (vehdyn's random draw, docs/vertical.md)",
    )


# -- 5.3 ------------------------------------------------------------------------------------------


def _optimisation(rep: Any) -> dict[str, Any]:
    from vehdyn.analysis.damper_optimisation import TABLES, notes_tables

    results = notes_tables(strict=False, gradient="reverse")
    for name, rows in results.items():
        with_travel = name in ("5.5", "5.6")
        header = ["road", "load", "p1", "p2", "p3", "p4", "p5", "comfort", "safety"]
        if with_travel:
            header.append("s. travel")
        header.append("converged")
        table_rows = []
        for (k, load, res), ref in zip(rows, NOTES_TABLES[name], strict=True):
            assert (k, load) == ref[:2]
            row: list[Any] = [k, load, *[round(v, 4) for v in res.row()], res.comfort, res.safety]
            if with_travel:
                row.append(res.travel)
            row.append("yes" if res.converged else "NO")
            table_rows.append(row)
            tag = f"table {name}, road {k}, load {load}"
            for i, pn in enumerate(("p1", "p2", "p3", "p4", "p5")):
                # linear tables optimise d = p1 only; p3 = p1 and p2 = p4 = p5 = 0 by construction
                forced = TABLES[name]["linear"] and pn != "p1"
                rep.add(
                    f"{tag}: {pn}",
                    computed=res.p[pn],
                    reference=ref[2 + i],
                    unit=PARAM_UNITS[pn],
                    kind="identity" if forced else "computed",
                    source=TABLE_TITLES[name],
                )
            rep.add(
                f"{tag}: comfort",
                computed=res.comfort,
                reference=ref[7],
                unit="-",
                kind="computed",
                source=TABLE_TITLES[name],
            )
            rep.add(
                f"{tag}: safety",
                computed=res.safety,
                reference=ref[8],
                unit="-",
                kind="computed",
                source=TABLE_TITLES[name],
            )
            if with_travel:
                rep.add(
                    f"{tag}: spring travel",
                    computed=res.travel,
                    reference=ref[9],
                    unit="-",
                    kind="computed",
                    source=TABLE_TITLES[name],
                )
            if not res.converged:
                log.warning("%s did not converge: %s", tag, res.message)
        rep.save_table(
            f"table_{name.replace('.', '_')}",
            header,
            table_rows,
            title=TABLE_TITLES[name] + " (vehdyn's tracks, docs/vertical.md)",
        )
    return results


def _find(results: dict[str, Any], table: str, track: int, load: str) -> Any:
    return next(r for (k, ll, r) in results[table] if k == track and ll == load)


def _run(res: Any, track: int, load: str) -> Any:
    from vehdyn.analysis.damper_optimisation import with_characteristics
    from vehdyn.core.simulate import simulate
    from vehdyn.models.quarter_car import MODEL, TrackInput, bus
    from vehdyn.road.obstacle_track import notes_track

    p = with_characteristics(bus("loaded" if load == "+" else "unloaded"), res.row())
    return simulate(
        MODEL,
        p,
        np.zeros(4),
        TrackInput(notes_track(track), 20.0),
        t_end=8.0,
        dt=1e-3,
        save_every=2,
        strict=True,
    )


def _optimisation_figures(rep: Any, results: dict[str, Any]) -> None:
    from vehdyn.analysis.damper_optimisation import with_characteristics
    from vehdyn.models.quarter_car import bus
    from vehdyn.plot.vertical import characteristics_figure, time_history_figure

    lin = _run(_find(results, "5.3", 2, "+"), 2, "+")
    non = _run(_find(results, "5.4", 2, "+"), 2, "+")
    rep.save_figure(
        time_history_figure(
            lin.t,
            [("linear (table 5.3)", lin["a_B"], ":"), ("nonlinear (table 5.4)", non["a_B"], "-")],
            ylabel="body acceleration [m/s^2]",
            title="Fig. 5.5: body accelerations, G_K1, track 2, loaded",
        ),
        "fig_5_5_body_acceleration",
    )
    x = np.linspace(-0.1, 0.1, 401)
    curves = []
    for k in (1, 2, 3):
        p = with_characteristics(bus("loaded"), _find(results, "5.4", k, "+").row())
        F = np.asarray(p.spring_force(x) - p.M * p.g)
        curves.append((f"track {k}, p5 = {float(p.p5):.3f}", 1e3 * x, F / 1e3))
    rep.save_figure(
        characteristics_figure(
            curves,
            xlabel="spring travel x [mm]",
            ylabel="F_F - M g [kN]",
            title="Fig. 5.6: optimal springs, loaded, G_K1",
        ),
        "fig_5_6_spring_characteristics",
    )
    g1 = _run(_find(results, "5.4", 2, "+"), 2, "+")
    g2 = _run(_find(results, "5.6", 2, "+"), 2, "+")
    rep.save_figure(
        time_history_figure(
            g1.t,
            [
                ("G_K1 (table 5.4)", 1e3 * g1["x_S"], "--"),
                ("G_K2 (table 5.6)", 1e3 * g2["x_S"], "-"),
            ],
            ylabel="spring travel x [mm]",
            title="Fig. 5.7: spring travels on profile 2, loaded",
        ),
        "fig_5_7_spring_travel",
    )
    v = np.linspace(-1.0, 1.0, 401)
    curves = []
    for load in ("+", "-"):
        for k in (1, 2, 3):
            p = with_characteristics(
                bus("loaded" if load == "+" else "unloaded"), _find(results, "5.6", k, load).row()
            )
            curves.append((f"track {k}, load {load}", v, np.asarray(p.damper_force(v)) / 1e3))
    rep.save_figure(
        characteristics_figure(
            curves,
            xlabel="damper velocity v [m/s]",
            ylabel="F_D [kN]",
            title="Fig. 5.8: optimal dampers of table 5.6",
        ),
        "fig_5_8_damper_characteristics",
    )
    # checkable statements of section 5.3.5
    t53 = {(k, ll): r for k, ll, r in results["5.3"]}
    t55 = {(k, ll): r for k, ll, r in results["5.5"]}
    t54 = {(k, ll): r for k, ll, r in results["5.4"]}
    src = "section 5.3.5 (1 = holds, 0 = does not)"
    rep.add(
        "loaded more comfortable than unloaded (table 5.3, all tracks)",
        computed=float(all(t53[k, "+"].comfort < t53[k, "-"].comfort for k in (1, 2, 3))),
        reference=1,
        unit="-",
        kind="computed",
        source=src,
    )
    rep.add(
        "loaded safer than unloaded (table 5.3, all tracks)",
        computed=float(all(t53[k, "+"].safety < t53[k, "-"].safety for k in (1, 2, 3))),
        reference=1,
        unit="-",
        kind="computed",
        source=src,
    )
    rep.add(
        "nonlinear improves comfort (table 5.4 vs 5.3, all rows)",
        computed=float(all(t54[key].comfort < t53[key].comfort for key in t53)),
        reference=1,
        unit="-",
        kind="computed",
        source=src,
    )
    rep.add(
        "G_K2 raises the optimal damping (table 5.5 vs 5.3, all rows)",
        computed=float(all(t55[key].p["p1"] > t53[key].p["p1"] for key in t53)),
        reference=1,
        unit="-",
        kind="computed",
        source=src,
    )
    # the three statements of issue 17 (investigated: docs/vertical.md, "Statements of 5.3.5")
    t56 = {(k, ll): r for k, ll, r in results["5.6"]}
    rep.add(
        "G_K2 worsens comfort and safety (table 5.5 vs 5.3, all rows)",
        computed=float(
            all(t55[k].comfort > t53[k].comfort and t55[k].safety > t53[k].safety for k in t53)
        ),
        reference=1,
        unit="-",
        kind="computed",
        source=src + "; 'the judging numbers ... have worsened' (5.3.5.3)",
    )

    def _share_below(rows_a: dict[Any, Any], rows_b: dict[Any, Any]) -> float:
        pairs = [(rows_a[k].comfort, rows_b[k].comfort) for k in rows_b]
        pairs += [(rows_a[k].safety, rows_b[k].safety) for k in rows_b]
        return float(np.mean([a < b for a, b in pairs]))

    def _printed(name: str) -> dict[Any, Any]:
        return {
            (r[0], r[1]): type("Row", (), {"comfort": r[7], "safety": r[8]})
            for r in NOTES_TABLES[name]
        }

    rep.add(
        "share of comfort and safety parts of table 5.6 below table 5.3 ('in most cases')",
        computed=_share_below(t56, t53),
        reference=_share_below(_printed("5.6"), _printed("5.3")),  # 9 of 12 in the notes
        unit="-",
        kind="computed",
        source="section 5.3.5.3 (reference: the share in the notes' printed tables); "
        "vehdyn's track: not the optimiser (multi-start: docs/vertical.md)",
    )
    t54_p5 = {key: t54[key].p["p5"] for key in t54}
    linear_only_on_3 = all((t54_p5[k, ll] < 0.05) == (k == 3) for k, ll in t54_p5)
    rep.add(
        "linear spring (p5 = 0) only on profile 3, strongly progressive (p5 > 0.5) on 1 and 2 "
        "(table 5.4)",
        computed=float(linear_only_on_3 and all(t54_p5[k, ll] > 0.5 for k, ll in t54_p5 if k < 3)),
        reference=1,
        unit="-",
        kind="computed",
        source="section 5.3.5.2, Fig. 5.6; p5 on track 3: "
        + ", ".join(f"{ll} {t54_p5[3, ll]:.3f}" for ll in ("+", "-"))
        + " (vehdyn's track: not the optimiser, docs/vertical.md)",
    )


def _cross_check(rep: Any, results: dict[str, Any]) -> None:
    """One nonlinear row (table 5.6, track 1, loaded) again with Powell (no gradients)."""
    from vehdyn.analysis.damper_optimisation import optimise
    from vehdyn.models.quarter_car import bus
    from vehdyn.road.obstacle_track import notes_track

    ref = _find(results, "5.6", 1, "+")
    start = _find(results, "5.5", 1, "+").row()
    pw = optimise(
        bus("loaded"),
        notes_track(1),
        criterion="G_K2",
        linear=False,
        start=start,
        p5_max=0.6,
        method="Powell",
        maxiter=4000,
        strict=False,
    )
    src = "table 5.6 road 1 loaded: L-BFGS-B with jax.grad (reference) vs Powell (computed)"
    for pn in ("p1", "p2", "p3", "p4", "p5"):
        rep.add(
            f"cross-check Powell: {pn}",
            computed=pw.p[pn],
            reference=ref.p[pn],
            unit=PARAM_UNITS[pn],
            kind="computed",
            source=src,
        )
    rep.add(
        "cross-check Powell: G_K2",
        computed=pw.value,
        reference=ref.value,
        unit="-",
        kind="computed",
        source=src,
    )
    rep.add(
        "cross-check Powell: evaluations",
        computed=pw.n_evaluations,
        reference=ref.n_evaluations,
        unit="-",
        kind="computed",
        source=src,
    )


# -- 5.4 ------------------------------------------------------------------------------------------


def _frequency(rep: Any) -> None:
    from vehdyn.analysis.frequency import stepped_sine, sweep_constants, sweep_response
    from vehdyn.elements import notes_hydromount
    from vehdyn.plot.vertical import dynamic_stiffness_figure

    c = sweep_constants(SWEEP_F0, SWEEP_FE, SWEEP_N)
    s = f"Eqs. (5.55), (5.56) with f_0 = {SWEEP_F0} Hz, f_E = {SWEEP_FE} Hz, N = {SWEEP_N}"
    rep.add("sweep sine q", computed=c["q"], unit="-", kind="computed", source=s)
    rep.add(
        "sweep sine q/p",
        computed=c["q_over_p"],
        unit="1/s",
        kind="computed",
        source=s + " (sign corrected)",
    )
    rep.add("sweep sine p", computed=c["p"], unit="s", kind="computed", source=s)
    rep.add(
        "sweep sine duration t_(N+1)", computed=c["duration"], unit="s", kind="computed", source=s
    )

    hm = notes_hydromount()
    for name, unit, ref in (
        ("m_F", "kg", 25.0),
        ("c_T", "N/m", 125_000.0),
        ("d_F", "N s/m", 750.0),
        ("c_F", "N/m", 100_000.0),
        ("s_F", "m", 0.0002e-3),
    ):
        src = "section 5.4.2.2"
        if name == "s_F":
            src += " (printed 0.0002 mm; vehdyn reads 0.0002 m, docs/vertical.md)"
        rep.add(
            f"hydro-mount {name}",
            computed=float(getattr(hm, name)),
            reference=ref,
            unit=unit,
            kind="input",
            source=src,
        )
    resp = stepped_sine(hm, HYDRO_FREQUENCIES, HYDRO_AMPLITUDES, max_dt=2e-3)
    sw = sweep_response(hm, [1e-3], f_0=SWEEP_F0, f_E=SWEEP_FE, N=SWEEP_N, max_dt=2e-3)
    rep.save_figure(
        dynamic_stiffness_figure(resp, sweep=sw, title="Fig. 5.10: hydro-mount (s_F = 0.2 mm)"),
        "fig_5_10_hydromount",
    )
    rows = []
    for j, A in enumerate(resp.A):
        k = int(np.argmax(resp.psi_deg[j]))
        rows.append(
            [
                1e3 * A,
                float(resp.f[k]),
                float(resp.psi_deg[j, k]),
                float(resp.c_dyn[j].max() / 1e3),
                float(resp.c_dyn[j, 0] / 1e3),
            ]
        )
        rep.add(
            f"hydro-mount A = {1e3 * A:g} mm: peak dissipation angle",
            computed=resp.psi_deg[j, k],
            unit="deg",
            kind="computed",
            source="Fig. 5.10 (stepped sine)",
        )
        rep.add(
            f"hydro-mount A = {1e3 * A:g} mm: frequency of the peak",
            computed=resp.f[k],
            unit="Hz",
            kind="computed",
            source="Fig. 5.10 (stepped sine)",
        )
    rep.save_table(
        "fig_5_10_summary",
        ["A [mm]", "f(psi max) [Hz]", "psi max [deg]", "c_dyn max [N/mm]", "c_dyn at 1 Hz [N/mm]"],
        rows,
        title="Fig. 5.10: hydro-mount, stepped sine",
    )
