"""The linear single-track model (section 4.3) built from the data of the full 3-D vehicle.

:func:`single_track_of` condenses a :class:`~vehdyn.models.vehicle.VehicleData` into a
:class:`~vehdyn.models.single_track.LinearSingleTrackParams`:

* mass: sprung mass plus the four unsprung masses; centre of gravity of the whole vehicle on the
  x axis (the unsprung masses sit at the axles), hence ``a1``, ``a2`` from the whole CG;
* yaw inertia: the sprung ``Theta_zz`` about its CG moved to the whole CG (Steiner), plus the
  unsprung bodies (their own ``Theta_u[z]`` and ``m_u (x^2 + y^2)``);
* cornering stiffness per axle: two tires, TMeasy's initial slope ``dF0y`` at the static wheel
  load (load interpolation of section 2.3; :func:`vehdyn.tire.params.characteristics_at`);
* with ``trail=True`` the pneumatic trail of the tires at small slip, ``n = (n/L)_0 L`` at the
  static load (``L`` the contact length, Eq. (2.47)), shortens the front and lengthens the rear
  lever, ``a1 -> a1 - n_1``, ``a2 -> a2 + n_2``, as the notes do after Eq. (4.131);
* with ``rolling_resistance=True`` the yaw moment of the rolling resistance in a turn: the load
  transfer ``sum (t/2) dF_z = m h a_y`` (``h`` the CG height of the whole vehicle) makes the
  loaded outer wheels roll harder, ``M_z = -f_r m h a_y = -f_r h (F_y1 + F_y2)`` -- linear in the
  side forces, so it is the same shift of the levers, ``a1 -> a1 - f_r1 h``,
  ``a2 -> a2 + f_r2 h`` (exact for equal ``f_r`` on both axles).  A neutral car (equal axle
  loads and tires, as the LFDM sedan) is sensitive to both shifts: they lower its yaw-rate gain
  by 9 % and 3.7 % (measured against the full vehicle: 0.4 % off with both, 3.3 % without the
  rolling resistance).

What the single-track model still leaves out: roll and the load transfer (second order in
``a_y``: the degressive tire), the bore torques, the tread dynamics and the steering lag.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vehdyn import tire
from vehdyn.models.single_track import LinearSingleTrackParams

__all__ = ["single_track_of", "vehicle_mass_properties"]


def vehicle_mass_properties(data: Any) -> dict[str, float]:
    """Whole-vehicle mass ``m`` [kg], yaw inertia ``Theta`` [kg m^2], ``a1``, ``a2`` [m] (CG of
    the whole vehicle to the axles) and its CG height ``h`` [m] (unsprung CGs at the loaded
    wheel radius)."""
    from vehdyn.models.vehicle.corner import half_track

    c = data.chassis
    m_s = float(c.m)
    m_uf, m_ur = float(data.front.m_u), float(data.rear.m_u)
    m = m_s + 2 * m_uf + 2 * m_ur
    x_cg = (2 * m_uf * float(c.a1) - 2 * m_ur * float(c.a2)) / m  # whole CG ahead of the sprung
    a1, a2 = float(c.a1) - x_cg, float(c.a2) + x_cg
    tf, tr = float(half_track(data.front.kin)), float(half_track(data.rear.kin))
    theta = float(np.asarray(c.Theta)[2, 2]) + m_s * x_cg**2
    theta += 2 * m_uf * (a1**2 + tf**2) + 2 * float(np.asarray(data.front.Theta_u)[2])
    theta += 2 * m_ur * (a2**2 + tr**2) + 2 * float(np.asarray(data.rear.Theta_u)[2])
    r_f, r_r = (
        float(ax.tire.r0 - tire.static_deflection(fz, ax.tire))
        for ax, fz in ((data.front, _axle_load(data, 0)), (data.rear, _axle_load(data, 2)))
    )
    h = (m_s * float(c.h_cg) + 2 * m_uf * r_f + 2 * m_ur * r_r) / m
    return {"m": m, "Theta": theta, "a1": a1, "a2": a2, "h": h}


def _axle_load(data: Any, k: int) -> float:
    from vehdyn.models.vehicle.corner import static_wheel_loads

    fz = np.asarray(static_wheel_loads(data))
    return float(0.5 * (fz[k] + fz[k + 1]))


def _axle(ax: Any, F_z: float) -> tuple[float, float]:
    """Cornering stiffness of one tire [N/rad] and its pneumatic trail [m] at the load ``F_z``."""
    from vehdyn.tire.params import characteristics_at

    p = ax.tire
    ch = characteristics_at(F_z, p)
    dz = tire.static_deflection(F_z, p)
    L = tire.contact_length(dz, p.r0)
    return float(ch.dF0y), float(ch.nL0 * L)


def single_track_of(
    data: Any,
    *,
    v: float,
    trail: bool = True,
    rolling_resistance: bool = True,
    a_x: float = 0.0,
) -> LinearSingleTrackParams:
    """Linear single-track parameters of the vehicle ``data`` at speed ``v`` [m/s] (module
    docstring).

    ``a_x`` [m/s^2]: a steady longitudinal acceleration, whose pitch load transfer
    ``m a_x h / (a1 + a2)`` (Eqs. (3.5), (3.6)) moves load from the
    front to the rear tires before their cornering stiffnesses are taken.
    """
    mp = vehicle_mass_properties(data)
    dF = mp["m"] * float(a_x) * mp["h"] / (mp["a1"] + mp["a2"]) / 2.0  # per tire
    c1, n1 = _axle(data.front, _axle_load(data, 0) - dF)
    c2, n2 = _axle(data.rear, _axle_load(data, 2) + dF)
    a1, a2 = mp["a1"], mp["a2"]
    if trail:
        a1, a2 = a1 - n1, a2 + n2
    if rolling_resistance:
        h = mp["h"]
        a1, a2 = a1 - float(data.front.tire.f_r) * h, a2 + float(data.rear.tire.f_r) * h
    return LinearSingleTrackParams(
        m=mp["m"], Theta=mp["Theta"], a1=a1, a2=a2, c_S1=2 * c1, c_S2=2 * c2, v=v
    )
