"""2-D suspension characteristic tables of a whole axle for the full vehicle (issue 13, item 2).

:func:`build_axle_table` solves the loop closure of any suspension of :mod:`.suspensions` on a
regular grid and stores, per grid node, the corner's pose channels **and their exact implicit
derivatives** (``f``, ``∂f/∂a``, ``∂f/∂b``, ``∂²f/∂a∂b`` from ``jax.jvp`` through the
``custom_root`` Newton solve of :func:`~vehdyn.kinematics.solver.solve_pose`).
:func:`evaluate_axle` interpolates them bicubically (Hermite) -- C1 in both arguments, exact at
the nodes, error O(h^4) -- with arithmetic and gathers only (no ``jnp.interp``, no search, no
linear-algebra custom call), so it can sit inside a vehicle's ``lax.scan`` that XLA:CPU compiles
into one kernel.

Grids
-----
* Independent suspensions (double wishbone, McPherson, five-link, arm kinds, twist beam in
  one of its modes): the table holds the **left** corner on the grid (wheel travel ``s``, rack
  travel ``u``); ``n_u = 1`` for an unsteered axle.  The right corner is the mirror image
  (y → −y) of the left one: its geometry at ``(s_R, u)`` is the mirror of the left geometry at
  ``(s_R, −u)`` (the rack moves both inner tie-rod joints by ``u`` along +y, which for the
  mirrored corner is the left corner's ``−u``).
* Solid axles (four links, e.g. two trailing links and an A-frame or a Panhard rod; Watt
  linkage): one rigid axle body, so both wheels depend on both travels (axle heave and roll).
  The grid is ``(s_L, s_R)`` and both corners are tabulated (a Panhard rod makes the axle
  asymmetric, so the right corner is *not* the mirror of the left one); no rack input.

Channels per corner (all relative to the design position, vehicle axes ISO 8855: x forward,
y left, z up): the wheel-centre displacement ``r`` [m] (3), the rotation vector ``θ`` [rad]
(3) of the wheel carrier (axle body) relative to its design orientation, the spring and
damper lengths [m] and the anti-roll-bar lever angle [rad].  The rotation is interpolated as
a rotation vector and turned into a matrix by Rodrigues' formula, so ``rot`` is orthonormal to
rounding whatever the interpolation error.

Wheel-carrier rotation ``rot`` (carrier axes → chassis axes) = ``R(θ) R0`` with the design
orientation ``R0`` of the left carrier ``R0 = R_z(−toe0) R_x(−camber0)`` (columns: wheel
heading e_xR, rotation axis e_yR of Eq. (1.1) -- toe-in and positive camber as in (1.2),
(1.4) --, radial direction e_zR).  The right carrier is the mirror image: ``rot_R = M rot_L' M``
with ``M = diag(1, −1, 1)`` (a proper rotation; its e_yR also points to the vehicle's left,
the convention of :mod:`.geometry`).

Anti-roll bar
-------------
With :class:`AntiRollBarGeometry` the bar is a torsion tube turning in body bushings about an
axis parallel to y_F; its lever (bar axis → ``lever_end``) is connected by a drop link (rigid,
ball-jointed) to ``link_point`` on the wheel carrier, arm or axle body.  ``arb_angle`` is the
lever rotation, **positive when the lever end moves up** (the jounce direction), defined the
same way on both corners.  The bar twist is ``φ_L − φ_R``; with the bar's torsional stiffness
``c_t`` [N m/rad] its potential is ``V = ½ c_t (φ_L − φ_R)²`` and the generalized force on the
wheel travel of corner i is ``Q_i = −c_t (φ_L − φ_R) (∂φ_L/∂s_i − ∂φ_R/∂s_i)`` (the bar's
kinematic lever ratio ``∂φ/∂s`` from the derivative of the table, e.g. ``jax.jacfwd`` of
:func:`evaluate_axle`).  Without a bar ``arb_angle`` is identically zero (``has_arb`` is
False): a bar-less axle has no bar lever.

Twist-beam axles are tabulated in the mode of their hardpoint set (``roll`` or ``parallel``,
the documented approximation of :class:`~vehdyn.kinematics.suspensions.TwistBeamHardpoints`)
as independent corners; the coupling of the two arms by the beam is not modelled.
"""

from __future__ import annotations

import dataclasses
from functools import partial
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array
from jax.typing import ArrayLike

from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.kinematics.solver import (
    Mechanism,
    carrier_point,
    check_closure,
    check_design,
    newton,
    solve_pose,
)
from vehdyn.kinematics.suspensions import mechanism_for

__all__ = [
    "AXLE_CHANNELS",
    "AntiRollBarGeometry",
    "AxleTable",
    "CornerGeometry",
    "arb_lever_angle",
    "build_axle_table",
    "design_rotation",
    "evaluate_axle",
]

AXLE_CHANNELS = (
    "r_x",
    "r_y",
    "r_z",
    "theta_x",
    "theta_y",
    "theta_z",
    "spring_length",
    "damper_length",
    "arb_angle",
)
"""Tabulated channels per corner (row order of :attr:`AxleTable.data`)."""

_M = np.array([1.0, -1.0, 1.0])
_N_CH = len(AXLE_CHANNELS)


@parameters
class AntiRollBarGeometry(ParamsBase):
    """Anti-roll bar of one axle: bar axis parallel to y_F, lever, drop link; left side [m].

    The right side is the mirror image.  ``link_point`` lies on the wheel carrier (independent
    suspensions; for an arm axle or a twist beam on the arm) or on the axle body (solid axles).
    """

    bar_pivot: ArrayLike = param("m", "a point on the bar's axis of rotation (body), left side")
    lever_end: ArrayLike = param("m", "drop-link joint at the end of the left bar lever")
    link_point: ArrayLike = param("m", "drop-link joint on the carrier / arm / axle body")

    def _validate(self) -> None:
        for name in ("bar_pivot", "lever_end", "link_point"):
            if np.shape(getattr(self, name)) != (3,):
                self._fail(name, f"a point [x, y, z], got shape {np.shape(getattr(self, name))}", 0)
        d = np.asarray(self.lever_end) - np.asarray(self.bar_pivot)
        if abs(d[0]) < 1e-3:
            self._fail("lever_end", "a lever with at least 1 mm extent along x", d[0])
        if np.linalg.norm(np.asarray(self.lever_end) - np.asarray(self.link_point)) < 1e-3:
            self._fail("link_point", "a drop link at least 1 mm long", 0.0)


def arb_lever_angle(pivot: Array, end0: Array, link0: Array, link: Array) -> Array:
    """Bar-lever angle φ [rad] that keeps the drop link at its design length (closed form).

    The lever end turns about the axis through ``pivot`` along y_F: ``E(ψ) = P + R_y(ψ) d``,
    ``d = E0 − P``; ``|E(ψ) − L|² = ℓ²`` reads ``A cos ψ + B sin ψ = C`` with ``w = P − L``,
    ``A = 2(w_x d_x + w_z d_z)``, ``B = 2(w_x d_z − w_z d_x)``,
    ``C = ℓ² − |w|² − |d|² − 2 w_y d_y``; ``ψ = atan2(B, A) + σ acos(C/√(A² + B²))`` on the
    branch with ψ = 0 in the design position.  Returned: ``φ = −sign(d_x) ψ``, positive when
    the lever end moves up.  Smooth away from the drop link's dead centre.
    """
    d = end0 - pivot
    ell2 = jnp.dot(end0 - link0, end0 - link0)

    def coeffs(lk: Array) -> tuple[Array, Array, Array]:
        w = pivot - lk
        a = 2.0 * (w[0] * d[0] + w[2] * d[2])
        b = 2.0 * (w[0] * d[2] - w[2] * d[0])
        c = ell2 - jnp.dot(w, w) - jnp.dot(d, d) - 2.0 * w[1] * d[1]
        return a, b, c

    a0, b0, _ = coeffs(link0)
    sigma = -jnp.sign(jnp.arctan2(b0, a0))
    a, b, c = coeffs(link)
    psi = jnp.arctan2(b, a) + sigma * jnp.arccos(jnp.clip(c / jnp.hypot(a, b), -1.0, 1.0))
    return -jnp.sign(d[0]) * psi


def design_rotation(toe0: ArrayLike, camber0: ArrayLike) -> Array:
    """Design wheel-carrier rotation ``R0 = R_z(−toe0) R_x(−camber0)`` of the left corner.

    Its second column is the design rotation axis of
    :func:`~vehdyn.kinematics.suspensions.design_axis` (toe-in and camber (1.2), (1.4)).
    """
    t, c = jnp.asarray(toe0, dtype=float), jnp.asarray(camber0, dtype=float)
    rz = jnp.array([[jnp.cos(t), jnp.sin(t), 0.0], [-jnp.sin(t), jnp.cos(t), 0.0], [0, 0, 1.0]])
    rx = jnp.array([[1.0, 0, 0], [0, jnp.cos(c), jnp.sin(c)], [0, -jnp.sin(c), jnp.cos(c)]])
    return rz @ rx


@parameters
class AxleTable(ParamsBase):
    """Characteristics of one axle on a regular grid (see the module docstring).

    ``data[i, j, k, c, :]`` = ``(f, ∂f/∂a, ∂f/∂b, ∂²f/∂a∂b)`` of channel ``c``
    (:data:`AXLE_CHANNELS`) of tabulated corner ``k`` at grid node ``(a_i, b_j)``:
    ``a = s`` (left wheel travel), ``b = u`` (rack travel) for independent suspensions (one
    tabulated corner, the left one); ``a = s_L``, ``b = s_R`` for solid axles (two corners).
    """

    s0: float = param("m", "first wheel-travel grid value (+ = jounce)")
    ds: float = param("m", "wheel-travel grid step", gt=0)
    u0: float = param("m", "first rack-travel grid value (0 for an unsteered axle)")
    du: float = param("m", "rack-travel grid step (1 m, unused, when n_u = 1)", gt=0)
    data: ArrayLike = param("-", "node values and derivatives, (n_s, n_b, n_corners, 9, 4), SI")
    design_r: ArrayLike = param("m", "design wheel-centre position of the left corner")
    design_rot: ArrayLike = param("-", "design carrier rotation R0 of the left corner (3, 3)")
    kingpin_point: ArrayLike = param(
        "m", "design kingpin (steering axis) point of the left corner; zeros if unsteered"
    )
    kingpin_axis: ArrayLike = param(
        "-", "design kingpin unit direction (upwards) of the left corner; zeros if unsteered"
    )
    r_static: float = param("m", "static loaded tire radius of the hardpoint set", gt=0)
    mechanism: str = param("", "suspension type (Mechanism.name)", static=True)
    coupled: bool = param("", "True for solid axles: grid (s_L, s_R), two corners", static=True)
    steered: bool = param("", "True if the grid has a rack-travel axis", static=True)
    has_arb: bool = param("", "True if arb_angle comes from an anti-roll bar", static=True)

    def _validate(self) -> None:
        d = np.shape(self.data)
        n_corners = 2 if self.coupled else 1
        if len(d) != 5 or d[2:] != (n_corners, _N_CH, 4) or d[0] < 2:
            self._fail("data", f"shape (n_s >= 2, n_b, {n_corners}, {_N_CH}, 4), got {d}", 0.0)
        if self.coupled and d[1] != d[0]:
            self._fail("data", f"a square (s_L, s_R) grid for a solid axle, got {d[:2]}", 0.0)
        if self.steered and (self.coupled or d[1] < 2):
            self._fail("data", "a rack axis of >= 2 nodes (independent suspension)", 0.0)
        if not self.steered and not self.coupled and d[1] != 1:
            self._fail("data", f"n_u = 1 for an unsteered axle, got {d[1]}", 0.0)
        for name, shape in (
            ("design_r", (3,)),
            ("design_rot", (3, 3)),
            ("kingpin_point", (3,)),
            ("kingpin_axis", (3,)),
        ):
            if np.shape(getattr(self, name)) != shape:
                self._fail(name, f"shape {shape}, got {np.shape(getattr(self, name))}", 0.0)

    @property
    def n_s(self) -> int:
        return int(np.shape(self.data)[0])

    @property
    def n_u(self) -> int:
        """Rack-travel nodes (1 for unsteered and solid axles)."""
        return 1 if self.coupled else int(np.shape(self.data)[1])

    @property
    def s_grid(self) -> np.ndarray:
        return float(self.s0) + float(self.ds) * np.arange(self.n_s)

    @property
    def u_grid(self) -> np.ndarray:
        return float(self.u0) + float(self.du) * np.arange(self.n_u)

    @property
    def design_r_both(self) -> np.ndarray:
        """Design wheel-centre positions (2, 3) [m], rows (left, right)."""
        r = np.asarray(self.design_r, dtype=float)
        return np.stack([r, r * _M])

    @property
    def track(self) -> float:
        """Design wheel-centre track 2 y_M [m]."""
        return 2.0 * float(np.asarray(self.design_r)[1])


class CornerGeometry(NamedTuple):
    """Geometry of both corners of an axle (leading axis ``(..., 2)`` = left, right).

    Attributes
    ----------
    r
        Wheel-centre position relative to the design wheel centres, (..., 2, 3) [m].
    rot
        Wheel-carrier rotation matrix, carrier axes → chassis axes, (..., 2, 3, 3).
    spring_length, damper_length
        Element lengths (..., 2) [m].
    arb_angle
        Anti-roll-bar lever angle (..., 2) [rad], positive with the lever end up.
    in_range
        (..., 2) bool: the inputs this corner depends on lie on the table's grid.
    """

    r: Array
    rot: Array
    spring_length: Array
    damper_length: Array
    arb_angle: Array
    in_range: Array


# ------------------------------------------------------------------------------- evaluation


def _hermite(t: Array) -> tuple[Array, Array]:
    """Cubic Hermite basis (h00, h10, h01, h11) and its derivatives at t ∈ [0, 1], (..., 4)."""
    t2 = t * t
    t3 = t2 * t
    h = jnp.stack([2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2], axis=-1)
    dh = jnp.stack([6 * t2 - 6 * t, 3 * t2 - 4 * t + 1, -6 * t2 + 6 * t, 3 * t2 - 2 * t], axis=-1)
    return h, dh


def _cell(x: Array, x0: Any, dx: Any, n: int) -> tuple[Array, Array, Array, Array]:
    """Cell index, local coordinate, clipped x and the in-range flag on a uniform grid."""
    x_end = x0 + (n - 1) * dx
    xc = jnp.clip(x, x0, x_end)
    t = (xc - x0) / dx
    i = jnp.clip(jnp.floor(t).astype(jnp.int32), 0, n - 2)
    tol = 1e-9 * dx
    ok = (x >= x0 - tol) & (x <= x_end + tol)
    return i, t - i, xc, ok


def _interp(table: AxleTable, a: Array, b: Array) -> tuple[Array, Array]:
    """Bicubic Hermite value of all corner channels at ``(a, b)`` -> ((..., n_c, 9), in_range).

    Beyond the grid the value is continued linearly with the interpolated boundary slopes.
    """
    data = jnp.asarray(table.data)
    n_a, n_b = data.shape[0], data.shape[1]
    if table.coupled:
        b0, db = table.s0, table.ds
    else:
        b0, db = table.u0, table.du
    i, ta, ac, ok_a = _cell(a, table.s0, table.ds, n_a)
    ha, dha = _hermite(ta)
    if n_b == 1:
        c0, c1 = data[i, 0], data[i + 1, 0]  # (..., n_c, 9, 4)
        w = (ha[..., 0], ha[..., 1] * table.ds, ha[..., 2], ha[..., 3] * table.ds)
        dw = (dha[..., 0], dha[..., 1] * table.ds, dha[..., 2], dha[..., 3] * table.ds)

        def comb(wts: tuple[Array, ...]) -> Array:
            e = (..., None, None)
            return (
                wts[0][e] * c0[..., 0]
                + wts[1][e] * c0[..., 1]
                + wts[2][e] * c1[..., 0]
                + wts[3][e] * c1[..., 1]
            )

        val = comb(w)
        slope = comb(dw) / table.ds
        return val + slope * (a - ac)[..., None, None], ok_a
    j, tb, bc, ok_b = _cell(b, b0, db, n_b)
    hb, dhb = _hermite(tb)
    # corner nodes (i + p, j + q), p, q ∈ {0, 1}; per node the blocks f, f_a, f_b, f_ab
    e = (..., None, None)
    val = jnp.zeros(data.shape[2:4])
    d_a = jnp.zeros(data.shape[2:4])
    d_b = jnp.zeros(data.shape[2:4])
    for p in (0, 1):
        for q in (0, 1):
            node = data[i + p, j + q]  # (..., n_c, 9, 4)
            # value weights: (h0p or h1p·Δa) × (h0q or h1q·Δb)
            wa_f, wa_d = ha[..., 2 * p], ha[..., 2 * p + 1] * table.ds
            wb_f, wb_d = hb[..., 2 * q], hb[..., 2 * q + 1] * db
            da_f, da_d = dha[..., 2 * p] / table.ds, dha[..., 2 * p + 1]
            db_f, db_d = dhb[..., 2 * q] / db, dhb[..., 2 * q + 1]
            blocks = (node[..., 0], node[..., 1], node[..., 2], node[..., 3])
            val = val + (
                (wa_f * wb_f)[e] * blocks[0]
                + (wa_d * wb_f)[e] * blocks[1]
                + (wa_f * wb_d)[e] * blocks[2]
                + (wa_d * wb_d)[e] * blocks[3]
            )
            d_a = d_a + (
                (da_f * wb_f)[e] * blocks[0]
                + (da_d * wb_f)[e] * blocks[1]
                + (da_f * wb_d)[e] * blocks[2]
                + (da_d * wb_d)[e] * blocks[3]
            )
            d_b = d_b + (
                (wa_f * db_f)[e] * blocks[0]
                + (wa_d * db_f)[e] * blocks[1]
                + (wa_f * db_d)[e] * blocks[2]
                + (wa_d * db_d)[e] * blocks[3]
            )
    out = val + d_a * (a - ac)[e] + d_b * (b - bc)[e]
    return out, ok_a & ok_b


def _rodrigues(theta: Array) -> Array:
    """Rodrigues' formula over leading axes, (..., 3) -> (..., 3, 3), element-wise only.

    ``R = I + a K + b K²`` with ``K² = θ θᵀ − |θ|² I`` (the series of
    :func:`~vehdyn.core.frames.rotation_from_vector` below ``|θ|² = 1e-8``); written without
    matrix products so that XLA:CPU fuses it into the surrounding kernel (a batched 3 × 3
    ``dot`` is a separate, slow library kernel in a step loop).
    """
    t2 = jnp.sum(theta * theta, axis=-1)
    small = t2 < 1e-8
    t2s = jnp.where(small, 1.0, t2)
    t = jnp.sqrt(t2s)
    a = jnp.where(small, 1.0 - t2 / 6.0 + t2 * t2 / 120.0, jnp.sin(t) / t)[..., None, None]
    b = jnp.where(small, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, (1.0 - jnp.cos(t)) / t2s)[
        ..., None, None
    ]
    x, y, z = theta[..., 0], theta[..., 1], theta[..., 2]
    zero = jnp.zeros_like(x)
    k = jnp.stack(
        [jnp.stack([zero, -z, y], -1), jnp.stack([z, zero, -x], -1), jnp.stack([-y, x, zero], -1)],
        axis=-2,
    )
    outer = theta[..., :, None] * theta[..., None, :]
    eye = jnp.eye(3)
    return eye + a * k + b * (outer - t2[..., None, None] * eye)


def _matmul3(a: Array, b: Array) -> Array:
    """``a @ b`` for (..., 3, 3) matrices by broadcasting and a sum (fusible, no ``dot``)."""
    return jnp.sum(a[..., :, :, None] * b[..., None, :, :], axis=-2)


def evaluate_axle(table: AxleTable, s: ArrayLike, u: ArrayLike = 0.0) -> CornerGeometry:
    """Geometry of both corners for wheel travels ``s`` (..., 2) = (left, right) and rack ``u``.

    Pure JAX (jit, vmap, grad), C1 in ``s`` and ``u``; ``u`` has shape ``(...)`` (ignored by
    unsteered and solid axles).  Outside the grid the channels continue linearly and
    ``in_range`` is False for the corners concerned.
    """
    s = jnp.asarray(s, dtype=float)
    u = jnp.broadcast_to(jnp.asarray(u, dtype=float), s.shape[:-1])
    s_l, s_r = s[..., 0], s[..., 1]
    rot0 = jnp.asarray(table.design_rot)
    mm = jnp.asarray(_M)
    if table.coupled:
        ch, ok = _interp(table, s_l, s_r)  # (..., 2, 9)
        ok2 = jnp.stack([ok, ok], axis=-1)
        rot0s = jnp.stack([rot0, mm[:, None] * rot0 * mm[None, :]])
        rot = _matmul3(_rodrigues(ch[..., 3:6]), rot0s)
    else:
        both_s = jnp.stack([s_l, s_r], axis=-1)
        both_u = jnp.stack([u, -u], axis=-1)
        ch, ok2 = _interp(table, both_s, both_u)  # (..., 2, 1, 9), (..., 2)
        ch = ch[..., 0, :]
        sgn = jnp.array([[1.0, 1.0, 1.0], [1.0, -1.0, 1.0]])  # r: y -> -y on the right
        rot_l = _matmul3(_rodrigues(ch[..., 3:6]), rot0)  # (..., 2, 3, 3), left-side frames
        flip = jnp.stack([jnp.ones(3), mm])
        rot = flip[:, :, None] * rot_l * flip[:, None, :]
        ch = jnp.concatenate([ch[..., :3] * sgn, ch[..., 3:]], axis=-1)
    return CornerGeometry(
        r=ch[..., 0:3],
        rot=rot,
        spring_length=ch[..., 6],
        damper_length=ch[..., 7],
        arb_angle=ch[..., 8],
        in_range=ok2,
    )


# ---------------------------------------------------------------------------------- building


def _mirror_traced(hp: Any) -> Any:
    """Mirror image (y → −y) of every point field, usable on traced hardpoints."""
    changes = {}
    for f in dataclasses.fields(hp):
        if f.metadata.get("unit") != "m" or f.metadata.get("static"):
            continue
        v = jnp.asarray(getattr(hp, f.name))
        if v.ndim >= 1 and v.shape[-1] == 3:
            changes[f.name] = v * jnp.asarray(_M)
    return dataclasses.replace(hp, **changes)


def _arb_fields(arb: AntiRollBarGeometry | None) -> Any:
    if arb is None:
        return None
    return (jnp.asarray(arb.bar_pivot), jnp.asarray(arb.lever_end), jnp.asarray(arb.link_point))


def _corner_channels(mech: Mechanism, hp: Any, arb: Any, q: Array, *, right: bool = False) -> Array:
    """The 9 table channels of one corner for the carrier (axle) pose ``q``."""
    c0 = mech.reference(hp)
    m0 = mech.wheel_centre(hp)
    mm = jnp.asarray(_M)
    hp_c = _mirror_traced(hp) if right else hp
    if right:
        m0 = m0 * mm
    r = carrier_point(q, c0, m0) - m0
    sp = mech.spring(q, hp_c) if mech.spring is not None else None
    dp = mech.damper(q, hp_c) if mech.damper is not None else None
    spring = jnp.linalg.norm(sp[0] - sp[1]) if sp is not None else jnp.zeros(())
    damper = jnp.linalg.norm(dp[0] - dp[1]) if dp is not None else jnp.zeros(())
    if arb is None:
        phi = jnp.zeros(())
    else:
        pivot, end0, link0 = (x * mm for x in arb) if right else arb
        phi = arb_lever_angle(pivot, end0, link0, carrier_point(q, c0, link0))
    return jnp.concatenate([r, q[3:], jnp.stack([spring, damper, phi])])


def _middle(grid: np.ndarray) -> int:
    return int(np.argmin(np.abs(grid)))


def _outward(grid: np.ndarray) -> list[int]:
    """Node indices from the node nearest 0 upwards, then downwards."""
    i0, n = _middle(grid), grid.size
    return [*range(i0, n), *range(i0 - 1, -1, -1)]


def _scan_plan(grid_a: np.ndarray, grid_b: np.ndarray) -> tuple[np.ndarray, ...]:
    """Continuation order over the grid and the warm start of every node.

    Columns (fixed b) outwards from the column nearest b = 0; in each column the nodes
    outwards from the node nearest a = 0.  That node starts from the same node of the
    neighbouring column towards the centre (the centre node from the design pose, scan index
    ``n_a n_b``), the others from their neighbour towards the middle.  Returns the flat grid
    index (``i n_b + j``) of each scan step, the scan step each node starts from, and the
    inverse order.
    """
    n_b = grid_b.size
    order = [(i, j) for j in _outward(grid_b) for i in _outward(grid_a)]
    pos = {node: k for k, node in enumerate(order)}
    i0, j0 = _middle(grid_a), _middle(grid_b)
    src = np.empty(len(order), dtype=np.int32)
    for k, (i, j) in enumerate(order):
        if i == i0:
            src[k] = len(order) if j == j0 else pos[(i0, j - 1 if j > j0 else j + 1)]
        else:
            src[k] = pos[(i - 1 if i > i0 else i + 1, j)]
    flat = np.array([i * n_b + j for i, j in order], dtype=np.int32)
    return flat, src, np.argsort(flat).astype(np.int32)


def _node(mech: Mechanism, hp: Any, arb: Any, q_guess: Array, a: Array, b: Array) -> Any:
    """Pose, channel values and the derivative blocks (f, f_a, f_b, f_ab) at one grid node.

    Newton's method closes the loops (warm start ``q_guess``); the derivatives of the pose are
    the implicit-function ones: ``q_a = −J⁻¹ F_a``, ``q_b = −J⁻¹ F_b`` and
    ``q_ab = −J⁻¹ (F_qq[q_a, q_b] + F_qa q_b + F_qb q_a + F_ab)`` (the bracket is the mixed
    second derivative of ``F(q + ε_a q_a + ε_b q_b, (a + ε_a, b + ε_b))``, a nested ``jvp``);
    the channels' derivatives follow by the chain rule along the second-order path
    ``q + ε_a q_a + ε_b q_b + ε_a ε_b q_ab``.
    """
    coupled = mech.n_travel == 2

    def res(q: Array, ab: Array) -> Array:
        if coupled:
            return mech.residual(q, hp, ab, 0.0)
        return mech.residual(q, hp, ab[:1], ab[1])

    def chans(q: Array) -> Array:
        out = [_corner_channels(mech, hp, arb, q)]
        if coupled:
            out.append(_corner_channels(mech, hp, arb, q, right=True))
        return jnp.concatenate(out)

    ab = jnp.stack([a, b])
    e_a, e_b = jnp.array([1.0, 0.0]), jnp.array([0.0, 1.0])
    q = newton(lambda qq: res(qq, ab), q_guess)
    jac, f_ab = jax.jacfwd(res, argnums=(0, 1))(q, ab)  # (6, 6), (6, 2)
    dq = -jnp.linalg.solve(jac, f_ab)
    q_a, q_b = dq[:, 0], dq[:, 1]

    def mixed(fun: Any) -> tuple[Array, Array, Array, Array]:
        """fun(ε_a, ε_b) and its derivatives ∂_a, ∂_b, ∂_ab at 0 (one nested jvp)."""

        def inner(eb: Array) -> tuple[Array, Array]:
            return jax.jvp(lambda ea: fun(ea, eb), (0.0,), (1.0,))

        (f0, fa), (fb, fab) = jax.jvp(inner, (0.0,), (1.0,))
        return f0, fa, fb, fab

    w = mixed(lambda ea, eb: res(q + ea * q_a + eb * q_b, ab + ea * e_a + eb * e_b))[3]
    q_ab = -jnp.linalg.solve(jac, w)
    blocks = jnp.stack(
        mixed(lambda ea, eb: chans(q + ea * q_a + eb * q_b + ea * eb * q_ab)), axis=-1
    )  # (n_c*9, 4)
    return q, blocks, res(q, ab)


@partial(jax.jit, static_argnums=(0,))
def _build_grid(
    mech: Mechanism, hp: Any, arb: Any, a: Array, b: Array, src: Array
) -> tuple[Array, Array, Array]:
    """One ``lax.scan`` over the grid nodes in continuation order (see :func:`_scan_plan`):
    each Newton solve starts from the converged pose of a neighbouring node."""
    n = a.shape[0]

    def step(q_all: Array, x: tuple[Array, Array, Array, Array]) -> Any:
        k, ak, bk, sk = x
        q, blocks, res = _node(mech, hp, arb, q_all[sk], ak, bk)
        return q_all.at[k].set(q), (blocks, res)

    _, (blocks, res) = jax.lax.scan(step, jnp.zeros((n + 1, 6)), (jnp.arange(n), a, b, src))
    jac0 = jax.jacfwd(lambda q: mech.residual(q, hp, jnp.zeros(mech.n_travel), 0.0))(jnp.zeros(6))
    return blocks, res, jac0


def _kingpin(mech: Mechanism, hp: Any) -> tuple[np.ndarray, np.ndarray]:
    """Design kingpin point and upward unit direction (virtual kingpin: screw axis of steering)."""
    from vehdyn.kinematics.solver import twist

    def f(u: Array) -> Array:
        return solve_pose(mech, hp, jnp.zeros(1), u)

    dq = jax.jacfwd(f)(0.0)
    v, w = twist(jnp.zeros(6), dq)
    if mech.kingpin is None:
        raise ConfigError(f"{mech.name}: the mechanism has no kingpin (not a steered axle)")
    pt, e = mech.kingpin(jnp.zeros(6), hp, v, w)
    e = jnp.where(e[2] < 0.0, -e, e)
    return np.asarray(pt, dtype=float), np.asarray(e / jnp.linalg.norm(e), dtype=float)


def build_axle_table(
    hp: Any,
    *,
    travel: tuple[float, float] = (-0.08, 0.08),
    n_s: int = 33,
    rack: tuple[float, float] | None = None,
    n_u: int = 15,
    arb: AntiRollBarGeometry | None = None,
    mech: Mechanism | None = None,
) -> AxleTable:
    """Tabulate an axle from its hardpoint set (left corner, or the whole solid axle).

    Parameters
    ----------
    hp
        Any hardpoint set of :mod:`vehdyn.kinematics.suspensions`.
    travel
        Wheel-travel range (rebound, jounce) [m] of the grid; must contain 0.
    n_s
        Wheel-travel nodes (per travel axis for solid axles).
    rack
        Rack-travel range [m] (e.g. ``(-p.rack_stroke, p.rack_stroke)`` of
        :class:`~vehdyn.kinematics.steering.RackPinionParams`) for a steered corner, ``None``
        for an unsteered axle.
    n_u
        Rack-travel nodes (with ``rack``).
    arb
        Anti-roll bar of the axle (:class:`AntiRollBarGeometry`) or ``None``.
    mech
        The mechanism (default :func:`~vehdyn.kinematics.suspensions.mechanism_for`).

    Raises
    ------
    KinematicsError
        Naming the constraint and the travel where the loops cannot be closed.
    ParameterError
        For bad grids, a rack on an unsteered or solid axle, singular hardpoints.
    """
    mech = mechanism_for(hp) if mech is None else mech
    lo, hi = float(travel[0]), float(travel[1])
    if not (lo < 0.0 < hi) or int(n_s) < 3:
        raise ParameterError(
            f"build_axle_table: travel = {travel!r}, n_s = {n_s}: expected rebound < 0 < jounce "
            "and n_s >= 3"
        )
    coupled = mech.n_travel == 2
    if rack is not None and (coupled or not mech.steered):
        raise ParameterError(f"build_axle_table: rack = {rack!r}: {mech.name} has no rack input")
    if rack is not None and (not float(rack[0]) < 0.0 < float(rack[1]) or int(n_u) < 3):
        raise ParameterError(
            f"build_axle_table: rack = {rack!r}, n_u = {n_u}: expected left < 0 < right, n_u >= 3"
        )
    grid_a = np.linspace(lo, hi, int(n_s))
    if coupled:
        grid_b = grid_a
    elif rack is not None:
        grid_b = np.linspace(float(rack[0]), float(rack[1]), int(n_u))
    else:
        grid_b = np.zeros(1)
    n_a, n_b = grid_a.size, grid_b.size
    flat, src, inverse = _scan_plan(grid_a, grid_b)
    # pad the scan to a power of two (>= 64 nodes) so that grids of similar size share one
    # compilation; the padding repeats the design-position solve
    n_pad = max(64, 1 << int(np.ceil(np.log2(flat.size))))
    a_nodes = np.zeros(n_pad)
    b_nodes = np.zeros(n_pad)
    a_nodes[: flat.size] = grid_a[flat // n_b]
    b_nodes[: flat.size] = grid_b[flat % n_b]
    src_pad = np.full(n_pad, n_pad, dtype=np.int32)
    src_pad[: flat.size] = np.where(src == flat.size, n_pad, src)
    blocks, res, jac0 = _build_grid(
        mech, hp, _arb_fields(arb), jnp.asarray(a_nodes), jnp.asarray(b_nodes), jnp.asarray(src_pad)
    )
    blocks, res = np.asarray(blocks)[: flat.size], np.asarray(res)[: flat.size]
    blocks = blocks[inverse].reshape(n_a, n_b, -1, _N_CH, 4)
    res = res[inverse]
    check_design(mech, hp, np.asarray(jac0))
    aa, bb = np.meshgrid(grid_a, grid_b, indexing="ij")
    if coupled:
        trav, rk = np.stack([aa.ravel(), bb.ravel()], axis=1), np.zeros(aa.size)
    else:
        trav, rk = aa.ravel(), bb.ravel()
    check_closure(mech, res, trav, rk)
    if rack is not None:
        kp, ke = _kingpin(mech, hp)
    else:
        kp, ke = np.zeros(3), np.zeros(3)
    return AxleTable(
        s0=float(grid_a[0]),
        ds=float(grid_a[1] - grid_a[0]),
        u0=float(grid_b[0]) if rack is not None else 0.0,
        du=float(grid_b[1] - grid_b[0]) if rack is not None else 1.0,
        data=np.asarray(blocks),
        design_r=np.asarray(mech.wheel_centre(hp), dtype=float),
        design_rot=np.asarray(design_rotation(hp.toe0, hp.camber0)),
        kingpin_point=kp,
        kingpin_axis=ke,
        r_static=float(hp.r_static),
        mechanism=mech.name,
        coupled=coupled,
        steered=rack is not None,
        has_arb=arb is not None,
    )
