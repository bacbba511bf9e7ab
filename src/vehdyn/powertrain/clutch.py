"""Dry friction clutch between the engine and the gearbox input (stick-slip, launch).

The clutch is a :class:`~vehdyn.elements.FrictionContact` (elasto-plastic stick-slip law) with
the sliding speed ``omega_e - omega_in`` and the torque capacity

``M_cap = M_max (1 - pedal) e phi``

* ``pedal`` in [0, 1], the driver's clutch pedal (1 = pressed, open);
* ``e`` the engagement of the automated launch (``launch = "auto"``, an AMT-type launch
  control): ``e = max(S((omega_e - omega_l0) / (omega_l1 - omega_l0)), S((omega_in - omega_s0) /
  (omega_s1 - omega_s0)))`` with the smoothstep ``S``: the clutch closes as the engine revs up
  (launch) and stays closed while the gearbox input turns fast enough for the engine not to
  stall (above ``omega_s1``); it opens as the car stops (input speed below ``omega_s0``).  ``launch = "pedal"``: ``e = 1`` (the pedal alone);
* ``phi`` the gearbox's torque interruption during a shift (the clutch opens for the shift).

When the capacity exceeds the transmitted torque the clutch sticks (engine and input turn
together, elastically, with the contact stiffness ``contact.c``); above it, it slips with the
torque ``M_cap`` against the slip.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import at, check_choice, param, parameters
from vehdyn.elements.friction import FrictionContact
from vehdyn.powertrain.converter import Coupling

__all__ = ["LAUNCH_MODES", "ClutchParams", "clutch_capacity", "smoothstep"]

LAUNCH_MODES = ("auto", "pedal")


@parameters
class ClutchParams(Coupling):
    """Friction clutch: capacity, launch engagement and the stick-slip contact."""

    launch: str = param("", "'auto' (automated launch) or 'pedal' (driver only)", static=True)
    M_max: float = param("N m", "torque capacity fully engaged", gt=0)
    omega_l0: float = param("rad/s", "launch: speed where the engagement starts", ge=0)
    omega_l1: float = param("rad/s", "launch: speed of full engagement", gt=0)
    omega_s0: float = param("rad/s", "stall protection: input speed where the clutch is open", ge=0)
    omega_s1: float = param("rad/s", "stall protection: input speed of full engagement", gt=0)
    contact: FrictionContact = param("", "stick-slip law of the friction faces (rotational)")

    def _validate(self) -> None:
        check_choice("ClutchParams.launch", self.launch, LAUNCH_MODES)
        l0, s0 = np.asarray(self.omega_l0), np.asarray(self.omega_s0)
        self._require(
            "omega_l1", np.asarray(self.omega_l1) > l0, lambda i: f"> omega_l0 = {at(l0, i):g}"
        )
        self._require(
            "omega_s1", np.asarray(self.omega_s1) > s0, lambda i: f"> omega_s0 = {at(s0, i):g}"
        )


def smoothstep(x: Any) -> Any:
    """``3 s^2 - 2 s^3`` of ``s = clip(x, 0, 1)``: 0 below 0, 1 above 1, ``C^1``."""
    s = jnp.clip(x, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


def clutch_capacity(omega_e: Any, omega_in: Any, pedal: Any, phi: Any, p: ClutchParams) -> Any:
    """Torque capacity [N m] (module docstring)."""
    e: Any = 1.0
    if p.launch == "auto":
        span = p.omega_l1 - p.omega_l0
        e = jnp.maximum(
            smoothstep((omega_e - p.omega_l0) / span),
            smoothstep((omega_in - p.omega_s0) / (p.omega_s1 - p.omega_s0)),
        )
    return p.M_max * (1.0 - jnp.clip(pedal, 0.0, 1.0)) * e * phi
