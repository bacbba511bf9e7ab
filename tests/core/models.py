"""Small models with closed-form solutions, shared by the core tests."""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn import Model, SignalLayout, param, parameters


@parameters
class OscParams:
    m: float = param("kg", "mass", gt=0)
    c: float = param("N/m", "spring rate", gt=0)
    d: float = param("N s/m", "damping", ge=0)


OSC_STATES = SignalLayout.of("OscState", ("z", "m", "travel"), ("v", "m/s", "velocity"))
OSC_INPUTS = SignalLayout.of("OscInput", ("F", "N", "external force"))
OSC_OUTPUTS = SignalLayout.of("OscOutput", ("a", "m/s^2", "acceleration"), ("E", "J", "energy"))


def _acc(x: Any, u: Any, p: OscParams) -> Any:
    s = OSC_STATES.unpack(x)
    return (OSC_INPUTS.unpack(u).F - p.c * s.z - p.d * s.v) / p.m


def osc_rhs(t: Any, x: Any, u: Any, p: OscParams) -> Any:
    return OSC_STATES.pack(z=OSC_STATES.unpack(x).v, v=_acc(x, u, p))


def osc_out(t: Any, x: Any, u: Any, p: OscParams) -> dict[str, Any]:
    s = OSC_STATES.unpack(x)
    return {"a": _acc(x, u, p), "E": 0.5 * p.m * s.v**2 + 0.5 * p.c * s.z**2}


OSCILLATOR = Model("oscillator", OSC_STATES, OSC_INPUTS, OSC_OUTPUTS, OscParams, osc_rhs, osc_out)


@parameters
class DecayParams:
    lam: float = param("1/s", "rate (negative: decay)")


DECAY_STATES = SignalLayout.of("DecayState", ("y", "-", "value"))
DECAY = Model(
    "decay",
    DECAY_STATES,
    SignalLayout.of("NoInput"),
    SignalLayout.of("NoOutput"),
    DecayParams,
    lambda t, x, u, p: p.lam * x,
)


@parameters
class BlowUpParams:
    k: float = param("1/s", "growth coefficient", gt=0)


BLOW_STATES = SignalLayout.of("BlowState", ("calm", "-", "stays put"), ("wild", "-", "blows up"))


def _blow(t: Any, x: Any, u: Any, p: BlowUpParams) -> Any:
    s = BLOW_STATES.unpack(x)
    return BLOW_STATES.pack(calm=jnp.zeros_like(s.calm), wild=p.k * s.wild**2)


BLOW_UP = Model(
    "blow_up", BLOW_STATES, SignalLayout.of("NoIn"), SignalLayout.of("NoOut"), BlowUpParams, _blow
)
