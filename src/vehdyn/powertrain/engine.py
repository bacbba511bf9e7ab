"""Combustion engine: full-load and drag maps, throttle law, idle speed control, rev limiter.

Torque at the crankshaft (Eq. numbers: the notes treat the drive torque as an input, section 3.3;
this is the usual quasi-static engine model of CarMaker / the MATLAB Vehicle Dynamics Blockset's
"mapped engine"):

* full-load curve ``T_full(omega)`` and drag (motoring) curve ``T_drag(omega) <= 0``, tables over
  the engine speed ``omega`` [rad/s], clamped outside;
* effective throttle ``a = clip(throttle (1 - reduction) + a_idle, 0, 1)``: the driver's pedal
  reduced by the torque-reduction request of TCS/ESC (``reduction`` in [0, 1]), plus the idle
  controller's throttle ``a_idle`` (a full reduction does not stall the engine);
* throttle law ``"linear"``: ``T = T_drag + a (T_full - T_drag)``; ``"map"``: ``T = T_drag +
  f(a, omega) (T_full - T_drag)`` with a part-load fraction map ``f`` (``part_load[i, j]`` at
  ``part_throttle[i]``, ``speeds[j]``; ``f = 0`` at zero throttle, 1 at full throttle);
  ``"additive"``: ``T = a T_full + T_drag`` (LFDM's ``map(speed) x throttle + losses(speed)``,
  so the drag acts at full load too);
* rev limiter (fuel cut): the fired part ``T - T_drag`` is scaled by
  ``clip((omega_cut - omega) / d_omega_cut, 0, 1)``, so the torque falls to the drag over
  ``d_omega_cut`` below ``omega_cut`` (continuous, no chatter);
* idle speed control: PI controller with state ``q_idle`` (integral of the speed error),
  ``a_idle = clip(k_p (omega_idle - omega) + k_i q_idle, 0, a_idle_max)``; the integral stops
  (anti-windup) while the output saturates in the direction of the error.

Rotating inertia ``J`` (crank, flywheel, clutch housing / converter pump) belongs to the
driveline's engine-speed state (:mod:`vehdyn.powertrain.driveline`).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.params import ParamsBase, at, check_choice, param, parameters
from vehdyn.powertrain.tables import check_table, interp1, interp2

__all__ = [
    "THROTTLE_LAWS",
    "EngineParams",
    "effective_throttle",
    "engine_torque",
    "full_load_power",
    "idle_integral_rate",
    "idle_throttle",
]

THROTTLE_LAWS = ("linear", "map", "additive")


@parameters
class EngineParams(ParamsBase):
    """Engine maps, inertia, idle controller and rev limiter (module docstring)."""

    throttle_law: str = param("", "'linear', 'map' or 'additive' (module docstring)", static=True)
    speeds: Any = param("rad/s", "speed breakpoints of the maps (strictly increasing)")
    T_full: Any = param("N m", "full-load torque at the speeds")
    T_drag: Any = param("N m", "drag (motoring) torque at zero throttle (opposes the rotation)")
    part_throttle: Any = param(
        "-", "throttle breakpoints of the part-load map ('map' law; [0, 1] otherwise)", ge=0, le=1
    )
    part_load: Any = param(
        "-", "part-load fraction f(throttle, speed), rows part_throttle, columns speeds", ge=0, le=1
    )
    J: float = param("kg m^2", "rotating inertia (crank, flywheel, clutch / pump)", gt=0)
    omega_idle: float = param("rad/s", "idle speed set point", gt=0)
    k_p: float = param("s/rad", "idle controller: throttle per speed error", ge=0)
    k_i: float = param("1/rad", "idle controller: throttle per integrated speed error", ge=0)
    a_idle_max: float = param("-", "largest throttle of the idle controller", ge=0, le=1)
    omega_cut: float = param("rad/s", "rev limiter: speed of full fuel cut", gt=0)
    d_omega_cut: float = param(
        "rad/s", "rev limiter: width of the torque ramp below omega_cut", gt=0
    )

    def _validate(self) -> None:
        check_choice("EngineParams.throttle_law", self.throttle_law, THROTTLE_LAWS)
        check_table(self, "speeds", ("T_full", "T_drag"), min_len=2)
        w, Td = np.asarray(self.speeds), np.asarray(self.T_drag)
        if np.any(w * Td > 0):
            k = int(np.argmax(w * Td > 0))
            self._fail("T_drag", f"a drag opposing the rotation (entry {k}, speed {w[k]:g})", Td[k])
        if not np.all(np.asarray(self.T_full) > np.asarray(self.T_drag)):
            self._fail("T_full", "> T_drag at every speed", value=np.min(self.T_full))
        check_table(self, "part_throttle", min_len=1)
        pl = np.asarray(self.part_load)
        n_a, n_w = np.asarray(self.part_throttle).size, np.asarray(self.speeds).size
        if pl.shape != (n_a, n_w):
            self._fail("part_load", f"shape ({n_a}, {n_w}) (part_throttle x speeds)", value=pl.size)
        if self.throttle_law == "map":
            if (
                n_a < 2
                or float(self.part_throttle[0]) != 0.0
                or float(self.part_throttle[-1]) != 1.0
            ):
                self._fail("part_throttle", "breakpoints from 0 to 1 for the 'map' law")
            if np.any(np.diff(pl, axis=0) < 0):
                self._fail("part_load", "non-decreasing with throttle in every column")
        idle = np.asarray(self.omega_idle)
        self._require(
            "omega_cut",
            np.asarray(self.omega_cut) > idle,
            lambda i: f"> omega_idle = {at(idle, i):g}",
        )


def idle_throttle(omega: Any, q_idle: Any, p: EngineParams) -> Any:
    """Throttle [-] of the idle PI controller at the engine speed ``omega`` [rad/s]."""
    return jnp.clip(p.k_p * (p.omega_idle - omega) + p.k_i * q_idle, 0.0, p.a_idle_max)


def idle_integral_rate(omega: Any, q_idle: Any, p: EngineParams) -> Any:
    """``dq_idle/dt`` [rad/s]: the speed error, stopped while the controller output saturates in
    the error's direction (anti-windup) and decaying to zero when the error is negative
    (engine above idle: the controller winds down instead of integrating a large negative)."""
    e = p.omega_idle - omega
    raw = p.k_p * e + p.k_i * q_idle
    sat_hi = (raw >= p.a_idle_max) & (e > 0)
    sat_lo = (raw <= 0.0) & (e < 0)
    return jnp.where(sat_hi | sat_lo, 0.0, e)


def effective_throttle(throttle: Any, a_idle: Any, reduction: Any) -> Any:
    """Throttle acting on the fuel [-]: the pedal reduced by the TCS/ESC request ``reduction``
    (clipped to [0, 1]), plus the idle controller, clipped to [0, 1]."""
    return jnp.clip(throttle * (1.0 - jnp.clip(reduction, 0.0, 1.0)) + a_idle, 0.0, 1.0)


def engine_torque(omega: Any, a: Any, p: EngineParams) -> Any:
    """Crankshaft torque [N m] at the speed ``omega`` [rad/s] and effective throttle ``a`` [-]
    (module docstring: throttle law and rev limiter)."""
    Tf = interp1(omega, p.speeds, p.T_full)
    Td = interp1(omega, p.speeds, p.T_drag)
    if p.throttle_law == "map":
        f = interp2(a, omega, p.part_throttle, p.speeds, p.part_load)
        fired = f * (Tf - Td)
    elif p.throttle_law == "additive":
        fired = a * Tf
    else:
        fired = a * (Tf - Td)
    cut = jnp.clip((p.omega_cut - omega) / p.d_omega_cut, 0.0, 1.0)
    return Td + cut * fired


def full_load_power(p: EngineParams) -> tuple[float, float]:
    """Largest full-load power [W] on the map breakpoints and its speed [rad/s] (a check of a
    preset against the maker's rating)."""
    w = np.asarray(p.speeds)
    P = w * np.asarray(engine_torque(w, 1.0, p))
    k = int(np.argmax(P))
    return float(P[k]), float(w[k])
