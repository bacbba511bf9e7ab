"""Driving straight ahead on random roads with the lane-keeping driver (section 6.1.3.2).

:func:`random_road`: the vehicle drives at constant speed (speed controller) along a straight
lane; the lane-keeping driver (:func:`vehdyn.control.driver.lane_keeping_params`: one preview
point, a dead band on the perceived offset, reaction time and neuromuscular lag) keeps it in
the lane while the road -- two parallel random tracks (Eq. (6.1)) with the PSD of Eq. (6.9)
and the isotropic coherence of the tracks -- disturbs it through the wheel loads, the road's
cross slope and roll.  One road quality per run, all runs in one batched (vmapped) simulation.

Results per road (after the start transient ``t_settle``): the steering-activity histogram of
Fig. 6.5 (shared bins) and its standard deviation, the steering-rate RMS, the largest lane
offset, the wheel-load variation (standard deviation over the static load), the RMS of roll and
of the vertical body acceleration.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

import vehdyn
from vehdyn.control import driver as drv
from vehdyn.core.errors import ParameterError
from vehdyn.core.params import stack_params
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.closed_loop import closed_loop, speed_driver_for
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle

__all__ = ["random_road", "road_for"]

_LEAD = 20.0  # road before the start [m]
_FADE = 30.0  # length over which the roughness fades in [m] (no jump at the start)


def road_for(
    veh: TestVehicle, S0: float, *, w: float, length: float, seed: int, spacing: float = 0.1
) -> Any:
    """Two parallel random tracks at the vehicle's track width with ``S_zz = S0 (Ω/Ω0)^-w``
    (Eq. (6.9)), from ``x = -20 m`` on, the roughness faded in over the first 30 m."""
    from vehdyn.road.psd import RoughnessPSD
    from vehdyn.road.random import random_parallel_tracks

    track = _track_width(veh)
    r = random_parallel_tracks(
        RoughnessPSD(S0=S0, w=w), length=length + _LEAD, spacing=spacing, track_width=track,
        seed=seed,
    )  # fmt: skip
    x = np.arange(np.size(r.z_left)) * spacing
    fade = np.clip(x / _FADE, 0.0, 1.0)
    fade = fade * fade * (3.0 - 2.0 * fade)
    return r.replace(
        x0=-_LEAD, z_left=np.asarray(r.z_left) * fade, z_right=np.asarray(r.z_right) * fade
    )


def _track_width(veh: TestVehicle) -> float:
    p = veh.params
    data = getattr(getattr(p, "vehicle", None), "vehicle", None)
    if data is None:
        veh.on_road(None)  # raises the one-line error for plants without a road contact
        raise AssertionError("on_road(None) raises")  # pragma: no cover
    from vehdyn.models.vehicle.corner import half_track

    return float(half_track(data.front.kin) + half_track(data.rear.kin))


def random_road(
    veh: TestVehicle,
    *,
    v: float = 90.0 / 3.6,
    S0: Sequence[float] = (1e-6, 10e-6, 100e-6),
    w: float = 2.0,
    t_end: float = 30.0,
    t_settle: float = 5.0,
    seed: int = 1,
    e_dead: float = 0.05,
    preview_time: float = 1.0,
    n_bins: int = 21,
) -> ManoeuvreResult:
    """Straight ahead at ``v`` [m/s] on one random road per entry of ``S0`` [m^3] (waviness
    ``w``), ``t_end`` [s] simulated, evaluated after ``t_settle`` [s] (module docstring).

    The defaults span the notes' range of real roads, ``1e-6 <= S0 <= 100e-6 m^3`` (6.1.3.1),
    at the speed of Fig. 6.5 (90 km/h).  ``seed`` draws the roads (one seed for all qualities:
    the same random phases, only the roughness level differs).
    """
    f = "straight ahead random road"
    if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
        raise ParameterError(f"{f}: v = {v!r} [m/s]: expected a finite number > 0")
    levels = np.atleast_1d(np.asarray(S0, dtype=float))
    if levels.ndim != 1 or levels.size == 0 or np.any(~(levels > 0)):
        raise ParameterError(f"{f}: S0 = {S0!r} [m^3]: expected one or more values > 0")
    if not (math.isfinite(t_end) and t_end > t_settle >= 0):
        raise ParameterError(f"{f}: t_end = {t_end!r}, t_settle = {t_settle!r} [s]: expected "
                             "t_end > t_settle >= 0")  # fmt: skip
    length = v * t_end + 50.0
    loop = closed_loop(veh, lateral=True, longitudinal=True)
    lat = drv.lane_keeping_params(
        length=length + 20.0, wheelbase=veh.wheelbase,
        understeer_gradient=veh.understeer_gradient, steering_ratio=veh.steering_ratio,
        preview_time=preview_time, e_dead=e_dead,
    )  # fmt: skip
    lon = speed_driver_for(veh, drv.constant_speed(v))
    params = []
    for s0 in levels:
        road = road_for(veh, float(s0), w=w, length=length, seed=seed)
        car = veh.on_road(road)
        params.append(loop.model.params_type(car=car, driver=lat, speed=lon))
    x0 = np.asarray(loop.initial_state(v=v, lateral=lat, longitudinal=lon))
    res = vehdyn.simulate_batch(
        loop.model, stack_params(params), x0, loop.external_inputs(), t_end=t_end, dt=veh.dt,
        batch_params=True, strict=True,
    )  # fmt: skip
    runs: dict[str, dict[str, np.ndarray]] = {}
    chans = []
    for i, s0 in enumerate(levels):
        ch = loop.channels(res.variant(i))
        ch["e_lat"] = ch["y"].copy()  # the lane centre line is y = 0
        runs[f"S0_{s0:.3g}"] = ch
        chans.append(ch)
    after = chans[0]["t"] >= t_settle
    lim = max(float(np.max(np.abs(c["delta_sw"][after]))) for c in chans)
    edges = np.linspace(-lim, lim, n_bins + 1)
    table = []
    for s0, ch in zip(levels, chans, strict=True):
        act = mt.steering_activity(ch["delta_sw"][after], bins=edges, dt=veh.dt)
        fz = ch["F_z"][after]
        table.append({
            "label": f"S0 = {s0 * 1e6:.3g}e-6 m^3",
            "S0": float(s0),
            "delta_sw_std": act["std"],
            "delta_sw_std_deg": math.degrees(act["std"]),
            "delta_sw_rate_rms": act["rate_rms"],
            "lane_offset_max": float(np.max(np.abs(ch["e_lat"][after]))),
            "wheel_load_variation": float(np.max(np.std(fz, axis=0) / np.mean(fz, axis=0))),
            "roll_rms": float(np.sqrt(np.mean((ch["roll"][after] - np.mean(ch["roll"][after]))
                                              ** 2))),
            "a_z_rms": float(np.std(ch["a_z"][after])) if "a_z" in ch else math.nan,
            "share_percent": act["share_percent"].tolist(),
            "edges": edges.tolist(),
        })  # fmt: skip
    stds = [r["delta_sw_std"] for r in table]
    metrics = {
        "v": v,
        "v_kmh": v * 3.6,
        "n_roads": int(levels.size),
        **{f"delta_sw_std_deg_S0_{r['S0']:.3g}": r["delta_sw_std_deg"] for r in table},
        "activity_grows_with_roughness": bool(np.all(np.diff(stds) > 0)),
    }
    return ManoeuvreResult(
        name="straight_ahead",
        vehicle=veh.name,
        options={
            "v": v, "S0": levels.tolist(), "w": w, "t_end": t_end, "t_settle": t_settle,
            "seed": seed, "e_dead": e_dead, "preview_time": preview_time, "n_bins": n_bins,
        },
        runs=runs,
        table=table,
        metrics=metrics,
        extra={"bin_edges": edges},
    )  # fmt: skip
