"""Random single-obstacle track of the notes, section 5.3.2 (Fig. 5.4).

"Each track consists of a number of single obstacles, which lengths and heights are distributed
randomly"; tracks 2 and 3 are track 1 scaled by 3 and 5.  The notes do not give the
distributions, so vehdyn fixes them (documented in ``docs/vertical.md``):

* obstacles follow one another along ``s`` with flat gaps between them, gap lengths uniform in
  ``[gap_min, gap_max]``, obstacle lengths uniform in ``[L_min, L_max]``;
* every obstacle is a raised cosine ``z = h/2 (1 - cos(2 pi (s - s_i) / L_i))`` with height
  ``h`` uniform in ``[-h_max, h_max]`` (bumps and potholes), so that ``z`` and ``dz/ds`` are
  continuous (the quarter car needs ``dz_R/dt``, Eq. (5.4));
* the draw is reproducible from ``seed`` (NumPy ``default_rng``).

At most one obstacle is active at any ``s``; it is found by comparing ``s`` with the obstacle
starts, and :meth:`ObstacleTrack.z_and_slope` returns height and slope from one lookup, so the
track stays cheap inside a time integrator.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.road.base import Track

__all__ = ["NOTES_TRACK_SCALES", "ObstacleTrack", "notes_track", "random_obstacle_track"]

NOTES_TRACK_SCALES = {1: 1.0, 2: 3.0, 3: 5.0}
"""Track number of section 5.3.2 -> scale factor relative to track 1."""

# The draw behind vehdyn's track 1 (see docs/vertical.md for how h_max was chosen).
_NOTES_SEED = 2
_NOTES_DRAW = {
    "length": 220.0,
    "L_min": 0.5,
    "L_max": 25.0,
    "gap_min": 1.0,
    "gap_max": 10.0,
    "h_max": 0.035,
}


@parameters
class ObstacleTrack(Track, ParamsBase):
    """Sequence of raised-cosine obstacles (see module docstring); flat (``z = 0``) elsewhere.

    ``s_start`` must be increasing with ``s_start[i] + L[i] <= s_start[i+1]`` (no overlap).
    ``scale`` multiplies all heights (tracks 2 and 3 of the notes: 3 and 5).
    """

    s_start: Any = param("m", "start of each obstacle along the track")
    L: Any = param("m", "length of each obstacle", gt=0)
    h: Any = param("m", "height of each obstacle (negative: pothole)")
    scale: float = param("-", "factor applied to every height", ge=0)

    def _validate(self) -> None:
        s0 = np.atleast_1d(np.asarray(self.s_start))
        L = np.atleast_1d(np.asarray(self.L))
        h = np.atleast_1d(np.asarray(self.h))
        if s0.ndim != 1 or s0.size == 0:
            self._fail("s_start", "a non-empty 1-D array")
        if L.shape != s0.shape:
            self._fail("L", f"an array of shape {s0.shape} like s_start", value=float(L.size))
        if h.shape != s0.shape:
            self._fail("h", f"an array of shape {s0.shape} like s_start", value=float(h.size))
        ends = s0[:-1] + L[:-1]
        bad = np.nonzero(ends > s0[1:] + 1e-12)[0]
        if bad.size:
            i = int(bad[0]) + 1
            self._fail("s_start", f"obstacle {i} to start after obstacle {i - 1} ends", s0[i])

    def _local(self, s: Any) -> tuple[Any, Any, Any, Any]:
        s = jnp.asarray(s, dtype=jnp.float64)
        s0 = jnp.atleast_1d(jnp.asarray(self.s_start))
        # a few dozen obstacles: comparing with all starts is cheaper than a binary search loop
        i = jnp.clip(
            jnp.searchsorted(s0, s, side="right", method="compare_all") - 1, 0, s0.shape[0] - 1
        )
        L = jnp.atleast_1d(jnp.asarray(self.L))[i]
        h = jnp.atleast_1d(jnp.asarray(self.h))[i] * self.scale
        xi = s - s0[i]
        inside = (xi >= 0.0) & (xi <= L)
        return xi, L, h, inside

    def z(self, s: Any) -> Any:
        """Track height ``z_R(s)`` [m]."""
        xi, L, h, inside = self._local(s)
        return jnp.where(inside, 0.5 * h * (1.0 - jnp.cos(2.0 * jnp.pi * xi / L)), 0.0)

    def dz_ds(self, s: Any) -> Any:
        """Slope ``dz_R/ds`` [-] (closed form)."""
        xi, L, h, inside = self._local(s)
        return jnp.where(inside, jnp.pi * h / L * jnp.sin(2.0 * jnp.pi * xi / L), 0.0)

    def z_and_slope(self, s: Any) -> tuple[Any, Any]:
        """``(z_R(s), dz_R/ds)`` with one obstacle lookup (used by time integrators)."""
        xi, L, h, inside = self._local(s)
        arg = 2.0 * jnp.pi * xi / L
        z = jnp.where(inside, 0.5 * h * (1.0 - jnp.cos(arg)), 0.0)
        return z, jnp.where(inside, jnp.pi * h / L * jnp.sin(arg), 0.0)

    def scaled(self, factor: float) -> ObstacleTrack:
        """The same obstacles with all heights multiplied by ``factor``."""
        return self.replace(scale=float(np.asarray(self.scale)) * factor)

    @property
    def length(self) -> float:
        """End of the last obstacle [m]."""
        return float(np.asarray(self.s_start)[-1] + np.asarray(self.L)[-1])


def random_obstacle_track(
    seed: int,
    *,
    length: float,
    L_min: float,
    L_max: float,
    gap_min: float,
    gap_max: float,
    h_max: float,
    s_first: float = 2.0,
) -> ObstacleTrack:
    """Draw a random obstacle track (see module docstring) covering ``[0, length]`` [m].

    The track is flat up to ``s_first`` [m], so that a vehicle starting in equilibrium at
    ``s = 0`` meets the first obstacle after a short run-in.
    """
    from vehdyn.core.errors import ParameterError

    checks = {
        "length": (length, length > s_first),
        "L_min": (L_min, 0 < L_min <= L_max),
        "gap_min": (gap_min, 0 <= gap_min <= gap_max),
        "h_max": (h_max, h_max >= 0),
    }
    expect = {
        "length": f"> s_first = {s_first}",
        "L_min": f"0 < L_min <= L_max = {L_max}",
        "gap_min": f"0 <= gap_min <= gap_max = {gap_max}",
        "h_max": ">= 0",
    }
    for name, (value, ok) in checks.items():
        if not (np.isfinite(value) and ok):
            raise ParameterError(
                f"random_obstacle_track.{name} = {value:g} [m]: expected {expect[name]}"
            )
    rng = np.random.default_rng(seed)
    starts, lengths, heights = [], [], []
    s = float(s_first)
    while s < length:
        L = rng.uniform(L_min, L_max)
        starts.append(s)
        lengths.append(L)
        heights.append(rng.uniform(-h_max, h_max))
        s += L + rng.uniform(gap_min, gap_max)
    return ObstacleTrack(
        s_start=np.array(starts), L=np.array(lengths), h=np.array(heights), scale=1.0
    )


def notes_track(number: int) -> ObstacleTrack:
    """vehdyn's version of track 1, 2 or 3 of section 5.3.2 (2 = 3 x 1, 3 = 5 x 1)."""
    from vehdyn.core.errors import ParameterError

    if number not in NOTES_TRACK_SCALES:
        raise ParameterError(f"notes_track.number = {number!r}: expected 1, 2 or 3")
    base = random_obstacle_track(_NOTES_SEED, **_NOTES_DRAW)
    return base.scaled(NOTES_TRACK_SCALES[number])
