"""Validation of issue 14 on the full vehicle (lfdm_sedan with its chassis presets), the long runs.

The fast subset runs in ``tests/powertrain/test_chassis_vehicle.py``; this script runs the whole
set with one compiled simulator (:class:`vehdyn.manoeuvres.chassis_runs.ChassisRig`, 5 s chunks at
1 ms, RK4) and prints the numbers recorded in ``docs/powertrain.md``:

* straight ABS stops from 100 km/h on mu = 1.0 / 0.5 / 0.1 (stopping distance against
  v^2 / (2 mu g), time a wheel ran locked above the ABS cut-off);
* mu-split 1.0 / 0.2 stops with and without select-low (peak yaw rate, yaw angle, the
  steering-wheel angle a driver would need to hold the yaw rate: i_s L r / v);
* ``acc10`` (shared/reference/lfdm_sedan.md) with the clutch and with the torque converter;
* sine with dwell at 80 km/h: the series 1.5 A ... 270 deg, ESC on and off (one run each; the
  batched series is ``--batch``).

Run: ``PYTHONPATH=src python benchmarks/validate_chassis.py [--quick] [--batch]``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from vehdyn.control import chassis as ch
from vehdyn.control.open_loop import SineWithDwell, sine_with_dwell_amplitudes
from vehdyn.manoeuvres import chassis_runs as cr
from vehdyn.manoeuvres import metrics as mt
from vehdyn.road.analytic import MuSplit
from vehdyn.road.base import FlatRoad

G = 9.81
V0 = 100.0 / 3.6
T_BRAKE = 0.1


def road(mu_left: float, mu_right: float) -> MuSplit:
    return MuSplit(base=FlatRoad(mu=1.0), y_split=0.0, mu_left=mu_left, mu_right=mu_right, edge=0.1)


def pedal(t):
    return 500.0 * np.clip((t - T_BRAKE) / 0.1, 0.0, 1.0)


ACC10_T = np.array([0.0, 1.0, 1.5, 7.5, 8.5, 10.0])
ACC10_THROTTLE = np.array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0])


def acc10_throttle(t):
    return np.interp(t, ACC10_T, ACC10_THROTTLE)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="skip mu = 0.1 and the SWD series")
    ap.add_argument("--batch", action="store_true", help="time the SWD series as one batch")
    ap.add_argument("--swd-step", type=int, default=1, help="every N-th amplitude of the series")
    ap.add_argument("--car", default="lfdm_sedan", help="vehicle preset (and sub-system presets)")
    ap.add_argument("--only-swd", action="store_true", help="the sine with dwell only")
    args = ap.parse_args()
    from vehdyn.cache import enable_compilation_cache

    enable_compilation_cache()
    model = ch.chassis_model()
    rig = cr.ChassisRig(model)
    p0 = ch.chassis_params(args.car, road=road(1.0, 1.0))
    steer_ratio = float(p0.esc.i_s)
    r_D = float(p0.abs.r_D)
    v_cut = float(p0.abs.law.v_min)

    t0 = time.perf_counter()
    x0 = ch.chassis_initial_state(model, p0, v=V0)
    rig.run(p0, x0, {"F_pedal": pedal}, t_end=0.1)
    print(f"compile + first chunk: {time.perf_counter() - t0:.1f} s")

    print("\n## Straight ABS stops from 100 km/h (500 N pedal in 0.1 s from t = 0.1 s)")
    for mu in () if args.only_swd else (1.0, 0.5) + (() if args.quick else (0.1,)):
        p = p0.replace(vehicle=p0.vehicle.replace(road=road(mu, mu)))
        x0 = ch.chassis_initial_state(model, p, v=V0)
        t_w = time.perf_counter()
        c = rig.run(p, x0, {"F_pedal": pedal}, t_end=V0 / (mu * G) * 1.4 + 1.0,
                    until=lambda c: c["vehicle.v"][-1] < 0.1)  # fmt: skip
        wall = time.perf_counter() - t_w
        s = cr.stopping_distance(c, T_BRAKE)
        ideal = V0**2 / (2 * mu * G)
        lock = cr.locked_wheels(c, r_D, v_cut=v_cut + 0.5)
        print(f"mu = {mu}: {s:.1f} m = {s / ideal:.3f} x v^2/(2 mu g) ({ideal:.1f} m); locked above "
              f"{v_cut + 0.5} m/s: {np.round(lock, 3)} s; {c['t'][-1]:.0f} s simulated in {wall:.1f} s "
              f"(RTF {c['t'][-1] / wall:.1f})")  # fmt: skip

    print("\n## mu-split 1.0 (left) / 0.2 (right) stops from 100 km/h, no steering correction")
    for sl in () if args.only_swd else (0.0, 1.0):
        p = p0.replace(
            vehicle=p0.vehicle.replace(road=road(1.0, 0.2)), abs=p0.abs.replace(select_low=sl)
        )
        x0 = ch.chassis_initial_state(model, p, v=V0)
        c = rig.run(p, x0, {"F_pedal": pedal}, t_end=3.0)
        r = c["vehicle.yaw_rate"]
        k = int(np.argmax(np.abs(r)))
        v = c["vehicle.v"][k]
        corr = steer_ratio * float(p0.esc.L) * r[k] / max(v, 1.0)
        i1 = int(np.searchsorted(c["t"], 1.0 + T_BRAKE))
        print(f"select_low = {sl:.0f}: peak yaw rate {r[k]:+.3f} rad/s at {c['t'][k]:.2f} s "
              f"(v = {v:.1f} m/s), yaw rate 1 s after the onset {r[i1]:+.3f} rad/s, yaw angle at "
              f"3 s {math.degrees(c['vehicle.psi'][-1]):+.1f} deg, steering-wheel correction to hold "
              f"the peak i_s L r / v = {math.degrees(corr):+.0f} deg, speed at 3 s "
              f"{c['vehicle.v'][-1]:.1f} m/s")  # fmt: skip

    print("\n## acc10 (LFDM driver input): standing start, full throttle 1.5 .. 7.5 s")
    no_tcs = p0.tcs.replace(k_p=0.0, k_i=0.0, k_brake=0.0)
    for name, tcs in (
        ("lfdm_sedan", no_tcs),
        ("lfdm_sedan", p0.tcs),
        ("lfdm_sedan_converter", no_tcs),
    ):
        from vehdyn.io.config import load_preset
        from vehdyn.powertrain import DrivelineParams

        p = p0.replace(driveline=load_preset(DrivelineParams, "driveline", name), tcs=tcs)
        name = name + (" (TCS on)" if tcs is p0.tcs else " (TCS off)")
        r2 = rig if "converter" not in name else cr.ChassisRig(model)  # another structure: compiles
        x0 = ch.chassis_initial_state(model, p, v=0.0)
        t_w = time.perf_counter()
        c = r2.run(p, x0, {"throttle": acc10_throttle}, t_end=10.0)
        wall = time.perf_counter() - t_w
        m = cr.launch_metrics(c, t_tip_in=1.0)
        print(f"{name}: 0-100 km/h at t = {m['t_100']:.2f} s ({m['t_100_after_tip_in']:.2f} s after the "
              f"tip-in at 1 s); upshifts {[(g, round(t, 2)) for g, t in m['upshifts']]}; distance after "
              f"10 s {m['distance']:.1f} m; v_max {m['v_max'] * 3.6:.1f} km/h; wall {wall:.1f} s")  # fmt: skip

    print("\n## Sine with dwell, 80 km/h, coasting; A from the linear estimate at 0.3 g")
    v = 80.0 / 3.6
    A = steer_ratio * (float(p0.esc.L) / v**2 + float(p0.esc.EG)) * 0.3 * 9.80665
    amps = sine_with_dwell_amplitudes(A)
    if args.quick:
        amps = [amps[0], amps[len(amps) // 2], amps[-1]]
    elif args.swd_step > 1:
        amps = sorted(set(amps[:: args.swd_step]) | {amps[-1]})
    print(
        f"A = {math.degrees(A):.1f} deg; {len(amps)} amplitudes up to {math.degrees(amps[-1]):.0f} deg"
    )
    off = p0.esc.replace(k_M=0.0, k_red=0.0, k_beta=0.0)
    worst = {}
    for label, pe in (("ESC on", p0.esc), ("ESC off", off)):
        p = p0.replace(esc=pe)
        x0 = ch.chassis_initial_state(model, p, v=v)
        first_fail = None
        for a in amps:
            for d in (1.0, -1.0):
                sw = SineWithDwell(t_start=0.5, amplitude=a, frequency=0.7, dwell=0.5, direction=d)
                c = rig.run(p, x0, {"delta_sw": lambda t, sw=sw: np.asarray(sw(t))}, t_end=5.0)
                dsw = np.asarray(sw(c["t"]))
                m = mt.sine_with_dwell(c["t"], dsw, c["vehicle.yaw_rate"], c["vehicle.x"], c["vehicle.y"],
                                       c["vehicle.psi"], A=A, min_displacement=1.83)  # fmt: skip
                ok = m.stable and (m.responsive is not False)
                w = worst.setdefault(label, [0.0, 0.0, 9.9])
                w[0], w[1] = max(w[0], m.yaw_rate_ratio_1_0), max(w[1], m.yaw_rate_ratio_1_75)
                if a >= 5 * A - 1e-9:
                    w[2] = min(w[2], m.lateral_displacement)
                if not ok and first_fail is None:
                    first_fail = (math.degrees(a), d, m.yaw_rate_ratio_1_0, m.yaw_rate_ratio_1_75,
                                  m.lateral_displacement)  # fmt: skip
        print(
            f"{label}: worst ratio 1.0 s {worst[label][0]:.3f}, 1.75 s {worst[label][1]:.3f}, "
            f"least lateral displacement (>= 5 A) {worst[label][2]:.2f} m; first failure: {first_fail}"
        )

    if args.batch:
        import jax

        from vehdyn.control.open_loop import stack_inputs
        from vehdyn.core.inputs import ChannelInputs, ConstantInput
        from vehdyn.core.simulate import make_simulator

        lay = model.inputs
        cases = [(a, d) for d in (1.0, -1.0) for a in amps]
        steer = stack_inputs([SineWithDwell(t_start=0.5, amplitude=a, frequency=0.7, dwell=0.5, direction=d)
                              for a, d in cases])  # fmt: skip
        n = len(cases)
        chans = tuple(steer if s.name == "delta_sw" else ConstantInput(np.zeros((n, *s.shape)))
                      for s in lay.signals)  # fmt: skip
        src = ChannelInputs(chans, tuple(max(1, math.prod(s.shape)) for s in lay.signals))
        run = make_simulator(model, t_end=4.7, dt=1e-3, save_every=10)
        x0 = ch.chassis_initial_state(model, p0, v=v)
        batch = jax.jit(jax.vmap(run, in_axes=(None, None, 0)))
        t_c = time.perf_counter()
        jax.block_until_ready(batch(p0, x0, src).x)
        t_w = time.perf_counter()
        jax.block_until_ready(batch(p0, x0, src).x)
        print(
            f"SWD series as one batch: {n} runs x 4.7 s, compile+run {t_w - t_c:.1f} s, warm "
            f"{time.perf_counter() - t_w:.1f} s"
        )


if __name__ == "__main__":
    main()
