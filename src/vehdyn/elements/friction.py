"""Stick-slip friction: a stiff spring with a friction limit (elasto-plastic contact).

Used for brakes (calliper on the wheel: the wheel is held at standstill and slides above the
friction limit), clutches, and damper seal friction.  Unlike :class:`~vehdyn.elements.DryFriction`
(``F_c tanh(v / v_eps)``, which creeps at any static load) this law has a true stick phase.

Law
---
Internal state ``z`` [m or rad]: deflection of the contact ("bristle", pad and calliper
compliance).  ``f = c z`` is the spring force, ``F_max >= 0`` the friction limit (a parameter of
:class:`StickSlipFriction`, or an input -- the brake's clamp torque -- of the functional forms).

* Spring force, saturated: ``F_s = sat(f; F_max)``; ``sat`` is linear (``F_s = f``) for
  ``|f| <= (1 - w) F_max``, a quadratic blend ``f - sign(f) (|f| - (1 - w) F_max)^2 / (4 w F_max)``
  up to ``|f| = (1 + w) F_max`` and ``sign(f) F_max`` beyond: continuous with a continuous
  slope, exactly linear where it holds a load (so a held load does not creep), never above
  ``F_max``.
* Deflection rate: ``dz/dt = v - e / (c tau)`` with the excess force
  ``e = sign(f) max(|f| - (1 + w) F_max, 0)``: inside the friction limit the contact moves with
  the body (``dz/dt = v``, stick; no creep at all -- the rate is exactly ``v``); beyond it the
  deflection relaxes back with the time constant ``tau`` (slip).  The relaxation rate ``1/tau``
  does not depend on the sliding speed (a Dahl/LuGre law relaxes with ``|v| / z_max``, which is
  stiff for a brake at speed: ``z_max`` ~ 0.01 rad, ``|v|`` ~ 100 rad/s), so RK4 is stable for
  ``dt < 2.78 tau``; the stick oscillation ``sqrt(c / J)`` of the inertia ``J`` it holds sets the
  other step limit (``dt sqrt(c / J) < ~2``).
* Damping of the stick oscillation: ``F_d = r tanh(d v / F_max)`` with the room to the limit
  ``r = F_max sqrt(1 + w^2) - sqrt(F_s^2 + w^2 F_max^2)`` (a smooth ``F_max - |F_s|``, never
  larger): a damper ``d (r / F_max)`` at small speeds, bounded so that ``|F_s + F_d| <= F_max``,
  zero once the spring force has reached the limit (no viscous drag while sliding).
* Friction force ``F = F_s + F_d``.

Sign convention (as the dampers, ``docs/elements.md``): ``v`` [m/s or rad/s] is the sliding
speed of the body relative to the friction partner, ``F`` acts against it: the body receives
``-F``, the partner ``+F``.  ``F`` has the sign of ``v`` while sliding, so ``F v >= 0``.

Energy: with the stored energy ``E(z) = int_0^z F_s dz'`` (``c z^2 / 2`` in the linear range)
and a constant ``F_max``, ``F v - dE/dt = F_d v + F_s e / (c tau) >= 0``: the element never
creates energy (both terms are non-negative).  A falling ``F_max`` (releasing brake) only lowers
``E``.  Cost of the regularisation: while sliding, ``z`` runs ahead of the limit by ``v tau``;
after an instantaneous reversal of ``v`` the force keeps its old sign for about ``tau`` (a real
contact reverses within the bristle deflection).

All functions are pure JAX, broadcast over arrays, and differentiable (``C^1`` in ``z`` and
``v``, Lipschitz in ``F_max``; ``F_max = 0`` is allowed: no force, the deflection relaxes).
"""

from __future__ import annotations

from typing import Any, ClassVar

import jax.numpy as jnp

from vehdyn.core.params import param, parameters
from vehdyn.elements.base import ForceElement

__all__ = [
    "FrictionContact",
    "StickSlipFriction",
    "friction_energy",
    "friction_force",
    "friction_rate",
    "saturated_spring_force",
]

_TINY = 1e-12  # guards the divisions by F_max (the law is 0 at F_max = 0)


def saturated_spring_force(f: Any, F_max: Any, w: Any) -> Any:
    """``sat(f; F_max)`` [N or N m]: linear below ``(1 - w) F_max``, quadratic blend to
    ``F_max`` at ``(1 + w) F_max``, constant beyond (``C^1``, odd in ``f``)."""
    f = jnp.asarray(f)
    F = jnp.maximum(jnp.asarray(F_max), 0.0)
    a = jnp.abs(f)
    lo = (1.0 - w) * F
    hi = (1.0 + w) * F
    den = jnp.maximum(4.0 * w * F, _TINY)
    blend = a - (a - lo) ** 2 / den
    mag = jnp.where(a <= lo, a, jnp.where(a < hi, blend, F))
    return jnp.sign(f) * mag


def friction_force(z: Any, v: Any, F_max: Any, c: Any, d: Any, w: Any) -> Any:
    """Friction force ``F = F_s + F_d`` [N or N m] against the sliding speed ``v`` (module
    docstring): ``z`` deflection [m or rad], ``F_max`` limit, ``c`` stiffness, ``d`` damping of the
    stick oscillation, ``w`` blend width (fraction of ``F_max``)."""
    F = jnp.maximum(jnp.asarray(F_max), 0.0)
    Fs = saturated_spring_force(c * jnp.asarray(z), F, w)
    Fsafe = jnp.maximum(F, _TINY)
    # room left to the limit, F - |F_s| with a smooth |.| (width w F); still <= F - |F_s|
    q = Fs**2 + (w * F) ** 2
    pos = q > 0.0  # q = 0 only at F = 0 with an unloaded contact: keep the derivatives finite
    room = F * jnp.sqrt(1.0 + w**2) - jnp.where(pos, jnp.sqrt(jnp.where(pos, q, 1.0)), 0.0)
    Fd = room * jnp.tanh(d * jnp.asarray(v) / Fsafe)
    return Fs + Fd


def friction_rate(z: Any, v: Any, F_max: Any, c: Any, w: Any, tau: Any) -> Any:
    """``dz/dt`` [m/s or rad/s]: ``v`` inside the limit (stick), relaxation of the excess
    spring force with the time constant ``tau`` beyond ``(1 + w) F_max`` (slip)."""
    F = jnp.maximum(jnp.asarray(F_max), 0.0)
    f = c * jnp.asarray(z)
    excess = jnp.sign(f) * jnp.maximum(jnp.abs(f) - (1.0 + w) * F, 0.0)
    return jnp.asarray(v) - excess / (c * tau)


def friction_energy(z: Any, F_max: Any, c: Any, w: Any) -> Any:
    """Stored energy ``E = int_0^z sat(c z'; F_max) dz'`` [J] of the deflected contact (closed
    form of the three ranges of :func:`saturated_spring_force`)."""
    F = jnp.maximum(jnp.asarray(F_max), 0.0)
    a = jnp.abs(c * jnp.asarray(z))
    lo = (1.0 - w) * F
    hi = (1.0 + w) * F
    den = jnp.maximum(4.0 * w * F, _TINY)
    lin = 0.5 * jnp.minimum(a, lo) ** 2
    ab = jnp.clip(a, lo, hi)
    blend = 0.5 * (ab**2 - lo**2) - (ab - lo) ** 3 / (3.0 * den)
    sat = F * jnp.maximum(a - hi, 0.0)
    return (lin + blend + sat) / c


@parameters
class FrictionContact:
    """Stick-slip contact whose friction limit is an input (a brake's clamp torque, a clutch's
    capacity); see the module docstring for the law and the step limits."""

    c: float = param("N/m", "contact stiffness (N m/rad for a rotational contact)", gt=0)
    d: float = param("N s/m", "damping of the stick oscillation (N m s/rad rotational)", ge=0)
    w: float = param("-", "blend width of the saturation, fraction of the limit", gt=0, lt=1)
    tau: float = param("s", "relaxation time of the deflection while sliding", gt=0)

    N_STATES: ClassVar[int] = 1

    def force(self, z: Any, v: Any, F_max: Any) -> Any:
        """Friction force [N or N m] (:func:`friction_force`)."""
        return friction_force(z, v, F_max, self.c, self.d, self.w)

    def rate(self, z: Any, v: Any, F_max: Any) -> Any:
        """``dz/dt`` (:func:`friction_rate`)."""
        return friction_rate(z, v, F_max, self.c, self.w, self.tau)

    def energy(self, z: Any, F_max: Any) -> Any:
        """Stored energy [J] (:func:`friction_energy`)."""
        return friction_energy(z, F_max, self.c, self.w)


@parameters
class StickSlipFriction(ForceElement):
    """Stick-slip friction element with a fixed limit ``F_c`` (damper seal, bushing friction).

    Internal state ``s = (z,)`` (deflection); ``force(u, v, s)`` ignores the element's own
    deflection ``u`` (friction depends on the relative speed ``v = du/dt`` and the state only).
    """

    N_STATES: ClassVar[int] = 1

    F_c: float = param("N", "friction limit (breakaway and sliding force)", ge=0)
    c: float = param("N/m", "contact stiffness", gt=0)
    d: float = param("N s/m", "damping of the stick oscillation", ge=0)
    w: float = param("-", "blend width of the saturation, fraction of F_c", gt=0, lt=1)
    tau: float = param("s", "relaxation time of the deflection while sliding", gt=0)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        z = jnp.asarray(s)[..., 0]
        return friction_force(z, v, self.F_c, self.c, self.d, self.w)

    def state_rate(self, u: Any, v: Any, s: Any) -> Any:
        z = jnp.asarray(s)[..., 0]
        return jnp.stack([friction_rate(z, v, self.F_c, self.c, self.w, self.tau)], axis=-1)
