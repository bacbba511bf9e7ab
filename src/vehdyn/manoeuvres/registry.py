"""Manoeuvres by name (the CLI's ``vehdyn manoeuvre NAME``): procedure, description, options.

:func:`run_manoeuvre` checks the option names against the procedure's keyword arguments (one-line
:class:`~vehdyn.core.errors.ConfigError` listing the allowed ones) and runs it.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from typing import Any

from vehdyn.core.errors import ConfigError
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.manoeuvres.vehicle import TestVehicle

__all__ = ["MANOEUVRES", "manoeuvre_options", "run_manoeuvre"]

MANOEUVRES: dict[str, tuple[str, str, dict[str, Any], str]] = {
    # name: (module, function, fixed keyword arguments, description)
    "iso7401-step": ("iso7401", "step_steer", {}, "ISO 7401 step steer (Fig. 6.3)"),
    "iso7401-random": ("iso7401", "frequency_response", {"kind": "random"},
                       "ISO 7401 random steer: gain/phase over frequency"),
    "iso7401-sine": ("iso7401", "frequency_response", {"kind": "sine"},
                     "ISO 7401 continuous sine steer at several frequencies (one batch)"),
    "iso7401-single-sine": ("iso7401", "single_sine", {}, "ISO 7401 single sine period"),
    "iso7401-pulse": ("iso7401", "pulse", {}, "ISO 7401 pulse steer"),
    "sine-with-dwell": ("sine_with_dwell", "sine_with_dwell", {},
                        "FMVSS 126 / UN R140 sine with dwell series with verdict"),
    "iso4138-constant-radius": ("iso4138", "constant_radius", {},
                                "ISO 4138 constant radius, speed slowly increased (Fig. 6.1)"),
    "iso4138-constant-speed": ("iso4138", "constant_speed", {},
                               "ISO 4138 constant speed, slow steering-wheel ramp"),
    "iso3888-1": ("iso3888", "lane_change", {"part": 1}, "ISO 3888-1 double lane change"),
    "iso3888-2": ("iso3888", "lane_change", {"part": 2}, "ISO 3888-2 obstacle avoidance"),
    "iso3888-1-highest-speed": ("iso3888", "highest_passing_speed", {"part": 1},
                                "ISO 3888-1 highest passing speed (batched bisection)"),
    "iso3888-2-highest-speed": ("iso3888", "highest_passing_speed", {"part": 2},
                                "ISO 3888-2 highest passing speed (batched bisection)"),
    "braking-in-turn": ("braking", "in_turn", {}, "ISO 7975 braking in a turn"),
    "throttle-off-in-turn": ("braking", "throttle_off", {}, "ISO 9816 power-off in a turn"),
    "braking-straight": ("braking", "straight_stop", {},
                         "straight-line stop (ISO 21994 style): distance, MFDD, deviation"),
    "braking-mu-split": ("braking", "mu_split", {},
                         "mu-split braking, steering fixed (ISO 14512 style; full vehicle)"),
    "straight-ahead-random-road": ("straight_ahead", "random_road", {},
                                   ("straight ahead on random roads with the lane-keeping "
                                    "driver: steering activity (Fig. 6.5; full vehicle)")),
}  # fmt: skip


def _procedure(name: str) -> tuple[Callable[..., ManoeuvreResult], dict[str, Any]]:
    if name not in MANOEUVRES:
        raise ConfigError(f"manoeuvre {name!r} not found; known: {', '.join(sorted(MANOEUVRES))}")
    mod, func, fixed, _ = MANOEUVRES[name]
    return getattr(importlib.import_module(f"vehdyn.manoeuvres.{mod}"), func), fixed


def manoeuvre_options(name: str) -> dict[str, Any]:
    """Option name -> default of a manoeuvre (SI units, radians)."""
    fn, fixed = _procedure(name)
    sig = inspect.signature(fn)
    return {
        k: p.default
        for k, p in sig.parameters.items()
        if p.kind is inspect.Parameter.KEYWORD_ONLY and k not in fixed
    }


def run_manoeuvre(name: str, vehicle: TestVehicle, **options: Any) -> ManoeuvreResult:
    """Run manoeuvre ``name`` with ``vehicle`` and the given options (SI units)."""
    fn, fixed = _procedure(name)
    allowed = manoeuvre_options(name)
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ConfigError(
            f"manoeuvre {name}: unknown option(s) {', '.join(unknown)}; allowed: "
            f"{', '.join(allowed)}"
        )
    return fn(vehicle, **fixed, **options)
