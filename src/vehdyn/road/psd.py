"""Road roughness spectra: the notes' form (6.9), ISO 8608 classes, and PSD estimates.

Two ways of writing the same displacement power spectral density (PSD) are in use:

* the notes, Eq. (6.9): ``S_zz(Ω) = S0 (Ω/Ω0)^(-w)`` over the angular spatial frequency
  ``Ω`` [rad/m] with ``Ω0 = 1 rad/m``; ``S0`` in [m²/(rad/m)] = [m³];
* ISO 8608: ``Gd(n) = Gd(n0) (n/n0)^(-w)`` over the spatial frequency ``n`` [cycles/m] with
  ``n0 = 0.1 cycles/m``; ``Gd`` in [m²/(cycles/m)] = [m³].

Both are one-sided.  Since ``Ω = 2π n`` and the variance is invariant,
``S(Ω) dΩ = Gd(n) dn``, hence ``S(Ω) = Gd(Ω/2π) / (2π)`` and

    S0 = Gd(n0) (2π n0)^w / (2π).

For ``w = 2`` and class C (``Gd(n0) = 256e-6 m³``) this gives ``S0 = 16.1e-6 m³``: the notes'
range ``1e-6 <= S0 <= 100e-6 m³`` (section 6.1.3.1) spans ISO classes A to D.

The mean square of a profile follows from Eq. (6.8), ``R_zz(0) = ∫ S_zz(Ω) dΩ``, here integrated
in closed form over a finite band (the integral over ``(0, ∞)`` diverges for every ``w``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.core.params import param, parameters

__all__ = [
    "ISO_CLASSES",
    "ISO_N0",
    "OMEGA0",
    "RoughnessPSD",
    "band_mean_square",
    "estimate_psd",
    "fit_psd",
    "fit_psd_line",
    "gd0_to_s0",
    "iso_class_gd0",
    "iso_class_limits",
    "iso_class_of",
    "octave_bands",
    "s0_to_gd0",
]

OMEGA0 = 1.0
"""Reference angular spatial frequency of Eq. (6.9) [rad/m]."""

ISO_N0 = 0.1
"""Reference spatial frequency of ISO 8608 [cycles/m]."""

ISO_CLASSES = ("A", "B", "C", "D", "E", "F", "G", "H")
"""ISO 8608 road classes, best (A) to worst (H)."""


def iso_class_gd0(cls: str) -> float:
    """Geometric-mean ``Gd(n0)`` [m³] of ISO 8608 class ``cls`` (A: 16e-6 ... H: 262144e-6).

    The class means are ``16e-6 · 4^k`` for ``k = 0 ... 7``; the class limits lie a factor 2
    above and below (see :func:`iso_class_limits`).
    """
    key = str(cls).strip().upper()
    if key not in ISO_CLASSES:
        raise ParameterError(f"ISO 8608 class = {cls!r}: expected one of {', '.join(ISO_CLASSES)}")
    return 16e-6 * 4.0 ** ISO_CLASSES.index(key)


def iso_class_limits(cls: str) -> tuple[float, float]:
    """Lower and upper ``Gd(n0)`` limits [m³] of a class (A starts at 0, H is open above)."""
    g = iso_class_gd0(cls)
    lower = 0.0 if cls.upper() == "A" else g / 2.0
    upper = math.inf if cls.upper() == "H" else 2.0 * g
    return lower, upper


def iso_class_of(gd0: float) -> str:
    """ISO 8608 class whose ``Gd(n0)`` range contains ``gd0`` [m³]."""
    if not (np.isfinite(gd0) and gd0 > 0):
        raise ParameterError(f"Gd(n0) = {gd0:.6g} [m^3]: expected a finite number > 0")
    for c in ISO_CLASSES:
        lo, hi = iso_class_limits(c)
        if lo <= gd0 < hi:
            return c
    return "H"  # pragma: no cover - the last class is open above


def gd0_to_s0(gd0: Any, w: Any = 2.0) -> Any:
    """Notes' ``S0`` [m³] (Eq. (6.9), Ω0 = 1 rad/m) from ISO ``Gd(n0)`` [m³], waviness ``w``."""
    return np.asarray(gd0) * (2.0 * np.pi * ISO_N0 / OMEGA0) ** np.asarray(w) / (2.0 * np.pi)


def s0_to_gd0(s0: Any, w: Any = 2.0) -> Any:
    """Inverse of :func:`gd0_to_s0`: ISO ``Gd(n0)`` [m³] from the notes' ``S0`` [m³]."""
    return np.asarray(s0) * (2.0 * np.pi) / (2.0 * np.pi * ISO_N0 / OMEGA0) ** np.asarray(w)


@parameters
class RoughnessPSD:
    """Road displacement PSD ``S_zz(Ω) = S0 (Ω/Ω0)^(-w)``, Eq. (6.9), Ω0 = 1 rad/m.

    The notes give ``1e-6 <= S0 <= 100e-6 m³`` for real roads (section 6.1.3.1; the line with
    the range of ``w`` is cut off in the notes' text).  ISO 8608 uses ``w = 2``; see
    :meth:`from_iso`.
    """

    S0: float = param("m^3", "reference PSD at Ω0 = 1 rad/m, Eq. (6.9)", gt=0)
    w: float = param("-", "waviness, Eq. (6.9)", gt=0)

    @classmethod
    def from_iso(cls, iso_class: str, w: float = 2.0) -> RoughnessPSD:
        """PSD of an ISO 8608 class at its geometric-mean ``Gd(n0)``."""
        return cls(S0=float(gd0_to_s0(iso_class_gd0(iso_class), w)), w=w)

    @property
    def gd0(self) -> float:
        """ISO ``Gd(n0)`` [m³] of this PSD."""
        return float(s0_to_gd0(self.S0, self.w))

    @property
    def iso_class(self) -> str:
        """ISO 8608 class containing :attr:`gd0` (meaningful for ``w = 2``)."""
        return iso_class_of(self.gd0)

    def __call__(self, omega: Any) -> Any:
        """``S_zz(Ω)`` [m³] at ``omega`` [rad/m] (NumPy)."""
        return float(self.S0) * (np.asarray(omega, float) / OMEGA0) ** (-float(self.w))

    def gd(self, n: Any) -> Any:
        """ISO form ``Gd(n)`` [m³] at ``n`` [cycles/m]."""
        return 2.0 * np.pi * self(2.0 * np.pi * np.asarray(n, float))

    def cell_integral(self, lo: Any, hi: Any) -> Any:
        """``∫_lo^hi S_zz dΩ`` [m²] in closed form (element-wise, ``0 < lo <= hi``)."""
        lo = np.asarray(lo, float)
        hi = np.asarray(hi, float)
        s0, w = float(self.S0), float(self.w)
        if abs(w - 1.0) < 1e-12:
            return s0 * OMEGA0 * np.log(hi / lo)
        return s0 * OMEGA0**w * (lo ** (1.0 - w) - hi ** (1.0 - w)) / (w - 1.0)


def band_mean_square(psd: RoughnessPSD, omega_min: float, omega_max: float) -> float:
    """Mean square ``R_zz(0)`` [m²] of a profile band-limited to ``[omega_min, omega_max]``.

    Eq. (6.8) integrated in closed form:
    ``S0 Ω0^w (Ω1^(1-w) - Ω2^(1-w)) / (w - 1)`` (``S0 Ω0 ln(Ω2/Ω1)`` for ``w = 1``).
    """
    if not (0 < omega_min < omega_max):
        raise ParameterError(
            f"band = ({omega_min:.6g}, {omega_max:.6g}) [rad/m]: expected 0 < omega_min < omega_max"
        )
    return float(psd.cell_integral(omega_min, omega_max))


def estimate_psd(z: Any, ds: float, *, segment_length: float | None = None) -> tuple[Any, Any]:
    """One-sided PSD estimate ``(Ω [rad/m], S_zz [m³])`` of a profile sampled at ``ds`` [m].

    Welch's method (Hann window, 50 % overlap, mean removed per segment) in the notes' form:
    SciPy's density over ``n`` [cycles/m] divided by 2π, at ``Ω = 2π n``.  ``segment_length``
    [m] defaults to an eighth of the profile (at least 64 samples).
    """
    from scipy.signal import welch

    z = np.asarray(z, float)
    if z.ndim != 1 or z.size < 16:
        raise ParameterError(f"profile of shape {z.shape}: expected a 1-D array of >= 16 samples")
    if not np.all(np.isfinite(z)):
        raise ParameterError("profile: expected finite heights, found NaN or inf")
    if segment_length is None:
        nper = max(64, z.size // 8)
    else:
        nper = round(segment_length / ds)
    nper = min(nper, z.size)
    n, g = welch(z, fs=1.0 / ds, window="hann", nperseg=nper, detrend="constant")
    return 2.0 * np.pi * n[1:], g[1:] / (2.0 * np.pi)


def octave_bands(omega_min: float, omega_max: float) -> list[tuple[float, float]]:
    """Consecutive octave bands ``[Ω, 2Ω)`` starting at ``omega_min`` inside ``omega_max``."""
    bands = []
    lo = omega_min
    while 2.0 * lo <= omega_max * (1 + 1e-12):
        bands.append((lo, 2.0 * lo))
        lo *= 2.0
    return bands


def fit_psd_line(omega: Any, s: Any, band: Sequence[float]) -> tuple[float, float]:
    """``(S0 [m^3], w [-])`` of the weighted least-squares line of Eq. (6.9) in log-log
    coordinates over ``band`` [rad/m], whatever its slope.

    A profile's PSD need not fall with the frequency: a periodic profile of short wavelength (a
    washboard, cobblestones) concentrates its power at high ``Ω`` and gives ``w <= 0``, which no
    :class:`RoughnessPSD` admits (Eq. (6.9) describes random roads).  :func:`fit_psd` builds the
    road model from this line where it is one.
    """
    omega = np.asarray(omega, float)
    s = np.asarray(s, float)
    sel = (omega >= band[0]) & (omega <= band[1]) & (s > 0)
    if np.count_nonzero(sel) < 3:
        raise ParameterError(
            f"fit band = ({band[0]:.4g}, {band[1]:.4g}) [rad/m]: expected at least 3 PSD bins "
            "with power in it"
        )
    x = np.log(omega[sel] / OMEGA0)
    y = np.log(s[sel])
    wt = 1.0 / omega[sel]
    a = np.vstack([np.ones_like(x), -x]).T * np.sqrt(wt)[:, None]
    coef, *_ = np.linalg.lstsq(a, y * np.sqrt(wt), rcond=None)
    return float(np.exp(coef[0])), float(coef[1])


def fit_psd(omega: Any, s: Any, band: Sequence[float], *, w: float | None = None) -> RoughnessPSD:
    """Least-squares fit of Eq. (6.9) in log-log coordinates over ``band`` [rad/m].

    Frequencies are weighted so that every octave counts equally (weight ``1/Ω``, since the
    estimate's bins are equally spaced).  With ``w`` given only ``S0`` is fitted (ISO 8608
    classification uses ``w = 2``; this works for any profile with power in the band).  Without
    ``w``, a PSD that does not fall over the band (fitted ``w <= 0``, e.g. a periodic profile of
    short wavelength) is not a road of Eq. (6.9): the one-line error names the fitted slope;
    :func:`fit_psd_line` gives the line itself.
    """
    if w is None:
        S0, w_fit = fit_psd_line(omega, s, band)
        if not w_fit > 0.0:
            raise ParameterError(
                f"fit band = ({band[0]:.4g}, {band[1]:.4g}) [rad/m]: the PSD does not fall with "
                f"the frequency there (fitted w = {w_fit:.4g}), so it is no road of Eq. (6.9) "
                "(w > 0); use fit_psd_line for the line, or fit with w given"
            )
        return RoughnessPSD(S0=S0, w=w_fit)
    omega = np.asarray(omega, float)
    s = np.asarray(s, float)
    sel = (omega >= band[0]) & (omega <= band[1]) & (s > 0)
    if np.count_nonzero(sel) < 3:
        raise ParameterError(
            f"fit band = ({band[0]:.4g}, {band[1]:.4g}) [rad/m]: expected at least 3 PSD bins "
            "with power in it"
        )
    x = np.log(omega[sel] / OMEGA0)
    y = np.log(s[sel])
    wt = 1.0 / omega[sel]
    ln_s0 = np.sum(wt * (y + w * x)) / np.sum(wt)
    return RoughnessPSD(S0=float(np.exp(ln_s0)), w=float(w))
