"""Dynamic tire forces from the tire deflection (TMeasy as in VeDynA, notes section 5.5.1).

Section 5.5.1 only names them ("the tire forces are calculated dynamically with respect to the
tire deformation"); the notes print no equations for them (chapter 2 ends with the steady
characteristics, section 2.8).  The law below is the tread-particle picture of Eqs.
(2.40)-(2.46) with the contact patch as one deflected particle and the slip of Eq. (2.51), the
first-order tire dynamics of Rill's later TMeasy.

The tread base of the contact patch is connected to the rim by a longitudinal and a lateral
spring-damper (``c_x``, ``d_x``; ``c_y``, ``d_y``).  Its deflections ``x_e``, ``y_e`` are states.
While the patch deflects, the tread particles slide with ``v_x + ẋ_e`` instead of ``v_x``, so the
steady-state force, written with the global slope ``G = F/s`` of :func:`combined_forces`
(``F^S = G s``), changes to ``F^S - (G / v_T) ẋ_e`` with ``v_T = r_D |Omega| + v_N``.  Equating it
with the spring-damper force ``c x_e + d ẋ_e`` gives the first-order law

    ẋ_e = (F_x^S - c_x x_e) / (d_x + G_x / v_T),      F_x = c_x x_e + d_x ẋ_e

and likewise laterally (camber included in ``F_y^S``).  Properties:

* in steady state ``ẋ_e = 0`` and ``F_x = c_x x_e = F_x^S`` exactly;
* at speed it is a first-order lag with the time constant ``(d + G/v_T)/c``, i.e. the
  relaxation length ``G/c + d v_T/c`` (about 0.3 m for the car tire at small slip);
* at standstill ``G / v_N`` is very large: the patch sticks (``ẋ_e ≈ -(v_x - r_D Omega)``), the
  tire acts as a spring ``c_x`` and nothing creeps.  The state equation is then stiff (time
  constant ``(d + G/v_N)/c`` is long but the coupling to the wheel spin is strong): use
  ``method="semi_implicit_euler"`` for vehicle models that stop; explicit RK4 is fine at speed;
* a lifted wheel (``F_z = 0``, ``G = 0``) relaxes with ``c/d``.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from vehdyn.core.errors import ParameterError
from vehdyn.tire.forces import CombinedForces, combined_forces, transport_velocity
from vehdyn.tire.params import TMeasyParams

__all__ = ["DynamicForces", "dynamic_forces"]


class DynamicForces(NamedTuple):
    """Result of :func:`dynamic_forces`.

    Attributes
    ----------
    F_x, F_y
        Dynamic tire forces [N].
    dx_e, dy_e
        Deflection rates ``ẋ_e``, ``ẏ_e`` [m/s] (the state derivatives).
    steady
        The steady-state :class:`CombinedForces` at the same kinematics.
    """

    F_x: Any
    F_y: Any
    dx_e: Any
    dy_e: Any
    steady: CombinedForces


def dynamic_forces(
    x_e: Any,
    y_e: Any,
    s_x: Any,
    s_y: Any,
    omega: Any,
    r_D: Any,
    F_z: Any,
    p: TMeasyParams,
    mu: Any = 1.0,
    s_y_gamma: Any = 0.0,
) -> DynamicForces:
    """First-order dynamic tire forces (module docstring).

    Parameters
    ----------
    x_e, y_e
        Longitudinal and lateral tire deflection states [m].
    s_x, s_y
        Slips of the kinematics (:func:`vehdyn.tire.slips`) [-].
    omega, r_D
        Wheel spin [rad/s] and dynamic rolling radius [m] (transport velocity).
    F_z, p, mu, s_y_gamma
        As for :func:`vehdyn.tire.combined_forces`.
    """
    if p.low_speed != "regularised":  # a static option: refused here, not ignored
        raise ParameterError(
            f"TMeasyParams.low_speed = {p.low_speed!r}: an option of the steady-state tire "
            "(LFDM's tire without tread dynamics); the dynamic tire takes 'regularised'"
        )
    f = combined_forces(s_x, s_y, F_z, p, mu, s_y_gamma)
    v_t = transport_velocity(omega, r_D, p)
    dx_e = (f.F_x - p.c_x * x_e) / (p.d_x + f.G_x / v_t)
    dy_e = (f.F_y - p.c_y * y_e) / (p.d_y + f.G_y / v_t)
    return DynamicForces(
        F_x=p.c_x * x_e + p.d_x * dx_e,
        F_y=p.c_y * y_e + p.d_y * dy_e,
        dx_e=dx_e,
        dy_e=dy_e,
        steady=f,
    )
