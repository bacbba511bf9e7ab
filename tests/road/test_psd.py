"""ISO 8608 classes, the (n, Gd) <-> (Ω, S) conversion and the mean square of Eq. (6.8)."""

import numpy as np
import pytest
from scipy.integrate import quad

from vehdyn.core.errors import ParameterError
from vehdyn.road.psd import (
    ISO_CLASSES,
    RoughnessPSD,
    band_mean_square,
    fit_psd,
    gd0_to_s0,
    iso_class_gd0,
    iso_class_limits,
    iso_class_of,
    octave_bands,
    s0_to_gd0,
)


def test_iso_class_geometric_means():
    # ISO 8608: 16, 64, 256, ... 262144 e-6 m^3 for A ... H (facts.md)
    expected = [16, 64, 256, 1024, 4096, 16384, 65536, 262144]
    got = [iso_class_gd0(c) / 1e-6 for c in ISO_CLASSES]
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    assert iso_class_gd0("c") == pytest.approx(256e-6, rel=1e-12)


def test_class_limits_and_classification():
    assert iso_class_limits("B") == pytest.approx((32e-6, 128e-6))
    for c in ISO_CLASSES:
        assert iso_class_of(iso_class_gd0(c)) == c
    assert iso_class_of(31.9e-6) == "A"
    assert iso_class_of(32.1e-6) == "B"
    assert iso_class_of(1.0) == "H"


def test_class_c_in_notes_form():
    # S(Ω) = Gd(n)/(2π) at Ω = 2πn; class C, w = 2 -> S0 = 256e-6 (0.2π)^2/(2π) ≈ 16.1e-6 m^3
    p = RoughnessPSD.from_iso("C")
    assert float(p.S0) == pytest.approx(256e-6 * (0.2 * np.pi) ** 2 / (2 * np.pi), rel=1e-12)
    assert float(p.S0) == pytest.approx(16.08e-6, rel=1e-3)
    assert p.gd0 == pytest.approx(256e-6, rel=1e-12)
    assert p.iso_class == "C"
    # the same variance in both forms: S(Ω) dΩ = Gd(n) dn at any frequency
    n = np.array([0.01, 0.1, 1.0, 5.0])
    np.testing.assert_allclose(p(2 * np.pi * n) * 2 * np.pi, p.gd(n), rtol=1e-12)
    np.testing.assert_allclose(p.gd(0.1), 256e-6, rtol=1e-12)


@pytest.mark.parametrize("w", [1.5, 2.0, 2.5, 3.0])
def test_conversion_round_trip(w):
    gd0 = np.array([16e-6, 1e-3])
    np.testing.assert_allclose(s0_to_gd0(gd0_to_s0(gd0, w), w), gd0, rtol=1e-12)


def test_notes_s0_range_spans_classes_a_to_d():
    # section 6.1.3.1: 1e-6 <= S0 <= 100e-6 m^3; with w = 2 that is ISO class A ... D
    assert iso_class_of(float(s0_to_gd0(1e-6))) == "A"
    assert iso_class_of(float(s0_to_gd0(100e-6))) == "D"


@pytest.mark.parametrize("w", [1.0, 2.0, 2.7])
def test_band_mean_square_matches_quadrature(w):
    # Eq. (6.8) closed form vs numerical integration of Eq. (6.9)
    p = RoughnessPSD(S0=10e-6, w=w)
    ref, _ = quad(lambda o: float(p(o)), 0.05, 60.0, limit=200)
    assert band_mean_square(p, 0.05, 60.0) == pytest.approx(ref, rel=1e-8)


def test_fit_recovers_exact_psd():
    p = RoughnessPSD(S0=20e-6, w=2.3)
    om = np.linspace(0.1, 50.0, 500)
    q = fit_psd(om, p(om), (0.2, 40.0))
    assert float(q.S0) == pytest.approx(20e-6, rel=1e-9)
    assert float(q.w) == pytest.approx(2.3, rel=1e-9)
    q2 = fit_psd(om, p(om), (0.2, 40.0), w=2.3)
    assert float(q2.S0) == pytest.approx(20e-6, rel=1e-9)


def test_octave_bands():
    bands = octave_bands(0.25, 4.0)
    assert bands == [(0.25, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 4.0)]


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: iso_class_gd0("Z"), r"ISO 8608 class = 'Z': expected one of A, B"),
        (lambda: RoughnessPSD(S0=-1e-6, w=2.0), r"RoughnessPSD.S0 = -1e-06 \[m\^3\]: expected > 0"),
        (lambda: RoughnessPSD(S0=float("nan"), w=2.0), r"RoughnessPSD.S0 = nan"),
        (lambda: RoughnessPSD(S0=1e-6, w=0.0), r"RoughnessPSD.w = 0 \[-\]: expected > 0"),
        (
            lambda: band_mean_square(RoughnessPSD(S0=1e-6, w=2.0), 1.0, 0.5),
            r"expected 0 < omega_min",
        ),
        (lambda: iso_class_of(-1.0), r"Gd\(n0\) = -1 \[m\^3\]: expected"),
    ],
)
def test_invalid_input_messages(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_estimate_psd_normalisation_parseval():
    # a sine of amplitude A has mean square A²/2; the estimate integrated over Ω must return it
    # (checks the n -> Ω conversion of the estimator independently of the generator)
    from vehdyn.road.psd import estimate_psd

    ds, a = 0.05, 0.01
    s = ds * np.arange(40000)
    z = a * np.sin(2.0 * np.pi * s / 3.7)
    om, sz = estimate_psd(z, ds, segment_length=200.0)
    d_om = om[1] - om[0]
    # Hann window: the line's power is spread over a few bins, the sum keeps it (0.5 %)
    assert np.sum(sz) * d_om == pytest.approx(a**2 / 2, rel=5e-3)
    assert om[np.argmax(sz)] == pytest.approx(2 * np.pi / 3.7, abs=d_om)


def test_fit_of_a_rising_psd():
    """A PSD rising with the frequency (periodic short-wavelength profile): the line fit gives
    its negative slope exactly; fit_psd refuses it as a road of Eq. (6.9) in one line naming the
    slope, and fits S0 with w given."""
    from vehdyn.core.errors import ParameterError
    from vehdyn.road.psd import OMEGA0, fit_psd, fit_psd_line

    om = np.linspace(1.0, 30.0, 200)
    s = 1e-6 * (om / OMEGA0) ** 3.0  # S0 = 1e-6, w = -3: exact power law
    S0, w = fit_psd_line(om, s, (2.0, 20.0))
    assert pytest.approx(1e-6, rel=1e-10) == S0  # lstsq of exact data: rounding only
    assert w == pytest.approx(-3.0, rel=1e-10)
    with pytest.raises(ParameterError, match=r"fitted w = -3\b.*w > 0"):
        fit_psd(om, s, (2.0, 20.0))
    assert float(fit_psd(om, s, (2.0, 20.0), w=2.0).w) == 2.0
