"""Braking manoeuvres: straight-line stop, braking in a turn, throttle-off in a turn, µ-split.

* :func:`straight_stop` (ISO 21994 style): from ``v0`` the brake force demand rises to its full
  value within ``rise_time`` (brake robot, :class:`~vehdyn.control.open_loop.RampStep`), the
  drive force drops to zero; steering held at zero (``steering = "fixed"``).  Metrics:
  stopping distance and time, mean fully developed deceleration, lateral deviation, yaw.
* :func:`in_turn` (ISO 7975 braking in a turn) and :func:`throttle_off` (ISO 9816 power-off
  reaction): steady circular driving on radius ``R`` at ``a_y`` (the path-following driver and
  the speed controller bring the car there), then, from that state, the steering wheel is held
  at its steady value and the brake is applied to the target deceleration (or the drive force is
  released); metrics: yaw rate and side slip 1 s after the event, change of path curvature,
  lateral deviation from the circle.
* :func:`mu_split` (ISO 14512 style): straight-line braking with the left and right wheels on
  different friction (a :class:`~vehdyn.road.analytic.MuSplit` road), steering wheel held at zero
  (the open-loop "steering fixed" variant) and no ABS: the yaw the unequal brake forces cause,
  the lateral deviation, the stopping distance.  Needs a plant with per-wheel road friction
  (the full 3-D vehicle; :meth:`TestVehicle.on_road`).

Turn manoeuvres: the characteristic values 1 s after the event (ISO 7975 / ISO 9816 use the
values at ``t_n = 1 s``): yaw-rate ratio ``r(t_n) / r_0``, yaw-angle deviation from the steady
turn ``psi(t_n) - psi_0 - r_0 t_n``, side-slip change, mean longitudinal deceleration over the
first second, and the radial offset from the circle at the end.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

import vehdyn
from vehdyn.control.driver import constant_speed
from vehdyn.control.open_loop import RampStep
from vehdyn.core.errors import ParameterError
from vehdyn.core.inputs import ConstantInput, StepInput
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.closed_loop import closed_loop, lateral_driver_for, speed_driver_for
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle
from vehdyn.road.paths import circle

__all__ = ["in_turn", "straight_stop", "throttle_off"]


def _check(func: str, name: str, v: Any, unit: str) -> float:
    if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
        raise ParameterError(f"{func}: {name} = {v!r} [{unit}]: expected a finite number > 0")
    return float(v)


def straight_stop(
    veh: TestVehicle,
    *,
    v: float = 100.0 / 3.6,
    F_brake: float | None = None,
    rise_time: float = 0.2,
    t_brake: float = 1.0,
    t_end: float | None = None,
) -> ManoeuvreResult:
    """Straight-line stop from ``v`` [m/s] (module docstring).

    ``F_brake`` [N]: the brake force demand (default: the vehicle's ``F_brake_max``, full
    braking); ``rise_time`` [s] from 0 to the full demand.
    """
    f = "braking straight"
    v = _check(f, "v", v, "m/s")
    F = veh.F_brake_max if F_brake is None else _check(f, "F_brake", F_brake, "N")
    rise_time = _check(f, "rise_time", rise_time, "s")
    a_est = min(F / veh.mass, 12.0)
    if t_end is None:
        t_end = round(t_brake + rise_time + 1.3 * v / a_est + 1.0, 1)
    inputs = veh.inputs(
        delta_sw=ConstantInput(np.float64(0.0)),
        F_drive=StepInput(t_brake, veh.road_load(v), 0.0),
        F_brake=RampStep(t_start=t_brake, amplitude=F, rate=F / rise_time),
    )
    res = vehdyn.simulate(
        veh.model, veh.params, veh.model.state_vector(veh.initial_state(v)), inputs,
        t_end=t_end, dt=veh.dt, strict=True,
    )  # fmt: skip
    ch = veh.channels(res)
    m = mt.braking(ch["t"], ch["x"], ch["y"], ch["psi"], ch["v"], ch["yaw_rate"], t_brake=t_brake)
    metrics = {"v_0_kmh": m.v_0 * 3.6, **m.to_dict()}
    return ManoeuvreResult(
        name="braking_straight",
        vehicle=veh.name,
        options={"v": v, "F_brake": F, "rise_time": rise_time, "t_brake": t_brake, "t_end": t_end},
        runs={"stop": ch},
        table=[m.to_dict()],
        metrics=metrics,
    )


def mu_split(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    mu_high: float = 1.0,
    mu_low: float = 0.3,
    high_side: str = "left",
    F_brake: float | None = None,
    rise_time: float = 0.2,
    t_brake: float = 0.5,
    t_end: float | None = None,
) -> ManoeuvreResult:
    """µ-split braking from ``v`` [m/s] (module docstring).

    ``mu_high``, ``mu_low`` [-]: road friction (relative to the tire data) on the two sides,
    ``high_side`` ``"left"`` or ``"right"``; ``F_brake`` [N] the brake force demand (default
    ``(mu_high + mu_low)/2 m g``: what both sides could carry on average, so the low-µ wheels
    lock -- there is no ABS in the plant).
    """
    from vehdyn.road.analytic import MuSplit
    from vehdyn.road.base import FlatRoad

    f = "braking mu-split"
    v = _check(f, "v", v, "m/s")
    mu_high = _check(f, "mu_high", mu_high, "-")
    mu_low = _check(f, "mu_low", mu_low, "-")
    if high_side not in ("left", "right"):
        raise ParameterError(f"{f}: high_side = {high_side!r}: expected 'left' or 'right'")
    if F_brake is None:
        F_brake = 0.5 * (mu_high + mu_low) * veh.mass * 9.81
    F = _check(f, "F_brake", F_brake, "N")
    rise_time = _check(f, "rise_time", rise_time, "s")
    left, right = (mu_high, mu_low) if high_side == "left" else (mu_low, mu_high)
    road = MuSplit(base=FlatRoad(mu=1.0), y_split=0.0, mu_left=left, mu_right=right, edge=0.05)
    params = veh.on_road(road)
    if t_end is None:
        t_end = round(t_brake + rise_time + 1.5 * v / (0.5 * (mu_high + mu_low) * 9.81) + 1.0, 1)
    inputs = veh.inputs(
        delta_sw=ConstantInput(np.float64(0.0)),
        F_drive=StepInput(t_brake, veh.road_load(v), 0.0),
        F_brake=RampStep(t_start=t_brake, amplitude=F, rate=F / rise_time),
    )
    res = vehdyn.simulate(
        veh.model, params, veh.model.state_vector(veh.initial_state(v)), inputs,
        t_end=t_end, dt=veh.dt, strict=True,
    )  # fmt: skip
    ch = veh.channels(res)
    m = mt.braking(ch["t"], ch["x"], ch["y"], ch["psi"], ch["v"], ch["yaw_rate"], t_brake=t_brake)
    k0 = int(np.searchsorted(ch["t"], t_brake))
    metrics = {
        "v_0_kmh": m.v_0 * 3.6,
        **m.to_dict(),
        "mu_high": mu_high,
        "mu_low": mu_low,
        "high_side": high_side,
        "yaw_towards_high_mu": bool(
            (m.yaw_angle_change > 0) == (high_side == "left") and abs(m.yaw_angle_change) > 0
        ),
        "beta_max": float(np.max(np.abs(ch["beta"][k0:]))),
    }
    return ManoeuvreResult(
        name="braking_mu_split",
        vehicle=veh.name,
        options={
            "v": v, "mu_high": mu_high, "mu_low": mu_low, "high_side": high_side, "F_brake": F,
            "rise_time": rise_time, "t_brake": t_brake, "t_end": t_end,
        },
        runs={"mu_split": ch},
        table=[m.to_dict()],
        metrics=metrics,
    )  # fmt: skip


def _steady_turn(
    veh: TestVehicle, R: float, a_y: float, t_settle: float
) -> tuple[Any, float, float]:
    """Steady circular driving (driver + speed controller): plant state, delta_sw, F_drive."""
    v = math.sqrt(a_y * R)
    lead_in = 2.0 * v
    path = circle(R, turns=(lead_in + v * t_settle) / (2 * math.pi * R) + 0.1, lead_in=lead_in)
    loop = closed_loop(veh, lateral=True, longitudinal=True)
    lat = lateral_driver_for(veh, path)
    lon = speed_driver_for(veh, constant_speed(v))
    x0 = loop.initial_state(v=v, x=-lead_in, y=0.0, lateral=lat, longitudinal=lon)
    res = vehdyn.simulate(
        loop.model,
        loop.params(lateral=lat, longitudinal=lon),
        x0,
        loop.external_inputs(),
        t_end=t_settle,
        dt=veh.dt,
        strict=True,
    )
    x_end = np.asarray(res.x[-1])
    parts = loop.model.split_states(x_end)
    return parts["car"], float(res["driver.delta_sw"][-1]), float(res["speed.F_drive"][-1])


def _turn_metrics(ch: dict[str, np.ndarray], t_event: float, R: float) -> dict[str, float]:
    t = ch["t"]
    k0 = int(np.searchsorted(t, t_event))
    r0, psi0, beta0 = ch["yaw_rate"][k0], ch["psi"][k0], ch["beta"][k0]
    tn = t_event + 1.0
    r1 = float(np.interp(tn, t, ch["yaw_rate"]))
    psi1 = float(np.interp(tn, t, ch["psi"]))
    v0, v1 = ch["v"][k0], float(np.interp(tn, t, ch["v"]))
    return {
        "v_0": float(v0),
        "a_y_0": float(ch["a_y"][k0]),
        "yaw_rate_0": float(r0),
        "yaw_rate_ratio_1s": r1 / float(r0),
        "yaw_angle_deviation_1s": psi1 - float(psi0) - float(r0) * 1.0,
        "beta_change_1s": float(np.interp(tn, t, ch["beta"])) - float(beta0),
        "a_x_mean_1s": (v1 - float(v0)) / 1.0,
        "radial_offset_end": float(np.hypot(ch["x"][-1], ch["y"][-1] - R) - R),
    }


def _turn_event(
    name: str,
    veh: TestVehicle,
    *,
    R: float,
    a_y: float,
    t_settle: float,
    t_after: float,
    brake: float,
) -> ManoeuvreResult:
    f = name.replace("_", " ")
    R = _check(f, "R", R, "m")
    a_y = _check(f, "a_y", a_y, "m/s^2")
    car0, d_sw, F_d = _steady_turn(veh, R, a_y, t_settle)
    t_event = 0.5
    inputs = veh.inputs(
        delta_sw=ConstantInput(np.float64(d_sw)),  # steering wheel held
        F_drive=StepInput(t_event, F_d, 0.0),
        F_brake=RampStep(t_start=t_event, amplitude=brake, rate=brake / 0.2)
        if brake > 0 else ConstantInput(np.float64(0.0)),
    )  # fmt: skip
    res = vehdyn.simulate(
        veh.model, veh.params, car0, inputs, t_end=t_event + t_after, dt=veh.dt, strict=True
    )
    ch = veh.channels(res)
    m = _turn_metrics(ch, t_event, R)
    return ManoeuvreResult(
        name=name, vehicle=veh.name,
        options={"R": R, "a_y": a_y, "t_settle": t_settle, "t_after": t_after, "F_brake": brake},
        runs={name: ch}, table=[m], metrics=m,
    )  # fmt: skip


def in_turn(
    veh: TestVehicle,
    *,
    R: float = 100.0,
    a_y: float = 5.0,
    a_x: float = 5.0,
    t_settle: float = 20.0,
    t_after: float = 3.0,
) -> ManoeuvreResult:
    """ISO 7975 braking in a turn: steady on radius ``R`` [m] at ``a_y`` [m/s^2], then the
    steering wheel held and a brake force ``m a_x`` (``a_x`` [m/s^2], deceleration) applied in
    0.2 s (module docstring)."""
    a_x = _check("braking in turn", "a_x", a_x, "m/s^2")
    return _turn_event(
        "braking_in_turn",
        veh,
        R=R,
        a_y=a_y,
        t_settle=t_settle,
        t_after=t_after,
        brake=veh.mass * a_x,
    )


def throttle_off(
    veh: TestVehicle,
    *,
    R: float = 100.0,
    a_y: float = 5.0,
    t_settle: float = 20.0,
    t_after: float = 3.0,
) -> ManoeuvreResult:
    """ISO 9816 power-off reaction in a turn: steady on radius ``R`` at ``a_y``, then the drive
    force released at once with the steering wheel held (module docstring)."""
    return _turn_event(
        "throttle_off_in_turn", veh, R=R, a_y=a_y, t_settle=t_settle, t_after=t_after, brake=0.0
    )
