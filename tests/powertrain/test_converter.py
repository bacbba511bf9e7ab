"""Torque converter: characteristics, stall point, coupling point, reverse flow, lock-up,
energy balance, and the driveline with one coupling or the other (bad input refused)."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn import ConfigError, ParameterError
from vehdyn.io.config import load_preset, params_from_mapping, preset_mapping
from vehdyn.powertrain import DrivelineParams
from vehdyn.powertrain import converter as tc
from vehdyn.powertrain import driveline as dl
from vehdyn.powertrain import engine as en
from vehdyn.powertrain import gearbox as gb

from . import rig
from .test_driveline import _stored_energy, _u, _x0

CONV = load_preset(DrivelineParams, "driveline", "lfdm_sedan_converter")
TC = CONV.coupling


def _dyno(p, omega, throttle, gear_cmd, x0, t_end=2.0):
    def rhs(t, x):
        u = _u(t, jnp.full(4, omega), throttle(t), gear_cmd=gear_cmd)
        return dl.driveline_rhs(x, u, p), dl.driveline_outputs(x, u, p)

    return rig.run(rhs, x0, t_end, dt=1e-3, every=1)


def test_characteristics_in_closed_form():
    wp = 200.0
    nu = np.array([0.0, 0.3, 0.7, 0.85, 0.9, 0.97])
    M_p, M_t = (np.asarray(a) for a in tc.converter_torques(wp, nu * wp, TC))
    # c = 1/K^2 linear in nu between the breakpoints (appended 0 at nu = 1)
    c = np.interp(nu, [*np.asarray(TC.nu), 1.0], [*(1.0 / np.asarray(TC.K) ** 2), 0.0])
    np.testing.assert_allclose(M_p, c * wp**2, rtol=1e-12)
    np.testing.assert_allclose(M_t / M_p, np.interp(nu, TC.nu, TC.TR), rtol=1e-12)
    # at stall: M_p = (omega_p / K(0))^2, M_t = TR(0) M_p
    assert M_p[0] == pytest.approx((wp / float(TC.K[0])) ** 2, rel=1e-12)
    assert M_t[0] == pytest.approx(2.0 * M_p[0], rel=1e-12)
    # no slip, no torque; the torque is continuous through nu = 1 from both sides (1e-9 of
    # slip gives c(0.95) / 0.05 * 1e-9 * wp^2 ~ 1.2e-6 N m)
    assert float(tc.converter_torques(wp, wp, TC)[0]) == 0.0
    for w_t in (wp * (1 - 1e-9), wp * (1 + 1e-9)):
        assert abs(float(tc.converter_torques(wp, w_t, TC)[0])) < 2e-6
    # efficiency TR nu <= 1 everywhere, = nu from the coupling point on
    eta = M_t * nu / M_p
    assert np.all(eta <= 1.0 + 1e-12)


def test_coupling_point():
    nu_c = tc.coupling_point(TC)
    # the table: TR 1.05 at 0.8, 1.0 at 0.85 -> the coupling point is the breakpoint 0.85
    assert nu_c == pytest.approx(0.85, abs=1e-12)
    wp = 250.0
    below, above = nu_c - 0.02, np.array([nu_c, 0.9, 0.95, 0.99])
    Mp_b, Mt_b = tc.converter_torques(wp, below * wp, TC)
    assert float(Mt_b / Mp_b) > 1.0  # torque multiplication below it
    Mp_a, Mt_a = tc.converter_torques(wp, above * wp, TC)
    np.testing.assert_allclose(np.asarray(Mt_a), np.asarray(Mp_a), rtol=1e-12)  # fluid coupling


def test_reverse_flow_drives_the_engine():
    # coasting: the turbine overruns the pump; roles swap, torque ratio 1
    wp, wt = 100.0, 160.0
    M_p, M_t = tc.converter_torques(wp, wt, TC)
    nu_r = wp / wt
    K_r = np.interp(nu_r, TC.nu_r, TC.K_r)
    c = np.interp(nu_r, [*np.asarray(TC.nu_r), 1.0], [*(1.0 / np.asarray(TC.K_r) ** 2), 0.0])
    assert float(M_p) == pytest.approx(-c * wt**2, rel=1e-12)
    assert float(M_p) < 0.0
    assert float(M_t) == float(M_p)
    assert K_r > 0


def test_stall_point_on_the_dynamometer():
    # wheels held at standstill, full throttle in gear 1, lock-up open (turbine speed 0): the
    # engine settles where the full-load torque meets the pump parabola (omega / K(0))^2
    w_stall = tc.stall_speed(TC, lambda w: en.engine_torque(w, 1.0, CONV.engine))
    x0 = _x0(CONV, gear=1.0)
    _, xs, ys = _dyno(CONV, 0.0, lambda t: 1.0, 1.0, x0, t_end=2.0)
    # the engine's time constant J / (dM_p/dw - dT/dw) ~ 0.05 s: settled to round-off in 2 s;
    # the carrier twists the compliance to the stall torque and stands (turbine speed ~0)
    assert float(xs["omega_e"][-1]) == pytest.approx(w_stall, rel=1e-6)
    assert abs(float(xs["omega_c"][-1])) < 1e-6
    T_t = float(ys["M_in"][-1])
    assert T_t == pytest.approx(2.0 * float(ys["M_cl"][-1]), rel=1e-6)  # stall torque ratio
    # 2280 rpm: a plausible stall speed for this 444 N m engine
    assert 2200.0 < w_stall * 30 / np.pi < 2400.0


def test_lockup_closes_in_top_gears_and_opens_in_a_shift():
    om = 25.0 / 0.3165  # 90 km/h
    g = 4.0
    w_in = om * float(gb.ratio(g, CONV.gearbox))
    x0 = _x0(CONV, omega_e=w_in * 1.05, gear=g, omega_c=om)
    _, _, ys = _dyno(CONV, om, lambda t: 0.3, g, x0, t_end=1.5)
    assert abs(float(ys["slip_cl"][-1])) < 0.01  # locked: the engine turns with the turbine
    assert float(tc.lockup_capacity(w_in, g, 1.0, TC)) == pytest.approx(600.0)
    assert float(tc.lockup_capacity(w_in, 2.0, 1.0, TC)) == 0.0  # not in 2nd gear
    assert float(tc.lockup_capacity(w_in, 4.5, 0.0, TC)) == 0.0  # open mid-shift


def test_energy_balance_with_the_converter():
    # 2nd gear, wheels at 10 m/s, converter slipping (no lock-up in 2nd): engine power =
    # wheel power + losses (fluid, gearbox) + rate of the stored energy, integrated over 1 s
    om = 10.0 / 0.3165
    g = 2.0
    x0 = _x0(CONV, omega_e=om * float(gb.ratio(g, CONV.gearbox)) * 1.1, gear=g, omega_c=om)
    ts, xs, ys = _dyno(CONV, om, lambda t: 0.6, g, x0, t_end=1.5)
    assert float(np.min(ys["slip_cl"])) > 1.0  # slipping converter
    sel = slice(500, None)
    dE = _stored_energy(CONV, {k: v[sel] for k, v in xs.items()})
    lhs = np.trapezoid(ys["P_e"][sel] - ys["P_wheels"][sel] - ys["P_loss"][sel], ts[sel])
    # trapezoidal quadrature of 1 ms samples of smooth powers: 1e-6 of the engine's work
    assert abs(lhs - (dE[-1] - dE[0])) < 1e-6 * np.trapezoid(ys["P_e"][sel], ts[sel])
    # the converter loss is (1 - TR nu) of the pump power
    nu = np.asarray(ys["nu"][-1])
    P_p = float(ys["M_cl"][-1]) * float(xs["omega_e"][-1])
    TR = float(np.interp(nu, TC.nu, TC.TR))
    P_fluid = float(ys["M_cl"][-1]) * float(xs["omega_e"][-1]) - float(ys["M_in"][-1]) * float(
        ys["nu"][-1] * xs["omega_e"][-1]
    )
    assert P_fluid == pytest.approx((1.0 - TR * nu) * P_p, rel=1e-6)


def test_one_coupling_or_the_other_and_bad_converter_data():
    raw = preset_mapping(DrivelineParams, "lfdm_sedan_converter")
    # the clutch variant and the converter variant load from the same field
    assert isinstance(load_preset(DrivelineParams, "driveline", "lfdm_sedan").coupling, tc.Coupling)
    assert isinstance(CONV.coupling, tc.TorqueConverterParams)
    for key, val, field in (
        ("TR", [2.0, 1.8, 1.9, 1.3, 1.05, 1.0, 1.0, 1.0], "TR"),  # torque ratio rising
        ("nu", [0.1, 0.2, 0.4, 0.6, 0.8, 0.85, 0.9, 0.95], "nu"),  # not from stall
        ("K", [11.5, 0.0, 12.1, 12.8, 14.7, 15.9, 18.8, 26.2], "K"),  # K <= 0
        ("TR", [2.0, 1.8, 1.55, 1.3, 1.05, 1.0, 1.0, 1.2], "TR"),  # TR != 1 at the end
    ):
        bad = {**raw, "coupling": {**raw["coupling"], key: val}}
        with pytest.raises((ParameterError, ConfigError)) as exc:
            params_from_mapping(DrivelineParams, bad)
        msg = str(exc.value)
        assert "\n" not in msg
        assert f"coupling.{field}" in msg, msg
    bad = {**raw, "coupling": {k: v for k, v in raw["coupling"].items() if k != "type"}}
    with pytest.raises(ConfigError, match="ClutchParams"):
        params_from_mapping(DrivelineParams, bad)
