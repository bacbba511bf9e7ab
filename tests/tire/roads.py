"""Small analytic road surfaces for the tire tests (the road package has its own)."""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.params import param, parameters
from vehdyn.road.base import RoadSurface


@parameters
class InclinedPlane(RoadSurface):
    """Plane ``z = z0 + tan_x x + tan_y y`` with uniform friction."""

    z0: float = param("m", "height at the origin")
    tan_x: float = param("-", "slope along x")
    tan_y: float = param("-", "slope along y")
    mu: float = param("-", "relative friction", gt=0)

    def height(self, x: Any, y: Any) -> Any:
        return self.z0 + self.tan_x * x + self.tan_y * y

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))


@parameters
class Step(RoadSurface):
    """A step of height ``h`` at ``x = x0`` (a discontinuity the three-point plane averages)."""

    x0: float = param("m", "position of the step")
    h: float = param("m", "step height")

    def height(self, x: Any, y: Any) -> Any:
        return jnp.where(x >= self.x0, self.h, 0.0) + 0.0 * y

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.ones(jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y)))
