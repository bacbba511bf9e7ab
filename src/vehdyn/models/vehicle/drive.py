"""The driven axles of a vehicle preset: per-wheel drive torques from an axle-torque demand.

The vehicle block takes a drive torque per wheel (``M_drive`` (4,), VEHICLE_IO); which axles a
preset drives is the documented field ``VehicleData.xi_drive`` (front-axle share of the drive
torque: 1 front-wheel drive, 0 rear-wheel drive, between a fixed four-wheel-drive split, the
``xi`` of :class:`vehdyn.powertrain` drivelines).  :func:`drive_torques` is the simple built-in
driveline of issue 13 item 7 (open differentials: equal torques left and right), so the vehicle
runs before a powertrain is connected; a powertrain block replaces it.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.models.vehicle.params import VehicleData

__all__ = ["drive_torques", "driven_axle"]


def drive_torques(data: VehicleData, M_total: Any) -> Any:
    """Per-wheel drive torques (4,) [N m] (``fl, fr, rl, rr``) for the total ``M_total`` [N m].

    ``xi M / 2`` on each front wheel and ``(1 - xi) M / 2`` on each rear wheel (open
    differentials); ``M_total`` may carry leading batch/time axes.
    """
    M = jnp.asarray(M_total, dtype=float)[..., None]
    xi = jnp.asarray(data.xi_drive, dtype=float)
    share = jnp.stack([xi, xi, 1.0 - xi, 1.0 - xi]) / 2.0
    return M * share


def driven_axle(data: VehicleData) -> str:
    """``"front"``, ``"rear"`` or ``"all"`` (a split drive) from ``xi_drive``."""
    xi = float(data.xi_drive)
    return "front" if xi == 1.0 else "rear" if xi == 0.0 else "all"
