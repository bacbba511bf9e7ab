"""The powertrain and brake components as blocks (:mod:`vehdyn.core.block`).

* :data:`DRIVELINE` -- engine, clutch, gearbox, differentials
  (:mod:`vehdyn.powertrain.driveline`); reads the wheel speeds ``omega`` (4,), writes
  ``M_drive`` (4,): ``("driveline.M_drive", "vehicle.M_drive")``,
  ``("vehicle.omega", "driveline.omega")``;
* :data:`BRAKES` -- brake hydraulics (:mod:`vehdyn.powertrain.brakes`): foot force ``F_pedal``
  and parking brake ``park`` in, calliper torque demand ``M_demand`` (4,) (to the ABS modulator,
  or straight to ``vehicle.M_brake`` without ABS) and the parking torque ``M_park`` (4,) (to
  ``vehicle.M_brake``: it bypasses the modulator) out.

Corner order ``fl, fr, rl, rr`` (:data:`vehdyn.core.signals.CORNERS`).
"""

from __future__ import annotations

from typing import Any

from vehdyn.core.block import Block
from vehdyn.core.signals import CORNERS, Signal, SignalLayout
from vehdyn.powertrain import brakes as bk
from vehdyn.powertrain import driveline as dl

__all__ = ["BRAKES", "DRIVELINE", "corner"]

DIFFS = ("front", "rear", "centre")


def corner(name: str, unit: str, doc: str) -> Signal:
    """A per-corner signal (shape (4,), labels ``fl, fr, rl, rr``)."""
    return Signal(name, unit, doc, shape=(4,), labels=(CORNERS,))


def _d(nt: Any) -> dict[str, Any]:
    return nt._asdict()


DRIVELINE_STATES = SignalLayout.of(
    "DrivelineState",
    ("omega_e", "rad/s", "engine speed"),
    ("q_idle", "rad", "integral of the idle controller's speed error"),
    ("z_cl", "rad", "clutch (or converter lock-up) contact deflection"),
    ("omega_c", "rad/s", "carrier speed (gearbox output after the final drive)"),
    ("gear", "-", "continuous gear state"),
    ("shift", "-", "shift-direction latch"),
    ("theta", "rad", "driveline twist at the carrier"),
    Signal("z_lock", "rad", "differential clutch-pack deflections", shape=(3,), labels=(DIFFS,)),
)
DRIVELINE_INPUTS = SignalLayout.of(
    "DrivelineInput",
    ("throttle", "-", "accelerator pedal, 0..1"),
    ("tq_red", "-", "engine torque reduction request (TCS, ESC), 0..1"),
    ("clutch", "-", "clutch pedal, 1 = pressed (open)"),
    ("gear_cmd", "-", "manual gear (0 = automatic)"),
    ("xi_cmd", "-", "front share of the drive torque (split = 'controlled')"),
    corner("omega", "rad/s", "wheel spin rates"),
)
DRIVELINE_OUTPUTS = SignalLayout.of(
    "DrivelineOutput",
    corner("M_drive", "N m", "drive torque on each wheel"),
    ("n_e", "rpm", "engine speed"),
    ("T_e", "N m", "engine torque"),
    ("M_cl", "N m", "coupling torque on the engine (clutch; converter pump + lock-up)"),
    ("M_in", "N m", "gearbox input torque (clutch; converter turbine + lock-up)"),
    ("slip_cl", "rad/s", "coupling slip speed, engine - gearbox input"),
    ("nu", "-", "speed ratio gearbox input / engine"),
    ("T_s", "N m", "driveline torque at the carrier"),
    ("P_e", "W", "engine power"),
    ("P_wheels", "W", "power delivered to the wheels"),
    ("P_loss", "W", "driveline losses (clutch, gearbox, damping, locking torques)"),
)


def _dl_rhs(t: Any, x: Any, u: Any, p: dl.DrivelineParams) -> dict[str, Any]:
    return dl.driveline_rhs(_d(x), _d(u), p)


def _dl_out(t: Any, x: Any, u: Any, p: dl.DrivelineParams) -> dict[str, Any]:
    y = dl.driveline_outputs(_d(x), _d(u), p)
    return {k: y[k] for k in DRIVELINE_OUTPUTS.names}  # (engine speed, gear: the states)


DRIVELINE = Block(
    name="driveline",
    states=DRIVELINE_STATES,
    inputs=DRIVELINE_INPUTS,
    outputs=DRIVELINE_OUTPUTS,
    params_type=dl.DrivelineParams,
    rhs=_dl_rhs,
    output_fn=_dl_out,
    feedthrough={
        "M_drive": ("omega", "xi_cmd"),
        "T_s": ("omega", "xi_cmd"),
        "P_wheels": ("omega", "xi_cmd"),
        "T_e": ("throttle", "tq_red"),
        "P_e": ("throttle", "tq_red"),
        "M_cl": ("clutch",),
        "M_in": ("clutch",),
        "P_loss": ("omega", "xi_cmd", "clutch"),
    },
    description="engine, launch clutch or torque converter, gearbox with shift schedule, differentials",
)

BRAKE_STATES = SignalLayout.of("BrakeState", ("p_mc", "Pa", "master-cylinder pressure"))
BRAKE_INPUTS = SignalLayout.of(
    "BrakeInput",
    ("F_pedal", "N", "foot force on the brake pedal"),
    ("park", "-", "parking brake lever, 0..1"),
)
BRAKE_OUTPUTS = SignalLayout.of(
    "BrakeOutput",
    corner("M_demand", "N m", "calliper torque demanded by the hydraulics"),
    corner("M_park", "N m", "parking brake torque"),
    ("p_rear", "Pa", "rear calliper pressure behind the proportioning valve"),
)


def _bk_rhs(t: Any, x: Any, u: Any, p: bk.BrakeSystemParams) -> dict[str, Any]:
    return {"p_mc": bk.master_cylinder_rate(x.p_mc, u.F_pedal, p)}


def _bk_out(t: Any, x: Any, u: Any, p: bk.BrakeSystemParams) -> dict[str, Any]:
    return {
        "M_demand": bk.wheel_torque_demand(x.p_mc, p),
        "M_park": bk.parking_torque(u.park, p),
        "p_rear": bk.rear_pressure(x.p_mc, p),
    }


BRAKES = Block(
    name="brakes",
    states=BRAKE_STATES,
    inputs=BRAKE_INPUTS,
    outputs=BRAKE_OUTPUTS,
    params_type=bk.BrakeSystemParams,
    rhs=_bk_rhs,
    output_fn=_bk_out,
    feedthrough={"M_park": ("park",)},
    description="pedal, booster, master cylinder, proportioning valve, callipers, parking brake",
)
