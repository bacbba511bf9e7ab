"""Shared fixtures of the tire tests: the built-in tires and random valid parameter sets."""

from __future__ import annotations

import pytest
from hypothesis import assume
from hypothesis import strategies as st

from vehdyn.core.errors import ParameterError
from vehdyn.io.config import load_preset
from vehdyn.tire import TMeasyParams

CAR = "passenger_car_205_55R16"
TRUCK = "truck_315_80R22_5"


@pytest.fixture(scope="session")
def car() -> TMeasyParams:
    return load_preset(TMeasyParams, "tire", CAR)


@pytest.fixture(scope="session")
def truck() -> TMeasyParams:
    return load_preset(TMeasyParams, "tire", TRUCK)


def _draw_curve(draw: st.DrawFn, Fz_N: float) -> dict[str, float]:
    f = st.floats
    out: dict[str, float] = {}
    for d in ("x", "y"):
        FM1 = Fz_N * draw(f(0.6, 1.3))
        sM1 = draw(f(0.05, 0.4))
        out[f"FM{d}_N"] = FM1
        out[f"FS{d}_N"] = FM1 * draw(f(0.5, 1.0))
        out[f"sM{d}_N"] = sM1
        out[f"sS{d}_N"] = sM1 * draw(f(1.5, 8.0))
        out[f"dF0{d}_N"] = FM1 / sM1 * draw(f(1.2, 3.8))
        for n, lo, hi in (("FM", 1.4, 2.4), ("FS", 1.4, 2.4), ("dF0", 1.1, 2.6)):
            out[f"{n}{d}_2N"] = out[f"{n}{d}_N"] * draw(f(lo, hi))
        out[f"sM{d}_2N"] = sM1 * draw(f(0.7, 1.5))
        out[f"sS{d}_2N"] = out[f"sS{d}_N"] * draw(f(0.8, 1.3))
    nL0 = draw(f(0.1, 0.25))
    sy0 = draw(f(0.1, 0.4))
    out["nL0_N"], out["nL0_2N"] = nL0, nL0 * draw(f(0.8, 1.3))
    out["sy0_N"], out["sy0_2N"] = sy0, sy0 * draw(f(0.8, 1.4))
    out["syE_N"] = sy0 * draw(f(1.5, 4.0))
    out["syE_2N"] = out["syE_N"] * draw(f(0.9, 1.3))
    return out


@st.composite
def tire_params(draw: st.DrawFn) -> TMeasyParams:
    """Random valid TMeasy parameter sets around the built-in tires (invalid draws rejected)."""
    base = load_preset(TMeasyParams, "tire", draw(st.sampled_from([CAR, TRUCK])))
    d = base.to_dict()
    d.update(_draw_curve(draw, d["Fz_N"]))
    try:
        return TMeasyParams(**d)
    except ParameterError:
        assume(False)
        raise  # pragma: no cover - assume() raises
