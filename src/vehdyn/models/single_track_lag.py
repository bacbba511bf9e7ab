"""Nonlinear single-track model with first-order tire lag (the foundation's reference model).

Four states: lateral velocity ``v_y``, yaw rate ``r`` and the two axle side forces ``F_y1``,
``F_y2``, which follow their steady-state values with the relaxation length ``sigma``:

* slip angles (small-angle kinematics, constant forward speed ``v > 0``)
  ``alpha_1 = delta - (v_y + a1 r) / v``, ``alpha_2 = -(v_y - a2 r) / v``
  (cf. Eqs. (4.80)-(4.86) of the notes);
* saturating steady-state characteristic ``F_ss = F_max tanh(c_alpha alpha / F_max)``
  (initial slope ``c_alpha``, limit ``F_max``);
* tire lag ``dF/dt = (v / sigma) (F_ss - F)``;
* Newton-Euler: ``m (dv_y/dt + v r) = F_y1 cos(delta) + F_y2``,
  ``Theta dr/dt = a1 F_y1 cos(delta) - a2 F_y2``.

It is deliberately small: the reference for benchmarks (``benchmarks/bench_core.py``) and the
first demo.  The linear single-track model of the notes (section 4.3) is in its own module.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.model import Model
from vehdyn.core.params import param, parameters
from vehdyn.core.signals import SignalLayout

__all__ = ["MODEL", "SingleTrackLagParams"]


@parameters
class SingleTrackLagParams:
    """Parameters of the single-track model with tire lag."""

    m: float = param("kg", "vehicle mass", gt=0)
    Theta: float = param("kg m^2", "yaw moment of inertia about the centre of gravity", gt=0)
    a1: float = param("m", "distance centre of gravity - front axle", gt=0)
    a2: float = param("m", "distance centre of gravity - rear axle", gt=0)
    v: float = param("m/s", "constant forward speed", gt=0)
    c_alpha1: float = param("N/rad", "front axle cornering stiffness", gt=0)
    c_alpha2: float = param("N/rad", "rear axle cornering stiffness", gt=0)
    F_max1: float = param("N", "front axle side-force limit", gt=0)
    F_max2: float = param("N", "rear axle side-force limit", gt=0)
    sigma1: float = param("m", "front relaxation length", gt=0)
    sigma2: float = param("m", "rear relaxation length", gt=0)


STATES = SignalLayout.of(
    "SingleTrackLagState",
    ("v_y", "m/s", "lateral velocity of the centre of gravity (vehicle frame)"),
    ("r", "rad/s", "yaw rate"),
    ("F_y1", "N", "front axle side force"),
    ("F_y2", "N", "rear axle side force"),
)
INPUTS = SignalLayout.of("SingleTrackLagInput", ("delta", "rad", "front wheel steering angle"))
OUTPUTS = SignalLayout.of(
    "SingleTrackLagOutput",
    ("a_y", "m/s^2", "lateral acceleration"),
    ("beta", "rad", "side-slip angle at the centre of gravity"),
    ("alpha_1", "rad", "front slip angle"),
    ("alpha_2", "rad", "rear slip angle"),
)


def _slip_angles(x: Any, u: Any, p: SingleTrackLagParams) -> tuple[Any, Any]:
    s = STATES.unpack(x)
    delta = INPUTS.unpack(u).delta
    alpha_1 = delta - (s.v_y + p.a1 * s.r) / p.v
    alpha_2 = -(s.v_y - p.a2 * s.r) / p.v
    return alpha_1, alpha_2


def _accelerations(x: Any, u: Any, p: SingleTrackLagParams) -> tuple[Any, Any]:
    s = STATES.unpack(x)
    cos_d = jnp.cos(INPUTS.unpack(u).delta)
    a_y = (s.F_y1 * cos_d + s.F_y2) / p.m
    r_dot = (p.a1 * s.F_y1 * cos_d - p.a2 * s.F_y2) / p.Theta
    return a_y, r_dot


def rhs(t: Any, x: Any, u: Any, p: SingleTrackLagParams) -> Any:
    """State derivative (see module docstring)."""
    s = STATES.unpack(x)
    alpha_1, alpha_2 = _slip_angles(x, u, p)
    a_y, r_dot = _accelerations(x, u, p)
    F_ss1 = p.F_max1 * jnp.tanh(p.c_alpha1 * alpha_1 / p.F_max1)
    F_ss2 = p.F_max2 * jnp.tanh(p.c_alpha2 * alpha_2 / p.F_max2)
    return STATES.pack(
        v_y=a_y - p.v * s.r,
        r=r_dot,
        F_y1=p.v / p.sigma1 * (F_ss1 - s.F_y1),
        F_y2=p.v / p.sigma2 * (F_ss2 - s.F_y2),
    )


def outputs(t: Any, x: Any, u: Any, p: SingleTrackLagParams) -> dict[str, Any]:
    s = STATES.unpack(x)
    alpha_1, alpha_2 = _slip_angles(x, u, p)
    a_y, _ = _accelerations(x, u, p)
    return {"a_y": a_y, "beta": jnp.arctan2(s.v_y, p.v), "alpha_1": alpha_1, "alpha_2": alpha_2}


MODEL = Model(
    name="single_track_lag",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=SingleTrackLagParams,
    rhs=rhs,
    output_fn=outputs,
    description="nonlinear single-track model with first-order tire lag (4 states)",
)
