"""Dampers: linear, digressive (Eq. (5.31)), smoothed dry friction, elastically mounted damper.

Sign convention (``docs/elements.md``): ``v = du/dt`` [m/s] is the compression rate
(``v > 0`` jounce / compression, "Druck"; ``v < 0`` rebound, "Zug"), ``F > 0`` pushes the ends
apart, so a damper force has the sign of ``v``.
"""

from __future__ import annotations

from typing import Any, ClassVar

import jax.numpy as jnp

from vehdyn.core.params import param, parameters
from vehdyn.elements.base import ForceElement

__all__ = [
    "DigressiveDamper",
    "DryFriction",
    "LinearDamper",
    "MountedDamper",
    "digressive_force",
]


@parameters
class LinearDamper(ForceElement):
    """Linear damper ``F = d v``."""

    d: float = param("N s/m", "damping constant", gt=0)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        return self.d * jnp.asarray(v)


def digressive_force(v: Any, p1: Any, p2: Any, p3: Any, p4: Any) -> Any:
    """Digressive damper law of Eq. (5.31) [N].

    ``F = p1 v / (1 + p2 v)`` for ``v >= 0`` (compression) and ``F = p3 v / (1 - p4 v)`` for
    ``v < 0`` (rebound).  Both branches pass through ``F = 0`` at ``v = 0``; the slope jumps from
    ``p3`` to ``p1`` there when ``p1 != p3``.  Written with ``|v|`` so that no branch divides by a
    vanishing denominator (``p2, p4 >= 0``).
    """
    v = jnp.asarray(v)
    a = jnp.abs(v)
    comp = p1 * v / (1.0 + p2 * a)
    reb = p3 * v / (1.0 + p4 * a)
    return jnp.where(v >= 0.0, comp, reb)


@parameters
class DigressiveDamper(ForceElement):
    """Digressive damper of the notes, Eq. (5.31), with compression ``p1, p2`` and rebound
    ``p3, p4`` (linear damper ``d``: ``p1 = p3 = d``, ``p2 = p4 = 0``)."""

    p1: float = param("N s/m", "compression damping at v = 0", ge=0)
    p2: float = param("s/m", "compression digression", ge=0)
    p3: float = param("N s/m", "rebound damping at v = 0", ge=0)
    p4: float = param("s/m", "rebound digression", ge=0)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        return digressive_force(v, self.p1, self.p2, self.p3, self.p4)


@parameters
class DryFriction(ForceElement):
    """Dry (Coulomb) friction ``F = F_c sign(v)``, smoothed as ``F_c tanh(v / v_eps)``.

    The smoothing keeps the law differentiable (gradients through simulations) at the price of a
    small creep: below ``|v| ~ v_eps`` the element acts as a viscous damper ``F_c / v_eps``.  It
    cannot hold a static force at ``v = 0`` (no stick phase).
    """

    F_c: float = param("N", "friction force", ge=0)
    v_eps: float = param("m/s", "regularising speed", gt=0)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        return self.F_c * jnp.tanh(jnp.asarray(v) / self.v_eps)


@parameters
class MountedDamper(ForceElement):
    """Linear damper ``d`` in series with an elastic mount ``c_M`` (Maxwell element).

    Internal state ``s = (u_D,)``: deflection [m] of the damper itself; the mount deflects by
    ``u - u_D``.  Force ``F = c_M (u - u_D)``, and the damper carries the same force:
    ``d du_D/dt = c_M (u - u_D)``.  For ``c_M -> inf`` it becomes the plain damper ``d v``; at
    high frequencies the mount makes it a spring ``c_M``.
    """

    N_STATES: ClassVar[int] = 1

    d: float = param("N s/m", "damping constant", gt=0)
    c_M: float = param("N/m", "mount stiffness", gt=0)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        return self.c_M * (jnp.asarray(u) - jnp.asarray(s)[..., 0])

    def state_rate(self, u: Any, v: Any, s: Any) -> Any:
        u_d = jnp.asarray(s)[..., 0]
        return jnp.stack([self.c_M * (jnp.asarray(u) - u_d) / self.d], axis=-1)
