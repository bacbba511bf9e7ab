"""Chapter 3, section 3.4 (drive and brake pitch) and the ABS of section 3.3.5.

Reproduces with the planar pitch model (:mod:`vehdyn.models.pitch_plane`, preset
``pitch_plane/compact_car``): the equilibrium loads of Eq. (3.54) found by the solver, the steady
brake and drive pitch per m/s^2 of acceleration (Eqs. (3.58)-(3.62)) with and without anti-dive /
anti-squat kinematics, the brake pitch pole (section 3.4.5), and straight braking from 100 km/h
on mu = 1.0, 0.5, 0.1 with a fixed brake distribution, with and without ABS
(:mod:`vehdyn.control.abs`), plus the dry stop with full anti-dive kinematics.  The notes print
formulas, not numbers, for these items: the ``reference`` column holds the closed forms
(Eq. (3.54)) and the bound ``v^2 / (2 mu g)`` of the stopping distance.
"""

from __future__ import annotations

import numpy as np

from vehdyn import tire
from vehdyn.analysis import pitch as ap
from vehdyn.control import abs as cabs
from vehdyn.io.config import load_preset
from vehdyn.models import pitch_plane as pp
from vehdyn.textbook.registry import Reproduction

CHAPTER = 3
TITLE = "drive and brake pitch (3.4), ABS braking (3.3.5)"

NOT_REPRODUCED = (
    (
        "section 3.4 prints formulas only; Tables 3.1, 3.2 (partial velocities, applied forces) "
        "are formed inside vehdyn's assembler, not printed"
    ),
    (
        "section 3.3.5 (ABS) prints no numbers or figures; vehdyn's braking runs have no notes' "
        "counterpart"
    ),
    "Figs. 3.8, 3.9: sketches",
)
"""Printed items of sections 3.3.5 and 3.4 that vehdyn does not reproduce."""

NU = 0.7
V0 = 100.0 / 3.6
M_B = 5000.0  # N m: the same panic demand on every road (over-brakes the front axle even when dry)


def reproduce(rep: Reproduction) -> None:
    from vehdyn.plot.pitch import plot_braking, plot_pitch_vs_deceleration

    car = load_preset(pp.PitchPlaneParams, "pitch_plane", "compact_car")
    ab = load_preset(cabs.AbsParams, "abs", "basic")
    eq = ap.equilibrium(car)
    ref = pp.static_loads(car)
    for key, what in (("F_z1", "front wheel load"), ("F_z2", "rear wheel load"),
                      ("F_F1", "front spring force"), ("F_F2", "rear spring force")):  # fmt: skip
        rep.add(f"equilibrium {what} (axle)", computed=eq[key], unit="N",
                kind="computed", source="Eq. (3.54), Newton solve",
                reference=float(ref[key]))  # fmt: skip

    # --- steady pitch per deceleration, kinematics variants
    s1, s2 = ap.full_anti_dive_slopes(car, NU)
    variants = {
        "no anti-dive": car,
        "50 % anti-dive/anti-lift": car.replace(
            kin1=pp.linear_kinematics(0.5 * s1, 0.0), kin2=pp.linear_kinematics(0.5 * s2, 0.0)
        ),
        "100 % anti-dive/anti-lift": car.replace(
            kin1=pp.linear_kinematics(s1, 0.0), kin2=pp.linear_kinematics(s2, 0.0)
        ),
    }
    torques = np.linspace(0.0, 4000.0, 9)
    decel: list[float] = []
    pitch: dict[str, list[float]] = {}
    for label, p in variants.items():
        e = eq if p is car else ap.equilibrium(p)
        rows = [ap.steady_pitch(p, M_B1=NU * m, M_B2=(1 - NU) * m, eq=e) for m in torques]
        pitch[label] = [r["beta_A"] for r in rows]
        if not decel:
            decel = [-r["a_x"] for r in rows]
        rep.add(f"steady brake pitch per deceleration, {label}",
                computed=np.rad2deg(rows[-1]["beta_A"] / -rows[-1]["a_x"]), unit="deg/(m/s^2)",
                kind="computed", source="Eqs. (3.58)-(3.62), nu = 0.7")  # fmt: skip
        ad = ap.anti_dive(p, NU)
        rep.add(f"anti-dive share front, {label}", computed=ad["front"], unit="-",
                kind="identity", source="1 - F_F1^a / F_z1^a, Eqs. (3.59)")  # fmt: skip
        if label != "no anti-dive":
            pole = ap.pitch_pole(p, eq=e)
            rep.add(f"brake pitch pole height, {label}", computed=pole["h_P"], unit="m",
                    kind="computed", source="section 3.4.5, Fig. 3.9")  # fmt: skip
    drive = ap.steady_pitch(car, M_A2=1500.0, eq=eq)
    rep.add("steady drive pitch per acceleration, rear drive", unit="deg/(m/s^2)",
            computed=np.rad2deg(drive["beta_A"] / drive["a_x"]), kind="computed",
            source="Eqs. (3.58)-(3.62)")  # fmt: skip
    rep.save_figure(
        plot_pitch_vs_deceleration(decel, pitch, title="steady brake pitch, nu = 0.7"),
        "ch3_pitch_vs_deceleration",
    )

    # --- braking from 100 km/h
    table = []
    dry_runs = {}
    for mu in (1.0, 0.5, 0.1):  # the notes' mu: the peak coefficient of the road
        runs = {}
        mu_rel = float(tire.relative_friction(mu, car.tire1))  # the model's relative friction
        for enabled in (True, False):
            p = cabs.braking_params(car.replace(mu=mu_rel), ab.replace(enabled=enabled))
            res, m = cabs.braking_test(p, v0=V0, M_B=M_B, eq=eq)
            label = "ABS" if enabled else "no ABS"
            runs[label] = res
            table.append([mu, label, "none", m["x_stop"], m["x_bound"], m["a_mean"],
                          m["kappa1_mean"], m["kappa2_mean"], m["kappa_peak"], m["locked_share"],
                          np.rad2deg(m["beta_max"])])  # fmt: skip
            rep.add(f"stopping distance 100 km/h, mu = {mu}, {label}", computed=m["x_stop"],
                    unit="m", kind="computed", source="section 3.3.5; reference: v^2/(2 mu g)",
                    reference=m["x_bound"])  # fmt: skip
            rep.add(f"mean deceleration, mu = {mu}, {label}", computed=m["a_mean"],
                    unit="m/s^2", kind="computed", source="v0^2 / (2 x_stop)",
                    reference=mu * float(car.g))  # fmt: skip
        if mu == 1.0:
            dry_runs = dict(runs)
        rep.save_figure(
            plot_braking(runs, R=float(car.R), title=f"braking from 100 km/h, mu = {mu}"),
            f"ch3_braking_mu{mu:g}",
        )
    pad = variants["100 % anti-dive/anti-lift"]
    p = cabs.braking_params(pad, ab)
    res, m = cabs.braking_test(p, v0=V0, M_B=M_B, eq=ap.equilibrium(pad))
    dry_runs["ABS, 100 % anti-dive"] = res
    table.append([1.0, "ABS", "100 % anti-dive", m["x_stop"], m["x_bound"], m["a_mean"],
                  m["kappa1_mean"], m["kappa2_mean"], m["kappa_peak"], m["locked_share"],
                  np.rad2deg(m["beta_max"])])  # fmt: skip
    rep.add("largest pitch, dry ABS stop, 100 % anti-dive", computed=np.rad2deg(m["beta_max"]),
            unit="deg", kind="computed", source="section 3.4.4")  # fmt: skip
    rep.add("largest pitch, dry ABS stop, no anti-dive", unit="deg", kind="computed",
            source="section 3.4.4", computed=table[0][-1])  # fmt: skip
    rep.save_figure(
        plot_braking(dry_runs, R=float(car.R), title="dry road: ABS, no ABS, anti-dive"),
        "ch3_braking_dry_antidive",
    )
    rep.save_table(
        "ch3_braking",
        ["mu (peak)", "brakes", "kinematics", "x_stop [m]", "v^2/(2 mu g) [m]", "a_mean [m/s^2]",
         "kappa_front_mean", "kappa_rear_mean", "kappa_peak", "locked share", "pitch max [deg]"],
        table,
        title="Straight braking from 100 km/h, fixed distribution 70 % front (section 3.3.5)",
    )  # fmt: skip
