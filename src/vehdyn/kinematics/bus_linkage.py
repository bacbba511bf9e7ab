"""Bus steering linkage of the notes, section 1.3.5 and Fig. 1.7 (spatial, rigid links).

In a bus the driver sits more than 2 m ahead of the front axle.  The notes' chain:

    steering wheel δ_L --(steering box)--> steer lever (Pitman arm) δ_H = δ_L / i_box
    --(steer link)--> left lever arm δ_G --(coupling link)--> right lever arm δ_GR
    --(drag links)--> left and right wheel δ1(δ_H), δ2(δ_H).

Every lever is a rigid body turning about a fixed axis (pivot point and axis direction); the
wheel carriers turn about their kingpin axes (kingpin inclination and caster included).  All
links are ball-jointed, rigid, with their design lengths, so the linkage has one degree of
freedom.  For a given Pitman-arm angle the four link-length constraints

    |A_k(φ_a) - B_k(φ_b)| - L_k = 0,      k = steer, coupling, drag left, drag right,

fix the four angles ``z = [δ_G, δ_GR, θ1, θ2]`` (lever and kingpin rotations); they are solved by
:func:`vehdyn.kinematics.solver.newton` inside ``lax.custom_root`` (implicit derivatives, so the
overall steering ratio dδ_L/dδ_mean is exact).  The wheel steering angle is the heading of the
turned wheel rotation axis, ``δ = atan2(-e_yR^(1), e_yR^(2))`` (positive to the left), which with
an inclined kingpin differs slightly from the kingpin rotation θ.

Left out: the suspension travel of the wheels (the linkage is solved in the design position of
the axle), the elasticity of the links and the power assistance of the steering box.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array
from jax.typing import ArrayLike

from vehdyn.core.frames import rotation_from_vector
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.kinematics.geometry import unit
from vehdyn.kinematics.solver import CLOSURE_TOL, KinematicsError, newton, quick_jit
from vehdyn.kinematics.steering import SteeringResult, _finish

__all__ = [
    "BUS_CONSTRAINTS",
    "BusSteeringParams",
    "bus_steering",
    "bus_steering_residual",
    "bus_steering_solve",
    "link_transmission",
]

BUS_CONSTRAINTS = ("steer link", "coupling link", "drag link left", "drag link right")
"""Names of the four closure constraints (rows of :func:`bus_steering_residual`)."""

_MIRROR = jnp.array([1.0, -1.0, 1.0])
_EY = jnp.array([0.0, 1.0, 0.0])


def _pt(doc: str) -> Any:
    return param("m", doc)


def _dir(doc: str) -> Any:
    return param("-", doc)


@parameters
class BusSteeringParams(ParamsBase):
    """Bus steering linkage (Fig. 1.7): points [x, y, z] in m in the vehicle frame F (x forward,
    y left, z up) in the straight-ahead position; axes are directions (normalised on use).

    The lever arms, drag links and steering arms are given for the left side; the right side is
    their mirror image at the vehicle centre plane (a symmetric layout; the steering box and
    steer link exist once, on the driver's side).
    """

    box_ratio: float = param("-", "steering-box ratio i_box = δ_L / δ_H", gt=0)
    lock_angle: float = param(
        "rad", "steering-wheel angle from centre to either lock", gt=0, plausible=(0.0, 25.0)
    )
    wheelbase: float = param("m", "wheelbase a of Eq. (4.2)", gt=0)
    track: float = param("m", "track width b of Eq. (4.3)", gt=0)
    pitman_pivot: Any = _pt("steering-box output shaft: a point on its axis")
    pitman_axis: Any = _dir("steering-box output-shaft direction (δ_H positive about it)")
    pitman_end: Any = _pt("steer-lever (Pitman-arm) ball joint of the steer link")
    lever_pivot: Any = _pt("left lever arm: a point on its pivot axis")
    lever_axis: Any = _dir("left lever-arm pivot direction (upwards)")
    lever_steer_joint: Any = _pt("left lever arm: steer-link ball joint")
    lever_coupling_joint: Any = _pt("left lever arm: coupling-link ball joint")
    lever_drag_joint: Any = _pt("left lever arm: drag-link ball joint")
    kingpin_point: Any = _pt("left kingpin: a point on the axis")
    kingpin_axis: Any = _dir("left kingpin direction e_S (upwards; caster, inclination)")
    arm_joint: Any = _pt("left steering arm: drag-link ball joint")

    def _validate(self) -> None:
        for name in (
            "pitman_pivot",
            "pitman_axis",
            "pitman_end",
            "lever_pivot",
            "lever_axis",
            "lever_steer_joint",
            "lever_coupling_joint",
            "lever_drag_joint",
            "kingpin_point",
            "kingpin_axis",
            "arm_joint",
        ):
            v = np.asarray(getattr(self, name), dtype=float)
            if v.shape != (3,):
                self._fail(name, f"a vector [x, y, z] (shape (3,)), got shape {v.shape}", v)
        for name in ("pitman_axis", "lever_axis", "kingpin_axis"):
            v = np.asarray(getattr(self, name), dtype=float)
            if np.linalg.norm(v) < 1e-9:
                self._fail(name, "a non-zero direction", v)
        for name in ("lever_axis", "kingpin_axis"):
            if float(np.asarray(getattr(self, name), dtype=float)[2]) <= 0.0:
                self._fail(name, "an upward direction (z component > 0)", getattr(self, name))
        for name in ("lever_pivot", "lever_coupling_joint", "lever_drag_joint", "kingpin_point"):
            if float(np.asarray(getattr(self, name), dtype=float)[1]) <= 0.0:
                self._fail(name, "a left-side point (y > 0)", getattr(self, name))


def _turn(pivot: Array, axis: Array, angle: Array, x0: Array) -> Array:
    """Point designed at ``x0`` on a body turned by ``angle`` about the axis (pivot, axis)."""
    return pivot + rotation_from_vector(angle * unit(axis)) @ (x0 - pivot)


def _points(p: BusSteeringParams, delta_h: Array, z: Array) -> dict[str, tuple[Array, Array]]:
    """End points of the four links for the Pitman-arm angle δ_H and z = [δ_G, δ_GR, θ1, θ2]."""
    a = {k: jnp.asarray(getattr(p, k), dtype=float) for k in BusSteeringParams.__dataclass_fields__}
    m = _MIRROR
    pit = _turn(a["pitman_pivot"], a["pitman_axis"], delta_h, a["pitman_end"])
    lev = lambda x0: _turn(a["lever_pivot"], a["lever_axis"], z[0], x0)  # noqa: E731
    lev_r = lambda x0: _turn(m * a["lever_pivot"], m * a["lever_axis"], z[1], m * x0)  # noqa: E731
    arm_l = _turn(a["kingpin_point"], a["kingpin_axis"], z[2], a["arm_joint"])
    arm_r = _turn(m * a["kingpin_point"], m * a["kingpin_axis"], z[3], m * a["arm_joint"])
    return {
        "steer link": (pit, lev(a["lever_steer_joint"])),
        "coupling link": (lev(a["lever_coupling_joint"]), lev_r(a["lever_coupling_joint"])),
        "drag link left": (lev(a["lever_drag_joint"]), arm_l),
        "drag link right": (lev_r(a["lever_drag_joint"]), arm_r),
    }


def bus_steering_residual(p: BusSteeringParams, delta_h: ArrayLike, z: ArrayLike) -> Array:
    """Link-length residuals (4,) [m] (order :data:`BUS_CONSTRAINTS`); zero when closed."""
    cur = _points(p, jnp.asarray(delta_h, dtype=float), jnp.asarray(z, dtype=float))
    ref = _points(p, jnp.asarray(0.0), jnp.zeros(4))
    return jnp.stack(
        [
            jnp.linalg.norm(cur[k][0] - cur[k][1]) - jnp.linalg.norm(ref[k][0] - ref[k][1])
            for k in BUS_CONSTRAINTS
        ]
    )


def _heading(p: BusSteeringParams, side: float, theta: Array) -> Array:
    """Steering angle [rad] (positive left) of a wheel turned by θ about its kingpin."""
    e_s = jnp.asarray(p.kingpin_axis, dtype=float) * (_MIRROR if side < 0 else 1.0)
    e = rotation_from_vector(theta * unit(e_s)) @ _EY
    return jnp.arctan2(-e[0], e[1])


def _initial_guess(p: BusSteeringParams, dh: Array) -> Array:
    """Linearised solution -J_z^{-1} J_h δ_H at the design position."""
    z00 = jnp.zeros(4)
    jz = jax.jacfwd(lambda z: bus_steering_residual(p, 0.0, z))(z00)
    jh = jax.jacfwd(lambda h: bus_steering_residual(p, h, z00))(0.0)
    return -jnp.linalg.solve(jz, jh) * dh


def _with_headings(p: BusSteeringParams, z: Array) -> Array:
    return jnp.concatenate([z, jnp.stack([_heading(p, 1.0, z[2]), _heading(p, -1.0, z[3])])])


def bus_steering_solve(p: BusSteeringParams, delta_h: ArrayLike) -> Array:
    """Angles ``[δ_G, δ_GR, θ1, θ2, δ1, δ2]`` [rad] for the Pitman-arm angle δ_H [rad].

    δ_G, δ_GR: left and right lever-arm rotations; θ1, θ2: kingpin rotations; δ1, δ2: wheel
    steering angles (left, right).  Newton's method started from the linearised solution,
    implicit derivatives through ``lax.custom_root``; pure, jittable and differentiable with
    respect to δ_H and the layout.
    """
    dh = jnp.asarray(delta_h, dtype=float)

    def f(z: Array) -> Array:
        return bus_steering_residual(p, dh, z)

    def tangent_solve(g: Any, y: Array) -> Array:
        return jnp.linalg.solve(jax.jacobian(g)(y), y)

    z0 = jax.lax.stop_gradient(_initial_guess(p, dh))
    z = jax.lax.custom_root(f, z0, lambda fun, x0: newton(fun, x0, max_step=0.2), tangent_solve)
    return _with_headings(p, z)


def _sweep_one(p: BusSteeringParams, delta_l: Array) -> tuple[Array, Array, Array]:
    """Angles, their exact derivatives d/dδ_L and the closure residual at one δ_L.

    The derivative is the implicit-function one, ``dz/dδ_H = −F_z⁻¹ F_h`` at the solution,
    written out here (cheaper to compile than forward-mode through ``custom_root``).
    """
    dh = delta_l / p.box_ratio
    z = newton(lambda zz: bus_steering_residual(p, dh, zz), _initial_guess(p, dh), max_step=0.2)
    jz = jax.jacfwd(lambda zz: bus_steering_residual(p, dh, zz))(z)
    jh = jax.jacfwd(lambda h: bus_steering_residual(p, h, z))(dh)
    dz = -jnp.linalg.solve(jz, jh) / p.box_ratio
    ang, d_ang = jax.jvp(lambda zz: _with_headings(p, zz), (z,), (dz,))
    return ang, d_ang, bus_steering_residual(p, dh, z)


_sweep = quick_jit(jax.vmap(_sweep_one, in_axes=(None, 0)))


def link_transmission(
    pivot_a: ArrayLike,
    axis_a: ArrayLike,
    joint_a: ArrayLike,
    pivot_b: ArrayLike,
    axis_b: ArrayLike,
    joint_b: ArrayLike,
) -> float:
    """Small-angle transmission dφ_b/dφ_a of a rigid link between two levers (closed form).

    Virtual power of the link (its length is constant): ``c·(ω_a × r_a) = c·(ω_b × r_b)`` with
    the link direction ``c = joint_b − joint_a``, ``r = joint − pivot``, ``ω = φ̇ e`` gives
    ``dφ_b/dφ_a = m_a / m_b`` with the effective lever arms ``m = e·(r × c)/|c|`` (the moment
    arm of the link line about each axis).  For a link normal to both arms and to both
    parallel axes, this is the ratio of the arm lengths ``|r_a| / |r_b|``.
    """
    pa, ea, ja = (np.asarray(v, dtype=float) for v in (pivot_a, axis_a, joint_a))
    pb, eb, jb = (np.asarray(v, dtype=float) for v in (pivot_b, axis_b, joint_b))
    c = (jb - ja) / np.linalg.norm(jb - ja)
    ma = float(np.dot(ea / np.linalg.norm(ea), np.cross(ja - pa, c)))
    mb = float(np.dot(eb / np.linalg.norm(eb), np.cross(jb - pb, c)))
    return ma / mb


def bus_steering(
    p: BusSteeringParams, max_delta_L: float | None = None, *, n: int = 41
) -> SteeringResult:
    """Steering characteristics of the bus linkage for δ_L in ±``max_delta_L`` (default: lock).

    Returns a :class:`~vehdyn.kinematics.steering.SteeringResult` (``rack`` holds the Pitman-arm
    angle δ_H [rad]); ``ratio`` is the exact overall steering ratio dδ_L / d((δ1 + δ2)/2).
    The sign of δ_L is chosen so that δ_L > 0 steers to the left.  Raises
    :class:`~vehdyn.kinematics.solver.KinematicsError` naming the link and the steering-wheel
    angle where the loop could not be closed (residual > 1e-10 m).
    """
    lim = float(p.lock_angle if max_delta_L is None else max_delta_L)
    dl = np.linspace(-lim, lim, int(n))
    ang, d_ang, res = (np.asarray(v) for v in _sweep(p, jnp.asarray(dl)))
    err = np.where(np.isfinite(res), np.abs(res), np.inf)
    bad = np.nonzero(err.max(axis=1) > CLOSURE_TOL)[0]
    if bad.size:
        i = int(bad[0])
        j = int(np.argmax(err[i]))
        raise KinematicsError(
            f"bus steering: loop closure failed at steering-wheel angle "
            f"{np.degrees(dl[i]):.4g} deg: constraint {BUS_CONSTRAINTS[j]!r} residual "
            f"{err[i, j]:.3g} m (beyond the linkage's reach or a dead centre?)"
        )
    i0 = int(np.argmin(np.abs(dl)))
    dmean = 0.5 * (d_ang[:, 4] + d_ang[:, 5])
    sign = float(np.sign(dmean[i0]))
    # δ_L > 0 steers left: reflect the grid if the box turns the other way
    if sign < 0:
        ang, dmean, dl_h = ang[::-1], -dmean[::-1], dl[::-1]
    else:
        dl_h = dl
    delta_h = dl_h / float(p.box_ratio)
    return _finish(
        dl,
        delta_h,
        ang[:, 4],
        ang[:, 5],
        1.0 / np.abs(dmean),
        float(p.track),
        float(p.wheelbase),
    )
