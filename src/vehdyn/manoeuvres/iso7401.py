"""ISO 7401 lateral transient response: step, single sine, random, continuous sine and pulse.

Open-loop steering-robot inputs (:mod:`vehdyn.control.open_loop`) at constant throttle: the drive
force is the road load at the test speed (ISO 7401 keeps the throttle fixed; the speed falls a
little with the cornering drag).

* :func:`step_steer` -- Fig. 6.3 of the notes / ISO 7401 step: the amplitude is set for the
  target steady lateral acceleration (first the linear estimate ``i_s (L/v^2 + EG) a_y``, then
  scaled once with the measured steady value), the steer is the real step of Fig. 6.2 with the
  given 10-90 % rise time; metrics: response times, peak response times, overshoots of yaw rate,
  lateral acceleration, side-slip (and roll where the plant has it), steady gains, TB factor.
* :func:`frequency_response` -- random steer (multisine, exact bins) or a set of continuous sines
  (one batched, vmapped simulation): yaw-rate and lateral-acceleration gain and phase per
  steering-wheel angle.
* :func:`single_sine` -- one sine period: peak values and peak time lags to the steer.
* :func:`pulse` -- triangular pulse: transfer function from the ratio of the Fourier transforms
  up to the frequency where the pulse spectrum has fallen to 10 % of its DC value.
"""

from __future__ import annotations

import math
from typing import Any

import jax
import numpy as np

import vehdyn
from vehdyn.control.open_loop import Pulse, RampStep, RandomSteer, Sine, stack_inputs
from vehdyn.core.errors import ParameterError
from vehdyn.core.inputs import ConstantInput
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle

__all__ = ["frequency_response", "pulse", "single_sine", "step_steer"]


def _positive(func: str, name: str, v: float, unit: str) -> float:
    if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
        raise ParameterError(f"{func}: {name} = {v!r} [{unit}]: expected a finite number > 0")
    return float(v)


def _run(veh: TestVehicle, v: float, steer: Any, t_end: float, *, batch: bool = False) -> Any:
    shape: tuple[int, ...] = ()
    if batch:  # every leaf of a batched input carries the batch axis
        shape = (int(np.shape(jax.tree_util.tree_leaves(steer)[0])[0]),)
    inputs = veh.inputs(
        batch=shape[0] if shape else None,
        delta_sw=steer,
        F_drive=ConstantInput(np.full(shape, veh.road_load(v))),
        F_brake=ConstantInput(np.zeros(shape)),
    )
    x0 = veh.model.state_vector(veh.initial_state(v))
    if batch:
        return vehdyn.simulate_batch(
            veh.model, veh.params, x0, inputs, batch_inputs=True, t_end=t_end, dt=veh.dt,
            strict=True,
        )  # fmt: skip
    return vehdyn.simulate(veh.model, veh.params, x0, inputs, t_end=t_end, dt=veh.dt, strict=True)


def step_steer(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    a_y: float = 4.0,
    rise_time: float = 0.1,
    t_start: float = 1.0,
    t_end: float = 6.0,
    direction: int = 1,
) -> ManoeuvreResult:
    """ISO 7401 step steer (module docstring).

    Parameters
    ----------
    v
        Test speed [m/s] (ISO 7401: 80 km/h; Fig. 6.3 of the notes: 100 km/h).
    a_y
        Target steady lateral acceleration [m/s^2] (ISO 7401: 4 m/s^2).
    rise_time
        10-90 % rise time of the steering-wheel angle [s] (ISO 7401: 0.05 ... 0.15 s).
    direction
        +1 left turn, -1 right turn.
    """
    f = "iso7401 step"
    v = _positive(f, "v", v, "m/s")
    a_y = _positive(f, "a_y", a_y, "m/s^2")
    rise_time = _positive(f, "rise_time", rise_time, "s")
    if direction not in (1, -1):
        raise ParameterError(f"{f}: direction = {direction!r}: expected +1 (left) or -1 (right)")
    amp = direction * veh.delta_sw_for(a_y, v)
    res = None
    for _ in range(2):  # linear estimate, then one correction with the measured steady a_y
        steer = RampStep(t_start=t_start, amplitude=amp, rate=0.8 * abs(amp) / rise_time)
        res = _run(veh, v, steer, t_end)
        ch = veh.channels(res)
        a_ss = float(np.mean(ch["a_y"][ch["t"] >= t_end - 1.0]))
        amp = amp * a_y / abs(a_ss) if a_ss != 0 else amp
    assert res is not None
    ch = veh.channels(res)
    names = [n for n in ("yaw_rate", "a_y", "beta", "roll") if n in ch]
    m = mt.step_response(ch["t"], ch["delta_sw"], {n: ch[n] for n in names})
    metrics: dict[str, Any] = {"v": v, "delta_sw_steady": float(np.mean(ch["delta_sw"][-10:]))}
    for n, s in m.items():
        metrics[f"{n}_steady"] = s.steady
        metrics[f"{n}_gain"] = s.gain
        metrics[f"{n}_response_time"] = s.response_time
        metrics[f"{n}_peak_time"] = s.peak_time
        metrics[f"{n}_overshoot"] = s.overshoot
    metrics["TB_factor"] = m["yaw_rate"].peak_time * abs(m["beta"].steady) if "beta" in m else None
    if "roll" in m:
        metrics["roll_gradient"] = m["roll"].steady / m["a_y"].steady
    return ManoeuvreResult(
        name="iso7401_step",
        vehicle=veh.name,
        options={
            "v": v,
            "a_y": a_y,
            "rise_time": rise_time,
            "t_start": t_start,
            "t_end": t_end,
            "direction": direction,
        },
        runs={"step": ch},
        table=[s.to_dict() for s in m.values()],
        metrics=metrics,
    )


def frequency_response(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    kind: str = "random",
    a_y_rms: float = 1.0,
    f_min: float = 0.1,
    f_max: float = 2.0,
    frequencies: tuple[float, ...] = (0.2, 0.5, 0.8, 1.0, 1.5, 2.0),
    t_record: float = 20.0,
    t_settle: float = 10.0,
    seed: int = 0,
) -> ManoeuvreResult:
    """ISO 7401 random / continuous-sine steer: gain and phase of yaw rate and a_y per delta_sw.

    ``kind = "random"``: one run with a multisine on the harmonics of ``1 / t_record`` in
    ``[f_min, f_max]``, evaluated over the record after ``t_settle``; ``kind = "sine"``: one
    continuous sine per entry of ``frequencies``, all in one batched simulation, each evaluated
    over the whole periods in the record.  The steer amplitude gives ``a_y_rms`` [m/s^2] at low
    frequency (linear estimate), inside the linear range.
    """
    f = "iso7401 frequency response"
    v = _positive(f, "v", v, "m/s")
    a_y_rms = _positive(f, "a_y_rms", a_y_rms, "m/s^2")
    t_record = _positive(f, "t_record", t_record, "s")
    rms = veh.delta_sw_for(a_y_rms, v)
    t_end = t_settle + t_record
    window = (t_settle, t_end)
    table = []
    runs = {}
    if kind == "random":
        steer = RandomSteer.create(rms=rms, f_min=f_min, f_max=f_max, t_record=t_record, seed=seed)
        ch = veh.channels(_run(veh, v, steer, t_end))
        fr = {
            n: mt.transfer_at_frequencies(
                ch["t"], ch["delta_sw"], ch[n], steer.frequencies, channel=n, window=window
            )
            for n in ("yaw_rate", "a_y")
        }
        freq = steer.frequencies
        runs["random"] = ch
    elif kind == "sine":
        freq = np.asarray(frequencies, dtype=float)
        if freq.size == 0 or np.any(freq <= 0):
            raise ParameterError(f"{f}: frequencies = {frequencies!r}: expected values > 0 [Hz]")
        amp = math.sqrt(2.0) * rms
        batch = stack_inputs(
            [Sine(t_start=0.0, amplitude=amp, frequency=fq, n_periods=math.inf) for fq in freq]
        )
        res = _run(veh, v, batch, t_end, batch=True)
        gains: dict[str, list[float]] = {"yaw_rate": [], "a_y": []}
        phases: dict[str, list[float]] = {"yaw_rate": [], "a_y": []}
        for i, fq in enumerate(freq):
            ch = veh.channels(res.variant(i))
            runs[f"sine_{fq:g}Hz"] = ch
            n_per = math.floor(t_record * fq)
            win = (t_end - n_per / fq, t_end)
            for n in gains:
                h = mt.transfer_at_frequencies(ch["t"], ch["delta_sw"], ch[n], [fq], window=win)
                gains[n].append(float(h.gain[0]))
                phases[n].append(float(h.phase[0]))
        fr = {
            n: mt.FrequencyResponse(n, freq, np.asarray(gains[n]), np.asarray(phases[n]))
            for n in gains
        }
    else:
        raise ParameterError(f"{f}: kind = {kind!r}: expected 'random' or 'sine'")
    for i, fq in enumerate(freq):
        table.append(
            {
                "frequency": float(fq),
                "yaw_rate_gain": float(fr["yaw_rate"].gain[i]),
                "yaw_rate_phase": float(fr["yaw_rate"].phase[i]),
                "a_y_gain": float(fr["a_y"].gain[i]),
                "a_y_phase": float(fr["a_y"].phase[i]),
            }
        )
    g_r = fr["yaw_rate"].gain
    metrics = {
        "v": v,
        "kind": kind,
        "yaw_rate_gain_low": float(g_r[0]),
        "yaw_rate_resonance_frequency": float(freq[int(np.argmax(g_r))]),
        "yaw_rate_peak_ratio": float(np.max(g_r) / g_r[0]),
        "a_y_gain_low": float(fr["a_y"].gain[0]),
    }
    return ManoeuvreResult(
        name=f"iso7401_{kind}",
        vehicle=veh.name,
        options={
            "v": v,
            "kind": kind,
            "a_y_rms": a_y_rms,
            "f_min": f_min,
            "f_max": f_max,
            "frequencies": list(map(float, freq)),
            "t_record": t_record,
            "t_settle": t_settle,
            "seed": seed,
        },
        runs=runs,
        table=table,
        metrics=metrics,
        extra={"frequency_response": fr},
    )


def _peak_lag(t: np.ndarray, u: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    ku, ky = int(np.argmax(np.abs(u))), int(np.argmax(np.abs(y)))
    return float(y[ky]), float(t[ky] - t[ku])


def single_sine(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    a_y: float = 4.0,
    frequency: float = 0.5,
    t_start: float = 1.0,
    t_end: float = 6.0,
) -> ManoeuvreResult:
    """ISO 7401 single sine period: peak values and time lags of yaw rate and a_y to the steer."""
    f = "iso7401 single sine"
    v = _positive(f, "v", v, "m/s")
    a_y = _positive(f, "a_y", a_y, "m/s^2")
    frequency = _positive(f, "frequency", frequency, "Hz")
    amp = veh.delta_sw_for(a_y, v)
    ch = veh.channels(
        _run(veh, v, Sine(t_start=t_start, amplitude=amp, frequency=frequency, n_periods=1), t_end)
    )
    metrics: dict[str, Any] = {"v": v, "delta_sw_amplitude": amp}
    for n in ("yaw_rate", "a_y"):
        peak, lag = _peak_lag(ch["t"], ch["delta_sw"], ch[n])
        metrics[f"{n}_peak"], metrics[f"{n}_time_lag"] = peak, lag
        metrics[f"{n}_peak_gain"] = abs(peak) / amp
    return ManoeuvreResult(
        "iso7401_single_sine",
        veh.name,
        {"v": v, "a_y": a_y, "frequency": frequency, "t_start": t_start, "t_end": t_end},
        {"single_sine": ch},
        [dict(metrics)],
        metrics,
    )


def pulse(
    veh: TestVehicle,
    *,
    v: float = 80.0 / 3.6,
    a_y: float = 4.0,
    duration: float = 0.4,
    t_start: float = 1.0,
    t_end: float = 8.0,
) -> ManoeuvreResult:
    """ISO 7401 pulse (triangular): transfer function ``Y(f) / U(f)`` from the FFTs."""
    f = "iso7401 pulse"
    v = _positive(f, "v", v, "m/s")
    duration = _positive(f, "duration", duration, "s")
    amp = veh.delta_sw_for(_positive(f, "a_y", a_y, "m/s^2"), v)
    ch = veh.channels(_run(veh, v, Pulse(t_start=t_start, amplitude=amp, duration=duration), t_end))
    t = ch["t"]
    dt = float(t[1] - t[0])
    U = np.fft.rfft(ch["delta_sw"]) * dt
    freq = np.fft.rfftfreq(t.size, dt)
    keep = (freq > 0) & (np.abs(U) >= 0.1 * abs(U[0]))
    keep &= np.cumprod(keep | (freq == 0)).astype(bool)  # up to the first weak bin
    table = []
    for n in ("yaw_rate", "a_y"):
        Y = np.fft.rfft(ch[n] - ch[n][0]) * dt
        H = Y[keep] / U[keep]
        for fq, h in zip(freq[keep], H, strict=True):
            table.append(
                {
                    "channel": n,
                    "frequency": float(fq),
                    "gain": float(abs(h)),
                    "phase": float(np.angle(h)),
                }
            )
    metrics = {"v": v, "delta_sw_amplitude": amp, "f_max_valid": float(freq[keep][-1])}
    return ManoeuvreResult(
        "iso7401_pulse",
        veh.name,
        {"v": v, "a_y": a_y, "duration": duration, "t_end": t_end},
        {"pulse": ch},
        table,
        metrics,
    )
