"""Vehicle + drivers as one composition, and the drivers' default settings for a test vehicle.

:func:`closed_loop` composes the test vehicle's plant block (``car``) with the path-following
driver (``driver``: ``car.x, y, psi, v_x, beta -> driver``, ``driver.delta_sw -> car.delta_sw``)
and/or the speed controller (``speed``: ``car.v_x -> speed``, ``speed.F_drive/F_brake -> car``)
with :func:`vehdyn.core.block.compose`; inputs nobody drives stay external (a steering robot's
``delta_sw``, a brake robot's ``F_brake``).  The drivers have no feed-through, so no algebraic
loop forms with the plant's feed-through outputs.

:func:`lateral_driver_for` and :func:`speed_driver_for` give a trained test driver for a vehicle:
its internal model is the vehicle's wheelbase, steering ratio and linear understeer gradient,
its road-load feed-forward the vehicle's mass, rolling resistance and drag.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from vehdyn.control import driver as drv
from vehdyn.control.driver import NEVER
from vehdyn.control.driver_blocks import LATERAL_DRIVER, LONGITUDINAL_DRIVER
from vehdyn.core.block import Composite, compose
from vehdyn.core.inputs import ConstantInput, InputSource
from vehdyn.manoeuvres.vehicle import TestVehicle
from vehdyn.road.paths import Path

__all__ = [
    "LANE_CHANGE_ANTICIPATION",
    "LANE_CHANGE_PREVIEW",
    "ClosedLoop",
    "closed_loop",
    "lateral_driver_for",
    "speed_driver_for",
]

LANE_CHANGE_PREVIEW = (0.25, 0.5, 0.75, 1.0)
"""Preview times [s] of the lane-change driver (ISO 3888)."""

LANE_CHANGE_ANTICIPATION = {"ff_weight": 1.0, "ff_time": 0.0, "ff_time_v": 0.012}
"""Curvature anticipation of the lane-change driver (:mod:`vehdyn.control.driver`): the path
curvature ``0.012 v`` seconds ahead (0.2 s at 60 km/h).  Tuned on the planar mid-size car on the
minimum-curvature ISO 3888-2 line: a constant anticipation time passes only a band of speeds
(0.15 s: 40-52 km/h, 0.2 s: 52-55 km/h; earlier it cuts the corners, later it lags), the time
proportional to the speed passes 35-55 km/h (docs/manoeuvres.md)."""

_LATERAL_LINKS = (("x", "x"), ("y", "y"), ("psi", "psi"), ("v_x", "v_x"), ("beta", "beta"))


def lateral_driver_for(
    veh: TestVehicle,
    path: Path,
    *,
    preview_times: tuple[float, ...] = (0.3, 0.6, 0.9, 1.2),
    preview_weights: tuple[float, ...] | None = None,
    l_0: float = 2.0,
    k_i: float = 0.002,
    ff_weight: float = 0.0,
    ff_time: float = 0.0,
    ff_time_v: float = 0.0,
    tau_delay: float = 0.08,
    tau_nm: float = 0.08,
    delta_sw_max: float = math.radians(540.0),
    rate_max: float = math.radians(1000.0),
) -> drv.LateralDriverParams:
    """A trained test driver for ``veh``: four preview points 0.3 ... 1.2 s ahead, dead time
    0.08 s and neuromuscular lag 0.08 s (an alert, practised driver), a normal driver's angle
    and rate limits (540 deg, 1000 deg/s).

    The preview is a compromise, measured with the planar test car: 0.3 ... 1.2 s follows a
    100 m circle at 80 km/h within 5 cm, while 0.2 ... 0.8 s tracks the ISO 3888 line more
    tightly but oscillates on a circle above about 70 km/h.  The lane-change driver
    (:func:`vehdyn.manoeuvres.iso3888.lane_change_driver`) previews 0.25 ... 1.0 s
    (:data:`LANE_CHANGE_PREVIEW`) and anticipates the line's curvature
    (:data:`LANE_CHANGE_ANTICIPATION`; ``ff_weight``, ``ff_time``, ``ff_time_v`` of
    :class:`~vehdyn.control.driver.LateralDriverParams`, none by default)."""
    w = np.ones(len(preview_times)) if preview_weights is None else np.asarray(preview_weights)
    return drv.LateralDriverParams(
        path=path,
        preview_times=np.asarray(preview_times, dtype=float),
        preview_weights=w,
        l_0=l_0,
        wheelbase=veh.wheelbase,
        understeer_gradient=veh.understeer_gradient,
        steering_ratio=veh.steering_ratio,
        k_i=k_i,
        ff_weight=ff_weight,
        ff_time=ff_time,
        ff_time_v=ff_time_v,
        e_dead=0.0,
        tau_delay=tau_delay,
        tau_nm=tau_nm,
        delta_sw_max=delta_sw_max,
        rate_max=rate_max,
        k_s=5.0,
    )


def speed_driver_for(
    veh: TestVehicle,
    profile: drv.SpeedProfile,
    *,
    t_release: float = NEVER,
    time_constant: float = 1.5,
    tau_pedal: float = 0.2,
) -> drv.LongitudinalDriverParams:
    """A speed controller for ``veh``: ``K_p = m / time_constant``, ``K_i = K_p / (2 time_constant)``
    (a well-damped PI loop around the vehicle's mass), the vehicle's force limits."""
    K_p = veh.mass / time_constant
    return drv.LongitudinalDriverParams(
        profile=profile,
        m=veh.mass,
        f_R=veh.f_R,
        c_d=veh.c_d,
        K_p=K_p,
        K_i=K_p / (2.0 * time_constant),
        tau_pedal=tau_pedal,
        F_drive_max=veh.F_drive_max,
        F_brake_max=veh.F_brake_max,
        t_release=t_release,
    )


@dataclasses.dataclass(frozen=True, eq=False)
class ClosedLoop:
    """A composition of the plant (``car``) with ``driver`` and/or ``speed`` blocks."""

    veh: TestVehicle
    model: Composite
    lateral: bool
    longitudinal: bool

    def params(
        self,
        *,
        lateral: drv.LateralDriverParams | None = None,
        longitudinal: drv.LongitudinalDriverParams | None = None,
    ) -> Any:
        """The composition's parameters (the vehicle's own parameters for ``car``)."""
        kw: dict[str, Any] = {"car": self.veh.params}
        if self.lateral:
            kw["driver"] = lateral
        if self.longitudinal:
            kw["speed"] = longitudinal
        return self.model.params_type(**kw)

    def initial_state(
        self,
        *,
        v: float,
        x: float = 0.0,
        y: float = 0.0,
        lateral: drv.LateralDriverParams | None = None,
        longitudinal: drv.LongitudinalDriverParams | None = None,
    ) -> Any:
        """Straight-ahead start at ``(x, y)`` along x at speed ``v``; drivers in equilibrium."""
        car = dict(self.veh.initial_state(v, x, y))
        parts: dict[str, Mapping[str, Any]] = {"car": car}
        if self.lateral:
            assert lateral is not None
            parts["driver"] = drv.lateral_initial_state(lateral, x=x, y=y)
        if self.longitudinal:
            assert longitudinal is not None
            parts["speed"] = drv.longitudinal_initial_state(longitudinal, v=v)
        return self.model.join_states(parts)

    def external_inputs(self, **sources: InputSource) -> dict[str, InputSource]:
        """Input mapping: given sources, zeros for the other external inputs."""
        out: dict[str, InputSource] = {}
        for sig in self.model.inputs.signals:
            name = sig.name
            short = name.split(".")[-1]
            zero = ConstantInput(np.zeros(sig.shape))
            out[name] = sources.get(short, sources.get(name, zero))
        return out

    def channels(self, res: Any) -> dict[str, np.ndarray]:
        """Standard channels (the plant's, under ``car.``) and the drivers' ``s_path``,
        ``v_target``."""
        ch = self.veh.channels(res, prefix="car.")
        names = set(res.channel_names)
        for key, std in (
            ("driver.s_path", "s_path"),
            ("speed.v_target", "v_target"),
            ("driver.delta_sw", "delta_sw"),
        ):
            if key in names:
                ch[std] = np.asarray(res[key])
        return ch


@functools.lru_cache(maxsize=32)
def _compose(veh: TestVehicle, lateral: bool, longitudinal: bool) -> Composite:
    blocks: dict[str, Any] = {"car": veh.block}
    conns: list[tuple[str, str]] = []
    own = veh.channel_map  # standard name -> the plant's output name
    if lateral:
        blocks["driver"] = LATERAL_DRIVER
        conns += [(f"car.{own.get(a, a)}", f"driver.{b}") for a, b in _LATERAL_LINKS]
        conns.append(("driver.delta_sw", "car.delta_sw"))
    if longitudinal:
        blocks["speed"] = LONGITUDINAL_DRIVER
        conns += [
            (f"car.{own.get('v_x', 'v_x')}", "speed.v_x"),
            ("speed.F_drive", "car.F_drive"),
            ("speed.F_brake", "car.F_brake"),
        ]
    tag = ("_lat" if lateral else "") + ("_lon" if longitudinal else "")
    # named by the plant model, not the test vehicle: variants of one plant (other parameter
    # values, e.g. with and without an anti-roll bar) share one composition, hence one compile
    return compose(
        f"{veh.model.name}{tag}",
        blocks=blocks,
        connections=conns,
        description=f"{veh.model.description} with drivers",
    )


def closed_loop(veh: TestVehicle, *, lateral: bool = True, longitudinal: bool = True) -> ClosedLoop:
    """The composition (cached: one compiled simulation per configuration)."""
    return ClosedLoop(veh, _compose(veh, lateral, longitudinal), lateral, longitudinal)
