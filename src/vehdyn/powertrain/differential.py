"""Differentials: open, locked, viscous, plate (torque-sensing clutch pack) and torque-bias.

A differential splits its input torque ``T`` between two outputs ``a`` and ``b`` (left / right
wheel of an axle; front / rear axle for the centre differential) and may add a locking torque
``M`` that acts against the outputs' speed difference ``dw = w_a - w_b``:
``T_a = s T - M``, ``T_b = (1 - s) T + M`` (``s = 1/2`` for an axle differential, the front
share ``xi`` for the centre).  ``M`` has the sign of ``dw`` (it always dissipates,
``-M dw <= 0``) and never changes the total ``T_a + T_b = T``.

``kind``:

* ``"open"``: ``M = 0``;
* ``"viscous"``: ``M = c_v dw`` (viscous coupling);
* ``"plate"``: clutch-pack limited slip, the stick-slip contact with the capacity
  ``T_pre + kappa |T|`` (preload and torque-sensing ramp; torque-bias ratio
  ``(1 + 2 kappa s') / (1 - 2 kappa s')``, about ``(1 + kappa) / (1 - kappa)`` for an axle);
  it holds the outputs together below the capacity (internal state: the contact deflection);
* ``"locked"``: the same contact with the capacity ``T_pre`` only (set it far above any wheel
  torque: a locked differential, elastic with the contact stiffness);
* ``"bias"``: torque-bias (Torsen-like, and LFDM's limited-slip rule): the slower output gets
  ``b / (1 + b)`` of ``T`` with the bias ``b = 1 + (tbr - 1) ramp(|dw|)``, ``ramp`` linear from 0
  at ``dw0`` to 1 at ``dw1`` (LFDM: tbr = 2, 0.25 .. 0.5 rad/s), i.e.
  ``M = |T| (b - 1) / (2 (b + 1)) sign(dw)`` (for an axle; the centre scales it by ``2 s(1-s)``
  around its split).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import ParamsBase, at, check_choice, param, parameters
from vehdyn.elements.friction import FrictionContact

__all__ = ["DIFF_KINDS", "DiffParams", "lock_rate", "lock_torque"]

DIFF_KINDS = ("open", "viscous", "plate", "locked", "bias")


@parameters
class DiffParams(ParamsBase):
    """One differential (module docstring); fields a kind does not use are ignored by it."""

    kind: str = param("", "'open', 'viscous', 'plate', 'locked' or 'bias'", static=True)
    c_v: float = param("N m s/rad", "viscous coupling coefficient ('viscous')", ge=0)
    T_pre: float = param("N m", "preload / locked capacity ('plate', 'locked')", ge=0)
    kappa: float = param("-", "torque-sensing factor of the clutch pack ('plate')", ge=0, lt=1)
    tbr: float = param("-", "torque-bias ratio ('bias')", ge=1)
    dw0: float = param("rad/s", "speed difference where the bias starts ('bias')", ge=0)
    dw1: float = param("rad/s", "speed difference of the full bias ('bias')", gt=0)
    contact: FrictionContact = param("", "stick-slip law of the clutch pack ('plate', 'locked')")

    def _validate(self) -> None:
        check_choice("DiffParams.kind", self.kind, DIFF_KINDS)
        dw0 = np.asarray(self.dw0)
        self._require("dw1", np.asarray(self.dw1) > dw0, lambda i: f"> dw0 = {at(dw0, i):g}")


def lock_torque(z: Any, dw: Any, T: Any, share: Any, p: DiffParams) -> Any:
    """Locking torque ``M`` [N m] (module docstring) from the contact deflection ``z`` [rad]
    (plate / locked), the speed difference ``dw`` [rad/s], the input torque ``T`` [N m] and the
    split ``share`` (1/2 for an axle)."""
    if p.kind == "open":
        return jnp.zeros_like(jnp.asarray(dw, dtype=float))
    if p.kind == "viscous":
        return p.c_v * dw
    if p.kind == "bias":
        ramp = jnp.clip((jnp.abs(dw) - p.dw0) / (p.dw1 - p.dw0), 0.0, 1.0)
        b = 1.0 + (p.tbr - 1.0) * ramp
        return (
            4.0 * share * (1.0 - share) * jnp.abs(T) * (b - 1.0) / (2.0 * (b + 1.0)) * jnp.sign(dw)
        )
    cap = p.T_pre + (p.kappa * jnp.abs(T) if p.kind == "plate" else 0.0)
    return p.contact.force(z, dw, cap)


def lock_rate(z: Any, dw: Any, T: Any, p: DiffParams) -> Any:
    """``dz/dt`` [rad/s] of the clutch-pack deflection (zero rate for the stateless kinds)."""
    if p.kind in ("plate", "locked"):
        cap = p.T_pre + (p.kappa * jnp.abs(T) if p.kind == "plate" else 0.0)
        return p.contact.rate(z, dw, cap)
    return jnp.zeros_like(jnp.asarray(z, dtype=float))
