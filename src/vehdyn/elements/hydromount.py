"""Hydro-mount of the notes, section 5.4.2, Eqs. (5.57)-(5.61).

``F_H = c_T x_e + F_F(x_e - u_F)`` (5.57): main spring ``c_T`` in parallel with the fluid
chamber, whose force ``F_F`` acts only when the membrane clearance ``s_F`` is used up (5.59).
The generalised fluid mass ``m_F`` (5.58) moves through the ring channel against the damping
``d_F u_F'`` (5.60).

Two readings of the notes, documented and tested:

* **Sign of (5.61).** As printed, ``m_F u_F'' = -F_F - F_D`` makes the fluid mass statically
  unstable (for ``x_e = 0`` and ``|u_F| > 2 s_F`` it gives ``m_F u_F'' = +c_F u_F + ...``).  The
  compressed chamber pushes the fluid into the ring channel, i.e. in the direction that relieves
  ``x_e - u_F``: ``m_F u_F'' = +F_F(x_e - u_F) - d_F u_F'``.  This is what vehdyn integrates.
* **Clearance.** The printed ``s_F = 0.0002 mm`` (0.2 um) is read as ``0.0002 m = 0.2 mm``:
  with 0.2 um the clearance would be far below any excitation amplitude of Fig. 5.10 and the
  amplitude dependence of the figure could not appear.
* **Smoothing.** (5.59) is replaced for ``|x_e - u_F| <= 2 s_F`` by the parabola
  ``c_F e |e| / (4 s_F)``, the only odd parabola that joins the straight branches
  ``c_F (e -+ s_F)`` with continuous force and slope at ``|e| = 2 s_F``.
"""

from __future__ import annotations

from typing import Any, ClassVar

import jax.numpy as jnp

from vehdyn.core.params import param, parameters
from vehdyn.elements.base import ForceElement

__all__ = ["HydroMount", "clearance_force", "notes_hydromount"]


def clearance_force(e: Any, c_F: Any, s_F: Any) -> Any:
    """Fluid force of Eq. (5.59) with the parabolic smoothing for ``|e| <= 2 s_F`` [N]."""
    e = jnp.asarray(e)
    a = jnp.abs(e)
    inner = c_F * e * a / (4.0 * s_F)
    outer = c_F * (e - jnp.sign(e) * s_F)
    return jnp.where(a <= 2.0 * s_F, inner, outer)


@parameters
class HydroMount(ForceElement):
    """Hydro-mount (Eqs. (5.57)-(5.61)); internal state ``s = (u_F, v_F)`` [m, m/s].

    ``u`` is the mount compression ``x_e`` [m]; ``F`` [N] pushes the ends apart.
    """

    N_STATES: ClassVar[int] = 2

    m_F: float = param("kg", "generalised fluid mass, Eq. (5.58)", gt=0)
    c_T: float = param("N/m", "stiffness of the main spring", gt=0)
    d_F: float = param("N s/m", "damping of the ring channel, Eq. (5.60)", ge=0)
    c_F: float = param("N/m", "fluid (chamber) stiffness", gt=0)
    s_F: float = param("m", "membrane clearance", gt=0)

    def fluid_force(self, u: Any, s: Any) -> Any:
        """``F_F(x_e - u_F)`` of Eq. (5.59), smoothed [N]."""
        return clearance_force(jnp.asarray(u) - jnp.asarray(s)[..., 0], self.c_F, self.s_F)

    def force(self, u: Any, v: Any = 0.0, s: Any = None) -> Any:
        return self.c_T * jnp.asarray(u) + self.fluid_force(u, s)

    def state_rate(self, u: Any, v: Any, s: Any) -> Any:
        s = jnp.asarray(s)
        v_f = s[..., 1]
        a_f = (self.fluid_force(u, s) - self.d_F * v_f) / self.m_F
        return jnp.stack([v_f, a_f], axis=-1)


def notes_hydromount() -> HydroMount:
    """The parameters printed in section 5.4.2.2 (``s_F`` read as 0.2 mm, see module doc)."""
    return HydroMount(m_F=25.0, c_T=125_000.0, d_F=750.0, c_F=100_000.0, s_F=0.2e-3)
