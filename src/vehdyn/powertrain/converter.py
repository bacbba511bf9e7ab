"""Hydrodynamic torque converter with lock-up clutch (the alternative to the launch clutch).

A driveline couples the engine to the gearbox input either by the friction clutch
(:class:`~vehdyn.powertrain.clutch.ClutchParams`) or by this converter: the field
``DrivelineParams.coupling`` holds one or the other (:class:`Coupling` is their common base; in
a YAML file ``coupling: {type: TorqueConverterParams, ...}``).

Steady-state converter characteristics (the usual quasi-static model of CarMaker's and the
MATLAB Vehicle Dynamics Blockset's torque converter, e.g. Kiencke & Nielsen, *Automotive
Control Systems*, section 6.3): with the pump (impeller) speed ``omega_p`` (= engine speed) and
the turbine speed ``omega_t`` (= gearbox input speed), the speed ratio ``nu = omega_t /
omega_p`` sets

* the **capacity factor** ``K(nu)`` [rad/s / sqrt(N m)]: the pump absorbs ``M_p = (omega_p /
  K)^2``.  (Data sheets give ``K`` in rpm / sqrt(N m): multiply by ``pi / 30``; in rpm /
  sqrt(lbf ft) multiply by ``pi / 30 / sqrt(1.3558)``.)  The table is interpolated as the
  capacity coefficient ``c = 1 / K^2`` (linear in ``nu``), with ``c = 0`` appended at ``nu = 1``:
  a fluid coupling transmits nothing without slip, and the torque is continuous through
  ``nu = 1`` (a table of ``K`` itself would have to reach infinity there);
* the **torque ratio** ``TR(nu) = M_t / M_p`` (stall torque ratio ``TR(0)`` about 2; 1 from the
  *coupling point* ``nu_c`` on, where the stator's free-wheel releases and the converter works
  as a fluid coupling).  Efficiency ``eta = TR nu``.

**Reverse flow** (coasting: the turbine overruns the pump, ``omega_t > omega_p``): the turbine
drives the pump; the roles swap: ``nu_r = omega_p / omega_t``, ``M_p = -(omega_t / K_r(nu_r))^2``
and ``M_t = M_p`` (stator free-wheeling, torque ratio 1), with its own capacity table
``K_r`` (usually smaller than ``K``: more torque at the same speed).  The engine is then
driven (engine braking through the converter).

**Lock-up clutch** (a :class:`~vehdyn.elements.FrictionContact` in parallel to the fluid
path, sliding speed ``omega_p - omega_t``; the driveline's clutch-contact state holds its
deflection) with the capacity ``M_lockup s((omega_t - omega_lu0) / (omega_lu1 -
omega_lu0)) clip(g - (gear_lu - 1), 0, 1) phi``: it closes above a turbine speed in the gears
from ``gear_lu`` on and opens during a shift (``phi``, the gearbox's torque factor).
``M_lockup = 0``: no lock-up clutch.

During a shift the converter keeps transmitting (the gearbox's clutches hand the torque over;
the ratio change is absorbed by the converter's slip); the transmission control cuts the
engine torque by ``shift_cut`` (fraction) times ``1 - phi``.

Signs: positive torques drive (``M_p`` loads the engine, ``M_t`` drives the gearbox input).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import VehdynError
from vehdyn.core.params import ParamsBase, at, param, parameters
from vehdyn.elements.friction import FrictionContact
from vehdyn.powertrain.tables import check_table, interp1

__all__ = [
    "Coupling",
    "TorqueConverterParams",
    "converter_torques",
    "coupling_point",
    "lockup_capacity",
    "stall_speed",
]

_W_MIN = 1e-3  # rad/s: guards the speed-ratio divisions (the torques vanish there anyway)


class Coupling(ParamsBase):
    """Base class of the engine-gearbox couplings: friction clutch or torque converter."""


def _smoothstep(x: Any) -> Any:
    s = jnp.clip(x, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


@parameters
class TorqueConverterParams(Coupling):
    """Converter characteristics, reverse flow, lock-up clutch (module docstring)."""

    nu: Any = param("-", "speed-ratio breakpoints omega_t / omega_p, from 0, below 1", ge=0, lt=1)
    # plausible: a car's converter absorbs ~200 N m at ~2000 rpm (K ~ 15); trucks ~5, small ~60
    K: Any = param(
        "rad/s/(N m)^0.5", "capacity factor at nu (M_p = (omega_p / K)^2)", gt=0,
        plausible=(1.0, 300.0),
    )  # fmt: skip
    TR: Any = param("-", "torque ratio M_t / M_p at nu", gt=0)
    nu_r: Any = param(
        "-", "reverse flow: breakpoints of omega_p / omega_t, from 0, below 1", ge=0, lt=1
    )
    K_r: Any = param(
        "rad/s/(N m)^0.5", "reverse flow: capacity factor at nu_r", gt=0, plausible=(1.0, 300.0)
    )
    M_lockup: float = param("N m", "lock-up clutch capacity (0: none)", ge=0)
    gear_lu: float = param("-", "lowest gear with the lock-up clutch closed", ge=1)
    omega_lu0: float = param("rad/s", "turbine speed where the lock-up starts to close", ge=0)
    omega_lu1: float = param("rad/s", "turbine speed of the fully closed lock-up", gt=0)
    shift_cut: float = param("-", "engine torque cut during a shift (fraction)", ge=0, le=1)
    contact: FrictionContact = param("", "stick-slip law of the lock-up clutch")

    def _validate(self) -> None:
        check_table(self, "nu", ("K", "TR"), min_len=2)
        check_table(self, "nu_r", ("K_r",), min_len=1)
        for name in ("nu", "nu_r"):
            if float(np.asarray(getattr(self, name))[0]) != 0.0:
                self._fail(name, "a first breakpoint 0 (stall)", np.asarray(getattr(self, name))[0])
        tr = np.asarray(self.TR)
        if tr[-1] > 1.0 + 1e-12:
            self._fail("TR", "1 at the last breakpoint (past the coupling point)", tr[-1])
        if np.any(np.diff(tr) > 1e-12):
            k = int(np.argmax(np.diff(tr) > 1e-12))
            self._fail("TR", f"non-increasing with nu (entry {k + 1})", tr[k + 1])
        lo = np.asarray(self.omega_lu0)
        self._require(
            "omega_lu1", np.asarray(self.omega_lu1) > lo, lambda i: f"> omega_lu0 = {at(lo, i):g}"
        )


def _capacity(nu: Any, xp: Any, K: Any) -> Any:
    """``1 / K(nu)^2`` [N m / (rad/s)^2], linear in ``nu``, 0 at ``nu = 1``."""
    xp = jnp.concatenate([jnp.asarray(xp, float), jnp.ones(1)])
    c = jnp.concatenate([1.0 / jnp.asarray(K, float) ** 2, jnp.zeros(1)])
    return interp1(nu, xp, c)


def converter_torques(omega_p: Any, omega_t: Any, p: TorqueConverterParams) -> tuple[Any, Any]:
    """Pump and turbine torques ``(M_p, M_t)`` [N m] of the fluid path (module docstring).

    ``omega_p`` [rad/s] pump (engine) speed, ``omega_t`` [rad/s] turbine speed.  A turbine
    turning backwards counts as stall (``nu = 0``)."""
    omega_p = jnp.asarray(omega_p, float)
    omega_t = jnp.asarray(omega_t, float)
    fwd = omega_p >= omega_t
    wp = jnp.maximum(omega_p, _W_MIN)
    wt = jnp.maximum(omega_t, _W_MIN)
    nu = jnp.clip(omega_t / wp, 0.0, 1.0)
    nu_r = jnp.clip(omega_p / wt, 0.0, 1.0)
    M_fwd = _capacity(nu, p.nu, p.K) * jnp.maximum(omega_p, 0.0) ** 2
    TR = interp1(nu, p.nu, p.TR)
    M_rev = -_capacity(nu_r, p.nu_r, p.K_r) * jnp.maximum(omega_t, 0.0) ** 2
    M_p = jnp.where(fwd, M_fwd, M_rev)
    M_t = jnp.where(fwd, TR * M_fwd, M_rev)
    return M_p, M_t


def lockup_capacity(omega_t: Any, g: Any, phi: Any, p: TorqueConverterParams) -> Any:
    """Capacity [N m] of the lock-up clutch (module docstring) at the turbine speed
    ``omega_t`` [rad/s], the continuous gear ``g`` and the shift torque factor ``phi``."""
    ramp = _smoothstep((omega_t - p.omega_lu0) / (p.omega_lu1 - p.omega_lu0))
    in_gear = jnp.clip(g - (p.gear_lu - 1.0), 0.0, 1.0)
    return p.M_lockup * ramp * in_gear * phi


def coupling_point(p: TorqueConverterParams) -> float:
    """Speed ratio [-] where the torque ratio first reaches 1 (the table's linear reading)."""
    nu, tr = np.asarray(p.nu, float), np.asarray(p.TR, float)
    k = int(np.argmax(tr <= 1.0 + 1e-12))
    if k == 0:
        return float(nu[0])
    return float(nu[k - 1] + (1.0 - tr[k - 1]) * (nu[k] - nu[k - 1]) / (tr[k] - tr[k - 1]))


def stall_speed(p: TorqueConverterParams, torque: Any) -> float:
    """Stall speed [rad/s]: the engine speed where the pump at ``nu = 0`` absorbs the engine
    torque, ``torque(omega) = (omega / K(0))^2``; ``torque`` is a function of the engine speed
    [rad/s] (the full-load curve for the stall test), found by bisection on ``[1, 2000]`` rad/s
    (the root of the difference, which falls with the speed past the torque peak)."""
    c0 = 1.0 / float(np.asarray(p.K)[0]) ** 2

    def f(w: float) -> float:
        return float(torque(w)) - c0 * w * w

    lo, hi = 1.0, 2000.0
    if f(lo) <= 0.0 or f(hi) >= 0.0:
        raise VehdynError(
            "stall_speed: the torque curve does not cross the stall parabola in [1, 2000] rad/s"
        )
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0.0 else (lo, mid)
    return 0.5 * (lo + hi)
