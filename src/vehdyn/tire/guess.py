"""An "engineer's guess" of TMeasy parameters from tire size, load index and inflation pressure.

This is a **guess**, not a measurement: it follows the per-load patterns Rill published for
TMeasy (Tyre Colloquium 2015; numbers in ``shared/reference/facts.md``) for passenger-car
(70 series) and truck (80 series) tires, plus a few choices of vehdyn's own, all listed here:

* geometry: ``r0 = rim/2 + h``, section height ``h = width * aspect / 100``, ``b = width``;
* maximum load ``F_LI`` of the load index from the fit ``F_LI = 45 kg * 1.0292^LI * g``
  (matches the ETRTO table to about 1 % between LI 70 and 160; e.g. LI 91: 617 kg vs 615 kg);
* nominal load ``F_z^N = 0.8 F_LI`` unless given;
* vertical stiffness ``c_z^N = F_z^N / (0.16 h) * (p / p_ref)`` (16 % deflection of the section
  height at the nominal load and the reference pressure, stiffness proportional to pressure;
  ``p_ref`` = 2.5 bar for cars, 8.5 bar for trucks), ``c_z^2N = 1.1 c_z^N``;
* tire stiffnesses ``c_x = 0.9 c_z^N``, ``c_y = 0.8 c_z^N``; dampings for a damping ratio 0.5
  with a tire mass ``m_T = F_z^N / (40 g)``: ``d = 2 * 0.5 * sqrt(c m_T)``;
* rolling resistance 0.015, regularising speed ``v_N = 0.01 m/s``;
* the force patterns below times ``F_z^N`` and ``2 F_z^N``; where the source gives one value for
  both loads it is used for both.

The patterns of 70-series (car) and 80-series (truck) tires are used for any aspect ratio.
"""

from __future__ import annotations

import math
from typing import Any

from vehdyn.core.errors import ParameterError
from vehdyn.core.params import check_choice
from vehdyn.core.units import G_NOTES
from vehdyn.tire.params import TMeasyParams

__all__ = ["PATTERNS", "engineer_guess", "load_index_capacity"]

#: Per-unit patterns (value at F_z^N, value at 2 F_z^N); force-like entries divided by the load.
PATTERNS: dict[str, dict[str, tuple[float, float]]] = {
    "car": {
        "dF0x": (18.6758, 20.1757),
        "sMx": (0.17, 0.15),
        "FMx": (1.1205, 1.072),
        "sSx": (0.9, 0.95),
        "FSx": (0.8766, 0.8245),
        "dF0y": (14.9858, 10.0505),
        "sMy": (0.18197, 0.24472),
        "FMy": (1.0084, 0.90003),
        "sSy": (0.82534, 0.91309),
        "FSy": (0.83941, 0.76782),
        "nL0": (0.178, 0.19),
        "sy0": (0.19107, 0.25695),
        "syE": (0.82534, 0.91309),
    },
    "truck": {
        "dF0x": (17.6866, 13.8046),
        "sMx": (0.12, 0.15),
        "FMx": (0.88468, 0.7479),
        "sSx": (0.9, 0.95),
        "FSx": (0.54397, 0.50365),
        "dF0y": (5.948, 5.506),
        "sMy": (0.38786, 0.38786),
        "FMy": (0.77253, 0.73048),
        "sSy": (0.82534, 0.91309),
        "FSy": (0.71139, 0.66823),
        "nL0": (0.178, 0.19),
        "sy0": (0.40726, 0.40726),
        "syE": (0.82534, 0.91309),
    },
}

_P_REF = {"car": 2.5e5, "truck": 8.5e5}
_FORCE_LIKE = ("dF0x", "FMx", "FSx", "dF0y", "FMy", "FSy")


def load_index_capacity(load_index: float) -> float:
    """Maximum tire load [N] of an ETRTO load index (exponential fit, module docstring)."""
    if not 0 <= load_index <= 200:
        raise ParameterError(f"engineer_guess.load_index = {load_index:g} [-]: expected 0 ... 200")
    return 45.0 * 1.0292**load_index * G_NOTES


def engineer_guess(
    width_mm: float,
    aspect_ratio: float,
    rim_inch: float,
    load_index: float,
    pressure_bar: float,
    *,
    kind: str = "car",
    nominal_load: float | None = None,
) -> TMeasyParams:
    """Engineer's guess of a full TMeasy parameter set (module docstring: the rules used).

    Parameters
    ----------
    width_mm, aspect_ratio, rim_inch
        Tire size, e.g. 205/55 R16 -> ``205, 55, 16``.
    load_index
        ETRTO load index, e.g. 91.
    pressure_bar
        Inflation pressure [bar].
    kind
        ``"car"`` or ``"truck"`` (which pattern to use).
    nominal_load
        Nominal load ``F_z^N`` [N]; default ``0.8 F_LI``.
    """
    checks = {
        "width_mm": (width_mm, 50.0, 600.0),
        "aspect_ratio": (aspect_ratio, 20.0, 120.0),
        "rim_inch": (rim_inch, 8.0, 30.0),
        "pressure_bar": (pressure_bar, 0.5, 15.0),
    }
    for name, (value, lo, hi) in checks.items():
        if not lo <= value <= hi:
            raise ParameterError(f"engineer_guess.{name} = {value:g}: expected {lo:g} ... {hi:g}")
    check_choice("engineer_guess.kind", kind, tuple(PATTERNS))
    F_LI = load_index_capacity(load_index)
    Fz_N = 0.8 * F_LI if nominal_load is None else float(nominal_load)
    if not Fz_N > 0:
        raise ParameterError(f"engineer_guess.nominal_load = {Fz_N:g} [N]: expected > 0")
    h = width_mm * aspect_ratio / 100.0 * 1e-3
    r0 = rim_inch * 0.0254 / 2.0 + h
    cz = Fz_N / (0.16 * h) * (pressure_bar * 1e5 / _P_REF[kind])
    m_T = Fz_N / (40.0 * G_NOTES)
    c_x, c_y = 0.9 * cz, 0.8 * cz
    values: dict[str, float] = {
        "r0": r0,
        "b": width_mm * 1e-3,
        "Fz_N": Fz_N,
        "cz_N": cz,
        "cz_2N": 1.1 * cz,
        "d_R": math.sqrt(cz * m_T),
        "c_x": c_x,
        "d_x": math.sqrt(c_x * m_T),
        "c_y": c_y,
        "d_y": math.sqrt(c_y * m_T),
        "f_r": 0.015,
        "v_N": 0.01,
    }
    for key, (v1, v2) in PATTERNS[kind].items():
        if key in _FORCE_LIKE:
            values[f"{key}_N"] = v1 * Fz_N
            values[f"{key}_2N"] = v2 * 2.0 * Fz_N
        else:
            values[f"{key}_N"] = v1
            values[f"{key}_2N"] = v2
    data: dict[str, Any] = {k: round(v, 6) for k, v in values.items()}
    # vehdyn's TMeasy options (docs/tire.md); the three speeds are LFDM's, unused here
    data.update(transition="cubic", combined_slip="normalised", low_speed="regularised")
    data.update(v_coulomb=1.0, v_blend_begin=1.0, v_blend_end=3.0)
    return TMeasyParams(**data)
