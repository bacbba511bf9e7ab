"""Random roads from a PSD (notes section 6.1.3.1): profiles, parallel tracks, isotropic surfaces.

All generators take a :class:`~vehdyn.road.psd.RoughnessPSD` (Eq. (6.9)), a seed and a band
``[Ω_min, Ω_max]`` [rad/m] and return sampled roads from :mod:`vehdyn.road.grid`.  They run in
NumPy (generation is set-up work); the returned roads are pure-JAX pytrees.

**Profiles** (:func:`random_profile`) are sums of harmonics with uniformly random phases,

    z(s) = Σ_k A_k cos(Ω_k s + φ_k),   A_k²/2 = ∫_{cell k} S_zz(Ω) dΩ,

so that the mean square equals the band integral of Eq. (6.8) exactly and the mean is zero
(Eq. (6.3)).  ``method="fft"`` puts the harmonics on the grid ``Ω_k = 2π k/(N ds)`` and sums them
by an inverse FFT (a periodic profile of period ``N ds``); ``method="harmonics"`` draws one
random frequency in each of ``n_harmonics`` logarithmic bins and sums directly (not periodic;
the sample mean is removed afterwards).  The amplitudes are deterministic (only the phases are
random): the profile is Gaussian in the limit of many harmonics and its periodogram has no
amplitude scatter.

**Two parallel tracks** (Eq. (6.1), :func:`random_parallel_tracks`) at distance ``b`` share the
PSD and have the real coherence function ``γ(Ω)`` (cross-spectrum ``S_12 = γ S``, no phase
shift):  ``z_2`` takes, per harmonic, ``γ e^{iφ} + sqrt(1 - γ²) e^{iψ}`` with an independent
phase ``ψ``.  The default coherence is that of two parallel lines on the isotropic surface
below, :func:`isotropic_coherence`, ``γ(Ω) = 2 (Ωb/2)^ν K_ν(Ωb)/Γ(ν)``, ``ν = w/2``
(``γ = Ωb K_1(Ωb)`` for ``w = 2``): 1 for long waves, → 0 for waves short against ``b``.

**Isotropic surface** (Eq. (6.2), :func:`random_surface`): the 2-D spectrum
``Φ(κ) = C |κ|^-(w+1)`` with ``C = S0 Ω0^w Γ((w+1)/2) / (2 sqrt(π) Γ(w/2))`` has the 1-D PSD
``S_zz(Ω)`` of Eq. (6.9) along every straight line, whatever its direction.  It is sampled on
the FFT grid with the band as an annulus ``Ω_min <= |κ| <= Ω_max``; along ``y`` each grid cell
carries the exact integral of ``Φ`` over the cell (closed form with the incomplete beta
function), which keeps narrow strips (few grid lines across) right at long wavelengths.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.road.grid import HeightMap, ProfileTrack, TwoTrackRoad
from vehdyn.road.psd import OMEGA0, RoughnessPSD

__all__ = [
    "default_band",
    "isotropic_coherence",
    "isotropic_spectrum_constant",
    "profile_heights",
    "random_parallel_tracks",
    "random_profile",
    "random_surface",
]

ISO_BAND_CYCLES = (0.01, 10.0)
"""Recommended ISO 8608 band for on-road work [cycles/m]."""


def default_band(length: float, spacing: float) -> tuple[float, float]:
    """Band [rad/m] used when none is given: ISO 0.01 ... 10 cycles/m within what the grid resolves.

    Lower end ``max(2π·0.01, 2·2π/length)`` (at least two periods in the profile), upper end
    ``min(2π·10, π/spacing)`` (Nyquist).
    """
    lo = max(2.0 * np.pi * ISO_BAND_CYCLES[0], 2.0 * 2.0 * np.pi / length)
    hi = min(2.0 * np.pi * ISO_BAND_CYCLES[1], np.pi / spacing)
    return float(lo), float(hi)


def _check_geometry(length: float, spacing: float, what: str = "length") -> int:
    if not (np.isfinite(length) and length > 0):
        raise ParameterError(f"road {what} = {length:g} [m]: expected a finite number > 0")
    if not (np.isfinite(spacing) and spacing > 0):
        raise ParameterError(f"road spacing = {spacing:g} [m]: expected a finite number > 0")
    n = round(length / spacing) + 1
    if n < 16:
        raise ParameterError(
            f"road {what} = {length:g} m at spacing {spacing:g} m: expected at least 16 samples"
        )
    return int(n)


def _check_band(
    band: tuple[float, float] | None, length: float, spacing: float
) -> tuple[float, float]:
    if band is None:
        band = default_band(length, spacing)
    lo, hi = float(band[0]), float(band[1])
    if not (0 < lo < hi):
        raise ParameterError(
            f"band = ({lo:.6g}, {hi:.6g}) [rad/m]: expected 0 < omega_min < omega_max"
        )
    nyq = np.pi / spacing
    if hi > nyq * (1 + 1e-9):
        raise ParameterError(
            f"band upper end = {hi:.6g} rad/m: expected <= the Nyquist frequency π/spacing = "
            f"{nyq:.6g} rad/m"
        )
    return lo, hi


def _fft_amplitudes(psd: RoughnessPSD, n: int, ds: float, band: tuple[float, float]) -> Any:
    """Amplitudes ``A_k`` of the harmonics ``k = 0 ... n//2`` (0 and Nyquist excluded)."""
    k = np.arange(n // 2 + 1)
    d_omega = 2.0 * np.pi / (n * ds)
    omega = k * d_omega
    lo = np.clip(omega - 0.5 * d_omega, band[0], band[1])
    hi = np.clip(omega + 0.5 * d_omega, band[0], band[1])
    power = np.zeros_like(omega)
    ok = (hi > lo) & (k > 0) & (k < n / 2)
    power[ok] = psd.cell_integral(lo[ok], hi[ok])
    return np.sqrt(2.0 * power), omega


def profile_heights(
    psd: RoughnessPSD,
    n: int,
    ds: float,
    seed: int,
    *,
    band: tuple[float, float],
    method: str = "fft",
    n_harmonics: int = 400,
) -> np.ndarray:
    """Heights ``z(k ds)``, ``k = 0 ... n-1``, of a random profile (see module docstring)."""
    rng = np.random.default_rng(seed)
    if method == "fft":
        amp, _ = _fft_amplitudes(psd, n, ds, band)
        phase = rng.uniform(0.0, 2.0 * np.pi, amp.size)
        return np.fft.irfft(0.5 * n * amp * np.exp(1j * phase), n=n)
    if method == "harmonics":
        if n_harmonics < 1:
            raise ParameterError(f"n_harmonics = {n_harmonics}: expected >= 1")
        edges = np.geomspace(band[0], band[1], n_harmonics + 1)
        amp = np.sqrt(2.0 * psd.cell_integral(edges[:-1], edges[1:]))
        omega = rng.uniform(edges[:-1], edges[1:])
        phase = rng.uniform(0.0, 2.0 * np.pi, n_harmonics)
        s = ds * np.arange(n)
        z = np.zeros(n)
        for c in range(0, n_harmonics, 32):
            sl = slice(c, c + 32)
            z += amp[sl] @ np.cos(np.outer(omega[sl], s) + phase[sl, None])
        return z - z.mean()
    raise ParameterError(f"method = {method!r}: expected 'fft' or 'harmonics'")


def random_profile(
    psd: RoughnessPSD,
    *,
    length: float,
    spacing: float,
    seed: int,
    band: tuple[float, float] | None = None,
    method: str = "fft",
    n_harmonics: int = 400,
    s0: float = 0.0,
    interpolation: str = "linear",
) -> ProfileTrack:
    """Random road profile ``z_R(s)`` on ``[s0, s0 + length]`` sampled every ``spacing`` [m].

    The same ``seed`` gives the identical profile.  ``band`` [rad/m] defaults to
    :func:`default_band`; the mean square is ``band_mean_square(psd, *band)`` (Eq. (6.8)).
    """
    n = _check_geometry(length, spacing)
    band = _check_band(band, length, spacing)
    z = profile_heights(psd, n, spacing, seed, band=band, method=method, n_harmonics=n_harmonics)
    return ProfileTrack(s0=s0, ds=spacing, heights=z, method=interpolation)


def isotropic_coherence(omega: Any, track_width: float, w: float) -> Any:
    """Coherence ``γ(Ω)`` of two parallel lines at distance ``b`` on an isotropic road.

    ``γ(Ω) = 2 (Ωb/2)^ν K_ν(Ωb) / Γ(ν)`` with ``ν = w/2`` (``K_ν``: modified Bessel function of
    the second kind), from the 2-D spectrum ``Φ ∝ |κ|^-(w+1)`` of :func:`random_surface`:
    ``γ = ∫ Φ(Ω, η) cos(η b) dη / ∫ Φ(Ω, η) dη``.  Real and between 0 and 1; the
    magnitude-squared coherence an estimator returns is ``γ²``.
    """
    from scipy.special import gamma, kv

    nu = 0.5 * float(w)
    x = np.maximum(np.asarray(omega, float) * float(track_width), 1e-12)
    with np.errstate(under="ignore", over="ignore"):
        g = 2.0 * (0.5 * x) ** nu * kv(nu, x) / gamma(nu)
    # for large Ωb, K_ν underflows to 0 while (Ωb/2)^ν overflows: 0·inf = NaN where the exact
    # limit is 0; the clip removes round-off just above 1 at Ωb -> 0
    return np.clip(np.nan_to_num(g, nan=0.0), 0.0, 1.0)


def random_parallel_tracks(
    psd: RoughnessPSD,
    *,
    length: float,
    spacing: float,
    track_width: float,
    seed: int,
    band: tuple[float, float] | None = None,
    coherence: str | Callable[[Any], Any] = "isotropic",
    mu: float = 1.0,
    interpolation: str = "linear",
) -> TwoTrackRoad:
    """Left and right tracks (Eq. (6.1)) at ``y = ±track_width/2`` with a coherence model.

    ``coherence``: ``"isotropic"`` (:func:`isotropic_coherence`, the default), ``"independent"``
    (γ = 0), ``"identical"`` (γ = 1) or a function ``γ(Ω)`` with values in ``[0, 1]``.
    Both tracks have the PSD ``psd`` and the same mean square.
    """
    n = _check_geometry(length, spacing)
    band = _check_band(band, length, spacing)
    if not (np.isfinite(track_width) and track_width > 0):
        raise ParameterError(f"track_width = {track_width:g} [m]: expected a finite number > 0")
    amp, omega = _fft_amplitudes(psd, n, spacing, band)
    if coherence == "isotropic":
        gam = isotropic_coherence(omega, track_width, float(psd.w))
    elif coherence == "independent":
        gam = np.zeros_like(omega)
    elif coherence == "identical":
        gam = np.ones_like(omega)
    elif callable(coherence):
        gam = np.asarray(coherence(omega), float) * np.ones_like(omega)
        if not np.all((gam >= 0) & (gam <= 1)):
            raise ParameterError("coherence function: expected values in [0, 1]")
    else:
        raise ParameterError(
            f"coherence = {coherence!r}: expected 'isotropic', 'independent', 'identical' or "
            "a function of Ω"
        )
    rng = np.random.default_rng(seed)
    phi = rng.uniform(0.0, 2.0 * np.pi, amp.size)
    psi = rng.uniform(0.0, 2.0 * np.pi, amp.size)
    left = 0.5 * n * amp * np.exp(1j * phi)
    right = 0.5 * n * amp * (gam * np.exp(1j * phi) + np.sqrt(1.0 - gam**2) * np.exp(1j * psi))
    return TwoTrackRoad(
        x0=0.0,
        dx=spacing,
        z_left=np.fft.irfft(left, n=n),
        z_right=np.fft.irfft(right, n=n),
        y_left=0.5 * track_width,
        y_right=-0.5 * track_width,
        mu=mu,
        method=interpolation,
    )


def isotropic_spectrum_constant(psd: RoughnessPSD) -> float:
    """``C`` of the 2-D spectrum ``Φ(κ) = C |κ|^-(w+1)`` whose line PSD is Eq. (6.9)."""
    w = float(psd.w)
    return (
        float(psd.S0)
        * OMEGA0**w
        * math.gamma(0.5 * (w + 1))
        / (2.0 * math.sqrt(math.pi) * math.gamma(0.5 * w))
    )


def _line_integral(kx: Any, a: Any, b: Any, band: tuple[float, float], w: float) -> Any:
    """``∫_a^b |κ|^-(w+1) dη`` with ``κ = (kx, η)`` restricted to the annulus ``band``."""
    from scipy.special import beta, betainc

    kx = np.abs(np.asarray(kx, float))
    lo2 = np.maximum(band[0] ** 2 - kx**2, 0.0)
    hi2 = np.maximum(band[1] ** 2 - kx**2, 0.0)
    eta_lo, eta_hi = np.sqrt(lo2), np.sqrt(hi2)
    norm = beta(0.5, 0.5 * w)

    def antideriv(eta: Any) -> Any:
        # F(η) = ∫_0^η (kx² + t²)^(-(w+1)/2) dt for kx > 0: kx^-w · B(sin²θ; 1/2, w/2)/2,
        # θ = atan(η/kx); for kx = 0 the integrand is |t|^-(w+1) (only used for |η| >= eta_lo > 0).
        eta = np.asarray(eta, float)
        with np.errstate(divide="ignore", invalid="ignore"):
            sin2 = eta**2 / (kx**2 + eta**2)
            f_pos = kx ** (-w) * 0.5 * norm * betainc(0.5, 0.5 * w, sin2)
            f_zero = -(np.abs(eta) ** (-w)) / w
        return np.where(kx > 0, f_pos, f_zero)

    total = np.zeros(np.broadcast_shapes(np.shape(kx), np.shape(a), np.shape(b)))
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    # [a, b] against the positive range [eta_lo, eta_hi] and (mirrored) the negative one
    for lo_end, hi_end in ((a, b), (-b, -a)):
        p = np.clip(lo_end, eta_lo, eta_hi)
        q = np.clip(hi_end, eta_lo, eta_hi)
        seg = q > p
        with np.errstate(invalid="ignore"):
            val = antideriv(np.where(seg, q, 1.0)) - antideriv(np.where(seg, p, 1.0))
        total = total + np.where(seg, val, 0.0)
    return total


def random_surface(
    psd: RoughnessPSD,
    *,
    length: float,
    width: float,
    spacing: float,
    seed: int,
    band: tuple[float, float] | None = None,
    x0: float = 0.0,
    y0: float | None = None,
    mu: float = 1.0,
    interpolation: str = "bilinear",
) -> HeightMap:
    """Isotropic random surface (Eq. (6.2)) on ``[x0, x0+length] × [y0, y0+width]``.

    Grid spacing ``spacing`` [m] in both directions; ``y0`` defaults to ``-width/2`` (the road
    centred on ``y = 0``).  Every straight line has the PSD of Eq. (6.9) inside the band, up to
    the annulus cut near ``Ω_max`` (lines see ``κ = sqrt(Ω² + η²) <= Ω_max`` only, which lowers
    the line PSD as ``Ω → Ω_max``; for ``w = 2`` by the factor ``sqrt(1 - (Ω/Ω_max)²)``).
    """
    nx = _check_geometry(length, spacing)
    ny = _check_geometry(width, spacing, "width")
    band = _check_band(band, max(length, width), spacing)
    w = float(psd.w)
    c = isotropic_spectrum_constant(psd)
    dkx = 2.0 * np.pi / (nx * spacing)
    dky = 2.0 * np.pi / (ny * spacing)
    kx = np.fft.fftfreq(nx, d=spacing) * 2.0 * np.pi
    ky = np.fft.fftfreq(ny, d=spacing) * 2.0 * np.pi
    power = np.zeros((nx, ny))
    for start in range(0, nx, 2048):  # rows in chunks (memory)
        kxs = kx[start : start + 2048, None]
        power[start : start + 2048] = (
            c * dkx * _line_integral(kxs, ky[None, :] - 0.5 * dky, ky[None, :] + 0.5 * dky, band, w)
        )
    # Nyquist lines have no conjugate partner on even grids: leave them out.
    if nx % 2 == 0:
        power[nx // 2, :] = 0.0
    if ny % 2 == 0:
        power[:, ny // 2] = 0.0
    amp = np.sqrt(2.0 * power)
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * np.pi, amp.shape)
    z = np.real(np.fft.ifft2(nx * ny * amp * np.exp(1j * phase)))
    return HeightMap(
        x0=x0,
        y0=-0.5 * width if y0 is None else y0,
        dx=spacing,
        dy=spacing,
        z=z,
        mu=mu,
        method=interpolation,
    )
