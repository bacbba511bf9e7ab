"""Section 5.2: table 5.1, eigenvalues, preload, optimal dampers and the criteria (5.21)/(5.22)."""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn import ParameterError, simulate
from vehdyn.analysis.vertical import (
    body_constants,
    comfort_integral,
    eigenvalues,
    integral_criteria,
    min_spring_rate,
    optimal_dampers,
    safety_integral,
    static_deflection,
    wheel_constants,
)
from vehdyn.models.quarter_car import (
    BODY_MODEL,
    WHEEL_MODEL,
    BodyOscillatorParams,
    WheelOscillatorParams,
)

# bus of table 5.2, fully loaded; c_S = F_R / x_R = 400 000 N/m as stated after table 5.3
M, m, C_S, C_T = 11_000.0, 800.0, 400_000.0, 3_200_000.0


def test_table_5_1_bus():
    d = 30_000.0
    delta_B, omega_B = body_constants(M, C_S, d)
    delta_W, omega_W = wheel_constants(m, C_S, C_T, d)
    assert delta_B == d / (2 * M)
    assert omega_B == np.sqrt(C_S / M)
    assert delta_W == d / (2 * m)
    assert omega_W == np.sqrt((C_S + C_T) / m)
    # the body of the bus oscillates at about 1 Hz, the axle at about 10.7 Hz
    assert omega_B / (2 * np.pi) == pytest.approx(0.9597, abs=1e-4)
    assert omega_W / (2 * np.pi) == pytest.approx(10.676, abs=1e-3)


@pytest.mark.parametrize(("delta", "omega"), [(1.0, 5.0), (5.0, 5.0), (7.0, 5.0)])
def test_eigenvalues_solve_the_characteristic_equation(delta, omega):
    for lam in eigenvalues(delta, omega):
        assert abs(lam**2 + 2 * delta * lam + omega**2) < 1e-12 * omega**2
        assert lam.real <= 0  # (5.12): never positive for delta >= 0
    l1, _l2 = eigenvalues(delta, omega)
    if delta < omega:  # (5.13): complex pair -delta +- i sqrt(omega^2 - delta^2)
        assert l1.imag == pytest.approx(np.sqrt(omega**2 - delta**2))


def test_four_optimal_dampers_exact():
    opt = optimal_dampers(M, m, C_S, C_T)
    assert opt["opt1"] == 2 * np.sqrt(C_S * M)  # (5.15)
    assert opt["opt2"] == 2 * np.sqrt((C_S + C_T) * m)  # (5.16)
    assert opt["opt3"] == np.sqrt(2 * C_S * M)  # (5.24)
    assert opt["opt4"] == np.sqrt((C_S + C_T) * m)  # (5.26)
    # (5.15) is the aperiodic limit delta_B = omega_B0 of table 5.1
    delta_B, omega_B = body_constants(M, C_S, opt["opt1"])
    assert delta_B == pytest.approx(omega_B, rel=1e-15)
    # (5.24) and (5.26) minimise the closed-form criteria (5.21), (5.22)
    for key, fn in (
        ("opt3", lambda d: comfort_integral(0.1, M, C_S, d)),
        ("opt4", lambda d: safety_integral(0.01, m, C_S, C_T, d)),
    ):
        d = opt[key]
        assert fn(d) < fn(0.99 * d)
        assert fn(d) < fn(1.01 * d)


def test_preload_and_spring_rate_bound():
    g = 9.81
    assert static_deflection(M, C_S, g) == pytest.approx(M * g / C_S)  # (5.5): 0.27 m
    dM, df = 5000.0, 0.05
    c_min = min_spring_rate(dM, df, g)  # (5.7)
    assert c_min == pytest.approx(dM * g / df)
    assert static_deflection(dM, c_min, g) == pytest.approx(df)  # (5.6) at the bound
    with pytest.raises(ParameterError, match=r"df_max = 0 \[m\]: expected a finite number > 0"):
        min_spring_rate(dM, 0.0, g)
    with pytest.raises(ParameterError, match=r"M = -1 \[kg\]"):
        body_constants(-1.0, C_S, 1.0)


def _free_vibration(model, p, x0, t_end, dt):
    road = {"z_R": 0.0, "zd_R": 0.0}
    return simulate(model, p, x0, road, t_end=t_end, dt=dt, strict=True)


@pytest.mark.parametrize("d_factor", [0.5, 1.0, 2.0])
def test_comfort_integral_5_21_converges(d_factor):
    """Numerical (5.19) with g1 = c_S, g2 = M, divided by M^2 (docstring), -> printed (5.21)."""
    d = d_factor * optimal_dampers(M, m, C_S, C_T)["opt3"]
    p = BodyOscillatorParams(M=M, c_S=C_S, d_S=d)
    z0 = 0.05
    closed = comfort_integral(z0, M, C_S, d)
    errs = []
    for dt in (4e-3, 2e-3):
        # t_E = 60 s: the slowest mode decays with >= 1.2 1/s, e^-70 of the start
        r = _free_vibration(BODY_MODEL, p, {"z_B": z0, "v_B": 0.0}, 60.0, dt)
        f = ((C_S * r["z_B"]) ** 2 + (M * r["a_B"]) ** 2) / M**2
        errs.append(abs(float(integral_criteria(r.t, f)) / closed - 1))
    # trapezoidal rule on the samples (RK4 error is far smaller): endpoint error
    # dt^2/12 |f'(0)| / int f, a few 1e-5 at dt = 2 ms; second order (ratio 4)
    assert errs[1] < 5e-5
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.1)


@pytest.mark.parametrize("d_factor", [0.5, 1.0, 2.0])
def test_safety_integral_5_22_converges(d_factor):
    d = d_factor * optimal_dampers(M, m, C_S, C_T)["opt4"]
    p = WheelOscillatorParams(m=m, c_S=C_S, d_S=d, c_T=C_T)
    z0 = 0.01
    closed = safety_integral(z0, m, C_S, C_T, d)
    errs = []
    for dt in (4e-4, 2e-4):
        r = _free_vibration(WHEEL_MODEL, p, {"z_W": z0, "v_W": 0.0}, 4.0, dt)
        errs.append(abs(float(integral_criteria(r.t, r["F_zD"] ** 2)) / closed - 1))
    # f'(0) = 2 c_T^2 z_W z_W' = 0: no trapezoidal endpoint error of order dt^2 is left, the
    # RK4 error (order 4) dominates; at least second-order convergence is required
    assert errs[1] < 1e-5
    assert errs[0] / errs[1] > 3.6


def test_notes_weights_g1_M_g2_cS_would_not_give_5_21():
    """The documented slip: with g1 = M, g2 = c_S the integral is not M^2 x (5.21)."""
    d = 40_000.0
    r = _free_vibration(
        BODY_MODEL, BodyOscillatorParams(M=M, c_S=C_S, d_S=d), {"z_B": 0.05, "v_B": 0.0}, 60.0, 2e-3
    )
    closed = comfort_integral(0.05, M, C_S, d)
    printed_weights = float(integral_criteria(r.t, (M * r["z_B"]) ** 2 + (C_S * r["a_B"]) ** 2))
    assert abs(printed_weights / (M**2 * closed) - 1) > 0.5
