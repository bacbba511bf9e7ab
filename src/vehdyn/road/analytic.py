"""Analytic roads: inclined plane, sine waves, single obstacles and friction patches.

Every road here is a ``@parameters`` pytree with pure-JAX ``height``/``normal``/``friction``
(notes section 1.1.5: the road acts on the vehicle through its irregularities and its
coefficient of friction).  Normals follow from the height gradient,
``e_n = (-z_x, -z_y, 1)/sqrt(1 + z_x² + z_y²)`` (the limit of the three-point track plane of
Eqs. (2.21)-(2.23) for a vanishing contact patch); the tire model may average them over its
contact patch with Eq. (2.23).

Obstacles are profiles ``z(x)`` that do not depend on ``y`` (except the pothole, which has a
width).  They are also :class:`~vehdyn.road.base.Track` objects with ``s = x`` (the track along
``y = 0``), for quarter-car models, Eqs. (5.3), (5.4).

Edges: ``edge`` [m] is the length over which a sharp edge is rounded by a half-sine transition
(C1 profile); ``edge = 0`` gives the sharp (discontinuous) obstacle, whose slope is zero almost
everywhere -- a tire model must then smooth it itself (Eq. (2.23)).  Friction patches blend
their µ over ``edge`` in the same way.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import ParamsBase, at, param, parameters
from vehdyn.road.base import RoadSurface, Track

__all__ = [
    "Bump",
    "Cleat",
    "InclinedPlane",
    "MuFunction",
    "MuSplit",
    "MuZone",
    "Pothole",
    "Ramp",
    "SineRoad",
    "Step",
    "smooth_ramp",
    "smooth_step",
]


def _shape(x: Any, y: Any) -> tuple[int, ...]:
    return jnp.broadcast_shapes(jnp.shape(x), jnp.shape(y))


def smooth_step(u: Any, edge: Any) -> Any:
    """Unit step at ``u = 0`` rounded over ``[-edge/2, edge/2]`` by ``(1 + sin(π u/edge))/2``.

    ``edge = 0`` gives the sharp step (``1`` for ``u >= 0``).  The rounded step is C1 and its
    derivative is finite everywhere, so gradients stay finite (no division by a zero edge).
    """
    u = jnp.asarray(u, float)
    e = jnp.asarray(edge, float)
    sharp = e <= 0.0
    e_safe = jnp.where(sharp, 1.0, e)
    arg = jnp.clip(u / e_safe, -0.5, 0.5)
    smooth = 0.5 * (1.0 + jnp.sin(jnp.pi * arg))
    return jnp.where(sharp, jnp.where(u >= 0.0, 1.0, 0.0), smooth)


def smooth_ramp(u: Any, edge: Any) -> Any:
    """Integral of :func:`smooth_step`: ``max(u, 0)`` with its corner rounded over ``edge``."""
    u = jnp.asarray(u, float)
    e = jnp.asarray(edge, float)
    sharp = e <= 0.0
    e_safe = jnp.where(sharp, 1.0, e)
    arg = jnp.clip(u / e_safe, -0.5, 0.5)
    inner = 0.5 * (u + 0.5 * e_safe) - e_safe / (2.0 * jnp.pi) * jnp.cos(jnp.pi * arg)
    rounded = jnp.where(u <= -0.5 * e_safe, 0.0, jnp.where(u >= 0.5 * e_safe, u, inner))
    return jnp.where(sharp, jnp.maximum(u, 0.0), rounded)


def _box(u: Any, length: Any, edge: Any) -> Any:
    """1 on ``[0, length]``, 0 outside, edges rounded over ``edge``."""
    return smooth_step(u, edge) - smooth_step(u - length, edge)


class _ProfileRoad(RoadSurface, Track, ParamsBase):
    """A surface whose height is a profile ``p(x)``; also a Track with ``s = x``."""

    mu: Any

    def profile(self, x: Any) -> Any:  # pragma: no cover - interface
        raise NotImplementedError

    def height(self, x: Any, y: Any) -> Any:
        x = jnp.asarray(x, float)
        return jnp.broadcast_to(self.profile(x), _shape(x, y))

    def z(self, s: Any) -> Any:
        return self.profile(jnp.asarray(s, float))

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, _shape(x, y))


@parameters
class InclinedPlane(RoadSurface, Track):
    """Plane ``z = z0 + grade·x + cross_slope·y`` (grade = tan of the slope angle, section 3.1.2).

    Its normal is ``(-grade, -cross_slope, 1)/sqrt(1 + grade² + cross_slope²)`` everywhere.
    As a Track, ``s = x`` along ``y = 0``.
    """

    z0: float = param("m", "height at x = y = 0")
    grade: float = param("-", "longitudinal slope dz/dx (0.1 = 10 % uphill in +x)")
    cross_slope: float = param("-", "cross slope dz/dy (positive: rises to the left)")
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def height(self, x: Any, y: Any) -> Any:
        return (
            self.z0 + self.grade * jnp.asarray(x, float) + self.cross_slope * jnp.asarray(y, float)
        )

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        shape = _shape(x, y)
        return jnp.broadcast_to(self.grade, shape), jnp.broadcast_to(self.cross_slope, shape)

    def z(self, s: Any) -> Any:
        return self.z0 + self.grade * jnp.asarray(s, float)

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, _shape(x, y))


@parameters
class SineRoad(RoadSurface, Track):
    """Sine wave ``z = A sin(2π (x cos ψ + y sin ψ)/λ + φ)`` travelling in direction ψ.

    ``heading = 0`` gives waves across the road (crests along y), the usual harmonic excitation
    of a quarter car: as a Track (``s = x`` along ``y = 0``) ``z_R(s) = A sin(2π s cos ψ/λ + φ)``.
    """

    amplitude: float = param("m", "amplitude A")
    wavelength: float = param("m", "wave length λ", gt=0)
    heading: float = param("rad", "direction ψ of the wave vector from the x axis")
    phase: float = param("rad", "phase φ at x = y = 0")
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def _arg(self, x: Any, y: Any) -> Any:
        k = 2.0 * jnp.pi / self.wavelength
        return k * (jnp.cos(self.heading) * x + jnp.sin(self.heading) * y) + self.phase

    def height(self, x: Any, y: Any) -> Any:
        x, y = jnp.asarray(x, float), jnp.asarray(y, float)
        return self.amplitude * jnp.sin(self._arg(x, y))

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        k = 2.0 * jnp.pi / self.wavelength
        c = self.amplitude * k * jnp.cos(self._arg(x, y))
        return c * jnp.cos(self.heading), c * jnp.sin(self.heading)

    def z(self, s: Any) -> Any:
        return self.height(s, 0.0)

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, _shape(x, y))


@parameters
class Bump(_ProfileRoad):
    """Cosine bump ``z = h/2 (1 - cos(2π (x - x0)/L))`` on ``[x0, x0 + L]`` (C1, no edges)."""

    x0: float = param("m", "start of the bump")
    length: float = param("m", "bump length L", gt=0)
    bump_height: float = param("m", "height h (negative: a dip)")
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def profile(self, x: Any) -> Any:
        u = (x - self.x0) / self.length
        inside = (u >= 0.0) & (u <= 1.0)
        return jnp.where(inside, 0.5 * self.bump_height * (1.0 - jnp.cos(2.0 * jnp.pi * u)), 0.0)


@parameters
class Step(_ProfileRoad):
    """Step of height ``h`` at ``x0`` (up for ``h > 0``), rounded over ``edge``."""

    x0: float = param("m", "position of the step (centre of the rounding)")
    step_height: float = param("m", "step height h")
    edge: float = param("m", "length of the rounded edge (0: sharp)", ge=0)
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def profile(self, x: Any) -> Any:
        return self.step_height * smooth_step(x - self.x0, self.edge)


@parameters
class Ramp(_ProfileRoad):
    """Linear ramp from 0 at ``x0`` to ``h`` at ``x0 + L``, then level; corners rounded."""

    x0: float = param("m", "start of the ramp")
    length: float = param("m", "ramp length L", gt=0)
    ramp_height: float = param("m", "height h reached at x0 + L")
    edge: float = param("m", "length of the rounded corners (0: sharp), <= L", ge=0)
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def _validate(self) -> None:
        length = np.asarray(self.length)
        self._require(
            "edge", np.asarray(self.edge) <= length, lambda i: f"<= length = {at(length, i):g} m"
        )

    def profile(self, x: Any) -> Any:
        u = x - self.x0
        r = smooth_ramp(u, self.edge) - smooth_ramp(u - self.length, self.edge)
        return self.ramp_height / self.length * r


@parameters
class Cleat(_ProfileRoad):
    """Rectangular cleat (bar across the road) of height ``h`` on ``[x0, x0 + L]``."""

    x0: float = param("m", "start of the cleat")
    length: float = param("m", "cleat length L along x", gt=0)
    cleat_height: float = param("m", "cleat height h", gt=0)
    edge: float = param("m", "length of the rounded edges (0: sharp), <= L", ge=0)
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def _validate(self) -> None:
        length = np.asarray(self.length)
        self._require(
            "edge", np.asarray(self.edge) <= length, lambda i: f"<= length = {at(length, i):g} m"
        )

    def profile(self, x: Any) -> Any:
        return self.cleat_height * _box(x - self.x0, self.length, self.edge)


@parameters
class Pothole(RoadSurface, Track, ParamsBase):
    """Rectangular pothole of depth ``d`` on ``[x0, x0+L] × [y_c - W/2, y_c + W/2]``.

    ``z = -d · box_x · box_y`` with edges rounded over ``edge``.  As a Track, ``s = x`` along
    ``y = 0``.
    """

    x0: float = param("m", "start of the pothole")
    length: float = param("m", "length L along x", gt=0)
    y_center: float = param("m", "lateral centre y_c")
    width: float = param("m", "width W", gt=0)
    depth: float = param("m", "depth d (positive: below the road)", gt=0)
    edge: float = param("m", "length of the rounded edges (0: sharp)", ge=0)
    mu: float = param("-", "friction coefficient relative to the tire's reference", gt=0)

    def _validate(self) -> None:
        self._require(
            "edge",
            np.asarray(self.edge) <= np.minimum(self.length, self.width),
            "<= min(length, width)",
        )

    def height(self, x: Any, y: Any) -> Any:
        x, y = jnp.asarray(x, float), jnp.asarray(y, float)
        bx = _box(x - self.x0, self.length, self.edge)
        by = _box(y - (self.y_center - 0.5 * self.width), self.width, self.edge)
        return -self.depth * bx * by

    def z(self, s: Any) -> Any:
        return self.height(s, 0.0)

    def friction(self, x: Any, y: Any) -> Any:
        return jnp.broadcast_to(self.mu, _shape(x, y))


# ------------------------------------------------------------------------------ friction patches
class _FrictionPatch(RoadSurface, ParamsBase):
    """Height and normal from ``base``; friction from the patch."""

    base: Any

    def height(self, x: Any, y: Any) -> Any:
        return self.base.height(x, y)

    def gradient(self, x: Any, y: Any) -> tuple[Any, Any]:
        return self.base.gradient(x, y)

    def normal(self, x: Any, y: Any) -> Any:
        return self.base.normal(x, y)


@parameters
class MuSplit(_FrictionPatch):
    """µ-split: ``mu_left`` for ``y > y_split``, ``mu_right`` below, blended over ``edge``."""

    base: Any = param("", "road providing the height (a RoadSurface)")
    y_split: float = param("m", "lateral position of the split line")
    mu_left: float = param(
        "-", "friction on the left (y > y_split), relative to the tire's reference", gt=0
    )
    mu_right: float = param(
        "-", "friction on the right (y < y_split), relative to the tire's reference", gt=0
    )
    edge: float = param("m", "width of the transition (0: sharp)", ge=0)

    def friction(self, x: Any, y: Any) -> Any:
        y = jnp.broadcast_to(jnp.asarray(y, float), _shape(x, y))
        lam = smooth_step(y - self.y_split, self.edge)
        return self.mu_right + lam * (self.mu_left - self.mu_right)


@parameters
class MuZone(_FrictionPatch):
    """Rectangular zone ``[x_min, x_max] × [y_min, y_max]`` of friction ``mu_zone`` on ``base``.

    Outside the zone the base road's friction applies; the boundary is blended over ``edge``
    (e.g. an ice patch or a wet strip).
    """

    base: Any = param("", "road providing height and the friction outside the zone")
    x_min: float = param("m", "zone start along x")
    x_max: float = param("m", "zone end along x")
    y_min: float = param("m", "zone right border")
    y_max: float = param("m", "zone left border")
    mu_zone: float = param("-", "friction inside the zone, relative to the tire's reference", gt=0)
    edge: float = param("m", "width of the transition (0: sharp)", ge=0)

    def _validate(self) -> None:
        x_min, y_min = np.asarray(self.x_min), np.asarray(self.y_min)
        self._require(
            "x_max", np.asarray(self.x_max) > x_min, lambda i: f"> x_min = {at(x_min, i):g} m"
        )
        self._require(
            "y_max", np.asarray(self.y_max) > y_min, lambda i: f"> y_min = {at(y_min, i):g} m"
        )

    def friction(self, x: Any, y: Any) -> Any:
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        inside = _box(x - self.x_min, self.x_max - self.x_min, self.edge) * _box(
            y - self.y_min, self.y_max - self.y_min, self.edge
        )
        mu0 = self.base.friction(x, y)
        return mu0 + inside * (self.mu_zone - mu0)


@parameters
class MuFunction(_FrictionPatch):
    """Friction given by a pure JAX function ``mu_fn(x, y) -> µ`` on top of ``base``.

    ``mu_fn`` is static (part of the pytree structure): define it once at module level; it
    must return positive values.
    """

    base: Any = param("", "road providing the height (a RoadSurface)")
    mu_fn: Callable[[Any, Any], Any] = param("", "µ(x, y) as a pure JAX function", static=True)

    def friction(self, x: Any, y: Any) -> Any:
        x, y = jnp.broadcast_arrays(jnp.asarray(x, float), jnp.asarray(y, float))
        return self.mu_fn(x, y)
