"""The road protocol.

A road surface answers, at ground-fixed coordinates ``x``, ``y`` [m] (ISO 8855, z up):

``height(x, y) -> z``
    road height [m];
``normal(x, y) -> e_n``
    outward unit normal, shape ``(..., 3)``; by default from the gradient of ``height`` with
    ``jax.grad``: ``e_n = (-dz/dx, -dz/dy, 1) / |...|`` (notes section 2.2.2);
``friction(x, y) -> mu``
    local friction coefficient [-] relative to the tire's reference friction.

All three are pure JAX and accept arrays (broadcasting ``x`` against ``y``).

A 1-D :class:`Track` (for quarter-car and pitch-plane models) gives the profile ``z_R(s)`` over
the travelled distance ``s`` and its slope, so that ``dz_R/dt = dz_R/ds * v`` (Eqs. (5.3), (5.4)).
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp

from vehdyn.core.params import param, parameters

__all__ = ["FlatRoad", "RoadSurface", "Track", "TrackView"]


class RoadSurface:
    """Base class of 2-D road surfaces (see module docstring)."""

    def height(self, x: Any, y: Any) -> Any:  # pragma: no cover - interface
        raise NotImplementedError

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        """``(dz/dx, dz/dy)`` [-]; default by automatic differentiation of :meth:`height`."""
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        gx = jax.grad(lambda a, b: self.height(a, b), argnums=0)
        gy = jax.grad(lambda a, b: self.height(a, b), argnums=1)
        fx = jnp.vectorize(gx)
        fy = jnp.vectorize(gy)
        return fx(x, y), fy(x, y)

    def normal(self, x: Any, y: Any) -> Any:
        """Unit normal ``(..., 3)`` from the height gradient."""
        zx, zy = self.gradient(x, y)
        n = jnp.stack([-zx, -zy, jnp.ones_like(zx)], axis=-1)
        return n / jnp.linalg.norm(n, axis=-1, keepdims=True)

    def height_and_normal(self, x: Any, y: Any) -> tuple[Any, Any]:
        """Height ``(...)`` and unit normal ``(..., 3)``; sampled roads do both in one lookup."""
        return self.height(x, y), self.normal(x, y)

    def friction(self, x: Any, y: Any) -> Any:  # pragma: no cover - interface
        raise NotImplementedError


class Track:
    """Base class of 1-D road profiles ``z_R(s)`` over travelled distance ``s`` [m]."""

    def z(self, s: Any) -> Any:  # pragma: no cover - interface
        raise NotImplementedError

    def dz_ds(self, s: Any) -> Any:
        """Slope ``dz_R/ds`` [-]; default by automatic differentiation of :meth:`z`."""
        return jnp.vectorize(jax.grad(lambda a: self.z(a)))(jnp.asarray(s, float))

    def z_dot(self, s: Any, v: Any) -> Any:
        """Vertical road velocity seen by a wheel at speed ``v`` [m/s], Eq. (5.4)."""
        return self.dz_ds(s) * v


@parameters
class FlatRoad(RoadSurface):
    """Level road ``z = 0`` with uniform friction."""

    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def height(self, x: Any, y: Any) -> Any:
        return jnp.zeros(jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))

    def normal(self, x: Any, y: Any) -> Any:
        shape = jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y))
        return jnp.broadcast_to(jnp.array([0.0, 0.0, 1.0]), (*shape, 3))

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))


@parameters
class TrackView(Track):
    """The 1-D profile of a surface along the straight line ``y = y0`` (``s = x``)."""

    surface: Any = param("", "road surface (a RoadSurface parameter set)")
    y0: float = param("m", "lateral position of the track")

    def z(self, s: Any) -> Any:
        return self.surface.height(s, self.y0)
