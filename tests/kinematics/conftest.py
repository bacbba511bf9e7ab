"""Shared fixtures: built-in hardpoint sets and their sweeps (computed once per session)."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from vehdyn.io.config import load_params, load_yaml
from vehdyn.kinematics.data import hardpoint_path, list_hardpoints
from vehdyn.kinematics.suspensions import SUSPENSION_TYPES
from vehdyn.kinematics.sweep import sweep_travel

TRAVEL = np.linspace(-0.08, 0.08, 33)
"""Travel grid of the tests [m]: ±80 mm, the usual jounce/rebound range of a car."""


@functools.cache
def builtin(name: str):
    path = hardpoint_path(name)
    return load_params(SUSPENSION_TYPES[load_yaml(path)["type"]], path)


@functools.cache
def builtin_sweep(name: str):
    return sweep_travel(builtin(name), TRAVEL)


@pytest.fixture(scope="session")
def names() -> list[str]:
    return list_hardpoints()
