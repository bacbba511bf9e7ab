"""The model contract.

A :class:`Model` bundles pure functions and named signals:

``rhs(t, x, u, p) -> dx``
    time derivative of the state vector; ``t`` [s] scalar, ``x`` shape ``(n_x,)``, ``u`` shape
    ``(n_u,)``, ``p`` a parameter pytree of type ``params_type``.
``outputs(t, x, u, p) -> Mapping[str, scalar]``
    derived quantities, one entry per name in ``output_layout``.

Both must be JAX-traceable (no Python branching on values, no side effects), so that they can be
jitted, vmapped and differentiated.  State, input and output names are unique across the three
layouts so that results can be addressed by name alone.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import SimulationError, VehdynError
from vehdyn.core.params import is_parameters
from vehdyn.core.signals import SignalLayout

__all__ = ["Model"]

RHS = Callable[[Any, Any, Any, Any], Any]
OutputFn = Callable[[Any, Any, Any, Any], Mapping[str, Any]]


@dataclasses.dataclass(frozen=True, eq=False)
class Model:
    """A dynamical system ``dx/dt = rhs(t, x, u, p)`` with named signals.

    Models are compared and hashed by identity; they are used as static arguments of compiled
    simulations, so create each model once (module level) and reuse it.
    """

    name: str
    states: SignalLayout
    inputs: SignalLayout
    output_layout: SignalLayout
    params_type: type
    rhs: RHS
    output_fn: OutputFn | None = None
    description: str = ""
    result_check: Callable[[Any, Any], None] | None = None
    """Optional post-run check ``(params, result) -> None`` that raises a one-line
    :class:`~vehdyn.SimulationError` naming what left the model's valid range (e.g. a wheel
    travel outside the kinematics tables); :func:`vehdyn.simulate` calls it for single runs with
    ``strict=True``, before the failure check."""
    prepare: Callable[[Any], Any] | None = None
    """Optional derived-parameter hook ``p -> Prepared`` (:mod:`vehdyn.core.prepare`): the
    simulators evaluate it once per run and variant, before the step loop, and pass its result
    to ``rhs``/``outputs`` in place of ``p``."""

    def __post_init__(self) -> None:
        if not is_parameters(self.params_type):
            raise VehdynError(
                f"Model {self.name!r}: params_type {self.params_type!r} is not a @parameters class"
            )
        seen: dict[str, str] = {}
        for kind, layout in (
            ("state", self.states),
            ("input", self.inputs),
            ("output", self.output_layout),
        ):
            for n in layout.names:
                if n in seen:
                    raise VehdynError(
                        f"Model {self.name!r}: name {n!r} used as {seen[n]} and as {kind}"
                    )
                seen[n] = kind
        if len(self.output_layout) and self.output_fn is None:
            raise VehdynError(f"Model {self.name!r}: output names given but no output_fn")

    @property
    def n_states(self) -> int:
        return len(self.states)

    def evaluate_outputs(self, t: Any, x: Any, u: Any, p: Any) -> Any:
        """Output vector in ``output_layout`` order (empty if the model has no outputs)."""
        if self.output_fn is None:
            return jnp.zeros((0,))
        values = self.output_fn(t, x, u, p)
        return self.output_layout.pack(values)

    def check_params(self, p: Any) -> None:
        if not isinstance(p, self.params_type):
            raise SimulationError(
                f"model {self.name!r}: params of type {type(p).__name__}, "
                f"expected {self.params_type.__name__}"
            )

    def state_vector(self, x0: Any) -> Any:
        """Initial state from a mapping of names or an array of shape ``(..., n_x)``."""
        if isinstance(x0, Mapping):
            return self.states.pack(x0)
        arr = jnp.asarray(x0, dtype=jnp.float64)
        if arr.ndim == 0 or arr.shape[-1] != self.n_states:
            raise SimulationError(
                f"model {self.name!r}: x0 has shape {arr.shape}, expected (..., {self.n_states}) "
                f"for states {', '.join(self.states.names)}"
            )
        self.check_finite_x0(np.asarray(arr))
        return arr

    def check_finite_x0(self, x0v: Any) -> None:
        """One-line :class:`SimulationError` naming the first non-finite entry of ``x0v``
        ``(..., n_x)`` (and its variant index for a batch)."""
        x0v = np.asarray(x0v)
        bad = ~np.isfinite(x0v)
        if not bad.any():
            return
        idx = np.argwhere(bad)[0]
        names = self.states.flat_names
        col = int(idx[-1])
        name = names[col] if col < len(names) else str(col)
        where = f" (variant {tuple(int(i) for i in idx[:-1])})" if idx.size > 1 else ""
        raise SimulationError(
            f"model {self.name!r}: x0.{name} = {x0v[tuple(idx)]}{where}: expected a finite number"
        )
