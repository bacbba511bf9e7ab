"""Chapter 6.3 of the notes: three rear-axle concepts for a passenger car (Figs. 6.9, 6.10).

The notes' mid-size car has a semi-trailing rear axle; "by accordingly changed data" it becomes a
trailing arm or a single wishbone.  vehdyn does the same with its rear-wheel-driven mid-size car
``midsize_rwd`` (semi-trailing arm ``sedan_rear_semi_trailing_arm``): the arm axis turned in plan
view into the y direction (``sedan_rear_trailing_arm``) or the x direction
(``sedan_rear_single_wishbone``), the spring and damper ratios kept (vehicle presets
``midsize_rwd_trailing_arm``, ``midsize_rwd_single_wishbone``; nothing else changed, "without
adaption of the other system parameters").

* Fig. 6.9: the rear-axle kinematics over the wheel travel (roll-centre height -- the roll
  support --, camber, toe, track change) from the hardpoints (:func:`vehdyn.kinematics.sweep.
  sweep_travel`);
* Fig. 6.10: steady-state cornering on R = 100 m (ISO 4138 constant radius with the
  path-following driver, the run of 6.1.1): steering angle, roll angle and the rear wheel-load
  difference over a_y.  The three cars share one compiled simulation (same model and table
  shapes; the data differ in values only) -- and that of Fig. 6.1.

Each statement of the text is a ``computed`` row.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from vehdyn.textbook.ch6_handling import _at, _load_difference
from vehdyn.textbook.registry import Reproduction

CHAPTER = 6
TITLE = "Different rear axle concepts for a passenger car (6.3)"

AXLES = {  # variant -> (hardpoint set, vehicle preset)
    "semi-trailing arm": ("sedan_rear_semi_trailing_arm", "midsize_rwd"),
    "single wishbone": ("sedan_rear_single_wishbone", "midsize_rwd_single_wishbone"),
    "trailing arm": ("sedan_rear_trailing_arm", "midsize_rwd_trailing_arm"),
}
STYLES = {"semi-trailing arm": "-", "single wishbone": "--", "trailing arm": ":"}  # as the notes
A_Y_REF = 6.0  # m/s^2: where roll and wheel-load differences are compared (as in 6.1.1)
T_END = 60.0  # s: the ISO 4138 run of 6.1.1 (7 -> 31 m/s), so its compile is shared
NOTE = "vehdyn's midsize_rwd with three rear axles, not the notes' car"

NOT_REPRODUCED = (
    (
        "Figs. 6.9, 6.10: the notes' car and axles (data not printed) -- the curves are vehdyn's "
        "midsize_rwd with its semi-trailing arm turned into a trailing arm and a single wishbone"
    ),
    (
        "6.3: in the linear range (0.5-2 m/s^2) the single wishbone is slightly more and the "
        "trailing arm slightly less understeering than the semi-trailing arm (the notes: the "
        "opposite), although the wheel-load differences and the roll angle change as the notes "
        "say: the camber gain of the axles (outer rear wheel to the road per roll 1.0 / 0.51 / "
        "-0.26 for trailing arm / semi-trailing arm / single wishbone) outweighs the load "
        "transfer in vehdyn's TMeasy tires there; at a_y = 6 m/s^2 the single wishbone needs "
        "less steering (0.94 of the semi-trailing arm's), the trailing arm about the same "
        "(0.995, not more); in the limit the single wishbone spins (side slip up to 87 deg: "
        "oversteer), but at its highest a_y the front slip angles are still 1.7 times the rear "
        "ones (the rear breaks away only after the peak)"
    ),
)
"""Printed figures and numbers of 6.3 that vehdyn does not reproduce."""


def vehicle(variant: str) -> Any:
    """The test vehicle of one rear-axle variant (``midsize_rwd_3d`` for the serial car)."""
    from vehdyn.manoeuvres.full_vehicle import full_vehicle
    from vehdyn.manoeuvres.vehicle import get_vehicle
    from vehdyn.models.vehicle import load_vehicle

    preset = AXLES[variant][1]
    if preset == "midsize_rwd":
        return get_vehicle("midsize_rwd_3d")  # the car of 6.1 (one equilibrium, one build)
    return _VEHICLES.setdefault(
        variant,
        full_vehicle(
            f"{preset}_3d",
            load_vehicle(preset),
            description=f"mid-size car, full 3-D vehicle, {variant} rear axle (preset {preset})",
            brake_front=0.7,
        ),
    )


_VEHICLES: dict[str, Any] = {}


def _kinematics(rep: Reproduction) -> None:
    from vehdyn.io.kinematics import load_hardpoints
    from vehdyn.kinematics.sweep import sweep_travel
    from vehdyn.plot.chapter6 import fig6_9

    s = np.linspace(-0.08, 0.08, 17)
    k0 = int(np.argmin(np.abs(s)))
    sweeps, rc = {}, {}
    for variant, (hp_name, _) in AXLES.items():
        sw = sweep_travel(load_hardpoints(hp_name), s)
        sweeps[variant] = {**sw.values, "travel": sw.grid}
        rc[variant] = float(sw["roll_center_z"][k0])
        src = f"6.3, Fig. 6.9; hardpoints {hp_name}, sweep over +-80 mm; {NOTE}"
        rep.add(
            f"6.3 rear roll-centre height at the design position, {variant}",
            computed=rc[variant], unit="m", kind="computed", source=src,
        )  # fmt: skip
        dcamber = float(sw.slopes["camber"][k0])  # rad/m, top outwards positive
        rep.add(
            f"6.3 rear camber change per jounce, {variant}",
            computed=math.degrees(dcamber) / 1e3, unit="deg/mm", kind="computed", source=src,
        )  # fmt: skip
        # body roll phi (outwards) tilts the outer wheel by +phi and jounces it by b phi: its
        # camber to the road is phi (1 + b dcamber/ds) -- < 1 leans it less out of the curve
        b = float(sw["cp_y"][k0])
        rep.add(
            f"6.3 rear outer wheel's camber to the road per body roll, {variant}",
            computed=1.0 + b * dcamber, unit="rad/rad", kind="computed",
            source=src + "; 1 + b dcamber/ds with b the half track of the contact points (the "
            "camber gain that explains the understeer rows below)",
        )  # fmt: skip
    share = (rc["semi-trailing arm"] - rc["trailing arm"]) / (
        rc["single wishbone"] - rc["trailing arm"]
    )
    rep.add(
        "6.3 roll support of the semi-trailing arm between trailing arm (0) and single wishbone "
        "(1): roll-centre height share",
        computed=share, unit="-", kind="computed",
        source=f"6.3, Fig. 6.9; roll-centre heights from the hardpoints; {NOTE}",
        reference="between 0 and 1 (a compromise between the trailing arm and the single "
        "wishbone)",
    )  # fmt: skip
    rep.save_figure(
        fig6_9(
            sweeps, styles=STYLES,
            title="Fig. 6.9: rear-axle kinematics (- semi-trailing arm, -- single wishbone, "
            ": trailing arm)",
        ),
        "fig6_9_rear_axle_kinematics",
    )  # fmt: skip


def cornering_runs(t_end: float = T_END) -> dict[str, Any]:
    """ISO 4138 constant radius R = 100 m of the three variants: the manoeuvre results."""
    from vehdyn.manoeuvres import iso4138

    return {v: iso4138.constant_radius(vehicle(v), R=100.0, t_end=t_end) for v in AXLES}


def _cornering(rep: Reproduction) -> None:
    from vehdyn.plot.chapter6 import fig6_1

    res = cornering_runs()
    ch = {v: r.runs["constant_radius"] for v, r in res.items()}
    src = f"6.3, Fig. 6.10; ISO 4138 R = 100 m, speed ramp 0.4 m/s^2; {NOTE}"
    semi, wish, trail = "semi-trailing arm", "single wishbone", "trailing arm"
    for v, r in res.items():
        rep.add(
            f"6.3 understeer gradient, linear range, {v}",
            computed=r.metrics["understeer_gradient_deg_per_g"], unit="deg/g", kind="computed",
            source=src,
        )  # fmt: skip
        rep.add(
            f"6.3 maximum lateral acceleration on R = 100 m, {v}",
            computed=r.metrics["a_y_max"], unit="m/s^2", kind="computed", source=src,
        )  # fmt: skip
        k = int(np.argmax(np.abs(ch[v]["a_y"])))
        sy = np.abs(np.asarray(ch[v]["slip_y"][k]))
        rep.add(
            f"6.3 front / rear slip angle at the limit a_y_max, {v}",
            computed=float(np.mean(sy[:2]) / np.mean(sy[2:])), unit="-", kind="computed",
            source=src,
            reference=("< 1 (oversteers in the limit range: the rear axle saturates first)"
                       if v == wish else None),
        )  # fmt: skip
        rep.add(
            f"6.3 largest side-slip angle of the run (a spin once the limit is passed), {v}",
            computed=math.degrees(float(np.max(np.abs(ch[v]["beta"])))), unit="deg",
            kind="computed", source=src,
            reference=("large (oversteers in the limit range)" if v == wish else None),
        )  # fmt: skip
    ug = {v: r.metrics["understeer_gradient_deg_per_g"] for v, r in res.items()}
    rep.add(
        "6.3 understeer gradient, trailing arm minus semi-trailing arm", unit="deg/g",
        computed=ug[trail] - ug[semi], kind="computed", source=src,
        reference="> 0 (the trailing-arm car is more understeering)",
    )  # fmt: skip
    rep.add(
        "6.3 understeer gradient, single wishbone minus semi-trailing arm", unit="deg/g",
        computed=ug[wish] - ug[semi], kind="computed", source=src,
        reference="< 0 (the understeer tendency is reduced)",
    )  # fmt: skip
    for v, ref in ((wish, "< 1 (the understeer tendency is reduced)"),
                   (trail, "> 1 (more understeering)")):  # fmt: skip
        rep.add(
            f"6.3 steering-wheel angle at a_y = {A_Y_REF:g} m/s^2, {v} / semi-trailing arm",
            computed=_at(ch[v], "delta_sw", A_Y_REF) / _at(ch[semi], "delta_sw", A_Y_REF),
            unit="-", kind="computed", source=src, reference=ref,
        )  # fmt: skip
    for axle, what, ref in (
        (1, "rear", "> 1 (higher roll support: larger rear wheel-load difference)"),
        (0, "front", "< 1 (reduced at the front axle)"),
    ):
        rep.add(
            f"6.3 {what} wheel-load difference at a_y = {A_Y_REF:g} m/s^2, single wishbone / "
            "semi-trailing arm",
            computed=_load_difference(ch[wish], axle, A_Y_REF)
            / _load_difference(ch[semi], axle, A_Y_REF),
            unit="-", kind="computed", source=src, reference=ref,
        )  # fmt: skip
    roll = {v: _at(c, "roll", A_Y_REF) for v, c in ch.items()}
    rep.add(
        f"6.3 roll angle at a_y = {A_Y_REF:g} m/s^2, trailing arm / semi-trailing arm",
        computed=roll[trail] / roll[semi], unit="-", kind="computed", source=src,
        reference="> 1 (the lack of roll support at the rear axle: larger roll angle)",
    )  # fmt: skip
    rep.save_figure(
        fig6_1(
            ch, styles=STYLES, rear_load_difference=True,
            title="Fig. 6.10: steady-state cornering, R = 100 m (- semi-trailing arm, -- single "
            "wishbone, : trailing arm)",
        ),
        "fig6_10_rear_axles_steady_state_cornering",
    )  # fmt: skip


def reproduce(rep: Reproduction) -> None:
    _kinematics(rep)
    _cornering(rep)
