"""Kinematic two-axle vehicle with a single-axle trailer, Sect. 4.1.4 of the notes (Fig. 4.4).

Kinematic tire model (4.1): no lateral velocity at the axle centres.  States: position
``x_F``, ``y_F`` of the vehicle's rear-axle centre, yaw angle ``γ`` of the vehicle and bend angle
``κ`` between vehicle and trailer.  Inputs: speed ``v_x2`` of the rear-axle centre (``< 0``
reversing) and steering angle ``δ`` of the front axle.

* ``dx_F/dt = cos γ v_x2``, ``dy_F/dt = sin γ v_x2`` (4.17),
* ``dγ/dt = v_x2/a tan δ`` (4.23),
* ``dκ/dt = -v_x2/a (a/c sin κ + (b/c cos κ + 1) tan δ)`` (4.37).

Parameters: wheelbase ``a``, distance ``b`` from the rear axle back to the coupling point ``K``
and ``c`` from ``K`` back to the trailer axle (notation of Fig. 4.4; ``b`` is *not* the track
width of Sect. 4.1.2).

Closed-form helpers: :func:`clothoid_entry` (4.24)-(4.29) and :func:`steady_circle` (steady
bend angle and off-tracking).
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.core.model import Model
from vehdyn.core.params import param, parameters
from vehdyn.core.signals import SignalLayout

__all__ = [
    "INPUTS",
    "MODEL",
    "OUTPUTS",
    "STATES",
    "TrailerParams",
    "clothoid_entry",
    "steady_circle",
]


@parameters
class TrailerParams:
    """Geometry of vehicle and trailer (Fig. 4.4)."""

    a: float = param("m", "wheelbase of the towing vehicle", gt=0)
    b: float = param("m", "rear axle to coupling point K (behind the rear axle)", ge=0)
    c: float = param("m", "coupling point K to the trailer axle", gt=0)


STATES = SignalLayout.of(
    "TrailerState",
    ("x_F", "m", "x position of the vehicle's rear-axle centre"),
    ("y_F", "m", "y position of the vehicle's rear-axle centre"),
    ("gamma", "rad", "yaw angle of the vehicle"),
    ("kappa", "rad", "bend angle trailer relative to vehicle"),
)
INPUTS = SignalLayout.of(
    "TrailerInput",
    ("v_x2", "m/s", "speed of the rear-axle centre (< 0 reversing)"),
    ("delta", "rad", "steering angle of the front axle"),
)
OUTPUTS = SignalLayout.of(
    "TrailerOutput",
    ("x_1", "m", "x position of the front-axle centre"),
    ("y_1", "m", "y position of the front-axle centre"),
    ("x_K", "m", "x position of the coupling point"),
    ("y_K", "m", "y position of the coupling point"),
    ("x_3", "m", "x position of the trailer-axle centre"),
    ("y_3", "m", "y position of the trailer-axle centre"),
    ("gamma_3", "rad", "yaw angle of the trailer, γ + κ"),
    ("v_x1", "m/s", "speed of the front-axle centre (4.22)"),
    ("v_x3", "m/s", "speed of the trailer-axle centre (4.36)"),
)


def rhs(t: Any, x: Any, u: Any, p: TrailerParams) -> Any:
    """State derivative, Eqs. (4.17), (4.23), (4.37)."""
    s = STATES.unpack(x)
    i = INPUTS.unpack(u)
    tan_d = jnp.tan(i.delta)
    return STATES.pack(
        x_F=jnp.cos(s.gamma) * i.v_x2,
        y_F=jnp.sin(s.gamma) * i.v_x2,
        gamma=i.v_x2 / p.a * tan_d,
        kappa=-i.v_x2
        / p.a
        * (p.a / p.c * jnp.sin(s.kappa) + (p.b / p.c * jnp.cos(s.kappa) + 1.0) * tan_d),
    )


def outputs(t: Any, x: Any, u: Any, p: TrailerParams) -> dict[str, Any]:
    """Axle and coupling positions (4.9), (4.11) and axle speeds (4.22), (4.36)."""
    s = STATES.unpack(x)
    i = INPUTS.unpack(u)
    cg, sg = jnp.cos(s.gamma), jnp.sin(s.gamma)
    ck, sk = jnp.cos(s.kappa), jnp.sin(s.kappa)
    # r_A2A3 in the vehicle frame (4.31)
    rx, ry = -p.b - p.c * ck, -p.c * sk
    gamma_dot = i.v_x2 / p.a * jnp.tan(i.delta)
    kappa_dot = STATES.unpack(rhs(t, x, u, p)).kappa
    w = kappa_dot + gamma_dot
    v3x = i.v_x2 + p.c * sk * w  # (4.33)
    v3y = -p.b * gamma_dot - p.c * ck * w
    return {
        "x_1": s.x_F + p.a * cg,
        "y_1": s.y_F + p.a * sg,
        "x_K": s.x_F - p.b * cg,
        "y_K": s.y_F - p.b * sg,
        "x_3": s.x_F + cg * rx - sg * ry,
        "y_3": s.y_F + sg * rx + cg * ry,
        "gamma_3": s.gamma + s.kappa,
        "v_x1": jnp.cos(i.delta) * i.v_x2 + jnp.sin(i.delta) * p.a * gamma_dot,  # (4.22)
        "v_x3": ck * v3x + sk * v3y,  # (4.36)
    }


MODEL = Model(
    name="vehicle_trailer_kinematic",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=TrailerParams,
    rhs=rhs,
    output_fn=outputs,
    description="kinematic vehicle with single-axle trailer, notes Sect. 4.1.4 (4 states)",
)


def clothoid_entry(t: Any, v: float, k_C: float, T: float, a: float) -> dict[str, Any]:
    """Analytic entry into a curve, Eqs. (4.24)-(4.29), at constant speed ``v`` [m/s].

    Curvature ``k = k_C t/T`` (4.26) for ``0 <= t <= T`` [s]; steering ``tan δ = a k`` (4.24),
    small-angle form ``δ ≈ a k`` (4.29); yaw angle ``γ = v k_C t²/(2T)`` (4.27); the position
    (4.28) is a clothoid, evaluated with Fresnel integrals (the notes' upper limit ``T`` in (4.28)
    stands for the running time ``t``).  Needs SciPy (NumPy result, not traceable).

    Returns ``delta``, ``delta_small``, ``gamma``, ``x_F``, ``y_F``.
    """
    from scipy.special import fresnel

    for name, value, unit in (("v", v, "m/s"), ("k_C", k_C, "1/m"), ("T", T, "s"), ("a", a, "m")):
        if not float(value) > 0.0:
            raise ParameterError(
                f"clothoid_entry: {name} = {float(value):g} [{unit}]: expected > 0"
            )
    t = np.asarray(t, dtype=float)
    alpha = v * k_C / (2.0 * T)  # gamma = alpha t^2
    scale = np.sqrt(np.pi / (2.0 * alpha))
    S, C = fresnel(t / scale)
    k = k_C * t / T
    return {
        "delta": np.arctan(a * k),
        "delta_small": a * k,
        "gamma": alpha * t**2,
        "x_F": v * scale * C,
        "y_F": v * scale * S,
    }


def steady_circle(p: TrailerParams, delta: Any) -> dict[str, Any]:
    """Steady circular drive at the constant steering angle ``delta`` (``dκ/dt = 0`` in (4.37)).

    Returns the bend angle ``kappa`` [rad], the radii ``R_2`` (rear axle, (4.2)), ``R_K``
    (coupling point), ``R_3`` (trailer axle) [m] and the off-tracking ``R_2 - R_3`` [m] (> 0: the
    trailer runs inside the vehicle's track).  For ``delta > 0`` (left turn).
    """
    if not isinstance(delta, jax.core.Tracer) and not float(np.min(np.asarray(delta))) > 0.0:
        raise ParameterError(
            f"steady_circle: delta = {float(np.min(np.asarray(delta))):g} [rad]: expected > 0 "
            "(left turn; straight driving has no circle)"
        )
    R2 = p.a / jnp.tan(delta)
    RK = jnp.sqrt(R2**2 + p.b**2)
    # a sin κ + b cos κ tan δ = -c tan δ  <=>  R2 sin κ + b cos κ = -c
    kappa = -jnp.arcsin(p.c / RK) - jnp.arctan2(p.b, R2)
    R3 = jnp.sqrt(RK**2 - p.c**2)
    return {"kappa": kappa, "R_2": R2, "R_K": RK, "R_3": R3, "off_tracking": R2 - R3}
