"""Roll steer of a vehicle's axles from its corner kinematics (notes, section 6.2.2, Fig. 6.6).

When the body rolls by ``phi`` (ISO 8855: + = right side down, the roll in a left turn) on an
axle whose wheels stay on the road, the wheels move relative to the body by the travels
``s_L = -b phi`` and ``s_R = +b phi`` (``b`` the half track of the wheel centres; small roll
angles, no heave).  The kinematics turn each wheel carrier about the vertical by its bump steer
(independent suspensions) or turn the whole axle (solid axles: the guiding links make the axle
yaw when it rolls); the *roll steer* of the axle is the mean change of the two wheels' heading,
``delta = (delta_L + delta_R) / 2`` (+ = towards the left, the steer sense of a left turn).  A
rear axle that steers with the front wheels (``delta > 0`` for ``phi > 0``) adds understeer.

The angles come from the vehicle's own corner geometry (:func:`vehdyn.models.vehicle.corner.
axle_geometry`: a strut or an axle table of :mod:`vehdyn.kinematics.axle_table`), i.e. from the
same kinematics the full vehicle runs on.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.models.vehicle.corner import axle_geometry, half_track
from vehdyn.models.vehicle.params import VehicleData

__all__ = ["roll_steer"]


def _heading(rot: Any) -> Any:
    return jnp.arctan2(rot[..., 1, 0], rot[..., 0, 0])


def roll_steer(data: VehicleData, roll: Any) -> dict[str, np.ndarray]:
    """Roll steer of the front and rear axle at the body roll angles ``roll`` [rad].

    Returns ``roll`` [rad], the wheel travels ``travel_front``/``travel_rear`` ((n, 2) [m],
    left and right) and per axle the steer angles ``front``/``rear`` [rad] (mean of the two
    wheels) and ``front_wheels``/``rear_wheels`` ((n, 2) [rad], left and right), each relative
    to the design position (the rack at its centre).
    """
    phi = jnp.atleast_1d(jnp.asarray(roll, dtype=float))
    out: dict[str, np.ndarray] = {"roll": np.asarray(phi)}
    for name, ax in (("front", data.front), ("rear", data.rear)):
        b = half_track(ax.kin)
        s = jnp.stack([-b * phi, b * phi], axis=-1)

        def steer(si: Any, kin: Any = ax.kin) -> Any:
            return _heading(axle_geometry(kin, si, jnp.zeros(())).rot)

        d0 = steer(jnp.zeros(2))
        d = jax.vmap(steer)(s) - d0
        out[f"travel_{name}"] = np.asarray(s)
        out[f"{name}_wheels"] = np.asarray(d)
        out[name] = np.asarray(jnp.mean(d, axis=-1))
    return out
