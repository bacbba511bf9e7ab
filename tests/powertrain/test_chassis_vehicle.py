"""Issue 14 on the full 3-D vehicle: lfdm_sedan with driveline, brakes, ABS, TCS and ESC
(:func:`vehdyn.control.chassis.chassis_model`).

One compiled simulator serves every test (:class:`~vehdyn.manoeuvres.chassis_runs.ChassisRig`,
2.5 s chunks at 1 ms, RK4): the roads are µ-splits (uniform where both sides agree), select-low
and "ESC off" (zero gains) are parameter values.  The long runs (µ = 0.5 / 0.1 stops, the whole
sine-with-dwell series, the converter's acc10) are in ``benchmarks/validate_chassis.py``; their
numbers are in ``docs/powertrain.md``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vehdyn.control import chassis as ch
from vehdyn.control.open_loop import SineWithDwell
from vehdyn.manoeuvres import chassis_runs as cr
from vehdyn.manoeuvres import metrics as mt
from vehdyn.models.registry import get_model
from vehdyn.road.analytic import MuSplit
from vehdyn.road.base import FlatRoad

MODEL = ch.chassis_model()
G = 9.81
V0 = 100.0 / 3.6
T_BRAKE = 0.1


def road(mu_left: float, mu_right: float) -> MuSplit:
    return MuSplit(base=FlatRoad(mu=1.0), y_split=0.0, mu_left=mu_left, mu_right=mu_right, edge=0.1)


def pedal(t):
    return 500.0 * np.clip((t - T_BRAKE) / 0.1, 0.0, 1.0)  # a panic stop: 500 N within 0.1 s


@pytest.fixture(scope="module")
def rig():
    return cr.ChassisRig(MODEL, t_chunk=2.5)


@pytest.fixture(scope="module")
def p0():
    return ch.chassis_params("lfdm_sedan", road=road(1.0, 1.0))


def with_road(p, mu_left, mu_right):
    return p.replace(vehicle=p.vehicle.replace(road=road(mu_left, mu_right)))


def test_the_composition_is_registered_and_connected_by_name(p0):
    assert get_model("vehicle_chassis") is MODEL
    assert set(MODEL.blocks) == {"vehicle", "driveline", "brakes", "abs", "tcs", "esc"}
    assert set(MODEL.inputs.names) == set(ch.CHASSIS_INPUTS)
    # the variants without controllers are compositions of their own
    assert ch.chassis_model(esc=False).name == "vehicle_chassis_no_esc"
    assert ch.chassis_model() is MODEL
    # presets per sub-system, named like the car
    assert float(p0.abs.m) == pytest.approx(1671.26 + 4 * 54.543, abs=0.01)  # preset: 1889.43
    assert float(p0.esc.L) == pytest.approx(2.776)


def test_abs_stop_from_100_kmh_on_dry_road(rig, p0):
    c = rig.run(p0, ch.chassis_initial_state(MODEL, p0, v=V0), {"F_pedal": pedal}, t_end=5.0,
                until=lambda c: c["vehicle.v"][-1] < 0.1)  # fmt: skip
    s = cr.stopping_distance(c, T_BRAKE)
    ideal = V0**2 / (2 * 1.0 * G)
    # the bound: within 15 % of v^2 / (2 mu g), from the pedal onset (pressure build-up
    # and the ABS cycles included); the tire's peak friction is 1.13 times the road's mu
    assert abs(s / ideal - 1.0) < 0.15, (s, ideal)
    # no wheel ran locked (brake slip beyond 50 %) above the ABS cut-off speed (+0.5 m/s: the
    # last cycle's release takes a few tenths of a second)
    v_cut = float(p0.abs.law.v_min) + 0.5
    assert np.all(cr.locked_wheels(c, float(p0.abs.r_D), v_cut=v_cut) == 0.0)
    # the ABS worked at the limit: mean deceleration above 0.8 g at 20 .. 5 m/s
    v, t = c["vehicle.v"], c["t"]
    t20, t5 = np.interp(-20.0, -v, t), np.interp(-5.0, -v, t)
    assert 15.0 / (t5 - t20) > 0.8 * G


@pytest.fixture(scope="module")
def mu_split(rig, p0):
    out = {}
    for sl in (0.0, 1.0):
        p = with_road(p0, 1.0, 0.2).replace(abs=p0.abs.replace(select_low=sl))
        out[sl] = rig.run(p, ch.chassis_initial_state(MODEL, p, v=V0), {"F_pedal": pedal},
                          t_end=2.5)  # fmt: skip
    return out


def test_mu_split_select_low_lowers_the_yaw(mu_split):
    # high friction on the left: the left wheels brake harder, the car yaws to the left
    r0, r1 = (np.asarray(mu_split[k]["vehicle.yaw_rate"]) for k in (0.0, 1.0))
    t = mu_split[0.0]["t"]
    first = t < 1.0 + T_BRAKE  # the first second of the stop, before either car spins
    assert r0[first].max() > 0.0
    assert r1[first].max() > 0.0
    # select-low takes the rear axle's yaw moment away: less yaw rate in the first second
    # (measured: 0.69 against 1.21 rad/s 1 s after the onset, docs/powertrain.md)
    assert r1[first].max() < 0.8 * r0[first].max()
    # and it costs deceleration (the rear high-mu wheel is under-braked)
    assert mu_split[1.0]["vehicle.v"][-1] > mu_split[0.0]["vehicle.v"][-1]


def test_driveline_energy_balance_at_constant_speed(rig, p0):
    # 100 km/h in 6th gear, the throttle holding the speed nearly constant (no aero, rolling
    # resistance only): engine power = wheel power + losses + rate of the stored energy
    x0 = ch.chassis_initial_state(MODEL, p0, v=V0)
    c = rig.run(p0, x0, {"throttle": lambda t: np.full_like(t, 0.08)}, t_end=2.5)
    assert c["driveline.gear"][-1] == pytest.approx(6.0, abs=1e-3)
    assert abs(c["vehicle.v_x"][-1] - V0) < 0.5  # nearly constant speed
    t = c["t"]
    sel = t > 1.0  # after the start transient of the compliance
    P_e, P_w, P_l = (c[f"driveline.{n}"][sel] for n in ("P_e", "P_wheels", "P_loss"))
    assert np.mean(P_e) > 1e3
    from vehdyn.powertrain import gearbox as gb

    pdl = p0.driveline
    J_c = np.asarray(gb.input_inertia(c["driveline.gear"][sel], pdl.gearbox))
    E = (0.5 * float(pdl.engine.J) * c["driveline.omega_e"][sel] ** 2
         + 0.5 * J_c * c["driveline.omega_c"][sel] ** 2
         + 0.5 * float(pdl.k) * c["driveline.theta"][sel] ** 2)  # fmt: skip
    work = np.trapezoid(P_e - P_w - P_l, t[sel])
    # trapezoidal quadrature of 10 ms samples of a driveline with a 4 ms stick-slip contact:
    # 0.5 % of the engine's work over the window
    assert abs(work - (E[-1] - E[0])) < 5e-3 * np.trapezoid(P_e, t[sel])
    # and in the steady state the losses are small: efficiency 1 in the preset, so only the
    # clutch contact and the compliance damping dissipate (< 1 % of the engine power)
    assert np.mean(P_l) < 0.01 * np.mean(P_e)


@pytest.fixture(scope="module")
def swd_270(rig, p0):
    v = 80.0 / 3.6
    A = 15.0 * (float(p0.esc.L) / v**2 + float(p0.esc.EG)) * 0.3 * 9.80665
    sw = SineWithDwell(t_start=0.5, amplitude=math.radians(270.0), frequency=0.7, dwell=0.5,
                       direction=1.0)  # fmt: skip
    out = {}
    for label, pe in (("on", p0.esc), ("off", p0.esc.replace(k_M=0.0, k_red=0.0, k_beta=0.0))):
        p = p0.replace(esc=pe)
        c = rig.run(p, ch.chassis_initial_state(MODEL, p, v=v),
                    {"delta_sw": lambda t: np.asarray(sw(t))}, t_end=5.0)  # fmt: skip
        out[label] = mt.sine_with_dwell(c["t"], np.asarray(sw(c["t"])), c["vehicle.yaw_rate"],
                                        c["vehicle.x"], c["vehicle.y"], c["vehicle.psi"], A=A,
                                        min_displacement=1.83)  # fmt: skip
    return out


def test_sine_with_dwell_270_deg_passes_with_esc(swd_270):
    m = swd_270["on"]
    # FMVSS 126 S5.2: yaw-rate ratios <= 35 % at 1.0 s and <= 20 % at 1.75 s after the
    # completion of steer, lateral displacement >= 1.83 m 1.07 s after its beginning
    assert m.yaw_rate_ratio_1_0 <= 0.35
    assert m.yaw_rate_ratio_1_75 <= 0.20
    assert m.lateral_displacement >= 1.83
    assert m.stable
    assert m.responsive


def test_sine_with_dwell_270_deg_fails_without_esc(swd_270):
    # the same car with the ESC's gains at zero spins (ratio far above the limit)
    assert swd_270["off"].yaw_rate_ratio_1_0 > 0.35
    assert not swd_270["off"].stable


def test_acc10_straight_acceleration_end_to_end(rig, p0):
    t_in = np.array([0.0, 1.0, 1.5, 7.5, 8.5, 10.0])
    thr = np.array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0])  # the peer's driver input acc10
    p = p0.replace(tcs=p0.tcs.replace(k_p=0.0, k_i=0.0, k_brake=0.0))  # as the peer: no TCS
    c = rig.run(p, ch.chassis_initial_state(MODEL, p, v=0.0),
                {"throttle": lambda t: np.interp(t, t_in, thr)}, t_end=10.0)  # fmt: skip
    m = cr.launch_metrics(c, t_tip_in=1.0)
    # standing start: the car stands still until the tip-in (idle, clutch open)
    assert abs(np.interp(1.0, c["t"], c["vehicle.x"])) < 0.01
    # full-throttle launch of a 1.9 t car with 444 N m: 100 km/h within 8 s of the tip-in
    # (measured 7.32 s, docs/powertrain.md), shifting up in order through the gears
    assert m["t_100_after_tip_in"] < 8.0
    gears = [g for g, _ in m["upshifts"]]
    assert gears == list(range(1, len(gears) + 1))
    assert len(gears) >= 3
    times = [t for _, t in m["upshifts"]]
    assert np.all(np.diff(times) > 0.5)  # no hunting: at least 0.5 s per gear
    # the distance is the integral of the speed (one saved sample every 10 ms)
    assert m["distance"] == pytest.approx(np.trapezoid(c["vehicle.v_x"], c["t"]), rel=2e-3)


def test_scenario_files_of_the_chassis_vehicle(tmp_path):
    from vehdyn import ConfigError
    from vehdyn.io.scenario import load_scenario

    sc = load_scenario("vehicle_chassis_acc10")
    assert sc.model is MODEL
    assert np.shape(sc.x0) == (MODEL.n_states,)
    assert set(sc.inputs) == set(MODEL.inputs.names)
    from vehdyn.io.catalog import scenarios_root

    text = (scenarios_root() / "vehicle_chassis_acc10.yaml").read_text()
    for old, new, needle in (
        ("driveline: lfdm_sedan,", "driveline: no_such_preset,", "no_such_preset"),
        ("brakes: lfdm_sedan,", "brake: lfdm_sedan,", "unknown sub-system 'brake'"),
        ("model: vehicle_chassis", "model: vehicle", "need model: vehicle_chassis"),
    ):
        f = tmp_path / "s.yaml"
        f.write_text(text.replace(old, new))
        with pytest.raises(ConfigError, match=needle) as exc:
            load_scenario(str(f))
        assert "\n" not in str(exc.value)
