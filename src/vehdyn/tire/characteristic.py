"""The 1-D TMeasy characteristic ``F(s)`` (notes, Figs. 2.7 and 2.9).

The curve is defined by the initial slope ``dF0``, the maximum ``FM`` at ``sM`` and the sliding
force ``FS`` reached at ``sS`` (the notes write ``s^G``, ``F^G`` for the sliding values).  With
``sigma = |s| / sM`` and the shape factor ``a = dF0 sM / FM``:

* adhesion, ``|s| <= sM``:  ``F = dF0 s / (1 + sigma (sigma + a - 2))``
  (rational function; slope ``dF0`` at 0, value ``FM`` and slope 0 at ``sM``);
* transition, ``sM < |s| <= sS``: ``F = sign(s) [FM - (FM - FS) lam^2 (3 - 2 lam)]`` with
  ``lam = (|s| - sM)/(sS - sM)`` (cubic; slope 0 at both ends);
* full sliding, ``|s| > sS``: ``F = sign(s) FS``.

The curve is odd, C¹ everywhere (slope 0 at ``sM`` from both sides and at ``sS``) and monotone on
the adhesion branch for ``0 < a < 4``; the parameter validation asks ``a < 3.9``
(:data:`vehdyn.tire.params.SHAPE_LIMIT`) and the evaluation limits ``a`` to that value where
load interpolation or slip combination would push it further (only outside the validated data).
For ``a >= 2`` the secant ``F/s`` never exceeds ``dF0`` (concave start, all built-in tires have
``a`` between 2.4 and 3); for ``1 < a < 2`` the curve starts slightly convex, which is allowed
but unusual.

:func:`global_slope` returns ``F(s)/s`` directly (no division at ``s = 0``), the "global
inclination" used for camber (Eq. (2.67)) and for the dynamic tire.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from vehdyn.tire.params import SHAPE_LIMIT

__all__ = ["characteristic", "global_slope"]


def global_slope(s: Any, dF0: Any, sM: Any, FM: Any, sS: Any, FS: Any) -> Any:
    """Global inclination ``G(s) = F(s)/s`` of the characteristic for ``s >= 0`` [N per unit slip].

    ``G(0) = dF0``.  All arguments broadcast; ``s`` must be non-negative (pass ``|s|``).
    ``FM`` and ``FS`` may be zero together with ``dF0`` (lifted wheel): the result is then 0.
    """
    s = jnp.asarray(s, dtype=float)
    # shape factor a = dF0 sM / FM, finite also for a lifted wheel (FM -> 0 with dF0 -> 0)
    FM_safe = jnp.where(FM > 0.0, FM, 1.0)
    a = jnp.where(FM > 0.0, dF0 * sM / FM_safe, 2.0)
    a = jnp.minimum(a, SHAPE_LIMIT)
    sigma = s / sM
    g_adh = dF0 / (1.0 + sigma * (sigma + a - 2.0))
    s_safe = jnp.where(s > sM, s, sM + 1.0)
    lam = jnp.clip((s_safe - sM) / (sS - sM), 0.0, 1.0)
    f_tr = FM - (FM - FS) * lam * lam * (3.0 - 2.0 * lam)
    g_tr = f_tr / s_safe
    return jnp.where(s <= sM, g_adh, g_tr)


def characteristic(s: Any, dF0: Any, sM: Any, FM: Any, sS: Any, FS: Any) -> Any:
    """TMeasy 1-D characteristic ``F(s)`` [N] (module docstring), odd in ``s``.

    Parameters
    ----------
    s
        Slip [-] (any sign).
    dF0
        Initial slope [N] (N per unit slip).
    sM, FM
        Slip [-] and value [N] of the maximum.
    sS, FS
        Slip [-] where full sliding starts and sliding force [N].
    """
    s = jnp.asarray(s, dtype=float)
    return s * global_slope(jnp.abs(s), dF0, sM, FM, sS, FS)
