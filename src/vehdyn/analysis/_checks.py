"""Argument checks shared by the closed-form analysis functions.

The analysis functions take plain numbers or arrays (not ``@parameters`` sets), so they check their
arguments here: a one-line :class:`~vehdyn.ParameterError` naming the function, the argument, its
value, its unit and what was expected.  Traced values (inside ``jax.jit``/``grad``/``vmap``) are
not checked, as for parameter sets.
"""

from __future__ import annotations

from typing import Any

import jax
import numpy as np

from vehdyn.core.errors import ParameterError

__all__ = ["check"]

_TESTS = {
    "gt": (np.greater, ">"),
    "ge": (np.greater_equal, ">="),
    "lt": (np.less, "<"),
    "le": (np.less_equal, "<="),
    "ne": (np.not_equal, "!="),
}


def _traced(value: Any) -> bool:
    return any(isinstance(leaf, jax.core.Tracer) for leaf in jax.tree_util.tree_leaves(value))


def _fmt(arr: np.ndarray) -> str:
    if arr.ndim == 0:
        return f"{float(arr):.6g}"
    return f"array{arr.shape}"


def check(func: str, name: str, value: Any, unit: str, **bounds: float) -> None:
    """Raise ``ParameterError("func: name = value [unit]: expected > 0")`` on a violated bound.

    ``bounds`` are ``gt``, ``ge``, ``lt``, ``le``, ``ne`` (element-wise); NaN is always rejected.
    """
    if _traced(value):
        return
    arr = np.asarray(value, dtype=float)
    if np.any(np.isnan(arr)):
        raise ParameterError(f"{func}: {name} = nan [{unit}]: expected a number")
    for key, bound in bounds.items():
        test, text = _TESTS[key]
        bad = ~test(arr, bound)
        if np.any(bad):
            shown = arr if arr.ndim == 0 else arr[bad].ravel()[0]
            raise ParameterError(
                f"{func}: {name} = {_fmt(np.asarray(shown))} [{unit}]: expected {text} {bound:g}"
            )
