"""Wheel load, slips, combined-slip forces and the TMeasy torques (notes, sections 2.3-2.8).

All functions are pure JAX, broadcast over their arguments and are finite (value and gradient)
for every finite input, including zero slip, zero speed and zero wheel load.

Slip regularisation
-------------------
The slips of the notes divide by the transport velocity ``r_D |Omega|`` (Eqs. (2.51), (2.53)),
which vanishes at standstill.  vehdyn adds the small regularising speed ``v_N`` of the tire
parameters (see ``docs/conventions.md``)::

    s_x = (r_D Omega - v_x) / (r_D |Omega| + v_N),     s_y = -v_y / (r_D |Omega| + v_N).

Above a few ``v_N`` this is the notes' definition; at standstill the slips are sliding
velocities divided by ``v_N``, i.e. the steady-state force acts as a very steep, but finite and
smooth, damper.  To use the tire down to and through standstill, integrate the dynamic tire
(:mod:`vehdyn.tire.dynamics`), whose deflection states turn that damper into a stiff spring and
stop any creep; the same regularisation is applied to the camber and bore slips.

Combined slip (TMeasy, section 2.8, Fig. 2.14)
----------------------------------------------
The slips are normalised, ``ŝ_x = s_x / ŝ_x^N``, ``ŝ_y = (s_y + s_y^γ) / ŝ_y^N``, with

    ŝ_x^N = sM_x/(sM_x + sM_y) + (FM_x/dF0_x) / (FM_x/dF0_x + FM_y/dF0_y)    (and x <-> y),

so that both directions reach their maxima at similar normalised slips.  The generalised slip
``s = sqrt(ŝ_x^2 + ŝ_y^2)`` and the direction ``cos φ = ŝ_x/s``, ``sin φ = ŝ_y/s`` give the
combined curve parameters

    dF0 = sqrt((dF0_x ŝ_x^N cos φ)^2 + (dF0_y ŝ_y^N sin φ)^2),
    sM  = sqrt((sM_x / ŝ_x^N cos φ)^2 + (sM_y / ŝ_y^N sin φ)^2),   FM = sqrt((FM_x cos φ)^2 + (FM_y sin φ)^2),

and likewise ``sS``, ``FS``.  The force ``F = F(s)`` of the 1-D characteristic acts along the
slip direction: ``F_x = F cos φ``, ``F_y = F sin φ``.  For pure slip (``φ = 0`` or ``90°``)
this *is* the 1-D curve of that direction.  At exactly zero slip the direction is undefined;
there ``F_x`` uses the x- and ``F_y`` the y-slope, so that ``jax.grad`` returns the driving and
cornering stiffnesses ``dF0_x``, ``dF0_y`` there.

Camber (section 2.6) enters through the equivalent lateral slip ``s_y^γ = s_γ/3`` (Eqs. (2.62),
(2.66)).  The camber part of the side force is ``F_y^γ = (F(s)/s) ŝ_y^γ`` with ``ŝ_y^γ =
s_y^γ / ŝ_y^N``: the linear law (2.67) with the *global* inclination ``F/s`` of the slip state
in place of ``dF_y^0``, as the notes recommend for Fig. 2.10; it fades where the tire slides.
So that the sum cannot leave the friction envelope, the camber part is limited smoothly to the
headroom ``h = FM(φ) - F(s)`` left by the slip force: ``F_y^γ -> h tanh(F_y^γ / h)`` (at
``s = 0`` and 2° camber this changes the linear law by about 0.2 %; near the maximum of the
curve the camber force vanishes).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax.numpy as jnp

from vehdyn.core.params import check_choice
from vehdyn.tire.characteristic import global_slope
from vehdyn.tire.params import (
    Characteristics,
    TMeasyParams,
    characteristics_at,
    radial_coefficients,
)

__all__ = [
    "CombinedForces",
    "bore_torque",
    "camber_slip",
    "combined_forces",
    "combined_from_characteristics",
    "contact_length",
    "low_speed_blend",
    "normalised_trail",
    "rolling_radius",
    "rolling_radius_exact",
    "rolling_resistance_torque",
    "self_aligning_torque",
    "sine_step",
    "slips",
    "static_deflection",
    "tilting_torque",
    "transport_velocity",
    "wheel_load",
]


_TINY = 1e-100


# --------------------------------------------------------------------------------------------
# wheel load and radii (sections 2.2.1, 2.3)
# --------------------------------------------------------------------------------------------
def wheel_load(dz: Any, dz_dot: Any, p: TMeasyParams) -> Any:
    """Wheel load ``F_z = a1 Δz + a2 Δz^2 + d_R Δż >= 0`` [N], Eqs. (2.34)-(2.39).

    Parameters
    ----------
    dz
        Normal tire deflection ``Δz = e_n^T Δr`` [m] (positive: compressed).
    dz_dot
        Deflection rate ``Δż`` [m/s] (positive: compressing).
    p
        Tire parameters (``cz_N``, ``cz_2N``, ``Fz_N``, ``d_R``).

    Returns
    -------
    Wheel load [N]; zero when the tire has lifted off (``Δz <= 0``) and when the damper would
    pull (the tire only pushes on the road).
    """
    a1, a2 = radial_coefficients(p)
    dzp = jnp.maximum(dz, 0.0)
    f = a1 * dzp + a2 * dzp * dzp + p.d_R * dz_dot
    return jnp.where(dz > 0.0, jnp.maximum(f, 0.0), 0.0)


def static_deflection(F_z: Any, p: TMeasyParams) -> Any:
    """Deflection ``Δz`` [m] with ``a1 Δz + a2 Δz^2 = F_z``, the inverse of Eq. (2.36).

    Written as ``2 F_z / (a1 + sqrt(a1^2 + 4 a2 F_z))`` (no cancellation for ``a2 -> 0``).
    """
    a1, a2 = radial_coefficients(p)
    F = jnp.maximum(F_z, 0.0)
    return 2.0 * F / (a1 + jnp.sqrt(a1 * a1 + 4.0 * a2 * F))


def rolling_radius(dr: Any, p: TMeasyParams) -> Any:
    """Dynamic rolling radius ``r_D = r0 - Δr/3`` [m], Eq. (2.6).

    With ``cos Δφ = r_S / r0 ≈ 1 - Δφ^2/2`` (2.3), Eq. (2.6) gives ``r_D = r0 (1 - Δφ^2/6)
    = r0 - Δr/3 = 2/3 r0 + 1/3 r_S``: this is TMeasy's weighting of ``r0`` and ``r_S``, used by
    vehdyn.  ``Δr`` is clipped to ``[0, r0]``.
    """
    return p.r0 - jnp.clip(dr, 0.0, p.r0) / 3.0


def rolling_radius_exact(dr: Any, p: TMeasyParams) -> Any:
    """Dynamic rolling radius ``r_D = r0 sin Δφ / Δφ`` with ``cos Δφ = r_S / r0`` [m], Eq. (2.5)."""
    c = 1.0 - jnp.clip(dr, 0.0, p.r0) / p.r0
    pos = c < 1.0
    phi = jnp.arccos(jnp.where(pos, c, 0.5))
    return jnp.where(pos, p.r0 * jnp.sin(phi) / phi, p.r0)


def contact_length(dr: Any, r0: Any) -> Any:
    """Contact length ``L = 2 sqrt(r0^2 - (r0 - Δr)^2)`` [m], Eq. (2.47) (≈ sqrt(8 r0 Δr), (2.48)).

    ``Δr`` is clipped to ``[0, r0]``; ``L = 0`` (with zero gradient) for an unloaded tire.
    """
    d = jnp.clip(dr, 0.0, r0)
    arg = d * (2.0 * r0 - d)
    pos = arg > 0.0
    return jnp.where(pos, 2.0 * jnp.sqrt(jnp.where(pos, arg, 1.0)), 0.0)


# --------------------------------------------------------------------------------------------
# slips (sections 2.4-2.7)
# --------------------------------------------------------------------------------------------
def transport_velocity(omega: Any, r_D: Any, p: TMeasyParams) -> Any:
    """Regularised transport velocity ``r_D |Omega| + v_N`` [m/s] (module docstring)."""
    return r_D * jnp.abs(omega) + p.v_N


def slips(v_x: Any, v_y: Any, omega: Any, r_D: Any, p: TMeasyParams) -> tuple[Any, Any]:
    """Longitudinal and lateral slip ``(s_x, s_y)`` [-], Eqs. (2.51), (2.53), regularised.

    Parameters
    ----------
    v_x, v_y
        Contact-point velocity along ``e_x`` and ``e_y`` [m/s], Eqs. (2.32), (2.33).
    omega
        Wheel angular speed ``Omega`` about ``e_yR`` [rad/s] (positive: rolling forward).
    r_D
        Dynamic rolling radius [m].
    p
        Tire parameters (``v_N``).
    """
    v_t = transport_velocity(omega, r_D, p)
    return (r_D * omega - v_x) / v_t, -v_y / v_t


def camber_slip(omega: Any, gamma: Any, r_D: Any, L: Any, p: TMeasyParams) -> Any:
    """Equivalent lateral camber slip ``s_y^γ = s_γ / 3`` [-], Eqs. (2.62), (2.66).

    ``s_γ = -Omega sin(γ) (L/2) / (r_D |Omega| + v_N)`` with the regularisation of the slips;
    ``γ`` is the camber angle of Eq. (2.15) [rad], ``L`` the contact length [m].
    """
    return -omega * jnp.sin(gamma) * 0.5 * L / transport_velocity(omega, r_D, p) / 3.0


# --------------------------------------------------------------------------------------------
# combined forces (section 2.8)
# --------------------------------------------------------------------------------------------
class CombinedForces(NamedTuple):
    """Result of :func:`combined_forces`.

    Attributes
    ----------
    F_x, F_y
        Longitudinal and lateral tire force [N] (camber force included in ``F_y``).
    F
        Magnitude ``F(s)`` of the combined force [N].
    s
        Generalised (normalised) slip ``s`` [-].
    G_x, G_y
        Global slopes ``dF_x = F_x/s_x`` and ``dF_y = F_y/s_y`` of the slip force (camber part
        excluded) [N per unit slip]
        (finite everywhere; equal to ``dF0_x``, ``dF0_y`` at zero slip); used by the bore torque
        and the dynamic tire.
    s_y_eq
        Generalised slip expressed as lateral slip, ``s ŝ_y^N`` [-] (the argument of the
        pneumatic trail in combined slip; ``|s_y|`` for pure lateral slip).
    char
        The load- and friction-dependent curve parameters used.
    """

    F_x: Any
    F_y: Any
    F: Any
    s: Any
    G_x: Any
    G_y: Any
    s_y_eq: Any
    char: Characteristics


def combined_from_characteristics(
    s_x: Any,
    s_y: Any,
    c: Characteristics,
    s_y_gamma: Any = 0.0,
    *,
    combined_slip: str = "normalised",
    transition: str = "cubic",
) -> CombinedForces:
    """Combined-slip forces for given curve parameters ``c`` (see :func:`combined_forces`).

    ``combined_slip="normalised"`` is Rill's normalisation of section 2.8 (vehdyn's default);
    ``"plain"`` combines the slips without it (``ŝ_x = ŝ_y = 1``: ``s = |(s_x, s_y)|``, the curve
    parameters mixed over the direction of the slip itself), as LFDM does.  ``transition`` is
    the curve between ``sM`` and ``sS`` (:func:`~vehdyn.tire.characteristic`).
    """
    check_choice("combined_slip", combined_slip, ("normalised", "plain"))
    if combined_slip == "normalised":
        rx = c.FMx_t / c.dF0x_t
        ry = c.FMy_t / c.dF0y_t
        sxn = c.sMx / (c.sMx + c.sMy) + rx / (rx + ry)
        syn = 2.0 - sxn  # = sMy/(sMx + sMy) + ry/(rx + ry)
    else:
        sxn = jnp.ones_like(c.sMx)
        syn = jnp.ones_like(c.sMy)
    ixn = 1.0 / sxn
    iyn = 1.0 / syn
    hx = s_x * ixn
    hy = s_y * iyn
    ss = hx * hx + hy * hy
    # below |s| ~ 1e-50 the slip is zero for all purposes; the threshold keeps the derivatives
    # of hx^2/ss (which contain ss^2) clear of floating-point underflow
    pos = ss > _TINY
    ss_safe = jnp.where(pos, ss, 1.0)
    s = jnp.where(pos, jnp.sqrt(ss_safe), 0.0)
    c2 = jnp.where(pos, hx * hx / ss_safe, 0.5)

    def mix(xv: Any, yv: Any, w: Any) -> Any:
        return jnp.sqrt(xv * xv * w + yv * yv * (1.0 - w))

    dF0 = mix(c.dF0x_t * sxn, c.dF0y_t * syn, c2)
    sM = mix(c.sMx * ixn, c.sMy * iyn, c2)
    FM = mix(c.FMx_t, c.FMy_t, c2)
    sS = mix(c.sSx * ixn, c.sSy * iyn, c2)
    FS = mix(c.FSx_t, c.FSy_t, c2)
    g = global_slope(s, dF0, sM, FM, sS, FS, transition=transition)  # per unit load ratio q
    gx = jnp.where(pos, g, c.dF0x_t * sxn)
    gy = jnp.where(pos, g, c.dF0y_t * syn)
    q = c.q
    if isinstance(s_y_gamma, int | float) and s_y_gamma == 0.0:
        # no camber (a Python zero, known at trace time): |F| = F(s), on the curve itself
        return CombinedForces(
            F_x=q * gx * hx,
            F_y=q * gy * hy,
            F=q * g * s,
            s=s,
            G_x=q * gx * ixn,
            G_y=q * gy * iyn,
            s_y_eq=s * syn,
            char=c,
        )
    # camber, Eq. (2.67) with the global inclination: F_y^g = q G hg, limited smoothly to the
    # headroom h = max(FM, FS)(phi) - F(s) of the combined curve, |F_y^g,eff| = h tanh(|F_y^g|/h)
    hg = s_y_gamma * iyn
    f_cam = gy * hg
    f_env = mix(jnp.maximum(c.FMx_t, c.FSx_t), jnp.maximum(c.FMy_t, c.FSy_t), c2)
    head = jnp.maximum(f_env - g * s, 0.0)
    hpos = head > _TINY
    h_safe = jnp.where(hpos, head, 1.0)
    f_cam = jnp.where(hpos, h_safe * jnp.tanh(f_cam / h_safe), 0.0)
    fx = gx * hx
    fy = gy * hy + f_cam
    ff = fx * fx + fy * fy
    fpos = ff > _TINY
    f_abs = jnp.where(fpos, jnp.sqrt(jnp.where(fpos, ff, 1.0)), 0.0)
    return CombinedForces(
        F_x=q * fx,
        F_y=q * fy,
        F=q * f_abs,
        s=s,
        G_x=q * gx * ixn,
        G_y=q * gy * iyn,
        s_y_eq=s * syn,
        char=c,
    )


def combined_forces(
    s_x: Any, s_y: Any, F_z: Any, p: TMeasyParams, mu: Any = 1.0, s_y_gamma: Any = 0.0
) -> CombinedForces:
    """TMeasy combined-slip tire forces (module docstring; notes section 2.8, Fig. 2.14).

    Parameters
    ----------
    s_x, s_y
        Longitudinal and lateral slip [-] (:func:`slips`).
    F_z
        Wheel load [N] (:func:`wheel_load`); negative values are treated as 0.
    p
        Tire parameters.
    mu
        Road friction relative to the tire's reference friction [-] (``RoadSurface.friction``).
    s_y_gamma
        Equivalent lateral camber slip [-] (:func:`camber_slip`); 0 without camber.

    Returns
    -------
    :class:`CombinedForces` (``.F_x``, ``.F_y`` [N], global slopes, generalised slip, curves).
    """
    return combined_from_characteristics(
        s_x,
        s_y,
        characteristics_at(F_z, p, mu),
        s_y_gamma,
        combined_slip=p.combined_slip,
        transition=p.transition,
    )


def sine_step(x: Any, x0: Any, x1: Any) -> Any:
    """Smooth step from 0 at ``x <= x0`` to 1 at ``x >= x1`` (C¹; Chrono's ``ChSineStep``):
    ``xi - sin(2 pi xi) / (2 pi)`` with ``xi = (x - x0) / (x1 - x0)`` clipped to [0, 1]."""
    xi = jnp.clip((x - x0) / (x1 - x0), 0.0, 1.0)
    return xi - jnp.sin(2.0 * jnp.pi * xi) / (2.0 * jnp.pi)


def low_speed_blend(
    F_x: Any, F_y: Any, v_x: Any, v_sx: Any, v_sy: Any, F_z: Any, p: TMeasyParams, mu: Any = 1.0
) -> tuple[Any, Any]:
    """Forces ``(F_x, F_y)`` [N] of the steady-state tire after the low-speed option.

    ``p.low_speed == "regularised"``: unchanged (the slips' ``v_N`` alone regularises).
    ``"coulomb_blend"`` (LFDM's tire without tread dynamics): the Coulomb force
    ``F_C = mu F_z tanh(-2 v_s / v_coulomb)`` per direction (``v_sx = v_x - r_D Omega``,
    ``v_sy``: the slip velocities [m/s]; the vector limited to the circle ``mu F_z``) is blended
    with the TMeasy force, ``F = (1 - w) F_C + w F``, ``w = sine_step(|v_x|, v_blend_begin,
    v_blend_end)`` over the contact's longitudinal speed ``v_x`` [m/s].  ``mu`` is the road's
    relative friction (docs/conventions.md; on the reference road the Coulomb coefficient is 1,
    as in LFDM).
    """
    if p.low_speed == "regularised":
        return F_x, F_y
    Fz = jnp.maximum(F_z, 0.0)
    lim = mu * Fz
    fx0 = lim * jnp.tanh(-2.0 * v_sx / p.v_coulomb)
    fy0 = lim * jnp.tanh(-2.0 * v_sy / p.v_coulomb)
    n2 = fx0 * fx0 + fy0 * fy0
    big = n2 > lim * lim
    scale = jnp.where(big, lim / jnp.sqrt(jnp.where(big, n2, 1.0)), 1.0)
    w = sine_step(jnp.abs(v_x), p.v_blend_begin, p.v_blend_end)
    return (1.0 - w) * scale * fx0 + w * F_x, (1.0 - w) * scale * fy0 + w * F_y


# --------------------------------------------------------------------------------------------
# torques (sections 2.5, 2.7; rolling resistance and tilting torque)
# --------------------------------------------------------------------------------------------
def normalised_trail(s_y: Any, nL0: Any, sy0: Any, syE: Any) -> Any:
    """Normalised pneumatic trail ``n/L`` [-] over lateral slip (Fig. 2.9).

    With ``w = s_y^0 / s_y^E`` and ``z = |s_y| / s_y^0``:

    * ``|s_y| <= s_y^0``: ``(n/L)_0 [(1 - w)(1 - z) + w (1 - (3 - 2z) z^2)]``
      (from ``(n/L)_0`` down to 0 at ``s_y^0``);
    * ``s_y^0 < |s_y| <= s_y^E``: ``-(n/L)_0 (1 - w) (|s_y| - s_y^0)/s_y^0
      [(s_y^E - |s_y|)/(s_y^E - s_y^0)]^2`` (the negative lobe);
    * ``|s_y| > s_y^E``: 0 (all particles slide; the force acts at the contact point).

    The function is even in ``s_y`` and C¹ (the slopes match at ``s_y^0`` and ``s_y^E``).
    """
    sa = jnp.abs(s_y)
    w = sy0 / syE
    z = sa / sy0
    n1 = nL0 * ((1.0 - w) * (1.0 - z) + w * (1.0 - (3.0 - 2.0 * z) * z * z))
    e = jnp.clip((syE - sa) / (syE - sy0), 0.0, 1.0)
    n2 = -nL0 * (1.0 - w) * (sa - sy0) / sy0 * e * e
    return jnp.where(sa <= sy0, n1, jnp.where(sa <= syE, n2, 0.0))


def self_aligning_torque(forces: CombinedForces, L: Any) -> Any:
    """Self-aligning torque ``M_S = -n F_y`` [N m], Eq. (2.55), with ``n = (n/L)(s_y) L``.

    The trail is evaluated at the generalised slip expressed as lateral slip
    (``CombinedForces.s_y_eq``): for pure lateral slip that is ``|s_y|`` (Fig. 2.9); under
    combined slip a sliding tire (large ``s_x``) loses its trail, as all particles slide.
    ``L`` is the contact length [m] (:func:`contact_length`).
    """
    c = forces.char
    n = normalised_trail(forces.s_y_eq, c.nL0, c.sy0, c.syE) * L
    return -n * forces.F_y


def bore_torque(
    omega_n: Any,
    omega: Any,
    r_D: Any,
    forces: CombinedForces,
    p: TMeasyParams,
) -> Any:
    """Bore torque ``M_B`` [N m], Eqs. (2.73)-(2.75).

    ``M_B = (1/12) B^2 dF_x (-omega_n) / (r_D |Omega| + v_N)`` with the bore slip (2.74)
    regularised like the other slips, ``B = b`` the tire width and ``dF_x`` the global
    longitudinal slope ``CombinedForces.G_x`` (the driving stiffness at small slip, smaller when
    the tire slides, "the actual friction and slip conditions" of section 2.7).  The result is
    limited to ``|M_B| <= B F_x^S / 4`` (2.75) with the actual sliding force.

    Parameters
    ----------
    omega_n
        Angular velocity of the wheel about the track normal ``e_n^T omega_0W`` [rad/s], (2.69).
    omega
        Wheel spin ``Omega`` [rad/s].
    r_D
        Dynamic rolling radius [m].
    forces
        The combined forces at the same operating point.
    p
        Tire parameters (``b``, ``v_N``).
    """
    m_lin = p.b * p.b / 12.0 * forces.G_x * (-omega_n) / transport_velocity(omega, r_D, p)
    m_max = 0.25 * p.b * forces.char.FSx
    return jnp.clip(m_lin, -m_max, m_max)


def rolling_resistance_torque(F_z: Any, r_S: Any, omega: Any, r_D: Any, p: TMeasyParams) -> Any:
    """Rolling resistance torque ``M_y = -f_r r_S F_z tanh(r_D Omega / v_N)`` [N m] about ``e_yR``.

    The simple law ``F_R = f_r F_z`` (force at the static radius), smoothed through standstill
    with the regularising speed ``v_N``; it opposes the wheel spin.
    """
    return -p.f_r * r_S * F_z * jnp.tanh(r_D * omega / p.v_N)


def tilting_torque(F_z: Any, F_y: Any, p: TMeasyParams) -> Any:
    """Tilting (overturning) torque ``M_x = -F_z F_y / c_y`` [N m] about ``e_x``.

    The lateral force deflects the tire by ``y = F_y / c_y``, which moves the contact patch, and
    with it the wheel load, against the force: the simplest law with the right sign.  Camber
    effects on the pressure distribution are left out.
    """
    return -F_z * F_y / p.c_y
