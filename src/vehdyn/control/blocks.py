"""The chassis controllers as blocks: :data:`WHEEL_ABS`, :data:`TCS`, :data:`ESC`.

Connections to the vehicle (:mod:`vehdyn.models.vehicle`, corner order ``fl, fr, rl, rr``)::

    ("vehicle.omega", "abs.omega"), ("vehicle.yaw_rate", "abs.yaw_rate"),
    ("vehicle.beta", "abs.beta"), ("vehicle.steer", "abs.steer"),   # steer: when the vehicle has it
    ("brakes.M_demand", "abs.M_demand"), ("tcs.M_tcs", "abs.M_demand"),   # summed
    ("esc.M_esc", "abs.M_esc"),                     # ESC requests: the ABS holds the ESC's slip
    ("abs.M_brake", "vehicle.M_brake"), ("brakes.M_park", "vehicle.M_brake"),
    ("vehicle.omega", "tcs.omega"), ("vehicle.v_x", "tcs.v_x"), ("vehicle.yaw_rate", "tcs.yaw_rate"),
    ("vehicle.v_x", "esc.v_x"), ("vehicle.yaw_rate", "esc.yaw_rate"), ("vehicle.beta", "esc.beta"),
    ("tcs.tq_red", "driveline.tq_red"), ("esc.tq_red", "driveline.tq_red"),   # summed, clipped

:func:`chassis_connections` returns this list (with the driveline's and the driver's signals).
"""

from __future__ import annotations

from typing import Any

from vehdyn.control import esc as esc_mod
from vehdyn.control import tcs as tcs_mod
from vehdyn.control import wheel_abs as wa
from vehdyn.core.block import Block
from vehdyn.core.signals import CORNERS, Signal, SignalLayout

__all__ = ["ESC", "TCS", "WHEEL_ABS", "chassis_connections"]


def _corner(name: str, unit: str, doc: str) -> Signal:
    return Signal(name, unit, doc, shape=(4,), labels=(CORNERS,))


def _d(nt: Any) -> dict[str, Any]:
    return nt._asdict()


def _pick(y: dict[str, Any], layout: SignalLayout) -> dict[str, Any]:
    return {k: y[k] for k in layout.names}


WHEEL_ABS_OUT = SignalLayout.of(
    "WheelAbsOutput",
    _corner("M_brake", "N m", "brake torque acting"),
    _corner("mode", "-", "valve: -1 decrease, 0 hold, 1 increase"),
    _corner("slip", "-", "slip against the per-wheel reference speed"),
)

WHEEL_ABS = Block(
    name="wheel_abs",
    states=SignalLayout.of(
        "WheelAbsState",
        _corner("M", "N m", "brake torque set by the modulator"),
        _corner("cycle", "-", "control-cycle flag"),
        _corner("valve1", "-", "valve dead time, first stage"),
        _corner("valve2", "-", "valve dead time, second stage (acting valve position)"),
        _corner("omega_f", "rad/s", "wheel-speed differentiator filter"),
        _corner("a_mu", "m/s^2", "friction estimate per wheel"),
        ("v_ref", "m/s", "vehicle reference speed"),
        ("a_est", "m/s^2", "vehicle deceleration estimate"),
    ),
    inputs=SignalLayout.of(
        "WheelAbsInput",
        _corner("omega", "rad/s", "wheel-speed sensors"),
        ("yaw_rate", "rad/s", "yaw-rate sensor"),
        ("beta", "rad", "side-slip angle (estimate)"),
        _corner("steer", "rad", "road-wheel steer angles"),
        _corner("M_demand", "N m", "brake torque demand (hydraulics, TCS)"),
        _corner("M_esc", "N m", "brake torque requests of the ESC"),
    ),
    outputs=WHEEL_ABS_OUT,
    params_type=wa.WheelAbsParams,
    rhs=lambda t, x, u, p: wa.wheel_abs_rhs(_d(x), _d(u), p),
    output_fn=lambda t, x, u, p: _pick(wa.wheel_abs_outputs(_d(x), _d(u), p), WHEEL_ABS_OUT),
    feedthrough={
        "mode": ("omega", "yaw_rate", "beta", "steer", "M_demand", "M_esc"),
        "slip": ("omega", "yaw_rate", "beta", "steer"),
    },
    description="ABS per wheel (section 3.3.5) with select-low, dead time and per-wheel estimates",
)

TCS = Block(
    name="tcs",
    states=SignalLayout.of(
        "TcsState",
        _corner("s_f", "-", "filtered drive slip"),
        ("r", "-", "integral part of the engine torque reduction"),
    ),
    inputs=SignalLayout.of(
        "TcsInput",
        _corner("omega", "rad/s", "wheel-speed sensors"),
        ("v_x", "m/s", "vehicle speed"),
        ("yaw_rate", "rad/s", "yaw-rate sensor"),
    ),
    outputs=SignalLayout.of(
        "TcsOutput",
        _corner("M_tcs", "N m", "brake torque requests"),
        ("tq_red", "-", "engine torque reduction request"),
        _corner("slip", "-", "filtered drive slips"),
    ),
    params_type=tcs_mod.TcsParams,
    rhs=lambda t, x, u, p: tcs_mod.tcs_rhs(_d(x), _d(u), p),
    output_fn=lambda t, x, u, p: tcs_mod.tcs_outputs(_d(x), _d(u), p),
    feedthrough={"M_tcs": ("v_x",)},
    description="traction control: engine torque reduction and brake on a spinning wheel",
)

ESC = Block(
    name="esc",
    states=SignalLayout.of("EscState", ("e_f", "rad/s", "filtered yaw-rate error")),
    inputs=SignalLayout.of(
        "EscInput",
        ("v_x", "m/s", "vehicle speed"),
        ("yaw_rate", "rad/s", "yaw-rate sensor"),
        ("delta_sw", "rad", "steering-wheel angle"),
        ("beta", "rad", "side-slip angle (estimate)"),
    ),
    outputs=SignalLayout.of(
        "EscOutput",
        _corner("M_esc", "N m", "brake torque requests"),
        ("tq_red", "-", "engine torque reduction request"),
        ("yaw_ref", "rad/s", "reference yaw rate"),
        ("yaw_err", "rad/s", "filtered yaw-rate error"),
    ),
    params_type=esc_mod.EscParams,
    rhs=lambda t, x, u, p: esc_mod.esc_rhs(_d(x), _d(u), p),
    output_fn=lambda t, x, u, p: esc_mod.esc_outputs(_d(x), _d(u), p),
    description="ESC: yaw-rate reference, side-slip limit, one-wheel brake, engine reduction",
)


def chassis_connections(
    vehicle: str = "vehicle",
    *,
    driveline: str | None = "driveline",
    brakes: str = "brakes",
    abs_: str | None = "abs",
    tcs: str | None = "tcs",
    esc: str | None = "esc",
    steer: bool = False,
) -> list[tuple[str, str]]:
    """The connections of the module docstring for the blocks present (``None``: left out;
    without ABS the hydraulics' demand goes to the vehicle directly).  ``steer``: the vehicle
    has the road-wheel angles ``steer`` (4,) for the ABS's wheel references (the full vehicle;
    not the straight-line rig, whose ``abs.steer`` input then stays an input, zero)."""
    v = vehicle
    c: list[tuple[str, str]] = [(f"{brakes}.M_park", f"{v}.M_brake")]
    if driveline:
        c += [(f"{driveline}.M_drive", f"{v}.M_drive"), (f"{v}.omega", f"{driveline}.omega")]
    if abs_:
        c += [
            (f"{v}.omega", f"{abs_}.omega"),
            (f"{v}.yaw_rate", f"{abs_}.yaw_rate"),
            (f"{v}.beta", f"{abs_}.beta"),
            (f"{brakes}.M_demand", f"{abs_}.M_demand"),
            (f"{abs_}.M_brake", f"{v}.M_brake"),
        ]
        if steer:
            c.append((f"{v}.steer", f"{abs_}.steer"))
    else:
        c += [(f"{brakes}.M_demand", f"{v}.M_brake")]
    sink = f"{abs_}.M_demand" if abs_ else f"{v}.M_brake"
    if tcs:
        c += [(f"{v}.omega", f"{tcs}.omega"), (f"{v}.v_x", f"{tcs}.v_x"),
              (f"{v}.yaw_rate", f"{tcs}.yaw_rate"), (f"{tcs}.M_tcs", sink)]  # fmt: skip
        if driveline:
            c.append((f"{tcs}.tq_red", f"{driveline}.tq_red"))
    if esc:
        c += [(f"{v}.v_x", f"{esc}.v_x"), (f"{v}.yaw_rate", f"{esc}.yaw_rate"),
              (f"{v}.beta", f"{esc}.beta"),
              (f"{esc}.M_esc", f"{abs_}.M_esc" if abs_ else sink)]  # fmt: skip
        if driveline:
            c.append((f"{esc}.tq_red", f"{driveline}.tq_red"))
    return c
