"""Common contract of the force elements (sign convention in ``docs/elements.md``).

Every element is a ``@parameters`` set that is also a :class:`ForceElement`:

``force(u, v, s=None) -> F``
    force law [N] of the element's own deflection ``u`` [m] (``u > 0`` compression), rate
    ``v = du/dt`` [m/s] and, for elements with internal dynamics, internal state ``s``;
    ``F > 0`` pushes the two ends apart.
``state_rate(u, v, s) -> ds/dt``
    time derivative of the internal state (elements with ``N_STATES > 0`` only).

The line of action (which points the element connects, its direction) belongs to the model that
uses the element: the model computes ``u`` and ``v`` from its own coordinates and applies ``F``
with opposite signs at the two ends.  All laws are pure JAX and broadcast over arrays.
"""

from __future__ import annotations

from typing import Any, ClassVar

import jax.numpy as jnp

from vehdyn.core.params import ParamsBase

__all__ = ["ForceElement"]


class ForceElement(ParamsBase):
    """Base class of the force laws (see module docstring)."""

    N_STATES: ClassVar[int] = 0
    """Number of internal states (0 for algebraic force laws)."""

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:  # pragma: no cover - interface
        raise NotImplementedError

    def state_rate(self, u: Any, v: Any, s: Any) -> Any:
        """``ds/dt``; algebraic elements have no state (an empty array)."""
        return jnp.zeros((0,))

    def initial_state(self) -> Any:
        """Internal state of the unloaded element at rest (``u = v = 0``)."""
        return jnp.zeros((self.N_STATES,))
