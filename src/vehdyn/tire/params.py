"""TMeasy tire parameters and their load dependency.

The characteristic curves of TMeasy (notes, sections 2.4-2.8, Figs. 2.7, 2.9, 2.12-2.14) are
given by a handful of values measured at the nominal wheel load ``F_z^N`` and at twice that load.
:class:`TMeasyParams` holds them, validated; :func:`characteristics_at` turns them into the
curve parameters at the actual wheel load and road friction.

Load interpolation rule (``q = F_z / F_z^N``)
---------------------------------------------
* **Forces and stiffnesses** ``X`` (``dF0``, ``FM``, ``FS``) pass through ``0``, ``X1`` at
  ``q = 1`` and ``X2`` at ``q = 2`` on the parabola
  ``X(q) = q [2 X1 - X2/2 - (X1 - X2/2) q]``.  Above ``q_e = min(2, q*)``, where ``q*`` is the
  vertex of the parabola (only below 2 when ``X2 < 4/3 X1``, a strongly digressive tire), the curve
  is continued by its tangent, so that ``X`` is C¹, never decreases with load and never turns
  negative at large loads.  (A parabola through the two data points alone would, e.g. for the
  cornering stiffness of the car preset, reach zero at about 4 ``F_z^N``.)  When ``X2 < 4/3 X1``
  the value at ``2 F_z^N`` is therefore the maximum of the parabola, slightly above ``X2``.
  ``X2 < 4 X1`` is required (positive slope at ``q = 0``).
* **Slips and trail parameters** (``sM``, ``sS``, ``(n/L)0``, ``s_y0``, ``s_yE``) vary linearly,
  ``X(q) = X1 + (X2 - X1)(q - 1)``, for ``0 <= q <= 2`` and are held at ``X2`` above ``2 F_z^N``
  (so that they cannot change sign or order at extreme loads).  The values extrapolated to
  ``q = 0`` are checked by the validation (positive, ``sM < sS``, ``s_y0 < s_yE``).
* **Road friction** ``mu`` (relative to the friction of the tire measurement) scales ``FM``,
  ``FS``, ``sM`` and ``sS`` by ``mu`` and leaves ``dF0`` unchanged, so the shape of the curve and
  its initial slope are kept (TMeasy's usual rule).

Every force value is returned as ``q * X~(q)`` (``X~`` finite and positive at ``q = 0``), so that
ratios such as ``FM/dF0`` stay finite at lift-off.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, at, check_choice, param, parameters

__all__ = [
    "SHAPE_LIMIT",
    "Characteristics",
    "TMeasyParams",
    "characteristics_at",
    "load_interp_force",
    "load_interp_slip",
    "peak_friction",
    "radial_coefficients",
    "relative_friction",
]

#: Upper limit of the shape factor ``dF0 sM / FM`` of the first branch of the 1-D characteristic;
#: the branch has a pole at 4 (see :mod:`vehdyn.tire.characteristic`).
SHAPE_LIMIT = 3.9

_DIRS = ("x", "y")
#: The static options of :class:`TMeasyParams` and their values (first: vehdyn's default).
_OPTIONS = {
    "transition": ("cubic", "two_parabolas"),
    "combined_slip": ("normalised", "plain"),
    "low_speed": ("regularised", "coulomb_blend"),
}
_CURVE = ("dF0", "sM", "FM", "sS", "FS")
_FORCE_LIKE = ("dF0", "FM", "FS")


@parameters
class TMeasyParams(ParamsBase):
    """Parameters of the TMeasy tire (notes, chapter 2).

    Values at the nominal load carry the suffix ``_N``, those at twice the nominal load ``_2N``.
    Slips are dimensionless (``s_x`` Eq. (2.51), ``s_y`` Eq. (2.53)); ``s_y = tan(alpha)`` for a
    freely rolling tire at slip angle ``alpha``.  All values refer to the road friction of the
    measurement (``mu = 1`` relative friction).
    """

    # geometry and vertical characteristic (sections 2.2, 2.3)
    r0: float = param("m", "unloaded tire radius r_0", gt=0)
    b: float = param("m", "tire (contact) width b = B, three-point plane and bore torque", gt=0)
    Fz_N: float = param("N", "nominal wheel load F_z^N", gt=0)
    cz_N: float = param("N/m", "radial stiffness at F_z^N, Eq. (2.37)", gt=0)
    cz_2N: float = param("N/m", "radial stiffness at 2 F_z^N, Eq. (2.38)", gt=0)
    d_R: float = param("N s/m", "radial damping d_R, Eq. (2.39)", ge=0)
    # longitudinal characteristic (section 2.4, Fig. 2.7)
    dF0x_N: float = param("N", "initial slope dF_x^0 (driving stiffness) at F_z^N", gt=0)
    sMx_N: float = param("-", "slip s_x^M of the maximum at F_z^N", gt=0)
    FMx_N: float = param("N", "maximum F_x^M at F_z^N", gt=0)
    sSx_N: float = param("-", "slip s_x^S (= s_x^G) where full sliding starts at F_z^N", gt=0)
    FSx_N: float = param("N", "sliding force F_x^S (= F_x^G) at F_z^N", gt=0)
    dF0x_2N: float = param("N", "initial slope dF_x^0 at 2 F_z^N", gt=0)
    sMx_2N: float = param("-", "slip s_x^M at 2 F_z^N", gt=0)
    FMx_2N: float = param("N", "maximum F_x^M at 2 F_z^N", gt=0)
    sSx_2N: float = param("-", "slip s_x^S at 2 F_z^N", gt=0)
    FSx_2N: float = param("N", "sliding force F_x^S at 2 F_z^N", gt=0)
    # lateral characteristic (section 2.5, Fig. 2.9)
    dF0y_N: float = param("N", "initial slope dF_y^0 (cornering stiffness) at F_z^N", gt=0)
    sMy_N: float = param("-", "slip s_y^M of the maximum at F_z^N", gt=0)
    FMy_N: float = param("N", "maximum F_y^M at F_z^N", gt=0)
    sSy_N: float = param("-", "slip s_y^S (= s_y^G) where full sliding starts at F_z^N", gt=0)
    FSy_N: float = param("N", "sliding force F_y^S (= F_y^G) at F_z^N", gt=0)
    dF0y_2N: float = param("N", "initial slope dF_y^0 at 2 F_z^N", gt=0)
    sMy_2N: float = param("-", "slip s_y^M at 2 F_z^N", gt=0)
    FMy_2N: float = param("N", "maximum F_y^M at 2 F_z^N", gt=0)
    sSy_2N: float = param("-", "slip s_y^S at 2 F_z^N", gt=0)
    FSy_2N: float = param("N", "sliding force F_y^S at 2 F_z^N", gt=0)
    # pneumatic trail (section 2.5, Fig. 2.9, Eq. (2.55))
    nL0_N: float = param("-", "initial normalised trail (n/L)_0 at F_z^N", gt=0, lt=0.5)
    sy0_N: float = param("-", "lateral slip s_y^0 where the trail changes sign, at F_z^N", gt=0)
    syE_N: float = param("-", "lateral slip s_y^E where the trail vanishes, at F_z^N", gt=0)
    nL0_2N: float = param("-", "initial normalised trail (n/L)_0 at 2 F_z^N", gt=0, lt=0.5)
    sy0_2N: float = param("-", "lateral slip s_y^0 at 2 F_z^N", gt=0)
    syE_2N: float = param("-", "lateral slip s_y^E at 2 F_z^N", gt=0)
    # tire dynamics (first-order dynamic forces from the tire deflection, section 5.5)
    c_x: float = param("N/m", "longitudinal tire stiffness c_x", gt=0)
    d_x: float = param("N s/m", "longitudinal tire damping d_x", gt=0)
    c_y: float = param("N/m", "lateral tire stiffness c_y", gt=0)
    d_y: float = param("N s/m", "lateral tire damping d_y", gt=0)
    # rolling resistance and low-speed regularisation
    f_r: float = param("-", "rolling resistance coefficient f_r (M_y = -f_r r_S F_z)", ge=0, lt=1)
    v_N: float = param("m/s", "regularising speed v_N of the slips, Eqs. (2.51), (2.53)", gt=0)
    # options where TMeasy implementations differ (docs/tire.md, "Options"); vehdyn's own
    # choices: transition 'cubic', combined_slip 'normalised', low_speed 'regularised'
    transition: str = param(
        "",
        "curve between s^M and s^S: 'cubic' (vehdyn) or 'two_parabolas' (Chrono, LFDM)",
        static=True,
    )
    combined_slip: str = param(
        "",
        "combined slip: 'normalised' (Rill, section 2.8) or 'plain' (no normalisation: LFDM)",
        static=True,
    )
    low_speed: str = param(
        "",
        "low-speed forces of the steady-state tire: 'regularised' (the slips' v_N only) or "
        "'coulomb_blend' (LFDM: a Coulomb force blended in below v_blend_end)",
        static=True,
    )
    v_coulomb: float = param(
        "m/s",
        "slip speed of the Coulomb force mu F_z tanh(-2 v_s / v_coulomb) (coulomb_blend)",
        gt=0,
    )
    v_blend_begin: float = param(
        "m/s", "contact speed |v_x| below which the Coulomb force alone acts (coulomb_blend)", ge=0
    )
    v_blend_end: float = param(
        "m/s", "contact speed |v_x| above which TMeasy alone acts (coulomb_blend)", gt=0
    )

    def _validate(self) -> None:
        for name, allowed in _OPTIONS.items():
            check_choice(f"TMeasyParams.{name}", getattr(self, name), allowed)

        # element-wise (batch-safe): every check broadcasts over batched fields
        def a(name: str) -> np.ndarray:
            return np.asarray(getattr(self, name), dtype=np.float64)

        self._require(
            "v_blend_end",
            a("v_blend_end") > a("v_blend_begin"),
            lambda i: f"> v_blend_begin = {at(a('v_blend_begin'), i):.6g}",
        )

        c1, c2 = a("cz_N"), a("cz_2N")
        self._require(
            "cz_2N",
            c2 >= c1,
            lambda i: f">= cz_N = {at(c1, i):.6g} (radial stiffness must not decrease)",
        )
        self._require(
            "cz_2N",
            c2 < np.sqrt(2.0) * c1,
            lambda i: (
                f"< sqrt(2) cz_N = {np.sqrt(2.0) * at(c1, i):.6g} "
                "(else a1^2 = 2 cz_N^2 - cz_2N^2 <= 0)"
            ),
        )
        for d in _DIRS:
            for name in _FORCE_LIKE:
                x1, x2 = a(f"{name}{d}_N"), a(f"{name}{d}_2N")
                self._require(
                    f"{name}{d}_2N",
                    x2 < 4.0 * x1,
                    lambda i, x1=x1, n=f"{name}{d}_N": (
                        f"< 4 {n} = {4.0 * at(x1, i):.6g} (load interpolation must rise at F_z = 0)"
                    ),
                )
            for load in ("N", "2N"):
                dF0 = a(f"dF0{d}_{load}")
                sM = a(f"sM{d}_{load}")
                FM = a(f"FM{d}_{load}")
                sS = a(f"sS{d}_{load}")
                FS = a(f"FS{d}_{load}")
                self._require(
                    f"sS{d}_{load}",
                    sS > sM,
                    lambda i, sM=sM, n=f"sM{d}_{load}": f"> {n} = {at(sM, i):.6g}",
                )
                self._require(
                    f"FS{d}_{load}",
                    FS <= FM,
                    lambda i, FM=FM, n=f"FM{d}_{load}": f"<= {n} = {at(FM, i):.6g}",
                )
                self._require(
                    f"dF0{d}_{load}",
                    dF0 * sM / FM < SHAPE_LIMIT,
                    lambda i, FM=FM, sM=sM, sfx=f"{d}_{load}": (
                        f"< {SHAPE_LIMIT:g} FM{sfx}/sM{sfx}"
                        f" = {SHAPE_LIMIT * at(FM, i) / at(sM, i):.6g} (the curve must reach its "
                        "maximum at sM)"
                    ),
                )
            # slips extrapolated linearly to zero load
            for name in ("sM", "sS"):
                self._require(
                    f"{name}{d}_2N",
                    2.0 * a(f"{name}{d}_N") - a(f"{name}{d}_2N") > 0.0,
                    f"< 2 {name}{d}_N (the slip extrapolated to F_z = 0 must stay positive)",
                )
            sM0 = 2.0 * a(f"sM{d}_N") - a(f"sM{d}_2N")
            sS0 = 2.0 * a(f"sS{d}_N") - a(f"sS{d}_2N")
            self._require(
                f"sS{d}_2N",
                sS0 > sM0,
                lambda i, sS0=sS0, d=d: (
                    f"such that sS{d} > sM{d} also at F_z = 0 (extrapolated {at(sS0, i):.4g})"
                ),
            )
        for load in ("N", "2N"):
            s0 = a(f"sy0_{load}")
            self._require(
                f"syE_{load}",
                a(f"syE_{load}") > s0,
                lambda i, s0=s0, n=f"sy0_{load}": f"> {n} = {at(s0, i):.6g}",
            )
        for name in ("nL0", "sy0", "syE"):
            self._require(
                f"{name}_2N",
                2.0 * a(f"{name}_N") - a(f"{name}_2N") > 0.0,
                f"< 2 {name}_N (the value extrapolated to F_z = 0 must stay positive)",
            )
        self._require(
            "syE_2N",
            2.0 * a("syE_N") - a("syE_2N") > 2.0 * a("sy0_N") - a("sy0_2N"),
            "such that syE > sy0 also at F_z = 0",
        )
        self._require(
            "nL0_2N",
            2.0 * a("nL0_N") - a("nL0_2N") < 0.5,
            "such that (n/L)_0 < 0.5 also at F_z = 0",
        )
        self._require(
            "v_N", a("v_N") <= 1.0, "<= 1 m/s (a regularising speed, small against driving speeds)"
        )


class Characteristics(NamedTuple):
    """Curve parameters at one wheel load and friction (see :func:`characteristics_at`).

    Force-like entries are in N; ``q`` is the load ratio ``F_z / F_z^N``.  ``*_t`` entries are the
    forces divided by ``q`` (finite at ``q = 0``).
    """

    q: Any
    dF0x_t: Any
    sMx: Any
    FMx_t: Any
    sSx: Any
    FSx_t: Any
    dF0y_t: Any
    sMy: Any
    FMy_t: Any
    sSy: Any
    FSy_t: Any
    nL0: Any
    sy0: Any
    syE: Any

    @property
    def dF0x(self) -> Any:
        return self.q * self.dF0x_t

    @property
    def FMx(self) -> Any:
        return self.q * self.FMx_t

    @property
    def FSx(self) -> Any:
        return self.q * self.FSx_t

    @property
    def dF0y(self) -> Any:
        return self.q * self.dF0y_t

    @property
    def FMy(self) -> Any:
        return self.q * self.FMy_t

    @property
    def FSy(self) -> Any:
        return self.q * self.FSy_t


def load_interp_force(q: Any, x1: Any, x2: Any, inv_q: Any = None) -> Any:
    """Force-like value divided by ``q``: ``X(q)/q`` for the C¹ rule of the module docstring.

    Parameters
    ----------
    q
        Load ratio ``F_z / F_z^N`` [-], ``q >= 0``.
    x1, x2
        Values at ``F_z^N`` and ``2 F_z^N``.
    inv_q
        Optional precomputed ``1 / max(q, 1)`` (shared by several values; the tangent branch is
        only used for ``q > q_e >= 1``).

    Returns
    -------
    ``X(q) / q`` (equal to ``2 x1 - x2/2`` at ``q = 0``); multiply by ``q`` for ``X(q)``.
    """
    alpha = 2.0 * x1 - 0.5 * x2  # X = q (alpha - beta q)
    beta = x1 - 0.5 * x2
    # vertex q* = alpha / (2 beta) >= 1 when beta > 0 (concave parabola; q* >= 1 iff x2 >= 0)
    q_star = jnp.where(beta > 0.0, alpha / (2.0 * jnp.where(beta > 0.0, beta, 1.0)), 2.0)
    q_e = jnp.minimum(2.0, q_star)
    x_e = q_e * (alpha - beta * q_e)
    slope_e = alpha - 2.0 * beta * q_e
    if inv_q is None:
        inv_q = 1.0 / jnp.where(q > 1.0, q, 1.0)
    above = (x_e + slope_e * (q - q_e)) * inv_q
    return jnp.where(q > q_e, above, alpha - beta * q)


def load_interp_slip(q: Any, x1: Any, x2: Any) -> Any:
    """Slip-like value: linear through ``x1`` at ``q = 1`` and ``x2`` at ``q = 2``, held above 2."""
    qc = jnp.clip(q, 0.0, 2.0)
    return x1 + (x2 - x1) * (qc - 1.0)


def characteristics_at(F_z: Any, p: TMeasyParams, mu: Any = 1.0) -> Characteristics:
    """Curve parameters at wheel load ``F_z`` [N] and relative road friction ``mu`` [-].

    Implements the load interpolation and friction scaling of the module docstring.  ``F_z`` is
    clipped at 0 from below (a lifted wheel has ``q = 0``).
    """
    q = jnp.maximum(jnp.asarray(F_z, dtype=float), 0.0) / p.Fz_N
    inv_q = 1.0 / jnp.where(q > 1.0, q, 1.0)
    out: dict[str, Any] = {"q": q}
    for d in _DIRS:
        for name in _CURVE:
            x1 = getattr(p, f"{name}{d}_N")
            x2 = getattr(p, f"{name}{d}_2N")
            if name in _FORCE_LIKE:
                v = load_interp_force(q, x1, x2, inv_q)
                if name != "dF0":
                    v = v * mu
                out[f"{name}{d}_t"] = v
            else:
                out[f"{name}{d}"] = load_interp_slip(q, x1, x2) * mu
    for name in ("nL0", "sy0", "syE"):
        out[name] = load_interp_slip(q, getattr(p, f"{name}_N"), getattr(p, f"{name}_2N"))
    return Characteristics(**out)


def peak_friction(p: TMeasyParams, mu: Any = 1.0, *, direction: str = "x") -> Any:
    """Peak friction coefficient ``F^M / F_z`` [-] at the nominal load on a road of relative
    friction ``mu``: ``mu FMx_N / Fz_N`` (``direction="x"``) or ``mu FMy_N / Fz_N`` (``"y"``).

    vehdyn's one friction convention (docs/conventions.md): every road and model friction ``mu``
    is relative to the tire's reference friction (``mu = 1`` reproduces the tire's data); this is
    the physical coefficient (force over load) such a ``mu`` gives, the notes' ``mu`` of
    ``|xdd| <= mu g`` (Eq. (3.17)) and of the stopping distance ``v^2 / (2 mu g)``.
    """
    if direction not in _DIRS:
        raise ParameterError(f"peak_friction: direction = {direction!r}: expected 'x' or 'y'")
    FM = p.FMx_N if direction == "x" else p.FMy_N
    return mu * FM / p.Fz_N


def relative_friction(mu_peak: Any, p: TMeasyParams, *, direction: str = "x") -> Any:
    """Relative road friction ``mu`` [-] that gives the peak coefficient ``mu_peak`` [-] at the
    nominal load (the inverse of :func:`peak_friction`): ``mu_peak Fz_N / FMx_N``."""
    return mu_peak / peak_friction(p, 1.0, direction=direction)


def radial_coefficients(p: TMeasyParams) -> tuple[Any, Any]:
    """Coefficients ``(a1, a2)`` of ``F_z^S = a1 dz + a2 dz^2``, Eq. (2.36), from (2.37), (2.38).

    With ``c(dz) = a1 + 2 a2 dz`` one has ``c^2 = a1^2 + 4 a2 F_z^S``; at ``F_z^N`` and
    ``2 F_z^N`` this gives ``a2 = (c_2N^2 - c_N^2) / (4 F_z^N)`` and
    ``a1 = sqrt(2 c_N^2 - c_2N^2)`` (validated: ``c_N <= c_2N < sqrt(2) c_N``).
    """
    a2 = (p.cz_2N**2 - p.cz_N**2) / (4.0 * p.Fz_N)
    a1 = jnp.sqrt(2.0 * p.cz_N**2 - p.cz_2N**2)
    return a1, a2
