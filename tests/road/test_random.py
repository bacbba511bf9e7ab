"""Random roads: PSD within ±20 % per octave band, rms (6.8), seeds, coherence, isotropy."""

import numpy as np
import pytest
from scipy.signal import coherence, welch

from vehdyn.core.errors import ParameterError
from vehdyn.road.psd import RoughnessPSD, band_mean_square, estimate_psd, octave_bands
from vehdyn.road.random import (
    default_band,
    isotropic_coherence,
    random_parallel_tracks,
    random_profile,
    random_surface,
)

PSD_C = RoughnessPSD.from_iso("C")
PSD_W25 = RoughnessPSD(S0=5e-6, w=2.5)
LENGTH, DS = 2000.0, 0.05


def band_ratios(omega, s_est, psd, lo, hi):
    """Mean estimate / mean target over each octave band (same bins for both)."""
    out = []
    for a, b in octave_bands(lo, hi):
        sel = (omega >= a) & (omega < b)
        out.append(s_est[sel].mean() / psd(omega[sel]).mean())
    return np.array(out)


@pytest.mark.parametrize("method", ["fft", "harmonics"])
@pytest.mark.parametrize("psd", [PSD_C, PSD_W25], ids=["classC", "w2.5"])
def test_psd_matches_target_in_octave_bands(method, psd):
    tr = random_profile(psd, length=LENGTH, spacing=DS, seed=11, method=method)
    lo, hi = default_band(LENGTH, DS)
    om, s = estimate_psd(np.asarray(tr.heights), DS, segment_length=200.0)
    # octaves inside the generated band: from 4 Ω_min (the Welch segment of 200 m resolves
    # 0.031 rad/m, 8+ bins per octave) to Ω_max/2 (away from the Nyquist roll-off)
    ratios = band_ratios(om, s, psd, 4 * lo, hi / 2)
    assert len(ratios) >= 6
    np.testing.assert_array_less(np.abs(ratios - 1.0), 0.2)


def test_rms_matches_eq_6_8():
    band = (0.1, 40.0)
    tr = random_profile(PSD_C, length=LENGTH, spacing=DS, seed=3, band=band)
    z = np.asarray(tr.heights)
    # fft method: the harmonic powers are the exact cell integrals, so the sample mean square
    # over the period equals the band integral of Eq. (6.8) to rounding
    assert np.mean(z**2) == pytest.approx(band_mean_square(PSD_C, *band), rel=1e-9)
    assert abs(z.mean()) < 1e-12  # Eq. (6.3)
    # harmonics method: random in-bin frequencies; over 2 km the cross terms of the long waves do
    # not average out completely: 20 % on the mean square (10 % on rms)
    trh = random_profile(PSD_C, length=LENGTH, spacing=DS, seed=3, band=band, method="harmonics")
    zh = np.asarray(trh.heights)
    assert np.mean(zh**2) == pytest.approx(band_mean_square(PSD_C, *band), rel=0.2)
    assert abs(zh.mean()) < 1e-12


def test_same_seed_same_road_different_seed_differs():
    a = random_profile(PSD_C, length=100.0, spacing=0.1, seed=5)
    b = random_profile(PSD_C, length=100.0, spacing=0.1, seed=5)
    c = random_profile(PSD_C, length=100.0, spacing=0.1, seed=6)
    np.testing.assert_array_equal(np.asarray(a.heights), np.asarray(b.heights))
    assert np.max(np.abs(np.asarray(a.heights) - np.asarray(c.heights))) > 1e-3
    s1 = random_surface(PSD_C, length=20.0, width=4.0, spacing=0.1, seed=2)
    s2 = random_surface(PSD_C, length=20.0, width=4.0, spacing=0.1, seed=2)
    np.testing.assert_array_equal(np.asarray(s1.z), np.asarray(s2.z))


def test_isotropic_coherence_limits():
    om = np.array([1e-6, 0.1, 1.0, 10.0, 1e3])
    g = isotropic_coherence(om, 1.5, 2.0)
    assert g[0] == pytest.approx(1.0, abs=1e-9)
    assert np.all(np.diff(g) < 0)
    assert g[-1] < 1e-12
    # w = 2: γ = x K_1(x), x = Ωb; at x = 1: K_1(1) = 0.6019072302
    assert isotropic_coherence(1.0 / 1.5, 1.5, 2.0) == pytest.approx(0.6019072302, rel=1e-8)


def _msc_octaves(a, b, ds, width, w, lo, hi, nperseg):
    n, c = coherence(a, b, fs=1 / ds, nperseg=nperseg)
    om = 2 * np.pi * n
    est, model = [], []
    for x, y in octave_bands(lo, hi):
        sel = (om >= x) & (om < y)
        est.append(c[sel].mean())
        model.append((isotropic_coherence(om[sel], width, w) ** 2).mean())
    return np.array(est), np.array(model)


def test_parallel_tracks_coherence_matches_model():
    b = 1.5
    road = random_parallel_tracks(PSD_C, length=4000.0, spacing=DS, track_width=b, seed=8)
    zl, zr = np.asarray(road.z_left), np.asarray(road.z_right)
    # both tracks carry the same mean square (expected value; 10 % for one 4 km realisation)
    assert np.var(zr) == pytest.approx(np.var(zl), rel=0.1)
    est, model = _msc_octaves(zl, zr, DS, b, 2.0, 0.25, 16.0, 2048)
    # magnitude-squared coherence from ~80 Welch segments of 102 m: bias and scatter of the
    # estimator about 0.03 (largest deviation over seeds 0-11: 0.07); 0.1 absolute
    np.testing.assert_array_less(np.abs(est - model), 0.1)
    ind = random_parallel_tracks(
        PSD_C, length=400.0, spacing=DS, track_width=b, seed=8, coherence="independent"
    )
    same = random_parallel_tracks(
        PSD_C, length=400.0, spacing=DS, track_width=b, seed=8, coherence="identical"
    )
    np.testing.assert_allclose(np.asarray(same.z_left), np.asarray(same.z_right), atol=1e-15)
    assert abs(np.corrcoef(np.asarray(ind.z_left), np.asarray(ind.z_right))[0, 1]) < 0.5


def _row_psd(rows, d, nper):
    n, g = welch(rows, fs=1 / d, nperseg=nper, axis=-1)
    return 2 * np.pi * n[1:], g[..., 1:].mean(axis=0) / (2 * np.pi)


@pytest.fixture(scope="module")
def square_surface():
    # 0.2 m grid: Ω_max = 15.7 rad/m; the annulus cut lowers a line PSD at 4 rad/m by 3 %
    return random_surface(PSD_C, length=204.8, width=204.8, spacing=0.2, seed=3)


def test_isotropic_surface_same_psd_along_x_y_and_45deg(square_surface):
    z = np.asarray(square_surface.z)
    ox, sx = _row_psd(z.T, 0.2, 512)  # lines along x (z[:, j])
    oy, sy = _row_psd(z, 0.2, 512)  # lines along y
    # lines at 45° through grid nodes z[i, (i + k) mod n]: the FFT surface is periodic, so a
    # wrapped diagonal is a straight line on it
    n = z.shape[0]
    i = np.arange(n)
    diag = z[i[None, :], (i[None, :] + np.arange(0, n, 4)[:, None]) % n]
    od, sd = _row_psd(diag, 0.2 * np.sqrt(2.0), 512)
    # octaves 0.5 ... 4 rad/m: below 0.5 rad/m a 205 m square holds too few independent long
    # waves (the octave 0.25-0.5 scatters by up to 20-30 % between seeds: finite size, no bias)
    rx = band_ratios(ox, sx, PSD_C, 0.5, 4.0)
    ry = band_ratios(oy, sy, PSD_C, 0.5, 4.0)
    rd = band_ratios(od, sd, PSD_C, 0.5, 4.0)
    for r in (rx, ry, rd):
        np.testing.assert_array_less(np.abs(r - 1.0), 0.2)
    np.testing.assert_array_less(np.abs(rx / ry - 1.0), 0.2)
    np.testing.assert_array_less(np.abs(rx / rd - 1.0), 0.2)


def test_surface_strip_psd_and_coherence_agree_with_track_model():
    # a 4 m wide strip (41 grid lines across): the along-x PSD matches Eq. (6.9) and two lines
    # 1.5 m apart have the coherence of the two-track model (one theory, two implementations)
    s = random_surface(PSD_C, length=2000.0, width=4.0, spacing=0.1, seed=4)
    rows = np.asarray(s.z).T
    om, ss = _row_psd(rows, 0.1, 2048)
    r = band_ratios(om, ss, PSD_C, 0.25, 8.0)
    # largest octave deviation over seeds 0-11: 12 %
    np.testing.assert_array_less(np.abs(r - 1.0), 0.2)
    est, model = _msc_octaves(rows[5], rows[20], 0.1, 1.5, 2.0, 0.25, 8.0, 1024)
    # ~40 Welch segments: estimator bias up to 0.06, largest deviation over seeds 0-11: 0.10
    np.testing.assert_array_less(np.abs(est - model), 0.15)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"length": -1.0}, r"road length = -1 \[m\]: expected a finite number > 0"),
        ({"spacing": 0.0}, r"road spacing = 0 \[m\]"),
        ({"band": (1.0, 1e3)}, r"band upper end = 1000 rad/m: expected <= the Nyquist"),
        ({"method": "spline"}, r"method = 'spline': expected 'fft' or 'harmonics'"),
    ],
)
def test_invalid_generation_input(kwargs, match):
    args = {"length": 100.0, "spacing": 0.1, "seed": 1} | kwargs
    with pytest.raises(ParameterError, match=match):
        random_profile(PSD_C, **args)


@pytest.mark.parametrize("w", [1.5, 2.0, 3.0])
def test_isotropic_spectrum_integrates_to_the_line_psd(w):
    # 2 ∫ Φ(Ω, η) dη over all η = S_zz(Ω) of Eq. (6.9), with Φ = C |κ|^-(w+1); the cell
    # integrals of random_surface sum to it (band wide enough not to cut the line)
    from vehdyn.road.random import _line_integral, isotropic_spectrum_constant

    psd = RoughnessPSD(S0=7e-6, w=w)
    c = isotropic_spectrum_constant(psd)
    omega = np.array([0.3, 1.0, 4.0])
    edges = np.concatenate([-np.geomspace(1e6, 1e-4, 400), np.geomspace(1e-4, 1e6, 400)])
    cells = _line_integral(omega[:, None], edges[None, :-1], edges[None, 1:], (1e-3, 1e7), w)
    np.testing.assert_allclose(2 * c * cells.sum(axis=1), psd(omega), rtol=1e-6)
    if w == 2.0:  # closed form: ∫ (Ω² + η²)^(-3/2) dη = 2/Ω²
        np.testing.assert_allclose(cells.sum(axis=1), 2 / omega**2, rtol=1e-6)
