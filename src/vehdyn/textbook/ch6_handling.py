"""Chapter 6.1 of the notes with the full 3-D vehicle: steady-state cornering (6.1.1, Fig. 6.1),
step steer (6.1.2, Figs. 6.2, 6.3) and the steering activity on random roads (6.1.3.2, Fig. 6.5).

The notes' cars are not given as data.  vehdyn runs its mid-size rear-wheel-driven car (preset
``midsize_rwd``: McPherson front axle with an anti-roll bar, semi-trailing-arm rear axle, open
differential on the rear axle; test vehicle ``midsize_rwd_3d``) and, for the anti-roll-bar
statement of 6.1.1, the same car without the front bar (``midsize_rwd_3d_no_arb``).  Each
statement of the text is a ``computed`` row: the quantity that decides it next to the notes'
statement.
"""

from __future__ import annotations

import math

import numpy as np

from vehdyn.textbook.registry import Reproduction

CHAPTER = 6
TITLE = "Standard driving manoeuvres with the 3-D vehicle (6.1.1, 6.1.2, 6.1.3.2)"

VEHICLE = "midsize_rwd_3d"  # with its front anti-roll bar
VEHICLE_NO_ARB = "midsize_rwd_3d_no_arb"
A_Y_REF = 6.0  # m/s^2: where the wheel-load differences and the understeer are compared
NOTE = "vehdyn's midsize_rwd, not the notes' car"

NOT_REPRODUCED = (
    (
        "Fig. 6.1: the notes' car (data not printed) -- the curves are vehdyn's midsize_rwd, with "
        "and without its front anti-roll bar; the statements are checked, not the printed curves"
    ),
    (
        "Fig. 6.3: the notes' passenger car (data not printed) and its steering amplitude -- "
        "midsize_rwd at 100 km/h and a_y = 4 m/s^2 (ISO 7401)"
    ),
    (
        "Fig. 6.5: the notes' roads and driver -- three roads of the notes' S0 range (1e-6, "
        "10e-6, 100e-6 m^3, w = 2) and vehdyn's lane-keeping driver"
    ),
    "6.1.1: front-driven vehicles cannot relieve the front axle at will (no FWD run made)",
)
"""Printed figures and numbers of 6.1 that vehdyn does not reproduce (6.2: ``ch6_coach``, 6.3:
``ch6_axles``)."""


def _at(ch: dict[str, np.ndarray], name: str, a_y: float) -> float:
    """Value of ``name`` at |a_y| = ``a_y`` on a quasi-steady run (a_y rises monotonically)."""
    ay = np.abs(ch["a_y"])
    k = int(np.argmax(ay))
    return float(np.interp(a_y, ay[: k + 1], np.asarray(ch[name])[: k + 1]))


def _load_difference(ch: dict[str, np.ndarray], axle: int, a_y: float) -> float:
    """Outer minus inner wheel load of an axle (0 front, 1 rear) at ``a_y`` (left turn)."""
    j = 2 * axle
    d = ch["F_z"][:, j + 1] - ch["F_z"][:, j]
    return _at({"a_y": ch["a_y"], "d": d}, "d", a_y)


def _local_gradient(ch: dict[str, np.ndarray], lo: float, hi: float) -> float:
    """d delta / d a_y [rad/(m/s^2)] (road wheel) fitted over ``lo <= |a_y| <= hi``."""
    ay = np.abs(ch["a_y"])
    m = (ay >= lo) & (ay <= hi)
    return float(np.polyfit(ay[m], ch["delta"][m], 1)[0])


def _steady_state_cornering(rep: Reproduction) -> None:
    from vehdyn.manoeuvres import iso4138
    from vehdyn.manoeuvres.vehicle import get_vehicle
    from vehdyn.plot.chapter6 import fig6_1

    runs, res = {}, {}
    for key, name in (("without", VEHICLE_NO_ARB), ("with", VEHICLE)):
        r = iso4138.constant_radius(get_vehicle(name), R=100.0, t_end=60.0)
        res[key] = r
        runs[f"{key} front anti-roll bar"] = r.runs["constant_radius"]
    ch0, ch1 = runs["without front anti-roll bar"], runs["with front anti-roll bar"]
    src = f"6.1.1, Fig. 6.1; ISO 4138 R = 100 m, speed ramp 0.4 m/s^2; {NOTE}"
    for key in ("without", "with"):
        m = res[key].metrics
        rep.add(
            f"6.1.1 understeer gradient, linear range, {key} front ARB (> 0: under-steering)",
            computed=m["understeer_gradient_deg_per_g"], unit="deg/g", kind="computed",
            source=src, reference="> 0 (the vehicle is under-steering and thus stable)",
        )  # fmt: skip
        rep.add(
            f"6.1.1 maximum lateral acceleration on R = 100 m, {key} front ARB",
            computed=m["a_y_max"], unit="m/s^2", kind="computed", source=src,
        )  # fmt: skip
    # "the inclination ... decides, according to (4.122) with (4.123)": the linear single-track
    # model from the same data (no roll steer, no kinematics: the difference is the axles')
    from vehdyn.analysis import single_track as st
    from vehdyn.analysis.vehicle_single_track import single_track_of
    from vehdyn.manoeuvres.vehicle import get_vehicle as _gv

    for key, name in (("without", VEHICLE_NO_ARB), ("with", VEHICLE)):
        data = _gv(name).params.vehicle.vehicle
        EG = float(st.understeer_gradient(single_track_of(data, v=15.0, a_x=0.4)))
        rep.add(
            f"6.1.1 understeer gradient, Eq. (4.122)/(4.123) of the single-track model from the "
            f"same data (axle loads at a_x = 0.4 m/s^2), {key} front ARB",
            computed=math.degrees(EG) * 9.81, unit="deg/g", kind="computed",
            source="Eqs. (4.122), (4.123) with single_track_of (no roll steer, no kinematics); "
            "compare the ISO 4138 row",
            reference=res[key].metrics["understeer_gradient_deg_per_g"],
        )  # fmt: skip
    # "weakly stable ... in the lower range, very stable but less sensitive in the limit"
    a_max = min(float(np.max(np.abs(ch0["a_y"]))), float(np.max(np.abs(ch1["a_y"]))))
    for key, ch in (("without", ch0), ("with", ch1)):
        ratio = _local_gradient(ch, 0.75 * a_max, 0.95 * a_max) / _local_gradient(ch, 0.5, 2.0)
        rep.add(
            f"6.1.1 d(delta)/d(a_y) near the limit / in the linear range, {key} front ARB",
            computed=ratio, unit="-", kind="computed", source=src,
            reference="> 1 (weakly stable at low a_y, very stable in the limit: degressive tire)",
        )  # fmt: skip
    # the anti-roll bar: wheel-load differences and understeer
    for axle, what, ref in ((0, "front", "> 1 (ARB raises it)"), (1, "rear", "< 1 (lowers it)")):
        rep.add(
            f"6.1.1 {what} wheel-load difference at a_y = {A_Y_REF:g} m/s^2, with / without "
            "front ARB",
            computed=_load_difference(ch1, axle, A_Y_REF) / _load_difference(ch0, axle, A_Y_REF),
            unit="-", kind="computed", source=src, reference=ref,
        )  # fmt: skip
    grow = [
        _at(ch, "delta", A_Y_REF) - _at(ch, "delta", 1.0) for ch in (ch1, ch0)
    ]  # more steering for the same a_y step at the same radius = more understeer
    rep.add(
        f"6.1.1 road-wheel angle added from a_y = 1 to {A_Y_REF:g} m/s^2, with / without front ARB",
        computed=grow[0] / grow[1], unit="-", kind="computed", source=src,
        reference="> 1 (more under-steering at increasing a_y with the ARB)",
    )  # fmt: skip
    # the limit: drifts out over the front axle -- front slip angles larger than the rear
    for key, ch in (("without", ch0), ("with", ch1)):
        k = int(np.argmax(np.abs(ch["a_y"])))
        sy = np.abs(np.asarray(ch["slip_y"][k]))
        rep.add(
            f"6.1.1 front / rear slip angle at the limit a_y_max, {key} front ARB",
            computed=float(np.mean(sy[:2]) / np.mean(sy[2:])), unit="-", kind="computed",
            source=src, reference="> 1 (drifts out of the curve over the front axle)",
        )  # fmt: skip
    rep.add(
        f"6.1.1 roll angle at a_y = {A_Y_REF:g} m/s^2 (without ARB), growing with a_y",
        computed=math.degrees(_at(ch0, "roll", A_Y_REF)), unit="deg", kind="computed",
        source=src,
        reference="larger with increasing a_y",
    )  # fmt: skip
    rep.add(
        "6.1.1 roll angle rises monotonically with a_y (1 = yes)",
        computed=float(np.all(np.diff(ch0["roll"][:: max(len(ch0["roll"]) // 50, 1)]) > 0)),
        unit="-", kind="computed", source=src, reference=1.0,
    )  # fmt: skip
    fig = fig6_1(
        runs, title="Fig. 6.1: steady-state cornering, R = 100 m, RWD mid-size car (midsize_rwd)"
    )
    rep.save_figure(fig, "fig6_1_steady_state_cornering")


def _step_steer(rep: Reproduction) -> None:
    from vehdyn.manoeuvres import iso7401
    from vehdyn.manoeuvres.vehicle import get_vehicle
    from vehdyn.plot.chapter6 import fig6_2, fig6_3

    r = iso7401.step_steer(
        get_vehicle(VEHICLE), v=100 / 3.6, a_y=4.0, rise_time=0.1, t_start=0.5, t_end=4.0
    )
    ch = r.runs["step"]
    m = r.metrics
    src = f"6.1.2, Fig. 6.3; ISO 7401 step, 100 km/h, a_y = 4 m/s^2, 0.1 s rise; {NOTE}"
    rate = float(np.max(np.abs(np.diff(ch["delta_sw"]) / np.diff(ch["t"]))))
    rep.add(
        "6.1.2 real step: steering-wheel rate of the step (Fig. 6.2)",
        computed=math.degrees(rate), unit="deg/s", kind="computed", source=src,
        reference="finite (a real step)",
    )  # fmt: skip
    statements = {
        "roll": "almost no overshoot",
        "a_y": "almost no overshoot",
        "yaw_rate": "small overshoot",
        "beta": "small overshoot",
    }
    for n, ref in statements.items():
        rep.add(
            f"6.1.2 step steer 100 km/h: overshoot of {n}",
            computed=100.0 * m[f"{n}_overshoot"], unit="%", kind="computed", source=src,
            reference=ref,
        )  # fmt: skip
    for n in ("yaw_rate", "a_y"):
        rep.add(
            f"6.1.2 step steer 100 km/h: response time (90 %) of {n}",
            computed=m[f"{n}_response_time"], unit="s", kind="computed", source=src + "; ISO 7401",
        )  # fmt: skip
    rep.add(
        "6.1.2 step steer 100 km/h: TB factor (peak time of yaw rate x steady side slip)",
        computed=math.degrees(abs(m["TB_factor"])), unit="deg s", kind="computed",
        source=src + "; ISO 7401",
    )  # fmt: skip
    rep.add(
        "6.1.2 step steer 100 km/h: steady yaw-rate gain per steering-wheel angle",
        computed=m["yaw_rate_gain"], unit="1/s", kind="computed", source=src + "; ISO 7401",
    )  # fmt: skip
    rep.save_figure(
        fig6_2(ch["t"], ch["delta_sw"], t_start=0.5, title="Fig. 6.2: real step input"),
        "fig6_2_step_input",
    )
    rep.save_figure(
        fig6_3(ch, title="Fig. 6.3: step steer, 100 km/h, RWD mid-size car (midsize_rwd)"),
        "fig6_3_step_steer",
    )


def _steering_activity(rep: Reproduction) -> None:
    from vehdyn.manoeuvres import straight_ahead
    from vehdyn.manoeuvres.vehicle import get_vehicle
    from vehdyn.plot.chapter6 import fig6_5

    S0 = (1e-6, 10e-6, 100e-6)
    r = straight_ahead.random_road(get_vehicle(VEHICLE), v=90 / 3.6, S0=S0, t_end=20.0)
    src = (
        "6.1.3.2, Fig. 6.5; 90 km/h, two random tracks (Eq. (6.1), isotropic coherence), w = 2, "
        f"lane-keeping driver (1 s preview, 5 cm dead band); {NOTE}"
    )
    for row in r.table:
        rep.add(
            f"6.1.3.2 steering-wheel angle std at 90 km/h, S0 = {row['S0'] * 1e6:g}e-6 m^3",
            computed=row["delta_sw_std_deg"], unit="deg", kind="computed", source=src,
        )  # fmt: skip
    rep.add(
        "6.1.3.2 steering activity, roughest / smoothest road (std ratio)",
        computed=r.table[-1]["delta_sw_std"] / r.table[0]["delta_sw_std"], unit="-",
        kind="computed", source=src,
        reference="> 1 (the track quality is reflected in the amount of steering actions)",
    )  # fmt: skip
    rep.save_figure(
        fig6_5(
            r.table, title="Fig. 6.5: steering activity at 90 km/h, RWD mid-size car (midsize_rwd)"
        ),
        "fig6_5_steering_activity",
    )


def reproduce(rep: Reproduction) -> None:
    _steady_state_cornering(rep)
    _step_steer(rep)
    _steering_activity(rep)
