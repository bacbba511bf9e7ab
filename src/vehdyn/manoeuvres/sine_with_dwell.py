"""Sine with dwell (FMVSS 126 S7, UN R140 Annex 3, ISO 19365).

1. Slowly increasing steer (S7.5): at 80 km/h, a steering-wheel ramp of 13.5 deg/s to the left
   and to the right (both in one batched run, constant throttle at the road load); ``A`` = the
   mean of the two steering-wheel angles at 0.3 g (:func:`~vehdyn.manoeuvres.metrics.sine_with_dwell_A`,
   rounded to 0.1 deg).
2. The series (S7.6): amplitudes ``1.5 A, 2 A, ...`` up to the final run
   (:func:`~vehdyn.control.open_loop.sine_with_dwell_amplitudes`), each counter-clockwise first
   and clockwise first -- all runs in one vmapped simulation, coasting from 80 km/h (throttle
   released).
3. Each run (S7.9): yaw-rate ratios 1.0 s and 1.75 s after the completion of steer (<= 35 % and
   <= 20 % of the first yaw-rate peak: lateral stability), lateral displacement 1.07 s after the
   beginning of steer (>= 1.83 m for amplitudes >= 5 A, GVWR <= 3500 kg: responsiveness).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

import vehdyn
from vehdyn.control.open_loop import Ramp, SineWithDwell, sine_with_dwell_amplitudes, stack_inputs
from vehdyn.core.errors import ParameterError
from vehdyn.core.inputs import ConstantInput
from vehdyn.core.units import G_STANDARD
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle

__all__ = ["sine_with_dwell"]

DEG = math.pi / 180.0


def _batch(veh: TestVehicle, steer: Any, n: int, v: float, F_drive: float, t_end: float) -> Any:
    inputs = veh.inputs(
        batch=n,
        delta_sw=steer,
        F_drive=ConstantInput(np.full((n,), F_drive)),
        F_brake=ConstantInput(np.zeros((n,))),
    )
    x0 = veh.model.state_vector(veh.initial_state(v))
    return vehdyn.simulate_batch(
        veh.model, veh.params, x0, inputs, t_end=t_end, dt=veh.dt, batch_inputs=True
    )


def sine_with_dwell(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    A: float | None = None,
    frequency: float = 0.7,
    dwell: float = 0.5,
    steer_rate_sis: float = 13.5 * DEG,
    min_displacement: float = 1.83,
    t_start: float = 0.5,
) -> ManoeuvreResult:
    """Run the FMVSS 126 sequence (module docstring).

    Parameters
    ----------
    v
        Test speed [m/s] (80 km/h).
    A
        Steering-wheel angle at 0.3 g [rad]; ``None``: from the slowly increasing steer.
    frequency, dwell
        Sine frequency [Hz] (0.7) and dwell [s] (0.5).
    min_displacement
        Required lateral displacement [m] (1.83 m for GVWR <= 3500 kg, 1.52 m above).
    """
    if not (math.isfinite(v) and v > 0):
        raise ParameterError(f"sine with dwell: v = {v!r} [m/s]: expected > 0")
    if steer_rate_sis <= 0:
        raise ParameterError(f"sine with dwell: steer_rate_sis = {steer_rate_sis!r}: expected > 0")
    runs: dict[str, dict[str, np.ndarray]] = {}
    sis_A = []
    if A is None:
        A_est = veh.delta_sw_for(0.3 * G_STANDARD, v)
        t_end_sis = round(1.0 + 2.5 * A_est / steer_rate_sis + 0.5, 1)
        ramps = stack_inputs(
            [Ramp(t_start=1.0, rate=s * steer_rate_sis, limit=math.pi * 2) for s in (1.0, -1.0)]
        )
        res = _batch(veh, ramps, 2, v, veh.road_load(v), t_end_sis)
        for i, side in enumerate(("left", "right")):
            ch = veh.channels(res.variant(i))
            runs[f"sis_{side}"] = ch
            sis_A.append(mt.sine_with_dwell_A(ch["delta_sw"], ch["a_y"]))
        A = math.radians(round(math.degrees(float(np.mean(sis_A))), 1))
    elif not (math.isfinite(A) and A > 0):
        raise ParameterError(f"sine with dwell: A = {A!r} [rad]: expected > 0")
    amps = sine_with_dwell_amplitudes(A)
    dirs = [1.0, -1.0]
    cases = [(a, d) for d in dirs for a in amps]
    T = 1.0 / frequency + dwell
    t_end = round(t_start + T + 1.75 + 0.5, 2)
    steer = stack_inputs([
        SineWithDwell(t_start=t_start, amplitude=a, frequency=frequency, dwell=dwell, direction=d)
        for a, d in cases
    ])  # fmt: skip
    res = _batch(veh, steer, len(cases), v, 0.0, t_end)
    table = []
    ok_stable, ok_resp = True, True
    for i, (a, d) in enumerate(cases):
        label = f"{'ccw' if d > 0 else 'cw'}_{math.degrees(a):.1f}deg"
        ch = veh.channels(res.variant(i))
        runs[label] = ch
        if not bool(np.asarray(res.success)[i]):
            raise vehdyn.SimulationError(
                f"sine with dwell run {label}: " + res.failure_messages()[0]
            )
        m = mt.sine_with_dwell(
            ch["t"],
            ch["delta_sw"],
            ch["yaw_rate"],
            ch["x"],
            ch["y"],
            ch["psi"],
            A=A,
            min_displacement=min_displacement,
        )
        ok_stable &= m.stable
        if m.responsive is not None:
            ok_resp &= m.responsive
        table.append(
            {
                "run": label,
                "direction": "ccw" if d > 0 else "cw",
                "amplitude_deg": math.degrees(a),
                "amplitude_per_A": a / A,
                **m.to_dict(),
            }
        )
    metrics: dict[str, Any] = {
        "v": v,
        "A": A,
        "A_deg": math.degrees(A),
        "A_left_deg": math.degrees(sis_A[0]) if sis_A else None,
        "A_right_deg": math.degrees(sis_A[1]) if sis_A else None,
        "n_runs": len(cases),
        "max_ratio_1_0": max(r["yaw_rate_ratio_1_0"] for r in table),
        "max_ratio_1_75": max(r["yaw_rate_ratio_1_75"] for r in table),
        "min_displacement_5A": min(
            (r["lateral_displacement"] for r in table if r["amplitude_per_A"] >= 5 - 1e-9),
            default=None,
        ),
        "stable": ok_stable,
        "responsive": ok_resp,
    }
    return ManoeuvreResult(
        name="sine_with_dwell",
        vehicle=veh.name,
        options={
            "v": v,
            "frequency": frequency,
            "dwell": dwell,
            "steer_rate_sis": steer_rate_sis,
            "min_displacement": min_displacement,
            "t_start": t_start,
        },
        runs=runs,
        table=table,
        metrics=metrics,
        passed=bool(ok_stable and ok_resp),
    )
