"""Basic tuning of vertical dynamics, notes section 5.2: closed forms and quality criteria.

Closed forms (all pure functions of floats or JAX arrays, SI units):

* table 5.1: attenuation constants ``delta_B = d_S / (2 M)``, ``delta_W = d_S / (2 m)`` and
  undamped natural circular frequencies ``omega_B0^2 = c_S / M``,
  ``omega_W0^2 = (c_S + c_T) / m`` -- :func:`body_constants`, :func:`wheel_constants`;
* eigenvalues (5.12)/(5.13) -- :func:`eigenvalues`;
* static deflection (5.5), (5.6) and the lower bound on the spring rate (5.7) --
  :func:`static_deflection`, :func:`min_spring_rate`;
* the four optimal dampers: (5.15) ``2 sqrt(c_S M)``, (5.16) ``2 sqrt((c_S + c_T) m)``,
  (5.24) ``sqrt(2 c_S M)``, (5.26) ``sqrt((c_S + c_T) m)`` -- :func:`optimal_dampers`;
* comfort and safety integrals of the free vibrations for ``t_E -> inf``, (5.21), (5.22) --
  :func:`comfort_integral`, :func:`safety_integral` (weights ``g_1 = M``, ``g_2 = c_S``);
* the quality criteria ``G_K1`` (5.34) and ``G_K2`` (5.35) of the nonlinear quarter car from a
  simulated trajectory -- :func:`quality_parts`;
* the transfer functions of the linear quarter car -- :func:`quarter_car_transfer`.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError

__all__ = [
    "QualityParts",
    "body_constants",
    "comfort_integral",
    "eigenvalues",
    "integral_criteria",
    "min_spring_rate",
    "optimal_dampers",
    "quality_parts",
    "quarter_car_transfer",
    "safety_integral",
    "static_deflection",
    "wheel_constants",
]


def _positive(name: str, value: Any, unit: str, *, allow_zero: bool = False) -> None:
    arr = np.asarray(value, dtype=float)
    ok = (arr >= 0) if allow_zero else (arr > 0)
    if not np.all(np.isfinite(arr) & ok):
        bad = arr[~(np.isfinite(arr) & ok)].flat[0] if arr.ndim else float(arr)
        rel = ">= 0" if allow_zero else "> 0"
        raise ParameterError(f"{name} = {bad:.6g} [{unit}]: expected a finite number {rel}")


def body_constants(M: Any, c_S: Any, d_S: Any) -> tuple[Any, Any]:
    """Table 5.1, body: ``(delta_B [1/s], omega_B0 [rad/s])``."""
    _positive("M", M, "kg")
    _positive("c_S", c_S, "N/m")
    _positive("d_S", d_S, "N s/m", allow_zero=True)
    return d_S / (2.0 * M), np.sqrt(c_S / M)


def wheel_constants(m: Any, c_S: Any, c_T: Any, d_S: Any) -> tuple[Any, Any]:
    """Table 5.1, wheel: ``(delta_W [1/s], omega_W0 [rad/s])`` (the notes write ``delta_R``)."""
    _positive("m", m, "kg")
    _positive("c_S", c_S, "N/m")
    _positive("c_T", c_T, "N/m")
    _positive("d_S", d_S, "N s/m", allow_zero=True)
    return d_S / (2.0 * m), np.sqrt((c_S + c_T) / m)


def eigenvalues(delta: Any, omega_0: Any) -> tuple[complex, complex]:
    """Roots of ``lambda^2 + 2 delta lambda + omega_0^2 = 0``, Eqs. (5.12), (5.13)."""
    root = np.sqrt(complex(delta**2 - omega_0**2))
    return -delta + root, -delta - root


def static_deflection(M: Any, c_S: Any, g: float) -> Any:
    """Static spring deflection ``f_0 = M g / c_S`` [m], Eq. (5.5) (also (5.6) with ``dM``)."""
    _positive("c_S", c_S, "N/m")
    return M * g / c_S


def min_spring_rate(dM_max: Any, df_max: Any, g: float) -> Any:
    """Lower bound ``c_S >= dM_max g / df_max`` [N/m] of Eq. (5.7)."""
    _positive("df_max", df_max, "m")
    _positive("dM_max", dM_max, "kg", allow_zero=True)
    return dM_max * g / df_max


def optimal_dampers(M: Any, m: Any, c_S: Any, c_T: Any) -> dict[str, Any]:
    """The four optimal damper constants [N s/m] of section 5.2.

    ``opt1`` (5.15) aperiodic limit of the body, ``opt2`` (5.16) of the wheel, ``opt3`` (5.24)
    minimum of the comfort integral (5.21), ``opt4`` (5.26) minimum of the safety integral (5.22).
    """
    for name, val, unit in (
        ("M", M, "kg"),
        ("m", m, "kg"),
        ("c_S", c_S, "N/m"),
        ("c_T", c_T, "N/m"),
    ):
        _positive(name, val, unit)
    return {
        "opt1": 2.0 * np.sqrt(c_S * M),
        "opt2": 2.0 * np.sqrt((c_S + c_T) * m),
        "opt3": np.sqrt(2.0 * c_S * M),
        "opt4": np.sqrt((c_S + c_T) * m),
    }


def comfort_integral(z_B0: Any, M: Any, c_S: Any, d_S: Any) -> Any:
    """Comfort integral of Eq. (5.21) for the free body vibration from ``z_B(0) = z_B0``,
    ``z_B'(0) = 0``, ``t_E -> inf`` [m^2/s^3].

    ``z_B0^2 c_S/M 1/2 [d_S/M + 2 c_S/d_S]`` as printed.  Reading checked numerically (tests):
    the printed value is ``1/M^2 int (c_S z_B)^2 + (M z_B'')^2 dt``, i.e. the weights that fit
    the two terms ``c_S z_B`` and ``M z_B''`` of (5.1) are ``g_1 = c_S``, ``g_2 = M`` (divided by
    ``M^2``).  The text after (5.20) names them the other way round (``g_1 = M``,
    ``g_2 = c_S``), which would not give (5.21) -- a slip in the notes.  The optimum (5.24) does
    not depend on a constant factor.
    """
    _positive("d_S", d_S, "N s/m")
    return z_B0**2 * c_S / M * 0.5 * (d_S / M + 2.0 * c_S / d_S)


def safety_integral(z_W0: Any, m: Any, c_S: Any, c_T: Any, d_S: Any) -> Any:
    """Eq. (5.22): ``int_0^inf (c_T z_W)^2 dt`` of the free wheel vibration from
    ``z_W(0) = z_W0``, ``z_W'(0) = 0`` [N^2 s]."""
    _positive("d_S", d_S, "N s/m")
    return z_W0**2 * c_T**2 * 0.5 * (d_S / (c_S + c_T) + m / d_S)


def integral_criteria(t: Any, values: Any) -> Any:
    """Trapezoidal ``int values dt`` over the samples ``t`` (last axis of ``values``)."""
    t = jnp.asarray(t)
    v = jnp.asarray(values)
    return jnp.sum(0.5 * (v[..., 1:] + v[..., :-1]) * jnp.diff(t), axis=-1)


@dataclasses.dataclass(frozen=True)
class QualityParts:
    """Parts of the quality criteria (5.34), (5.35), each a time average over ``[t0, t_E]``."""

    comfort: Any
    safety: Any
    travel: Any

    @property
    def G_K1(self) -> Any:
        """``G_K1`` of Eq. (5.34): comfort + safety."""
        return self.comfort + self.safety

    @property
    def G_K2(self) -> Any:
        """``G_K2`` of Eq. (5.35): comfort + safety + spring travel."""
        return self.comfort + self.safety + self.travel


def quality_parts(t: Any, a_B: Any, F_zD: Any, x_S: Any, p: Any) -> QualityParts:
    """Comfort ``(z_B''/g)^2``, safety ``(F_z^D/F_z^S)^2`` and travel ``(x/x_R)^2`` parts of
    (5.34), (5.35), averaged over the sampled interval with the trapezoidal rule.

    ``F_zD`` is the dynamic wheel load ``F_z - F_z^S``; without lift-off it equals the notes'
    ``c_T (z_R - z_W)``, with lift-off (``F_z = 0``) it is ``-F_z^S`` (the notes do not say which
    they used; the difference only appears on track 3).  ``p`` is a
    :class:`~vehdyn.models.quarter_car.QuarterCarParams` (``g``, ``M``, ``m``, ``x_R``).
    """
    t = jnp.asarray(t)
    span = t[-1] - t[0]
    F_S = (p.M + p.m) * p.g

    def mean(v: Any) -> Any:
        return integral_criteria(t, v) / span

    return QualityParts(
        comfort=mean((jnp.asarray(a_B) / p.g) ** 2),
        safety=mean((jnp.asarray(F_zD) / F_S) ** 2),
        travel=mean((jnp.asarray(x_S) / p.x_R) ** 2),
    )


def quarter_car_transfer(
    omega: Any, M: Any, m: Any, c_S: Any, d_S: Any, c_T: Any
) -> dict[str, Any]:
    """Complex transfer functions of the linear quarter car (5.27) with ``p5 = 0``,
    ``p1 = p3 = d_S``, ``p2 = p4 = 0`` from road height ``z_R`` to ``z_B``, ``z_W``, body
    acceleration and dynamic wheel load, at circular frequencies ``omega`` [rad/s].

    From ``[-w^2 M + i w d + c, -(i w d + c); -(i w d + c), -w^2 m + i w d + c + c_T] z = (0,
    c_T z_R)``.
    """
    w = jnp.asarray(omega, dtype=jnp.float64)
    k = 1j * w * d_S + c_S
    a11 = -(w**2) * M + k
    a22 = -(w**2) * m + k + c_T
    det = a11 * a22 - k * k
    z_W = a11 * c_T / det
    z_B = k * c_T / det
    return {"z_B": z_B, "z_W": z_W, "a_B": -(w**2) * z_B, "F_zD": c_T * (1.0 - z_W)}
