"""Shared fixtures of the pitch-model tests."""

from __future__ import annotations

import pytest

from vehdyn.analysis import pitch as ap
from vehdyn.io.config import load_preset
from vehdyn.models import pitch_plane as pp


@pytest.fixture(scope="session")
def car() -> pp.PitchPlaneParams:
    return load_preset(pp.PitchPlaneParams, "pitch_plane", "compact_car")


@pytest.fixture(scope="session")
def car_eq(car) -> dict:
    return ap.equilibrium(car)
