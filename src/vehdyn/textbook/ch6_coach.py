"""Chapter 6.2 of the notes: the travel coach of Table 6.1, empty and fully laden.

* 6.2.1, Table 6.1: the data of the presets ``coach_empty`` / ``coach_laden`` (``input`` rows:
  vehdyn echoes them);
* 6.2.2, Fig. 6.6: roll steer of the front and rear axle from the coach's axle tables
  (:func:`vehdyn.analysis.roll_steer.roll_steer`);
* 6.2.4, Fig. 6.8: step steer at 80 km/h with the steering-wheel angles of the notes (90 deg
  empty, 135 deg laden; 0.1 s rise, ISO 7401): steady roll angle laden vs empty ("50 % larger"),
  overshoots of a_y, yaw rate and side slip (larger laden), and the wheel loads with the first
  lift-off of a wheel (time and corner) where one occurs.

6.2.3 (Fig. 6.7, steady-state cornering) is not run: see :data:`NOT_REPRODUCED`.

The notes print Table 6.1 and the text; the coach's axles, springs, dampers and tires are
vehdyn's own choices (preset provenance), so the figures are vehdyn's coach, not the notes'
curves.  The empty and laden coach share one compiled simulator (the same model; the laden
data differ in values only).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from vehdyn.core.signals import CORNERS
from vehdyn.textbook.registry import Reproduction

CHAPTER = 6
TITLE = "Coach with different loading conditions (6.2)"

LOADINGS = ("empty", "laden")
V_STEP = 80.0 / 3.6  # m/s, 6.2.4
STEER_DEG = {"empty": 90.0, "laden": 135.0}  # steering-wheel angles of 6.2.4
RISE_TIME = 0.1  # s, 10-90 % of the real step (ISO 7401: 0.05 ... 0.15 s)
T_START, T_END = 0.5, 5.0  # s: the step and the horizon of the step-steer runs
LIFT_OFF_SHARE = 0.01
"""A wheel has lifted off when its load falls below this share of its static load (the tire's
radial force is exactly zero off the ground; 1 % marks the loss of contact independent of the
output sampling)."""
NOTE = "vehdyn's coach (presets coach_empty / coach_laden: Table 6.1 + own axles, tires, springs)"

NOT_REPRODUCED = (
    (
        "6.2.3, Fig. 6.7: steady-state cornering of the coach on R = 100 m (lift-off of the inner "
        "front wheel at a_y = 0.4 g empty / 0.35 g laden, laden slightly more understeering) -- "
        "not run: the ISO 4138 run of vehdyn's coach (speed ramp to 23 m/s in 40 s) fails at "
        "t = 39.6 s when the coach overturns, and a run that stops at the limit was not finished "
        "in this session"
    ),
    (
        "Figs. 6.6-6.8: the notes' coach model (axle hardpoints, tires, springs, dampers not "
        "printed) -- the curves are vehdyn's coach with Table 6.1's mass, CG and inertia"
    ),
)
"""Printed figures and numbers of 6.2 that vehdyn does not reproduce."""


@functools.cache
def coach(loading: str) -> Any:
    """The coach as a test vehicle of the manoeuvres (full 3-D vehicle, twin rear tires)."""
    from vehdyn.manoeuvres.full_vehicle import full_vehicle
    from vehdyn.models.vehicle import load_vehicle

    data = load_vehicle(f"coach_{loading}")
    return full_vehicle(
        f"coach_{loading}_3d",
        data,
        description=f"travel coach of Table 6.1, {loading}, full 3-D vehicle, rear-wheel drive",
    )


def lift_off(
    t: Any, F_z: Any, *, static: Any = None, share: float = LIFT_OFF_SHARE
) -> tuple[float, str] | None:
    """First lift-off of a wheel: ``(time [s], corner)`` where a wheel load ``F_z`` ``(n_t, 4)``
    [N] first falls below ``share`` of its static load ``static`` (4,) [N] (default: the
    loads at ``t[0]``, the start of a run from the equilibrium), or ``None``."""
    fz = np.asarray(F_z, dtype=float)
    ref = fz[0] if static is None else np.asarray(static, dtype=float)
    below = fz < share * ref
    if not np.any(below):
        return None
    k = int(np.argmax(np.any(below, axis=1)))
    j = int(np.argmax(below[k]))
    return float(np.asarray(t)[k]), CORNERS[j]


def _table_6_1(rep: Reproduction) -> None:
    from vehdyn.models.vehicle import load_vehicle

    notes = {
        "empty": (12500.0, 3.800, 1.500, 12500.0, 155000.0, 155000.0, 0.0),
        "laden": (18000.0, 3.860, 1.600, 15400.0, 200550.0, 202160.0, 250.0),
    }
    names = ("mass", "CG behind the front axle", "CG height", "Theta_xx", "Theta_yy", "Theta_zz",
             "Theta_xz")  # fmt: skip
    units = ("kg", "m", "m", "kg m^2", "kg m^2", "kg m^2", "kg m^2")
    for loading in LOADINGS:
        c = load_vehicle(f"coach_{loading}").chassis
        th = np.asarray(c.Theta)
        vals = (c.m, c.a1, c.h_cg, th[0, 0], th[1, 1], th[2, 2], th[0, 2])
        for n, u, val, ref in zip(names, units, vals, notes[loading], strict=True):
            rep.add(
                f"6.2.1 Table 6.1, {loading} coach: {n}", computed=float(val), unit=u,
                kind="input", source=f"preset coach_{loading} (echoes Table 6.1)", reference=ref,
            )  # fmt: skip


def _roll_steer(rep: Reproduction) -> None:
    from vehdyn.analysis.roll_steer import roll_steer
    from vehdyn.models.vehicle import load_vehicle
    from vehdyn.plot.chapter6 import fig6_6

    phi = np.radians(np.linspace(-6.0, 6.0, 25))
    rs = roll_steer(load_vehicle("coach_empty"), phi)
    small = np.abs(phi) <= math.radians(2.0)
    slope = {ax: float(np.polyfit(phi[small], rs[ax][small], 1)[0]) for ax in ("front", "rear")}
    src = (
        "6.2.2, Fig. 6.6; roll steer from the coach's axle tables (analysis.roll_steer), slope "
        f"over |roll| <= 2 deg; {NOTE} (the rear hardpoints were laid out for a notable roll "
        "steer, as the text says)"
    )
    rep.add(
        "6.2.2 roll steer of the front axle, d delta / d roll", computed=slope["front"],
        unit="rad/rad", kind="computed", source=src,
        reference="about 0 (hardly any steering movement at roll motions)",
    )  # fmt: skip
    rep.add(
        "6.2.2 roll steer of the rear axle, d delta / d roll", computed=slope["rear"],
        unit="rad/rad", kind="computed", source=src,
        reference="> 0, notable (the rear axle steers with the front wheels: roll understeer)",
    )  # fmt: skip
    rep.add(
        "6.2.2 roll steer rear / front (magnitudes)",
        computed=abs(slope["rear"]) / max(abs(slope["front"]), 1e-12), unit="-",
        kind="computed", source=src, reference="> 1 (the rear axle steers notably more)",
    )  # fmt: skip
    rep.save_figure(
        fig6_6(rs, title="Fig. 6.6: roll steer of the coach (-- front, - rear)"),
        "fig6_6_coach_roll_steer",
    )


def step_runs(t_end: float = T_END) -> dict[str, dict[str, np.ndarray]]:
    """The step steers of 6.2.4 (80 km/h, 90 deg empty / 135 deg laden): standard channels."""
    import vehdyn
    from vehdyn.control.open_loop import RampStep
    from vehdyn.core.inputs import ConstantInput

    runs = {}
    for loading in LOADINGS:
        veh = coach(loading)
        amp = math.radians(STEER_DEG[loading])
        steer = RampStep(t_start=T_START, amplitude=amp, rate=0.8 * amp / RISE_TIME)
        inputs = veh.inputs(
            delta_sw=steer,
            F_drive=ConstantInput(np.asarray(veh.road_load(V_STEP))),
            F_brake=ConstantInput(np.asarray(0.0)),
        )  # constant throttle (ISO 7401): the road load at the test speed
        x0 = veh.model.state_vector(veh.initial_state(V_STEP))
        res = vehdyn.simulate(
            veh.model, veh.params, x0, inputs, t_end=t_end, dt=veh.dt, strict=True
        )
        runs[loading] = veh.channels(res)
    return runs


def _step_steer(rep: Reproduction) -> None:
    from vehdyn.manoeuvres import metrics as mt
    from vehdyn.plot.chapter6 import fig6_8

    runs = step_runs()
    src = (
        f"6.2.4, Fig. 6.8; step steer 80 km/h, {RISE_TIME:g} s rise at t = {T_START:g} s, "
        f"constant throttle, {T_END:g} s; {NOTE}"
    )
    m = {}
    for loading, ch in runs.items():
        names = ("yaw_rate", "a_y", "beta", "roll")
        m[loading] = mt.step_response(ch["t"], ch["delta_sw"], {n: ch[n] for n in names})
        d = STEER_DEG[loading]
        rep.add(
            f"6.2.4 step steer {d:g} deg, {loading}: steady lateral acceleration",
            computed=m[loading]["a_y"].steady / 9.81, unit="g", kind="computed", source=src,
            reference="comparable empty and laden (the reason for 90 / 135 deg)",
        )  # fmt: skip
        for n, u, f in (("roll", "deg", math.degrees), ("yaw_rate", "deg/s", math.degrees),
                        ("beta", "deg", math.degrees)):  # fmt: skip
            rep.add(
                f"6.2.4 step steer {d:g} deg, {loading}: steady {n}",
                computed=f(m[loading][n].steady), unit=u, kind="computed", source=src,
            )  # fmt: skip
        rep.add(
            f"6.2.4 step steer {d:g} deg, {loading}: roll gradient (steady roll / steady a_y)",
            computed=math.degrees(m[loading]["roll"].steady) / (m[loading]["a_y"].steady / 9.81),
            unit="deg/g", kind="computed", source=src,
        )  # fmt: skip
        for n in ("a_y", "yaw_rate", "beta"):
            rep.add(
                f"6.2.4 step steer {d:g} deg, {loading}: overshoot of {n}",
                computed=100.0 * m[loading][n].overshoot, unit="%", kind="computed", source=src,
            )  # fmt: skip
        lo = lift_off(ch["t"], ch["F_z"])
        rep.add(
            f"6.2.4 step steer {d:g} deg, {loading}: smallest wheel load / its static load ("
            + ("no wheel lifts off)" if lo is None else f"{lo[1]} lifts off)"),
            computed=float(np.min(ch["F_z"] / ch["F_z"][0])), unit="-", kind="computed",
            source=src + f"; lift-off: below {LIFT_OFF_SHARE:g} of the static load",
        )  # fmt: skip
        if lo is not None:
            rep.add(
                f"6.2.4 step steer {d:g} deg, {loading}: first wheel lift-off ({lo[1]}), time "
                "after the start of the step",
                computed=lo[0] - T_START, unit="s", kind="computed", source=src,
            )  # fmt: skip
    e, la = m["empty"], m["laden"]
    rep.add(
        "6.2.4 steady roll angle, laden / empty", computed=la["roll"].steady / e["roll"].steady,
        unit="-", kind="computed", source=src, reference=1.5,
    )  # fmt: skip
    rep.add(
        "6.2.4 steady lateral acceleration, laden / empty",
        computed=la["a_y"].steady / e["a_y"].steady, unit="-", kind="computed", source=src,
        reference="about 1 (comparable values)",
    )  # fmt: skip
    for n in ("a_y", "yaw_rate", "beta"):
        rep.add(
            f"6.2.4 overshoot of {n}, laden minus empty", unit="percentage points",
            computed=100.0 * (la[n].overshoot - e[n].overshoot), kind="computed", source=src,
            reference="> 0 (the laden coach is not damped as well: higher exceeds)",
        )  # fmt: skip
    rep.save_figure(
        fig6_8(
            runs, styles={"empty": "--", "laden": "-"},
            labels={k: f"{k}, {STEER_DEG[k]:g} deg" for k in LOADINGS},
            title="Fig. 6.8: step steer at 80 km/h, coach (-- empty 90 deg, - laden 135 deg)",
        ),
        "fig6_8_coach_step_steer",
    )  # fmt: skip


def reproduce(rep: Reproduction) -> None:
    _table_6_1(rep)
    _roll_steer(rep)
    _step_steer(rep)
