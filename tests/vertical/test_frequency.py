"""Section 5.4: first harmonic, sweep sine, dynamic stiffness, hydro-mount."""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn import ParameterError
from vehdyn.analysis.frequency import (
    SweepSine,
    first_harmonic,
    stepped_sine,
    sweep_constants,
    sweep_response,
)
from vehdyn.elements import LinearSpring, MountedDamper, notes_hydromount


def test_first_harmonic_one_period_and_general_window():
    f = 3.0
    t = np.linspace(0.0, 1.0 / f, 257)
    F = (
        2.0 * np.sin(2 * np.pi * f * t)
        - 0.7 * np.cos(2 * np.pi * f * t)
        + 0.3 * np.sin(6 * np.pi * f * t)
    )
    a, b = first_harmonic(t, F, f)  # whole period: the Fourier coefficients (5.42)
    assert float(a) == pytest.approx(2.0, abs=1e-12)
    assert float(b) == pytest.approx(-0.7, abs=1e-12)
    # a window that is not a whole period: the corrected normal equations (5.40) still recover
    # a pure first harmonic exactly (the printed denominator "- 2 int sin cos" would not)
    t2 = np.linspace(0.1, 0.37, 2001)
    F2 = 2.0 * np.sin(2 * np.pi * f * t2) - 0.7 * np.cos(2 * np.pi * f * t2)
    a2, b2 = first_harmonic(t2, F2, f)
    assert float(a2) == pytest.approx(2.0, rel=1e-10)
    assert float(b2) == pytest.approx(-0.7, rel=1e-9)


def test_sweep_constants_5_55_5_56():
    f0, fE, N = 0.5, 50.0, 200
    c = sweep_constants(f0, fE, N)
    sw = SweepSine(A=1.0, p=c["p"], q=c["q"])
    assert c["q_over_p"] > 0  # the printed (5.55) would be negative (module docstring)
    assert float(sw.period(0)) == pytest.approx(1 / f0, rel=1e-12)  # T_0 = 1/f_0 (5.54)
    assert float(sw.period(N)) == pytest.approx(1 / fE, rel=1e-12)  # T_N = 1/f_E
    n = np.arange(N + 2)
    t_n = np.asarray(sw.time_of_phase(n))  # zeros (5.52)
    np.testing.assert_allclose(sw(t_n[1:]), 0.0, atol=1e-9)
    np.testing.assert_allclose(np.diff(t_n), sw.period(n[:-1]), rtol=1e-12)  # (5.53)
    assert t_n[-1] == pytest.approx(c["duration"], rel=1e-12)  # t_(N+1), (5.56)
    # the derivative (5.46)
    t = np.linspace(0, 50, 7)
    h = 1e-6
    np.testing.assert_allclose(sw.rate(t), (sw(t + h) - sw(t - h)) / (2 * h), rtol=1e-6)
    with pytest.raises(ParameterError, match=r"sweep_constants.f_E = 0.1 \[Hz\]: expected > f_0"):
        sweep_constants(0.5, 0.1, 10)


def _maxwell(f, d=1e3, c=1e5):
    w = 2 * np.pi * f
    return 1j * w * d * c / (c + 1j * w * d)


def test_stepped_sine_of_a_linear_element_matches_its_complex_stiffness():
    md = MountedDamper(d=1e3, c_M=1e5)
    f = np.geomspace(0.5, 50.0, 9)
    r = stepped_sine(md, f, [1e-3, 5e-3], max_dt=2e-4)
    H = _maxwell(f)
    for j in range(2):  # linear: independent of the amplitude
        # RK4 at lambda dt = 0.02 and a spectrally accurate one-period quadrature
        np.testing.assert_allclose(r.c_dyn[j], np.abs(H), rtol=1e-6)
        np.testing.assert_allclose(r.psi[j], np.angle(H), atol=1e-6)
    s = stepped_sine(LinearSpring(c=2e5, F_0=0.0), [1.0, 10.0], [1e-3])
    np.testing.assert_allclose(s.c_dyn, 2e5, rtol=1e-12)
    np.testing.assert_allclose(s.psi, 0.0, atol=1e-12)


def test_sweep_agrees_with_stepped_sine_for_a_slow_sweep():
    md = MountedDamper(d=1e3, c_M=1e5)
    r = sweep_response(md, [1e-3], f_0=1.0, f_E=20.0, N=300, max_dt=5e-4)
    H = _maxwell(r.f)
    # skip the first periods (start-up transient of the mount, d/c_M = 10 ms, and the fade of
    # the period within one cycle, relative change q = ln(20)/300 = 1 %)
    sel = slice(20, None)
    np.testing.assert_allclose(r.c_dyn[0, sel], np.abs(H[sel]), rtol=0.02)
    np.testing.assert_allclose(r.psi[0, sel], np.angle(H[sel]), atol=0.02)


def test_hydromount_small_amplitude_is_the_main_spring():
    hm = notes_hydromount()
    f = np.array([1.0, 10.0, 40.0])
    r = stepped_sine(hm, f, [0.01 * float(hm.s_F)])
    # inside the clearance only the parabola c_F e^2/(4 s_F) acts: relative to c_T A at most
    # c_F A / (4 s_F c_T) = 0.2 %
    np.testing.assert_allclose(r.c_dyn[0], float(hm.c_T), rtol=2e-3)
    assert np.all(np.abs(r.psi_deg) < 0.5)


def test_hydromount_large_amplitude_shows_fluid_resonance():
    """Far outside the clearance: main spring + fluid spring/mass/damper; stiffening and a
    dissipation peak near sqrt(c_F/m_F)/(2 pi) = 10 Hz, c_T + c_F at high frequency."""
    hm = notes_hydromount()
    f = np.array([1.0, 8.0, 10.0, 12.0, 60.0])
    r = stepped_sine(hm, f, [2e-3])
    assert r.c_dyn[0, 0] < 1.3 * float(hm.c_T)
    assert int(np.argmax(r.psi_deg[0])) in (1, 2, 3)
    assert r.psi_deg[0].max() > 30.0
    assert r.c_dyn[0, -1] == pytest.approx(float(hm.c_T + hm.c_F), rel=0.08)


def test_frequency_bad_input():
    md = MountedDamper(d=1e3, c_M=1e5)
    with pytest.raises(ParameterError, match=r"amplitudes A = -1 \[m\]: expected > 0"):
        stepped_sine(md, [1.0], [-1.0])
    with pytest.raises(ParameterError, match=r"frequencies f = 0 \[Hz\]"):
        stepped_sine(md, [0.0], [1e-3])
