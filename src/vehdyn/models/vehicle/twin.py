"""Twin tires on the rear axle (coach of section 6.2): an inner and an outer tire per wheel.

The twin tires of a corner sit on one hub (one wheel carrier, one spin ``Omega``, one brake);
their centre planes lie ``twin_spacing / 2`` outboard and inboard of the hub centre plane, along
the carrier's rotation axis ``e_yR``: with the hub half track ``y_hub`` the notes' track
widths of the outer and inner tires are ``s_h^o = 2 y_hub + spacing`` and
``s_h^i = 2 y_hub - spacing`` (coach: 2.152 and 1.492 m, ``y_hub = 0.911``, spacing 0.33 m).  Each
tire has its own contact point on the road, its own TMeasy evaluation (wheel load, slips --
the two tires of a pair roll at different longitudinal speeds in a turn --, dynamic tread
deflection states) and its own forces and torques; their sum, reduced to the hub centre, acts
on the wheel carrier and, about the axle, on the common spin.

State: the outer tires of the twin corners use the vehicle's ``tire_defl`` rows; the inner
tires have the extra state ``twin_defl`` (2, 2) (labels ``rl, rr`` and ``x, y``), which only
the twin-tire layout of the vehicle block holds (:func:`vehdyn.models.vehicle.vehicle_model_for`).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.errors import SimulationError
from vehdyn.models.vehicle.params import VehicleData, per_corner

__all__ = ["TWIN_CORNERS", "check_layout", "has_twins", "inner_offset", "outer_offset", "shift"]

TWIN_CORNERS = ("rl", "rr")
"""Corners that can carry twin tires (the rear axle)."""


def has_twins(data: VehicleData) -> bool:
    """True if the rear axle has twin tires (static: ``AxleParams.tires`` is pytree metadata)."""
    return int(data.rear.tires) == 2


def check_layout(data: VehicleData, layout_has_twins: bool) -> None:
    """Refuse a vehicle whose tires do not match the block's state layout (at trace time)."""
    if has_twins(data) != layout_has_twins:
        want = "with" if has_twins(data) else "without"
        raise SimulationError(
            f"vehicle data with rear.tires = {int(data.rear.tires)} needs the vehicle block {want} "
            "twin-tire states: build it with vehdyn.models.vehicle.vehicle_model_for(data) "
            "(or vehicle_block(attach, twin_rear=" + str(has_twins(data)) + "))"
        )


def outer_offset(data: VehicleData) -> Any:
    """Outboard offset (4,) [m] of the tire that the ``tire_defl`` rows describe.

    ``twin_spacing / 2`` on twin corners (the outer tire), 0 on single-tire corners.
    """
    sp = per_corner(data.front.twin_spacing, data.rear.twin_spacing)
    return 0.5 * sp


def inner_offset(data: VehicleData) -> Any:
    """Outboard offset (2,) [m] of the inner tires of the twin corners (negative: inboard)."""
    return -0.5 * jnp.stack([data.rear.twin_spacing, data.rear.twin_spacing])


def shift(r_M: Any, v_M: Any, E: Any, w: Any, offset: Any, side: Any) -> tuple[Any, Any]:
    """Tire-centre position and velocity (earth axes) ``offset`` outboard of the hub centre.

    ``r_T = r_M + side offset e_yR``, ``v_T = v_M + w x (r_T - r_M)`` (a point of the carrier;
    ``w`` the carrier's angular velocity without the spin, which does not move the centre);
    ``E`` (..., 3, 3) carrier axes in earth axes (columns), ``side`` +1 left, -1 right (the
    carriers' ``e_yR`` point to the vehicle's left on both sides).
    """
    d = (side * offset)[..., None] * E[..., :, 1]
    return r_M + d, v_M + jnp.cross(w, d)
