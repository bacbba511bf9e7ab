"""Road-side helpers of the contact geometry (notes 2.2.2-2.2.3): track points and track plane.

The tire model decides where its contact points are; the road answers where the track is:

* :func:`track_point` -- Eq. (2.13): the track point below (or above) an estimated point
  ``P*``, ``r_0P0 = (x*, y*, z(x*, y*))``;
* :func:`track_plane_normal` -- Eqs. (2.22), (2.23): the unit normal of the plane through three
  track points ``L``, ``R``, ``F`` (left, right, front of the wheel centre),
  ``e_n = r_RF × r_RL / |r_RF × r_RL|``; it averages the road over the contact patch and so
  smooths steps and ramps (2.2.3).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.road.base import RoadSurface

__all__ = ["track_plane_normal", "track_point"]


def track_point(road: RoadSurface, p_est: Any) -> Any:
    """Track point ``(x*, y*, z(x*, y*))`` of estimated points ``p_est`` ``(..., 3)``, Eq. (2.13)."""
    p = jnp.asarray(p_est, float)
    return jnp.stack([p[..., 0], p[..., 1], road.height(p[..., 0], p[..., 1])], axis=-1)


def track_plane_normal(road: RoadSurface, p_left: Any, p_right: Any, p_front: Any) -> Any:
    """Unit normal ``(..., 3)`` of the track plane through the track points of L, R, F.

    ``p_left``, ``p_right``, ``p_front`` ``(..., 3)`` are the estimated points of Eq. (2.21);
    only their ``x``, ``y`` matter (Eq. (2.13)).  With L to the left of R and F ahead, the
    normal of Eq. (2.23) points upwards.
    """
    r_l = track_point(road, p_left)
    r_r = track_point(road, p_right)
    r_f = track_point(road, p_front)
    n = jnp.cross(r_f - r_r, r_l - r_r)  # Eq. (2.22), (2.23)
    return n / jnp.linalg.norm(n, axis=-1, keepdims=True)
