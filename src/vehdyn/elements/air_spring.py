"""Air spring with level control (coach of section 6.2): a closed polytropic gas volume.

Section 6.2 of the notes only states the effect: "By the niveau-control the air spring
stiffness increases with the load.  Because the damper effect remains unchanged, the fully
laden vehicle is not damped as well as the empty one."  vehdyn models the bellows as the usual
closed gas spring of vehicle engineering:

* effective area ``A(u) = A_e + dA_du u`` (rolling-lobe piston contour; ``u`` compression [m],
  ``u > 0`` shortens the spring), enclosed volume ``V(u) = V_0 - A_e u - dA_du u^2 / 2``
  (``dV = -A du``);
* polytropic change of state at constant air mass, ``P V^n = const`` with ``1 <= n <= 1.4``
  (``n = 1`` isothermal, slow motions; ``n = 1.4`` adiabatic, fast ones); ``P`` absolute;
* force ``F(u) = A(u) (P(u) - p_a)`` (gauge pressure on the effective area, ``F > 0`` pushes
  the ends apart, the convention of :mod:`vehdyn.elements.base`);
* **level control**: the valve meters the air mass so that the spring carries the static load
  ``F_s`` at the design height (``u = 0``): gauge pressure ``p_s = F_s / A_e`` there.  The valve
  acts over seconds to minutes; in a handling manoeuvre the air mass stays constant, which is
  what this law describes.  The static stiffness

      ``c = dF/du|_0 = n (p_s + p_a) A_e^2 / V_0 + p_s dA_du``

  rises with the load (``p_s`` grows with ``F_s``) -- the statement of section 6.2 -- while a
  damper keeps its characteristic.

The static force is an argument of the law, not a parameter: the vehicle computes it from its
statics (the same preload the steel springs get, ``vehdyn.models.vehicle``).
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.core.params import param, parameters
from vehdyn.elements.base import ForceElement

__all__ = ["AirSpring"]


@parameters
class AirSpring(ForceElement):
    """Level-controlled air spring: polytropic gas volume on a rolling-lobe piston (module doc)."""

    A_e: float = param("m^2", "effective area at the design height", gt=0)
    dA_du: float = param("m", "change of the effective area per compression (piston contour)")
    V_0: float = param("m^3", "gas volume at the design height (bellows + reservoir)", gt=0)
    n: float = param("-", "polytropic exponent (1 isothermal .. 1.4 adiabatic)", ge=1.0, le=1.4)
    p_a: float = param("Pa", "ambient pressure (absolute)", gt=0)

    def _validate(self) -> None:
        # the gas column V_0 / A_e must outlast the compressions a suspension reaches before its
        # bump stop (vehicle springs: about 0.1 m)
        self._require("V_0", 0.1 * self.A_e < self.V_0, "a gas column V_0 / A_e longer than 0.1 m")

    def volume(self, u: Any) -> Any:
        """Gas volume [m^3] at the compression ``u`` [m]."""
        u = jnp.asarray(u)
        return self.V_0 - self.A_e * u - 0.5 * self.dA_du * u * u

    def area(self, u: Any) -> Any:
        """Effective area [m^2] at the compression ``u`` [m]."""
        return self.A_e + self.dA_du * jnp.asarray(u)

    def static_pressure(self, F_s: Any) -> Any:
        """Gauge pressure [Pa] the level control sets for the static load ``F_s`` [N]."""
        return jnp.asarray(F_s) / self.A_e

    def force(self, u: Any, v: Any = 0.0, s: Any = None, *, F_s: Any = None) -> Any:
        """Spring force [N] at the compression ``u`` for the static (levelled) load ``F_s`` [N]."""
        if F_s is None:
            raise TypeError("AirSpring.force: the static load F_s (level control) is required")
        P0 = self.static_pressure(F_s) + self.p_a
        V = self.volume(u)
        # at V <= 0 the spring is blocked and the law has no meaning: NaN, as Eq. (5.32) at its
        # pole, so that a simulation reports the divergence instead of going on
        P = P0 * (self.V_0 / jnp.where(V > 0.0, V, 1.0)) ** self.n
        return jnp.where(V > 0.0, self.area(u) * (P - self.p_a), jnp.nan)

    def rate(self, u: Any, *, F_s: Any) -> Any:
        """Tangent stiffness ``dF/du`` [N/m] at ``u`` for the static load ``F_s``."""
        P0 = self.static_pressure(F_s) + self.p_a
        V = self.volume(u)
        A = self.area(u)
        P = P0 * (self.V_0 / V) ** self.n
        return self.dA_du * (P - self.p_a) + A * A * self.n * P / V

    def potential(self, u: Any, *, F_s: Any) -> Any:
        """Work ``int_0^u F du`` [J] stored at the compression ``u`` (exact: ``A du = -dV``).

        ``-int (P - p_a) dV`` from ``V_0`` to ``V(u)``, with ``int P dV = P0 V0^n V^(1-n)/(1-n)``
        (``P0 V0 ln V`` for ``n = 1``).
        """
        P0 = self.static_pressure(F_s) + self.p_a
        V = self.volume(u)
        n = jnp.asarray(self.n)
        iso = jnp.abs(n - 1.0) < 1e-9
        n_s = jnp.where(iso, 2.0, n)
        poly = P0 * self.V_0 * ((self.V_0 / V) ** (n_s - 1.0) - 1.0) / (n_s - 1.0)
        gas = jnp.where(iso, P0 * self.V_0 * jnp.log(self.V_0 / V), poly)
        return gas + self.p_a * (V - self.V_0)
