"""ISO 3888-1 double lane change and ISO 3888-2 obstacle avoidance.

The path-following driver follows the course's centre-line path (it does not see the cones);
the speed controller holds the entry speed up to the course entry, where -- ISO 3888-2 -- the
driver releases the throttle (coasting) or -- ISO 3888-1 -- keeps holding the speed.  Cones are
placed along the lane boundaries (:meth:`~vehdyn.road.paths.ConeCourse.cones`); a cone is hit
when the body rectangle (from the centre of gravity, yaw angle and the body dimensions, or the
vehicle's own ``corner_xy``) touches its base circle; a run passes with no cone hit and the course
completed.

:func:`lane_change` runs one or several entry speeds (one vmapped simulation);
:func:`highest_passing_speed` searches the highest passing speed by batched bisection: each
round simulates ``n`` speeds of the current bracket in one call and narrows the bracket to the
interval between the last passing speed before the first failure and that failure.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

import vehdyn
from vehdyn.control.driver import NEVER, constant_speed, path_deviation
from vehdyn.core.errors import ParameterError
from vehdyn.core.params import stack_params
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.closed_loop import (
    LANE_CHANGE_ANTICIPATION,
    LANE_CHANGE_PREVIEW,
    closed_loop,
    lateral_driver_for,
    speed_driver_for,
)
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle
from vehdyn.road.paths import ConeCourse, iso3888_1, iso3888_2

__all__ = ["course_for", "highest_passing_speed", "lane_change", "lane_change_driver"]


def course_for(veh: TestVehicle, part: int) -> ConeCourse:
    """The ISO 3888-``part`` course for the vehicle's body (width, CG to front and rear end)."""
    if part not in (1, 2):
        raise ParameterError(f"iso3888: part = {part!r}: expected 1 (double lane change) or 2")
    return _course(part, veh.width, veh.front, veh.rear)


@functools.lru_cache(maxsize=16)
def _course(part: int, width: float, front: float, rear: float) -> ConeCourse:
    make = iso3888_1 if part == 1 else iso3888_2
    return make(width, front=front, rear=rear)


def lane_change_driver(veh: TestVehicle, course: ConeCourse, **options: Any) -> Any:
    """The lane-change driver for ``veh`` on ``course``: :func:`lateral_driver_for` with the
    preview :data:`LANE_CHANGE_PREVIEW` and the curvature anticipation
    :data:`LANE_CHANGE_ANTICIPATION`; ``options`` override its keywords."""
    kw: dict[str, Any] = {"preview_times": LANE_CHANGE_PREVIEW, **LANE_CHANGE_ANTICIPATION}
    return lateral_driver_for(veh, course.path, **{**kw, **options})


def _run_speeds(
    veh: TestVehicle,
    course: ConeCourse,
    part: int,
    speeds: np.ndarray,
    cone_radius: float,
    driver: dict[str, Any] | None = None,
) -> tuple[list[dict[str, np.ndarray]], list[dict[str, Any]]]:
    loop = closed_loop(veh, lateral=True, longitudinal=True)
    lead_in = -float(course.path.x[0])
    lat = lane_change_driver(veh, course, **(driver or {}))
    params, x0s = [], []
    for v in speeds:
        t_rel = lead_in / v if part == 2 else NEVER
        lon = speed_driver_for(veh, constant_speed(float(v)), t_release=t_rel)
        params.append(loop.params(lateral=lat, longitudinal=lon))
        x0s.append(
            np.asarray(
                loop.initial_state(
                    v=float(v), x=-lead_in, y=course.path.y[0], lateral=lat, longitudinal=lon
                )
            )
        )
    dist = lead_in + course.x_end + veh.rear + 10.0
    t_end = math.ceil(1.25 * dist / float(np.min(speeds)) * 10.0) / 10.0
    res = vehdyn.simulate_batch(  # a run that diverges (spins off) counts as failed
        loop.model, stack_params(params), np.stack(x0s), loop.external_inputs(),
        t_end=t_end, dt=veh.dt, batch_params=True, batch_x0=True,
    )  # fmt: skip
    runs, rows = [], []
    cones = course.cones()
    for i, v in enumerate(speeds):
        ch = loop.channels(res.variant(i))
        ch["e_lat"] = path_deviation(course.path, ch["x"], ch["y"], ch["s_path"])
        corners = mt.vehicle_corners(
            ch["x"], ch["y"], ch["psi"], front=veh.front, rear=veh.rear, width=veh.width
        )
        hits = mt.cone_hits(corners, cones, x_end=course.x_end, cone_radius=cone_radius)
        ok = bool(np.asarray(res.success)[i])
        inside = (ch["x"] >= 0.0) & (ch["x"] <= course.x_end)
        rows.append({
            "v_set": float(v),
            "v_set_kmh": float(v) * 3.6,
            "v_entry": float(np.interp(0.0, ch["x"], ch["v"])),
            "v_exit": float(np.interp(course.x_end, ch["x"], ch["v"])),
            "n_cone_hits": hits.n_hits,
            "completed": hits.completed and ok,
            "passed": hits.passed and ok,
            "a_y_max": float(np.max(np.abs(ch["a_y"][inside]))) if inside.any() else math.nan,
            "delta_sw_max": float(np.max(np.abs(ch["delta_sw"]))),
            "yaw_rate_max": float(np.max(np.abs(ch["yaw_rate"]))),
            "path_offset_max": float(np.max(np.abs(ch["e_lat"][inside]))) if inside.any()
            else math.nan,
        })  # fmt: skip
        runs.append(ch)
    return runs, rows


def _extra(course: ConeCourse) -> dict[str, Any]:
    return {
        "course": course.name,
        "cones": course.cones(),
        "lanes": [
            {"name": ln.name, "x_start": ln.x_start, "x_end": ln.x_end, "y_right": ln.y_right,
             "y_left": ln.y_left}
            for ln in course.lanes
        ],
    }  # fmt: skip


def lane_change(
    veh: TestVehicle,
    *,
    part: int = 2,
    v: float | Sequence[float] = 60.0 / 3.6,
    cone_radius: float = 0.0,
    driver: dict[str, Any] | None = None,
) -> ManoeuvreResult:
    """ISO 3888-``part`` at the entry speed(s) ``v`` [m/s] (several speeds: one batch);
    ``driver``: keywords of :func:`lane_change_driver` (default: the trained test driver)."""
    course = course_for(veh, part)
    speeds = np.atleast_1d(np.asarray(v, dtype=float))
    if speeds.ndim != 1 or np.any(~np.isfinite(speeds)) or np.any(speeds <= 0):
        raise ParameterError(f"iso3888: v = {v!r} [m/s]: expected speeds > 0")
    runs, rows = _run_speeds(veh, course, part, speeds, cone_radius, driver)
    passed = all(r["passed"] for r in rows)
    return ManoeuvreResult(
        name=f"iso3888_{part}",
        vehicle=veh.name,
        options={
            "part": part,
            "v": speeds.tolist(),
            "cone_radius": cone_radius,
            "driver": dict(driver or {}),
        },
        runs={f"{r['v_set_kmh']:.1f}kmh": ch for r, ch in zip(rows, runs, strict=True)},
        table=rows,
        metrics={
            "course": course.name,
            "n_speeds": len(rows),
            "all_passed": passed,
            **({k: rows[0][k] for k in rows[0]} if len(rows) == 1 else {}),
        },
        passed=passed,
        extra=_extra(course),
    )


def highest_passing_speed(
    veh: TestVehicle,
    *,
    part: int = 2,
    v_min: float = 40.0 / 3.6,
    v_max: float = 120.0 / 3.6,
    n: int = 16,
    rounds: int = 2,
    cone_radius: float = 0.0,
    driver: dict[str, Any] | None = None,
) -> ManoeuvreResult:
    """Highest passing entry speed by batched bisection (module docstring).

    Returns the highest passing speed found (``metrics["v_pass"]``, ``None`` if ``v_min`` fails)
    and the bracket ``[v_pass, v_fail]`` whose width is the resolution ``(v_max - v_min) /
    (n - 1)^rounds``.
    """
    if not (0 < v_min < v_max) or not math.isfinite(v_max):
        raise ParameterError(
            f"iso3888: v_min, v_max = {v_min!r}, {v_max!r} [m/s]: expected 0 < v_min < v_max"
        )
    if n < 2 or rounds < 1:
        raise ParameterError(f"iso3888: n = {n}, rounds = {rounds}: expected n >= 2, rounds >= 1")
    course = course_for(veh, part)
    lo, hi = float(v_min), float(v_max)
    v_pass: float | None = None
    v_fail: float | None = None
    all_rows: list[dict[str, Any]] = []
    runs: dict[str, dict[str, np.ndarray]] = {}
    for rnd in range(rounds):
        speeds = np.linspace(lo, hi, n)
        rr, rows = _run_speeds(veh, course, part, speeds, cone_radius, driver)
        for r, ch in zip(rows, rr, strict=True):
            r["round"] = rnd
            runs[f"r{rnd}_{r['v_set_kmh']:.2f}kmh"] = ch
        all_rows += rows
        ok = np.array([r["passed"] for r in rows])
        if not ok[0]:
            if rnd == 0:
                v_fail = float(speeds[0])
                break
            v_fail = float(speeds[0])
            break
        k = int(np.argmin(ok)) - 1 if not ok.all() else n - 1
        v_pass = float(speeds[k])
        if k == n - 1:
            v_fail = None  # the whole bracket passes
            break
        v_fail = float(speeds[k + 1])
        lo, hi = v_pass, v_fail
    metrics = {
        "course": course.name,
        "v_pass": v_pass,
        "v_pass_kmh": v_pass * 3.6 if v_pass is not None else None,
        "v_fail": v_fail,
        "v_fail_kmh": v_fail * 3.6 if v_fail is not None else None,
        "resolution_kmh": (v_fail - v_pass) * 3.6 if (v_pass and v_fail) else None,
        "n_per_round": n,
        "rounds_run": 1 + max(r["round"] for r in all_rows),
    }
    return ManoeuvreResult(
        name=f"iso3888_{part}_highest_speed",
        vehicle=veh.name,
        options={
            "part": part,
            "v_min": v_min,
            "v_max": v_max,
            "n": n,
            "rounds": rounds,
            "cone_radius": cone_radius,
            "driver": dict(driver or {}),
        },
        runs=runs,
        table=all_rows,
        metrics=metrics,
        passed=v_pass is not None,
        extra=_extra(course),
    )
