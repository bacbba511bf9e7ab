"""Whole-body vibration evaluation after ISO 2631-1:1997 and the ride measures of section 5.5.

Frequency weightings (ISO 2631-1, Annex A, Table A.2).  Every weighting is the product of
(``s = j 2 pi f``, ``w_i = 2 pi f_i``)

* band limiting: a 2nd-order Butterworth high-pass at ``f1`` and low-pass at ``f2``
  ``H_h = s^2 / (s^2 + w1 s / Q1 + w1^2)``, ``H_l = w2^2 / (s^2 + w2 s / Q2 + w2^2)``,
  ``Q1 = Q2 = 1/sqrt(2)`` (Eqs. (A.1), (A.2));
* the acceleration-velocity transition
  ``H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)`` (A.3) (``f3 = inf``: numerator 1);
* the upward step
  ``H_s = (s^2 + w5 s / Q5 + w5^2) / (s^2 + w6 s / Q6 + w6^2)`` (A.4), ``(f5 / f6)^2`` at
  ``f -> 0`` and unity at ``f -> inf`` (so that Wk is about 0.5 below 2 Hz and about 1 at
  4 - 10 Hz, as tabulated).

Parameters (Hz; ``None`` = infinite, the section is absent):

====  =====  =====  =====  =====  ====  ======  ====  =====  ====
name  f1     f2     f3     f4     Q4    f5      Q5    f6     Q6
====  =====  =====  =====  =====  ====  ======  ====  =====  ====
Wk    0.4    100    12.5   12.5   0.63  2.37    0.91  3.35   0.91
Wd    0.4    100    2.0    2.0    0.63  --      --    --     --
Wf    0.08   0.63   --     0.25   0.86  0.0625  0.80  0.10   0.80
Wc    0.4    100    8.0    8.0    0.63  --      --    --     --
We    0.4    100    1.0    1.0    0.63  --      --    --     --
Wj    0.4    100    --     --     --    3.75    0.91  5.32   0.91
====  =====  =====  =====  =====  ====  ======  ====  =====  ====

Wk and Wd are the values in ``/work/shared/reference/facts.md``; the others are the standard's
Table A.2.  The magnitudes are checked in ``tests/analysis/test_comfort.py`` against the
standard's Tables 3 and 4 (one-third-octave values) within 0.1 dB.  Wb of ISO 2631-4 (rail) is
not included: its tabulated values were not available to check it.

Time-domain weighting: each (at most 2nd-order) section is discretised by the bilinear (Tustin)
transform with its natural frequency pre-warped, and the sections run as a cascade of
second-order sections (``scipy.signal.sosfilt``) -- exact gains at the section frequencies and
well-conditioned for ``f1 / fs`` down to 1e-5.  This is analysis-layer NumPy/SciPy (not used in a
step loop).

Measures (ISO 2631-1, clause 6): weighted r.m.s. ``a_w`` (Eq. (1)), running r.m.s. with linear
integration over ``tau = 1 s`` and its maximum MTVV (Eqs. (2), (4)), fourth-power vibration dose
value VDV (Eq. (5)), crest factor, the vibration total value ``a_v`` with the axis multiplying
factors ``k`` (Eq. (8)), the comfort reactions of Annex C; and the notes' table 5.7 (peak
accelerations) and table 5.8 (wheel-load variation ``Delta F_z = F_z^max - F_z^min``) with the
relative standard deviation ``sigma(F_z) / F_z^static``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from scipy import signal as _sig

from vehdyn.core.errors import ParameterError

__all__ = [
    "AXIS_FACTORS",
    "WEIGHTINGS",
    "ComfortAxis",
    "Weighting",
    "comfort_reaction",
    "crest_factor",
    "evaluate_axes",
    "mtvv",
    "peak_values",
    "running_rms",
    "seat_effective_amplitude_transmissibility",
    "vdv",
    "vibration_total_value",
    "weight",
    "weighted_rms",
    "weighting_magnitude",
    "weighting_response",
    "weighting_sos",
    "wheel_load_variation",
]

_Q_BAND = 1.0 / math.sqrt(2.0)


@dataclasses.dataclass(frozen=True)
class Weighting:
    """Parameters of one ISO 2631-1 weighting (Table A.2); ``None`` = infinite frequency [Hz]."""

    name: str
    use: str
    f1: float
    f2: float
    f3: float | None
    f4: float | None
    Q4: float | None
    f5: float | None
    Q5: float | None
    f6: float | None
    Q6: float | None

    def sections(self) -> list[tuple[np.ndarray, np.ndarray, float]]:
        """Analog sections ``(b, a, f_warp)``: polynomials in ``s`` (highest power first) and
        the frequency [Hz] at which the bilinear transform is pre-warped."""
        w1, w2 = 2 * math.pi * self.f1, 2 * math.pi * self.f2
        out = [
            (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / _Q_BAND, w1**2]), self.f1),
            (np.array([0.0, 0.0, w2**2]), np.array([1.0, w2 / _Q_BAND, w2**2]), self.f2),
        ]
        if self.f4 is not None:
            assert self.Q4 is not None  # validated together with f4
            w4 = 2 * math.pi * self.f4
            den = np.array([1.0 / w4**2, 1.0 / (self.Q4 * w4), 1.0])
            if self.f3 is None:
                num = np.array([0.0, 0.0, 1.0])
            else:
                num = np.array([0.0, 1.0 / (2 * math.pi * self.f3), 1.0])
            out.append((num, den, self.f4))
        if self.f5 is not None:
            # validated together with f5
            assert self.f6 is not None
            assert self.Q5 is not None
            assert self.Q6 is not None
            w5, w6 = 2 * math.pi * self.f5, 2 * math.pi * self.f6
            num = np.array([1.0, w5 / self.Q5, w5**2])
            den = np.array([1.0, w6 / self.Q6, w6**2])
            out.append((num, den, math.sqrt(self.f5 * self.f6)))
        return out


_INF = None
# name, use, f1, f2, f3, f4, Q4, f5, Q5, f6, Q6 (ISO 2631-1 Table A.2)
_TABLE_A2 = (
    ("Wk", "z seat surface, z feet, z standing", 0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    ("Wd", "x, y seat surface, standing, recumbent", 0.4, 100.0, 2.0, 2.0, 0.63, _INF, _INF, _INF, _INF),
    ("Wf", "motion sickness, z", 0.08, 0.63, _INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80),
    ("Wc", "x seat back", 0.4, 100.0, 8.0, 8.0, 0.63, _INF, _INF, _INF, _INF),
    ("We", "rotational (rx, ry, rz) seat", 0.4, 100.0, 1.0, 1.0, 0.63, _INF, _INF, _INF, _INF),
    ("Wj", "vertical, recumbent, under the head", 0.4, 100.0, _INF, _INF, _INF, 3.75, 0.91, 5.32, 0.91),
)  # fmt: skip
WEIGHTINGS: dict[str, Weighting] = {row[0]: Weighting(*row) for row in _TABLE_A2}

AXIS_FACTORS: dict[str, dict[str, tuple[str, float]]] = {
    "seat_comfort": {"x": ("Wd", 1.0), "y": ("Wd", 1.0), "z": ("Wk", 1.0)},
    "seat_health": {"x": ("Wd", 1.4), "y": ("Wd", 1.4), "z": ("Wk", 1.0)},
    "seat_rotation": {"rx": ("We", 0.63), "ry": ("We", 0.4), "rz": ("We", 0.2)},
    "backrest": {"x": ("Wc", 0.8), "y": ("Wd", 0.5), "z": ("Wd", 0.4)},
    "feet": {"x": ("Wk", 0.25), "y": ("Wk", 0.25), "z": ("Wk", 0.4)},
}
"""Weighting and multiplying factor ``k`` per axis and measuring location, ISO 2631-1 clause 8.2
(comfort, seated: seat surface x, y, z with ``k = 1``; rotation ``k = 0.63, 0.4, 0.2``; backrest
x (Wc) 0.8, y, z (Wd) 0.5, 0.4; feet x, y, z (Wk) 0.25, 0.25, 0.4) and clause 7.2 (health: seat
x, y with ``k = 1.4``)."""


def _weighting(name: str) -> Weighting:
    try:
        return WEIGHTINGS[name]
    except KeyError:
        raise ParameterError(
            f"weighting = {name!r}: expected one of {', '.join(WEIGHTINGS)}"
        ) from None


def weighting_response(name: str, f: Any) -> np.ndarray:
    """Complex analog frequency response ``W(j 2 pi f)`` of weighting ``name`` at ``f`` [Hz]."""
    f = np.asarray(f, dtype=float)
    s = 2j * np.pi * f
    h = np.ones_like(s)
    for b, a, _ in _weighting(name).sections():
        h = h * np.polyval(b, s) / np.polyval(a, s)
    return h


def weighting_magnitude(name: str, f: Any) -> np.ndarray:
    """``|W(f)|`` [-] of weighting ``name`` at ``f`` [Hz] (the standard's tabulated factor)."""
    return np.abs(weighting_response(name, f))


def weighting_sos(name: str, fs: float) -> np.ndarray:
    """Second-order sections (``scipy.signal`` layout) of weighting ``name`` at ``fs`` [Hz].

    Each analog section is mapped by the bilinear transform pre-warped at its own frequency
    (``f1``, ``f2``, ``f4`` or ``sqrt(f5 f6)``), which must lie below the Nyquist frequency.
    """
    w = _weighting(name)
    if not (isinstance(fs, int | float) and math.isfinite(fs) and fs > 0):
        raise ParameterError(f"fs = {fs!r} [Hz]: expected a finite number > 0")
    rows = []
    for b, a, f_w in w.sections():
        if f_w >= 0.5 * fs:
            raise ParameterError(
                f"fs = {fs:g} [Hz]: expected > {2 * f_w:g} Hz (twice the {name} section "
                f"frequency {f_w:g} Hz); ISO 2631-1 asks for >= 250 Hz"
            )
        # pre-warping: scale s so that the digital response equals the analog one at f_w
        k = 2 * math.pi * f_w / math.tan(math.pi * f_w / fs)
        bz, az = _sig.bilinear(b, a, fs=k / 2.0)
        bz = np.pad(bz, (3 - len(bz), 0)) if len(bz) < 3 else bz
        az = np.pad(az, (3 - len(az), 0)) if len(az) < 3 else az
        rows.append(np.concatenate([bz / az[0], az / az[0]]))
    return np.array(rows)


def _signal(a: Any, name: str = "a") -> np.ndarray:
    arr = np.asarray(a, dtype=float)
    if arr.ndim < 1 or arr.shape[-1] < 2:
        raise ParameterError(f"{name}: shape {arr.shape}, expected (..., n >= 2) samples")
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name}: contains NaN or inf, expected finite samples")
    return arr


def weight(a: Any, fs: float, name: str) -> np.ndarray:
    """Frequency-weighted signal ``a_w(t)`` [same unit as ``a``], along the last axis.

    ``a`` is sampled at ``fs`` [Hz]; the filter starts from rest (remove a static offset such as
    ``g`` first -- the band-limiting high-pass rejects it, but its start transient would enter the
    first seconds).
    """
    arr = _signal(a)
    return _sig.sosfilt(weighting_sos(name, fs), arr, axis=-1)


def weighted_rms(a_w: Any) -> np.ndarray:
    """Weighted r.m.s. ``a_w = sqrt(1/T int a_w^2 dt)``, ISO 2631-1 Eq. (1)."""
    arr = _signal(a_w, "a_w")
    return np.sqrt(np.mean(arr**2, axis=-1))


def running_rms(a_w: Any, fs: float, *, tau: float = 1.0) -> np.ndarray:
    """Running r.m.s. with linear integration over the last ``tau`` [s], ISO 2631-1 Eq. (2).

    Returns one value per sample from the first full window on (length ``n - N + 1`` with
    ``N = round(tau fs)`` samples per window).
    """
    arr = _signal(a_w, "a_w")
    n_win = round(tau * fs)
    if n_win < 1 or n_win > arr.shape[-1]:
        raise ParameterError(
            f"tau = {tau:g} [s]: expected a window of 1 .. {arr.shape[-1]} samples at fs = {fs:g}"
        )
    c = np.cumsum(np.concatenate([np.zeros((*arr.shape[:-1], 1)), arr**2], axis=-1), axis=-1)
    return np.sqrt(np.maximum(c[..., n_win:] - c[..., :-n_win], 0.0) / n_win)


def mtvv(a_w: Any, fs: float, *, tau: float = 1.0) -> np.ndarray:
    """Maximum transient vibration value, ISO 2631-1 Eq. (4): max of the running r.m.s."""
    return np.max(running_rms(a_w, fs, tau=tau), axis=-1)


def vdv(a_w: Any, fs: float) -> np.ndarray:
    """Fourth-power vibration dose value ``(int a_w^4 dt)^(1/4)`` [m/s^1.75], Eq. (5)."""
    arr = _signal(a_w, "a_w")
    return (np.sum(arr**4, axis=-1) / fs) ** 0.25


def crest_factor(a_w: Any) -> np.ndarray:
    """Crest factor ``max|a_w| / a_w,rms`` [-] (ISO 2631-1 clause 6.2.1: basic method for <= 9)."""
    arr = _signal(a_w, "a_w")
    return np.max(np.abs(arr), axis=-1) / weighted_rms(arr)


def vibration_total_value(rms: Mapping[str, Any], factors: Mapping[str, float]) -> Any:
    """``a_v = sqrt(sum_i k_i^2 a_wi^2)``, ISO 2631-1 Eq. (8), over the axes in ``factors``."""
    missing = [ax for ax in factors if ax not in rms]
    if missing:
        raise ParameterError(f"rms: axes {missing} missing, expected {sorted(factors)}")
    return np.sqrt(sum(factors[ax] ** 2 * np.asarray(rms[ax]) ** 2 for ax in factors))


def comfort_reaction(a_v: float) -> str:
    """Likely reaction to ``a_v`` [m/s^2] after ISO 2631-1 Annex C.2.3 (public transport).

    The standard's bands overlap; the returned label is the highest band whose lower limit is
    reached.
    """
    bands = (
        (2.0, "extremely uncomfortable"),
        (1.25, "very uncomfortable"),
        (0.8, "uncomfortable"),
        (0.5, "fairly uncomfortable"),
        (0.315, "a little uncomfortable"),
    )
    for limit, label in bands:
        if a_v >= limit:
            return label
    return "not uncomfortable"


@dataclasses.dataclass(frozen=True)
class ComfortAxis:
    """Measures of one axis: weighting, factor ``k`` and ``a_w`` [m/s^2], MTVV [m/s^2],
    VDV [m/s^1.75], crest factor [-], peak min/max of the unweighted signal [m/s^2]."""

    axis: str
    weighting: str
    k: float
    rms: float
    mtvv: float
    vdv: float
    crest: float
    peak_min: float
    peak_max: float


def evaluate_axes(
    signals: Mapping[str, Any],
    fs: float,
    *,
    location: str = "seat_comfort",
    t_settle: float = 0.0,
    tau: float = 1.0,
) -> tuple[list[ComfortAxis], float]:
    """Evaluate acceleration signals of one measuring location after ISO 2631-1.

    Parameters
    ----------
    signals
        ``{"x": a_x, "y": a_y, "z": a_z}`` (or rotational ``rx, ry, rz``) [m/s^2], dynamic parts
        (static ``g`` removed), sampled at ``fs`` [Hz].
    location
        key of :data:`AXIS_FACTORS`.
    t_settle
        leading time [s] dropped after weighting (filter and simulation start transients).
    tau
        running r.m.s. window [s] (ISO: 1 s).

    Returns
    -------
    rows, a_v
        one :class:`ComfortAxis` per axis and the vibration total value [m/s^2].
    """
    if location not in AXIS_FACTORS:
        raise ParameterError(f"location = {location!r}: expected one of {', '.join(AXIS_FACTORS)}")
    table = AXIS_FACTORS[location]
    n0 = round(t_settle * fs)
    rows = []
    for ax, (wname, k) in table.items():
        if ax not in signals:
            continue
        raw = _signal(signals[ax], ax)
        if n0 >= raw.shape[-1] - 1:
            raise ParameterError(f"t_settle = {t_settle:g} [s]: expected less than the record")
        aw = weight(raw, fs, wname)[..., n0:]
        rows.append(
            ComfortAxis(
                axis=ax,
                weighting=wname,
                k=k,
                rms=float(weighted_rms(aw)),
                mtvv=float(mtvv(aw, fs, tau=tau)),
                vdv=float(vdv(aw, fs)),
                crest=float(crest_factor(aw)),
                peak_min=float(np.min(raw[..., n0:])),
                peak_max=float(np.max(raw[..., n0:])),
            )
        )
    if not rows:
        raise ParameterError(f"signals: none of the axes {sorted(table)} of {location!r} given")
    a_v = float(vibration_total_value({r.axis: r.rms for r in rows}, {r.axis: r.k for r in rows}))
    return rows, a_v


def seat_effective_amplitude_transmissibility(
    a_surface: Any,
    a_floor: Any,
    fs: float,
    *,
    weighting: str = "Wk",
    use_vdv: bool = False,
    t_settle: float = 0.0,
) -> float:
    """SEAT value [-]: weighted seat-surface over weighted floor (rail) vibration.

    ``SEAT = a_w(surface) / a_w(floor)`` (r.m.s.; ``use_vdv=True``: the ratio of the VDVs, for
    shocks) -- the seat's isolation on a given ride (Griffin; ISO 10326-1 uses it for seat
    tests).  Below 1 the seat isolates; ``t_settle`` [s] drops the start transients.
    """
    n0 = round(t_settle * fs)
    s_w = weight(a_surface, fs, weighting)[..., n0:]
    f_w = weight(a_floor, fs, weighting)[..., n0:]
    if use_vdv:
        return float(vdv(s_w, fs) / vdv(f_w, fs))
    return float(weighted_rms(s_w) / weighted_rms(f_w))


def peak_values(a: Any, *, axis: int = -1) -> tuple[np.ndarray, np.ndarray]:
    """``(min, max)`` of a signal along ``axis`` -- the peak accelerations of table 5.7."""
    arr = np.asarray(a, dtype=float)
    return np.min(arr, axis=axis), np.max(arr, axis=axis)


def wheel_load_variation(F_z: Any, F_z_static: Any, *, axis: int = 0) -> dict[str, np.ndarray]:
    """Wheel-load measures of table 5.8 along the time ``axis`` of ``F_z`` [N].

    Returns ``delta`` = ``F_z^max - F_z^min`` [N], ``min``, ``max`` [N], ``sigma`` (standard
    deviation) [N] and ``sigma_rel = sigma / F_z^static`` [-] per wheel.
    """
    F = np.asarray(F_z, dtype=float)
    F_s = np.asarray(F_z_static, dtype=float)
    if np.any(F_s <= 0.0):
        raise ParameterError(f"F_z_static = {F_s.min():g} [N]: expected > 0")
    lo, hi = np.min(F, axis=axis), np.max(F, axis=axis)
    sigma = np.std(F, axis=axis)
    return {"delta": hi - lo, "min": lo, "max": hi, "sigma": sigma, "sigma_rel": sigma / F_s}
