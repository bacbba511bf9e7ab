"""Suspension springs of the vehicle: force and potential for each spring kind, per corner.

The vehicle's springs carry the static load in the design position (the preload computed from
the statics, :func:`vehdyn.models.vehicle.dynamics.static_spring_forces`):

* :class:`~vehdyn.elements.ProgressiveSpring` (steel spring): ``F = F_s + F_0 + f(u)`` with the
  static preload ``F_s``, the spring's own extra preload ``F_0`` and Eq. (5.32) above it;
* :class:`~vehdyn.elements.AirSpring` (level control): the valve sets the air mass for the
  static load, ``F = A(u) (P(u) - p_a)`` with ``P(0) - p_a = F_s / A_e`` -- its stiffness rises
  with the load (section 6.2).

The dispatch is on the (static) spring type; both axles have the same kind
(:class:`~vehdyn.models.vehicle.params.VehicleData` checks it).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.elements import AirSpring, ProgressiveSpring

__all__ = ["progressive_potential", "spring_force", "spring_potential", "spring_rate"]


def spring_force(spring: Any, u: Any, F_s: Any) -> Any:
    """Spring force (4,) [N] at the compressions ``u`` with the static loads ``F_s``."""
    if isinstance(spring, AirSpring):
        return type(spring).force(spring, u, F_s=F_s)
    return F_s + type(spring).force(spring, u)


def spring_rate(spring: Any, u: Any, F_s: Any) -> Any:
    """Tangent stiffness ``dF/du`` [N/m] (air spring: at the levelled air mass)."""
    if isinstance(spring, AirSpring):
        return type(spring).rate(spring, u, F_s=F_s)
    return type(spring).rate(spring, u)


def spring_potential(spring: Any, u: Any, F_s: Any) -> Any:
    """Work ``int_0^u F du`` [J] of the spring from the design position."""
    if isinstance(spring, AirSpring):
        return type(spring).potential(spring, u, F_s=F_s)
    if not isinstance(spring, ProgressiveSpring):
        raise TypeError(f"vehicle spring of type {type(spring).__name__}: no potential")
    return (F_s + spring.F_0) * u + progressive_potential(u, spring)


def progressive_potential(u: Any, sp: ProgressiveSpring) -> Any:
    """Potential of Eq. (5.32) above the preload: ``int_0^u progressive_force``."""
    c = sp.F_R / sp.x_R
    a = sp.p5 / sp.x_R
    au = jnp.abs(u)
    safe_a = jnp.where(a > 1e-9, a, 1.0)
    exact = c * (1.0 - sp.p5) * (-au / safe_a - jnp.log1p(-safe_a * au) / safe_a**2)
    return jnp.where(a > 1e-9, exact, 0.5 * c * u * u)
