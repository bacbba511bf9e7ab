"""The 1-D TMeasy characteristic ``F(s)`` (notes, Figs. 2.7 and 2.9).

The curve is defined by the initial slope ``dF0``, the maximum ``FM`` at ``sM`` and the sliding
force ``FS`` reached at ``sS`` (the notes write ``s^G``, ``F^G`` for the sliding values).  With
``sigma = |s| / sM`` and the shape factor ``a = dF0 sM / FM``:

* adhesion, ``|s| <= sM``:  ``F = dF0 s / (1 + sigma (sigma + a - 2))``
  (rational function; slope ``dF0`` at 0, value ``FM`` and slope 0 at ``sM``);
* transition, ``sM < |s| <= sS``: ``F = sign(s) [FM - (FM - FS) lam^2 (3 - 2 lam)]`` with
  ``lam = (|s| - sM)/(sS - sM)`` (cubic; slope 0 at both ends);
* full sliding, ``|s| > sS``: ``F = sign(s) FS``.

The transition is an option (``transition="two_parabolas"``: Chrono's and LFDM's two parabolas
joined between ``sM`` and ``sS``, C² at ``sM``; :func:`characteristic`); the cubic is vehdyn's
default.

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

from vehdyn.core.params import check_choice
from vehdyn.tire.params import SHAPE_LIMIT

__all__ = ["TRANSITIONS", "characteristic", "global_slope"]


TRANSITIONS = ("cubic", "two_parabolas")
"""Curves between ``sM`` and ``sS`` (:attr:`vehdyn.tire.TMeasyParams.transition`)."""


def global_slope(
    s: Any, dF0: Any, sM: Any, FM: Any, sS: Any, FS: Any, *, transition: str = "cubic"
) -> Any:
    """Global inclination ``G(s) = F(s)/s`` of the characteristic for ``s >= 0`` [N per unit slip].

    ``G(0) = dF0``.  All arguments broadcast; ``s`` must be non-negative (pass ``|s|``).
    ``FM`` and ``FS`` may be zero together with ``dF0`` (lifted wheel): the result is then 0.
    ``transition`` picks the curve between ``sM`` and ``sS`` (a static option,
    :func:`characteristic`).
    """
    check_choice("transition", transition, TRANSITIONS)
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
    if transition == "two_parabolas":
        f_tr = _two_parabolas(jnp.minimum(s_safe, sS), dF0, sM, FM, sS, FS, f_tr)
    g_tr = f_tr / s_safe
    return jnp.where(s <= sM, g_adh, g_tr)


def _two_parabolas(s: Any, dF0: Any, sM: Any, FM: Any, sS: Any, FS: Any, cubic: Any) -> Any:
    """Chrono's and LFDM's transition ``sM < s <= sS`` (``cubic``: the fallback values).

    ``F = FM - A (s - sM)^2`` up to ``s* = sM + (FM - FS) / (A (sS - sM))``, then
    ``F = FS + B (sS - s)^2`` with ``B = A (s* - sM) / (sS - s*)``; ``A = FM^2 / (dF0 sM^3)``
    matches the curvature of the adhesion branch at ``sM`` (C² there), the two parabolas join
    with equal value and slope at ``s*`` and reach ``FS`` with slope 0 at ``sS``.  Where
    ``s* > sS`` (a steep fall) the cubic is used, as in Chrono.  (Chrono also raises ``dF0`` to
    ``2 FM / sM`` in its adhesion branch; vehdyn's adhesion branch is unchanged.)
    """
    dF0_safe = jnp.where(dF0 > 0.0, dF0, 1.0)
    A = jnp.where(dF0 > 0.0, FM * FM / (dF0_safe * sM**3), 1.0)
    s_star = sM + (FM - FS) / (A * (sS - sM))
    two = s_star <= sS
    s_star_safe = jnp.where(two & (s_star < sS), s_star, 0.5 * (sM + sS))
    B = A * (s_star_safe - sM) / (sS - s_star_safe)
    first = FM - A * (s - sM) ** 2
    second = FS + B * (sS - s) ** 2
    f = jnp.where(s <= s_star_safe, first, second)
    f = jnp.where(FS >= FM, FM, f)  # no fall at all: flat (s* = sM)
    return jnp.where(two, f, cubic)


def characteristic(
    s: Any, dF0: Any, sM: Any, FM: Any, sS: Any, FS: Any, *, transition: str = "cubic"
) -> Any:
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
    transition
        Curve between ``sM`` and ``sS``: ``"cubic"`` (vehdyn's default, module docstring) or
        ``"two_parabolas"`` (Chrono's and LFDM's ``tmxy_combined``: :func:`_two_parabolas`;
        the two differ by up to ~12 % of ``FM`` there, tests/tire/test_options.py).
    """
    s = jnp.asarray(s, dtype=float)
    return s * global_slope(jnp.abs(s), dF0, sM, FM, sS, FS, transition=transition)
