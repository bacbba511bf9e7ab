"""Steering systems (notes, section 1.3) and the Ackermann deviation (section 4.1.2).

* Rack and pinion (1.3.2): the steering box turns the steering-wheel angle δ_L into the rack
  travel ``u_z = c δ_L`` (c = rack travel per steering-wheel angle); the tie rods and the
  suspension kinematics turn it into the wheel steering angles δ1(u_z), δ2(u_z).  Both corners
  are solved with the full hardpoint mechanism (:func:`rack_and_pinion`).
* Steering trapezoid / drag link of a solid axle (1.3.4): the track rod transmits the rotation
  of the left wheel to the right wheel, δ2 = δ2(δ1) (:func:`trapezoid_steering`; planar model
  in the plane normal to the kingpins, kingpin inclination and caster neglected).
* Lever-arm steering (1.3.3): the steering box turns the steer levers by δ_G = δ_L / i_G (a
  pitman arm and an idler arm of equal length, coupled so that both turn by δ_G); a drag link
  from each lever to the wheel's steering arm gives δ1(δ_G), δ2(δ_G)
  (:func:`lever_arm_steering`; planar, like the trapezoid).

Steering angles are positive to the left (counter-clockwise seen from above).  In a left turn
the left wheel is the inner wheel: δ2 of Eq. (4.2) is the inner, δ1 of Eq. (4.3) the outer
wheel's angle, and the Ackermann deviation is Δδ1 = δ1^a − δ1^A with δ1^A from Eq. (4.4).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array
from jax.typing import ArrayLike

from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.kinematics.geometry import ackermann_outer_angle
from vehdyn.kinematics.solver import newton, quick_jit
from vehdyn.kinematics.suspensions import mirror
from vehdyn.kinematics.sweep import SweepResult, sweep_rack

__all__ = [
    "LeverArmParams",
    "RackPinionParams",
    "SteeringResult",
    "TrapezoidParams",
    "lever_arm_angles",
    "lever_arm_steering",
    "rack_and_pinion",
    "trapezoid_angle",
    "trapezoid_steering",
]


@parameters
class RackPinionParams(ParamsBase):
    """Rack-and-pinion steering box and the vehicle data needed for the Ackermann reference."""

    rack_gain: float = param("m/rad", "rack travel per steering-wheel angle (pinion radius)", gt=0)
    rack_stroke: float = param("m", "rack travel from centre to either end stop", gt=0)
    wheelbase: float = param("m", "wheelbase a of Eq. (4.2)", gt=0)


@dataclasses.dataclass(frozen=True)
class SteeringResult:
    """Steering characteristics over the steering range (NumPy arrays, rad and m).

    ``delta_L`` steering-wheel angle; ``rack`` rack travel; ``delta_left``, ``delta_right``
    wheel steering angles; ``delta_inner``/``delta_outer`` (δ2, δ1); ``ackermann_outer`` δ1^A
    from (4.4); ``ackermann_deviation`` Δδ1; ``ratio`` overall steering ratio
    dδ_L / d((δ1 + δ2)/2); ``track`` b and ``wheelbase`` a used in (4.4).
    """

    delta_L: np.ndarray
    rack: np.ndarray
    delta_left: np.ndarray
    delta_right: np.ndarray
    delta_inner: np.ndarray
    delta_outer: np.ndarray
    ackermann_outer: np.ndarray
    ackermann_deviation: np.ndarray
    ratio: np.ndarray
    track: float
    wheelbase: float
    left: SweepResult | None = None
    right: SweepResult | None = None


def _finish(
    delta_L: np.ndarray,
    rack: np.ndarray,
    dl: np.ndarray,
    dr: np.ndarray,
    ratio: np.ndarray,
    track: float,
    wheelbase: float,
    **extra: Any,
) -> SteeringResult:
    left_turn = (dl + dr) > 0
    inner = np.where(left_turn, dl, dr)
    outer = np.where(left_turn, dr, dl)
    ack = np.asarray(ackermann_outer_angle(jnp.asarray(inner), wheelbase, track))
    return SteeringResult(
        delta_L=delta_L,
        rack=rack,
        delta_left=dl,
        delta_right=dr,
        delta_inner=inner,
        delta_outer=outer,
        ackermann_outer=ack,
        ackermann_deviation=outer - ack,
        ratio=ratio,
        track=track,
        wheelbase=wheelbase,
        **extra,
    )


def rack_and_pinion(hp_left: Any, p: RackPinionParams, *, n: int = 41) -> SteeringResult:
    """Wheel steering angles over the full rack stroke for a steered corner (left hardpoints).

    The right corner is the mirror image of ``hp_left``; both inner tie-rod joints move by the
    rack travel u along +y.  The sign of the steering-wheel angle is chosen so that δ_L > 0
    steers to the left.  The track b of (4.4) is the contact-point track at straight ahead.
    """
    u = np.linspace(-float(p.rack_stroke), float(p.rack_stroke), int(n))
    left = sweep_rack(hp_left, u)
    right = sweep_rack(mirror(hp_left), u)
    i0 = int(np.argmin(np.abs(u)))
    dl = left["steer"] - left["steer"][i0]
    dr = right["steer"] - right["steer"][i0]
    dmean = 0.5 * (left.slopes["steer"] + right.slopes["steer"])
    sign = float(np.sign(dmean[i0]))
    delta_L = sign * u / float(p.rack_gain)
    ratio = 1.0 / (float(p.rack_gain) * np.abs(dmean))
    track = float(left["cp_y"][i0] - right["cp_y"][i0])
    return _finish(delta_L, u, dl, dr, ratio, track, float(p.wheelbase), left=left, right=right)


@parameters
class TrapezoidParams(ParamsBase):
    """Planar steering trapezoid of a solid axle (kingpins, steering arms, track rod)."""

    kingpin_track: float = param("m", "distance of the two kingpins", gt=0)
    arm_length: float = param("m", "steering-arm length (kingpin to track-rod joint)", gt=0)
    arm_angle: float = param(
        "rad", "inward inclination of the (rearward) steering arms from the x axis", gt=-0.8, lt=0.8
    )
    wheelbase: float = param("m", "wheelbase a of Eq. (4.2)", gt=0)
    track: float = param("m", "track width b of Eq. (4.3)", gt=0)
    steering_ratio: float = param("-", "steering-box ratio δ_L / δ1", gt=0)

    def _validate(self) -> None:
        self._require(
            "arm_length",
            2 * np.asarray(self.arm_length) * np.sin(np.abs(self.arm_angle))
            < np.asarray(self.kingpin_track),
            "arms shorter than half the kingpin track / sin(arm_angle)",
        )


def _arm_ends(p: TrapezoidParams, d1: ArrayLike, d2: ArrayLike) -> tuple[Array, Array]:
    k, arm, lam = p.kingpin_track, p.arm_length, p.arm_angle
    a1 = jnp.array([-arm * jnp.cos(lam + d1), 0.5 * k - arm * jnp.sin(lam + d1)])
    a2 = jnp.array([-arm * jnp.cos(lam - d2), -0.5 * k + arm * jnp.sin(lam - d2)])
    return a1, a2


def trapezoid_angle(p: TrapezoidParams, delta_left: ArrayLike) -> Array:
    """Right-wheel angle δ_right [rad] for the left-wheel angle ``delta_left`` (track-rod closure).

    Arms point rearwards, inclined inwards by ``arm_angle``; the track-rod length is the design
    distance of the arm ends.  Newton's method on the single closure equation; differentiable.
    """
    a1_0, a2_0 = _arm_ends(p, 0.0, 0.0)
    length = jnp.linalg.norm(a1_0 - a2_0)

    def f(d2: Array) -> Array:
        a1, a2 = _arm_ends(p, delta_left, d2[0])
        return jnp.atleast_1d(jnp.linalg.norm(a1 - a2) - length)

    def tangent_solve(g: Any, y: Array) -> Array:
        return jnp.linalg.solve(jax.jacobian(g)(y), y)

    d2 = jax.lax.custom_root(
        f, jnp.atleast_1d(delta_left), lambda fun, x0: newton(fun, x0, max_step=0.2), tangent_solve
    )
    return d2[0]


_trapezoid_sweep = quick_jit(jax.vmap(trapezoid_angle, in_axes=(None, 0)))
"""Compiled once: the parameters are traced arguments, not constants."""


def trapezoid_steering(p: TrapezoidParams, max_left: float, *, n: int = 41) -> SteeringResult:
    """Steering characteristics of a trapezoid (drag-link steering) for δ_left in ±``max_left``."""
    d1 = np.linspace(-max_left, max_left, int(n))
    dr = np.asarray(_trapezoid_sweep(p, jnp.asarray(d1)))
    mean = 0.5 * (d1 + dr)
    ratio = float(p.steering_ratio) * np.gradient(d1, mean)
    return _finish(
        float(p.steering_ratio) * d1,
        np.zeros_like(d1),
        d1,
        dr,
        ratio,
        float(p.track),
        float(p.wheelbase),
    )


@parameters
class LeverArmParams(ParamsBase):
    """Planar lever-arm steering (Fig. 1.5): steer levers, drag links, steering arms; left side
    given, the right side is its mirror image."""

    kingpin_track: float = param("m", "distance of the two kingpins", gt=0)
    arm_length: float = param("m", "steering-arm length (kingpin to drag-link joint)", gt=0)
    arm_angle: float = param(
        "rad", "inward inclination of the (rearward) steering arms from the x axis", gt=-0.8, lt=0.8
    )
    lever_x: float = param("m", "x of the left steer-lever pivot (kingpin at x = 0)")
    lever_y: float = param("m", "y of the left steer-lever pivot", gt=0)
    lever_length: float = param("m", "steer-lever length", gt=0)
    lever_angle: float = param(
        "rad", "design direction of the levers from the -x axis, inwards positive"
    )
    steering_ratio: float = param("-", "steering-box ratio δ_L / δ_G", gt=0)
    wheelbase: float = param("m", "wheelbase a of Eq. (4.2)", gt=0)
    track: float = param("m", "track width b of Eq. (4.3)", gt=0)


def _lever_side(p: LeverArmParams, delta_g: ArrayLike, delta: ArrayLike, side: float) -> Array:
    """Drag-link vector of one side (side = +1 left, -1 right) for lever and wheel angles."""
    k, arm, lam = p.kingpin_track, p.arm_length, p.arm_angle
    d, dg = jnp.asarray(delta), jnp.asarray(delta_g)
    # rearward arms inclined inwards; a rotation by +δ (counter-clockwise) on either side
    a = jnp.array(
        [-arm * jnp.cos(lam + side * d), side * (0.5 * k - arm * jnp.sin(lam + side * d))]
    )
    r, mu = p.lever_length, p.lever_angle
    g = jnp.array(
        [p.lever_x - r * jnp.cos(mu + side * dg), side * (p.lever_y - r * jnp.sin(mu + side * dg))]
    )
    return a - g


def lever_arm_angles(p: LeverArmParams, delta_g: ArrayLike) -> Array:
    """Wheel angles (δ_left, δ_right) [rad] for the steer-lever angle δ_G (drag-link closure)."""
    out = []
    for side in (1.0, -1.0):
        length = jnp.linalg.norm(_lever_side(p, 0.0, 0.0, side))

        def f(d: Array, side: float = side, length: Array = length) -> Array:
            return jnp.atleast_1d(jnp.linalg.norm(_lever_side(p, delta_g, d[0], side)) - length)

        def tangent_solve(g: Any, y: Array) -> Array:
            return jnp.linalg.solve(jax.jacobian(g)(y), y)

        d0 = jnp.atleast_1d(jnp.asarray(delta_g, dtype=float))
        sol = jax.lax.custom_root(
            f, d0, lambda fun, x0: newton(fun, x0, max_step=0.2), tangent_solve
        )
        out.append(sol[0])
    return jnp.stack(out)


_lever_arm_sweep = quick_jit(jax.vmap(lever_arm_angles, in_axes=(None, 0)))


def lever_arm_steering(p: LeverArmParams, max_lever: float, *, n: int = 41) -> SteeringResult:
    """Steering characteristics of lever-arm steering for δ_G in ±``max_lever`` [rad]."""
    dg = np.linspace(-max_lever, max_lever, int(n))
    ang = np.asarray(_lever_arm_sweep(p, jnp.asarray(dg)))
    dl, dr = ang[:, 0], ang[:, 1]
    mean = 0.5 * (dl + dr)
    ratio = float(p.steering_ratio) * np.gradient(dg, mean)
    return _finish(
        float(p.steering_ratio) * dg,
        np.zeros_like(dg),
        dl,
        dr,
        ratio,
        float(p.track),
        float(p.wheelbase),
    )
