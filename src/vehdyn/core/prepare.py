"""Derived parameters: per-parameter-set work done once per run, before the step loop.

Some right-hand sides need quantities that depend on the parameters alone and are expensive to
trace or to evaluate: the full vehicle's spring preloads from the statics (a ``jax.jacfwd`` of
its kinematics), its design wheel positions (a fixed-point iteration on the tire deflections),
the design geometry of its axle tables.  Computed inside ``rhs`` they are evaluated four times
per RK4 step unless something hoists them, and they are traced every time the right-hand side
is traced.

A model or block may therefore declare ``prepare(p) -> Prepared``: a pure JAX function that
returns the parameters together with their derived quantities.  The simulators evaluate it once
per run (per variant in a batch), inside the traced run and before the loop --
:func:`vehdyn.simulate`, :func:`vehdyn.simulate_batch`, :func:`vehdyn.make_simulator` (so
``jax.grad`` and ``jax.jacfwd`` of a simulation differentiate through it), the adaptive
reference path, the failure refinement, the vehicle's static-equilibrium solver and the FMU
co-simulation engine -- and pass the :class:`Prepared` object to ``rhs``, ``outputs`` and the
events in place of the parameters.

Rules:

* ``rhs(t, x, u, p)`` must still accept the plain parameters (every other caller: tests,
  linearisation, user code) and compute the derived quantities itself there; it reads them with
  :func:`derived` (``derived(p, compute)`` returns the prepared ones or ``compute(p)``).
* A :class:`Prepared` object forwards attribute access to the parameters it wraps, so code
  written for the parameters reads ``p.vehicle``, ``p.road``, ... unchanged.
* A composition (:func:`vehdyn.compose`) prepares each block that declares ``prepare``;
  ``getattr(p, block_name)`` of the prepared composition gives that block's prepared parameters.
* Never store a :class:`Prepared` object and modify its parameters: the derived values would
  be stale.  The simulators always prepare the parameters they are given.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import jax

__all__ = ["Prepared", "derived", "prepare_blocks", "prepare_params"]


@jax.tree_util.register_pytree_node_class
class Prepared:
    """Parameters ``params`` with their derived quantities ``values`` (a pytree) and, for a
    composition, the prepared parameters of its blocks (``blocks``: name -> prepared).

    Attribute access falls through to the block overrides, then to ``params``.
    """

    __slots__ = ("blocks", "params", "values")

    def __init__(self, params: Any, values: Any = None, blocks: Mapping[str, Any] | None = None):
        object.__setattr__(self, "params", params)
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "blocks", dict(blocks or {}))

    def __getattr__(self, name: str) -> Any:
        # only called when the slots do not have ``name``
        if name.startswith("__"):
            raise AttributeError(name)
        blocks = object.__getattribute__(self, "blocks")
        if name in blocks:
            return blocks[name]
        return getattr(object.__getattribute__(self, "params"), name)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Prepared parameters are immutable")

    def __repr__(self) -> str:
        return f"Prepared({self.params!r}, blocks={sorted(self.blocks)})"

    def tree_flatten(self) -> tuple[tuple[Any, ...], tuple[str, ...]]:
        names = tuple(sorted(self.blocks))
        return (self.params, self.values, *(self.blocks[n] for n in names)), names

    @classmethod
    def tree_unflatten(cls, names: tuple[str, ...], children: Any) -> Prepared:
        params, values, *blocks = children
        return cls(params, values, dict(zip(names, blocks, strict=True)))


def derived(p: Any, compute: Callable[[Any], Any]) -> Any:
    """The derived quantities of ``p``: those prepared before the loop, else ``compute(p)``."""
    if isinstance(p, Prepared) and p.values is not None:
        return p.values
    return compute(p)


def prepare_params(model: Any, p: Any) -> Any:
    """``model.prepare(p)`` where the model declares it, else ``p`` (any object with an
    optional ``prepare`` attribute: a :class:`~vehdyn.Model` or a block)."""
    fn = getattr(model, "prepare", None)
    if fn is None or isinstance(p, Prepared):
        return p
    return fn(p)


def prepare_blocks(blocks: Mapping[str, Any]) -> Callable[[Any], Any] | None:
    """The ``prepare`` of a composition of ``blocks`` (None when no block declares one)."""
    names = tuple(b for b, blk in blocks.items() if getattr(blk, "prepare", None) is not None)
    if not names:
        return None

    def prepare(p: Any) -> Prepared:
        return Prepared(p, None, {b: blocks[b].prepare(getattr(p, b)) for b in names})

    return prepare
