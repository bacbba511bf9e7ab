"""Linearisation of a model about an operating point (exact derivatives by ``jax.jacfwd``).

``dx = A dx + B du``, ``dy = C dx + D du`` with the model's own state, input and output names;
eigenvalues, natural frequencies and damping ratios follow from ``A``.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.model import Model

__all__ = ["LinearSystem", "linearize"]


@dataclasses.dataclass(frozen=True)
class LinearSystem:
    """State-space matrices with the signal names of the model they came from."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of ``A`` [1/s], sorted by real part."""
        ev = np.linalg.eigvals(self.A)
        return ev[np.argsort(ev.real)]

    def modes(self) -> list[tuple[complex, float, float]]:
        """``(eigenvalue, undamped natural frequency [Hz], damping ratio [-])`` per eigenvalue."""
        out = []
        for lam in self.eigenvalues():
            w0 = abs(lam)
            zeta = -lam.real / w0 if w0 > 0 else 1.0
            out.append((complex(lam), w0 / (2 * np.pi), zeta))
        return out


def linearize(model: Model, p: Any, x: Any, u: Any = None, t: float = 0.0) -> LinearSystem:
    """Jacobians of ``rhs`` and ``outputs`` at ``(t, x, u)``.

    ``x``/``u`` may be mappings of names or vectors; ``u`` defaults to no inputs.
    """
    model.check_params(p)
    xv = model.state_vector(x)
    if u is None:
        uv = jnp.zeros((len(model.inputs),))
    elif isinstance(u, dict):
        uv = model.inputs.pack(u)
    else:
        uv = jnp.asarray(u, dtype=jnp.float64)
    f = lambda xx, uu: model.rhs(t, xx, uu, p)  # noqa: E731
    g = lambda xx, uu: model.evaluate_outputs(t, xx, uu, p)  # noqa: E731
    A, B = jax.jacfwd(f, argnums=(0, 1))(xv, uv)
    C, D = jax.jacfwd(g, argnums=(0, 1))(xv, uv)
    n_x, n_u, n_y = len(model.states), len(model.inputs), len(model.output_layout)
    return LinearSystem(
        A=np.asarray(A).reshape(n_x, n_x),
        B=np.asarray(B).reshape(n_x, n_u),
        C=np.asarray(C).reshape(n_y, n_x),
        D=np.asarray(D).reshape(n_y, n_u),
        states=model.states.names,
        inputs=model.inputs.names,
        outputs=model.output_layout.names,
    )
