"""Kinematic characteristics of a corner: outputs of one pose and sweeps over travel / rack.

:func:`corner_channels` is the pure, differentiable map (hardpoints, travel, rack) -> named
characteristics; :func:`sweep_travel` and :func:`sweep_rack` evaluate it along a grid with
warm-started Newton solves (``lax.scan`` outwards from the design position), return the values
and their derivatives with respect to the swept variable, and check the loop closure.

Rates inside a channel (``spring_ratio``, ``roll_center_z``, ``tan_pitch_*``, the virtual
kingpin) are exact implicit-function derivatives.  The ``slopes`` of the channels along the
sweep come from a not-a-knot cubic spline through the swept values (error O(h^3) in the grid
step h; a full forward-mode derivative of every channel would double the compiled graph);
:func:`corner_channels` under ``jax.jvp`` gives exact slopes where they are needed.

Channels (all SI; angles in rad; "ratio" = element compression per wheel travel):

==================  ========================================================================
``wc_x/y/z``        wheel-centre position [m] (wheelbase change = Δwc_x)
``axis_x/y/z``      wheel rotation axis e_yR (1.1) [-]
``toe``             toe angle, Eq. (1.2), toe-in positive [rad]
``camber``          camber angle, Eq. (1.4), top outwards positive [rad]
``steer``           wheel heading angle −side·toe, positive to the left [rad]
``cp_x/y/z``        contact point P on the flat track [m] (track change = 2 Δcp_y)
``roll_center_z``   roll-centre height from the contact-point paths (section 4.2.3) [m]
``tan_pitch_P``     dx/dz of the carrier point at P (brake support angle, section 3.4.5) [-]
``tan_pitch_C``     dx/dz of the wheel centre (drive / inboard-brake support angle) [-]
``spring_length``   spring length [m]; ``spring_ratio`` = −d(length)/d(travel) [-]
``damper_length``   damper length [m]; ``damper_ratio`` likewise [-]
``caster``          caster angle ν, Eq. (1.5) [rad]          (steered suspensions only)
``kingpin``         kingpin inclination σ, Eq. (1.5) [rad]   (steered suspensions only)
``lever_d``         disturbing-force lever d (Fig. 1.15) [m] (steered suspensions only)
``n_K``, ``r_S``    kinematic kingpin offset and caster offset (Fig. 1.15) [m]
``anti_brake``      anti-dive (front) / anti-lift (rear) in braking [%]   (with ``anti=``)
``anti_drive``      anti-lift (front) / anti-squat (rear) in driving [%]  (with ``anti=``)
==================  ========================================================================

The anti-pitch channels need vehicle data (wheelbase, centre-of-gravity height, brake and
drive force shares, where brake and drive torques are reacted): pass :class:`AntiPitchParams`
as ``anti=`` to :func:`sweep_travel`, or add them to a finished sweep with
:func:`with_anti_pitch`.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array
from scipy.interpolate import CubicSpline

from vehdyn.core.frames import rotation_from_vector
from vehdyn.core.params import ParamsBase, check_choice, param, parameters
from vehdyn.kinematics import geometry as geo
from vehdyn.kinematics.solver import (
    Mechanism,
    carrier_point,
    check_closure,
    check_design,
    newton,
    quick_jit,
    twist,
)
from vehdyn.kinematics.suspensions import ARM_KINDS, design_axis, mechanism_for

__all__ = [
    "ANTI_POINTS",
    "CHANNEL_UNITS",
    "AntiPitchParams",
    "SweepResult",
    "channel_names",
    "corner_channels",
    "sweep_rack",
    "sweep_travel",
    "with_anti_pitch",
]

CHANNEL_UNITS = {
    "wc_x": "m",
    "wc_y": "m",
    "wc_z": "m",
    "axis_x": "-",
    "axis_y": "-",
    "axis_z": "-",
    "toe": "rad",
    "camber": "rad",
    "steer": "rad",
    "cp_x": "m",
    "cp_y": "m",
    "cp_z": "m",
    "roll_center_z": "m",
    "tan_pitch_P": "-",
    "tan_pitch_C": "-",
    "spring_length": "m",
    "spring_ratio": "-",
    "damper_length": "m",
    "damper_ratio": "-",
    "caster": "rad",
    "kingpin": "rad",
    "lever_d": "m",
    "n_K": "m",
    "r_S": "m",
    "anti_brake": "%",
    "anti_drive": "%",
}


def channel_names(mech: Mechanism) -> tuple[str, ...]:
    """The channels :func:`corner_channels` returns for ``mech`` (static)."""
    names = list(CHANNEL_UNITS)[:15]
    if mech.spring is not None:
        names += ["spring_length", "spring_ratio"]
    if mech.damper is not None:
        names += ["damper_length", "damper_ratio"]
    if mech.kingpin is not None:
        names += ["caster", "kingpin", "lever_d", "n_K", "r_S"]
    return tuple(names)


def _travel_vec(mech: Mechanism, s: Array) -> Array:
    return jnp.full((mech.n_travel,), s)


def corner_channels(mech: Mechanism, hp: Any, q: Array, travel: Array, rack: Array) -> Array:
    """Characteristics of the corner in pose ``q`` (closed at ``travel``, ``rack``) -> (n_ch,).

    Rates per unit travel come from the implicit-function theorem, ``dq/ds = -F_q^{-1} F_s``
    (parallel travel of both wheels for a solid axle); the virtual kingpin from the carrier
    twist per unit rack travel.  Order of the result: :func:`channel_names`.
    """
    trav = _travel_vec(mech, travel)
    c0 = mech.reference(hp)
    m0 = mech.wheel_centre(hp)
    side = jnp.sign(m0[1])
    e0 = design_axis(hp.toe0, hp.camber0, side)

    def geom(qq: Array) -> dict[str, Array]:
        m = carrier_point(qq, c0, m0)
        e = rotation_from_vector(qq[3:]) @ e0
        p, _, _ = geo.contact_point(m, e, hp.r_static)
        out = {"m": m, "e": e, "p": p}
        if mech.spring is not None:
            a, b = mech.spring(qq, hp)
            out["spring"] = jnp.linalg.norm(a - b)
        if mech.damper is not None:
            a, b = mech.damper(qq, hp)
            out["damper"] = jnp.linalg.norm(a - b)
        return out

    def res(qq: Array, tt: Array, uu: Array) -> Array:
        return mech.residual(qq, hp, tt, uu)

    # one forward-mode pass for F_q, F_travel, F_rack; one factorisation for all rates
    rack = jnp.asarray(rack, dtype=float)
    jac, f_t, f_u = jax.jacfwd(res, argnums=(0, 1, 2))(q, trav, rack)
    rhs = [f_t @ jnp.ones_like(trav)]
    if mech.n_travel == 2:
        rhs.append(f_t @ jnp.array([1.0, -1.0]))
    if mech.kingpin is not None:
        rhs.append(f_u)
    rates = -jnp.linalg.solve(jac, jnp.stack(rhs, axis=1))
    dq_s = rates[:, 0]
    g, dg = jax.jvp(geom, (q,), (dq_s,))
    m, e, p = g["m"], g["e"], g["p"]
    ref = c0 + q[:3]
    v_ref, w_s = twist(q, dq_s)
    v_p = v_ref + jnp.cross(w_s, p - ref)
    dm = dg["m"]

    if mech.n_travel == 2:
        v_r, w_r = twist(q, rates[:, 1])
        pt, ax = geo.screw_axis(v_r, w_r, ref)
        lam = (ref[0] - pt[0]) / ax[0]
        rc = pt[2] + lam * ax[2]
    else:
        rc = geo.roll_center_height(p[1], p[2], dg["p"][1], dg["p"][2])

    toe = geo.toe_angle(e, side)
    vals = [
        m[0],
        m[1],
        m[2],
        e[0],
        e[1],
        e[2],
        toe,
        geo.camber_angle(e, side),
        -side * toe,
        p[0],
        p[1],
        p[2],
        rc,
        v_p[0] / v_p[2],
        dm[0] / dm[2],
    ]
    if mech.spring is not None:
        vals += [g["spring"], -dg["spring"]]
    if mech.damper is not None:
        vals += [g["damper"], -dg["damper"]]
    if mech.kingpin is not None:
        v_u, w_u = twist(q, rates[:, -1])
        kp, e_s = mech.kingpin(q, hp, v_u, w_u)
        e_s = jnp.where(e_s[2] < 0.0, -e_s, e_s)
        off = geo.steering_offsets(kp, e_s, m, e, hp.r_static, side, track_height=p[2])
        vals += [
            geo.caster_angle(e_s),
            geo.kingpin_inclination(e_s, side),
            off["d"],
            off["n_K"],
            off["r_S"],
        ]
    return jnp.stack([jnp.asarray(v, dtype=float) for v in vals])


SWEEP_CHUNK = 32
"""Grid points per compiled scan of a sweep: every grid length and both swept variables
(travel, rack) of a suspension type share one compilation."""


def _sweep_chunk_impl(
    mech: Mechanism,
    hp: Any,
    q_start: Array,
    xs: Array,
    restart: Array,
    base: Array,
    step: Array,
) -> tuple[Array, tuple[Array, Array, Array], Array]:
    """One ``lax.scan`` over :data:`SWEEP_CHUNK` points at ``(travel, rack) = base + x step``.

    Each Newton solve starts from the previous point's pose (from the design pose where
    ``restart``); ``q_start`` carries the pose across chunks.  The hardpoints are traced, so
    one compilation serves every hardpoint set, corner and grid of a suspension type.  Also
    returns the constraint Jacobian at the design pose (for :func:`check_design`).
    """

    def point(q_prev: Array, xr: tuple[Array, Array]) -> tuple[Array, tuple[Array, Array, Array]]:
        x, rs = xr
        q_prev = jnp.where(rs, jnp.zeros(6), q_prev)
        s, u = base + x * step
        trav = _travel_vec(mech, s)
        q = newton(lambda qq: mech.residual(qq, hp, trav, u), q_prev)
        c = corner_channels(mech, hp, q, s, u)
        r = mech.residual(q, hp, trav, u)
        return q, (q, c, r)

    q_last, out = jax.lax.scan(point, q_start, (xs, restart))
    jac0 = jax.jacfwd(lambda q: mech.residual(q, hp, jnp.zeros(mech.n_travel), 0.0))(jnp.zeros(6))
    return q_last, out, jac0


_sweep_chunk = quick_jit(_sweep_chunk_impl, static_argnums=(0,))


def unlabelled(hp: Any) -> Any:
    """``hp`` with the static fields that only label it (arm ``kind``, solid-axle
    ``link_names``) set to fixed values, so that they do not split the compilation (static
    fields are part of the compiled function's key; these never enter the equations)."""
    changes: dict[str, str] = {}
    if hasattr(hp, "kind"):
        changes["kind"] = ARM_KINDS[0]
    if hasattr(hp, "link_names"):
        changes["link_names"] = "link_1, link_2, link_3, link_4"
    return hp.replace(**changes) if changes else hp


def _sweep(
    mech: Mechanism, hp: Any, grid: np.ndarray, base: Array, step: Array
) -> tuple[np.ndarray, ...]:
    """Poses, channels and residuals along ``grid``: from the design pose up the grid, then
    from the design pose down (warm-started Newton), in chunks of :data:`SWEEP_CHUNK`."""
    n = grid.size
    i0 = int(np.searchsorted(grid, 0.0))
    order = np.concatenate([np.arange(i0, n), np.arange(i0 - 1, -1, -1)])
    restart = np.zeros(n, dtype=bool)
    restart[0] = True
    restart[n - i0 :] = np.arange(n - i0, n) == n - i0
    n_pad = -(-n // SWEEP_CHUNK) * SWEEP_CHUNK
    xs = np.concatenate([grid[order], np.full(n_pad - n, grid[order[-1]])])
    rs = np.concatenate([restart, np.zeros(n_pad - n, dtype=bool)])
    q = jnp.zeros(6)
    outs = []
    jac0 = None
    for k in range(0, n_pad, SWEEP_CHUNK):
        q, out, jac0 = _sweep_chunk(
            mech,
            hp,
            q,
            jnp.asarray(xs[k : k + SWEEP_CHUNK]),
            jnp.asarray(rs[k : k + SWEEP_CHUNK]),
            base,
            step,
        )
        outs.append(out)
    inverse = np.argsort(order)
    q_all, c_all, r_all = (
        np.concatenate([np.asarray(o[i]) for o in outs])[:n][inverse] for i in range(3)
    )
    return q_all, c_all, r_all, np.asarray(jac0)


@dataclasses.dataclass(frozen=True)
class SweepResult:
    """Characteristics along a travel or rack grid (concrete NumPy arrays).

    ``values[name]`` and ``slopes[name]`` (derivative with respect to ``variable``) per channel;
    ``pose`` (n, 6); ``residual`` (n, 6) of the closed loops [m].
    """

    mechanism: str
    variable: str
    grid: np.ndarray
    channels: tuple[str, ...]
    values: dict[str, np.ndarray]
    slopes: dict[str, np.ndarray]
    pose: np.ndarray
    residual: np.ndarray

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[name]


def _run(mech: Mechanism | None, hp: Any, grid: Any, var: str, fixed: float) -> SweepResult:
    mech = mechanism_for(hp) if mech is None else mech
    g = np.asarray(grid, dtype=float)
    if g.ndim != 1 or g.size < 2 or np.any(np.diff(g) <= 0):
        from vehdyn.core.errors import ParameterError

        raise ParameterError(
            f"sweep grid: expected an increasing 1-D array of >= 2 values, got shape {g.shape}"
        )
    if var == "rack" and not mech.steered:
        from vehdyn.core.errors import ParameterError

        raise ParameterError(f"sweep_rack: {mech.name} has no steering (rack) input")
    if var == "travel":
        base, step = jnp.array([0.0, fixed]), jnp.array([1.0, 0.0])
    else:
        base, step = jnp.array([fixed, 0.0]), jnp.array([0.0, 1.0])
    q, c, r, jac0 = _sweep(mech, unlabelled(hp), g, base, step)
    if hasattr(hp, "link_names"):  # solid axles: the user's link names in messages
        names4 = tuple(n.strip() for n in hp.link_names.split(","))
        mech = dataclasses.replace(mech, constraint_names=names4 + tuple(mech.constraint_names[4:]))
    check_design(mech, hp, np.asarray(jac0))
    r = np.asarray(r)
    trav = g if var == "travel" else np.full_like(g, fixed)
    rack = g if var == "rack" else np.full_like(g, fixed)
    check_closure(mech, r, trav, rack)
    names = channel_names(mech)
    c = np.asarray(c)
    dc = (
        CubicSpline(g, c, axis=0, bc_type="not-a-knot").derivative()(g)
        if g.size > 2
        else np.gradient(c, g, axis=0)
    )
    return SweepResult(
        mechanism=mech.name,
        variable=var,
        grid=g,
        channels=names,
        values={n: c[:, i] for i, n in enumerate(names)},
        slopes={n: dc[:, i] for i, n in enumerate(names)},
        pose=np.asarray(q),
        residual=r,
    )


def sweep_travel(
    hp: Any,
    travel: Any,
    *,
    rack: float = 0.0,
    mech: Mechanism | None = None,
    anti: AntiPitchParams | None = None,
) -> SweepResult:
    """Characteristics over the wheel travel grid ``travel`` [m] at fixed ``rack`` [m].

    With ``anti`` (:class:`AntiPitchParams`) the sweep also has the channels ``anti_brake``
    and ``anti_drive`` [%] (:func:`with_anti_pitch`).  Raises :class:`~vehdyn.kinematics.solver.KinematicsError` naming the constraint and the
    travel where the loops cannot be closed, :class:`~vehdyn.ParameterError` for hardpoints
    that do not fix the carrier.
    """
    res = _run(mech, hp, travel, "travel", rack)
    return res if anti is None else with_anti_pitch(res, anti)


def sweep_rack(
    hp: Any, rack: Any, *, travel: float = 0.0, mech: Mechanism | None = None
) -> SweepResult:
    """Characteristics over the rack-travel grid ``rack`` [m] at fixed wheel ``travel`` [m]."""
    return _run(mech, hp, rack, "rack", travel)


ANTI_POINTS = ("contact_point", "wheel_centre")
"""Where a brake or drive force acts on the suspension (see :class:`AntiPitchParams`)."""


@parameters
class AntiPitchParams(ParamsBase):
    """Vehicle data for the anti-dive / anti-lift / anti-squat percentages of one axle (3.4.5).

    ``brake_point`` / ``drive_point``: ``contact_point`` if the torque is reacted by the wheel
    carrier or the axle body (brakes on the carrier; drive with the final drive on a solid
    axle) -- the support angle then follows from the contact-point path (``tan_pitch_P``);
    ``wheel_centre`` if it is reacted by the body (inboard brakes; half-shaft drive), which
    leaves the force at the wheel centre (``tan_pitch_C``).
    """

    axle: str = param("", "front | rear: the axle this corner belongs to", static=True)
    wheelbase: float = param("m", "wheelbase l = a + b", gt=0)
    cg_height: float = param("m", "centre-of-gravity height h above the track", gt=0)
    brake_fraction: float = param("-", "this axle's share of the braking force", ge=0, le=1)
    drive_fraction: float = param("-", "this axle's share of the driving force", ge=0, le=1)
    brake_point: str = param("", "contact_point | wheel_centre (see class doc)", static=True)
    drive_point: str = param("", "contact_point | wheel_centre (see class doc)", static=True)

    def _validate(self) -> None:

        for name, allowed in (
            ("axle", ("front", "rear")),
            ("brake_point", ANTI_POINTS),
            ("drive_point", ANTI_POINTS),
        ):
            check_choice(f"AntiPitchParams.{name}", getattr(self, name), allowed)


def with_anti_pitch(sweep: SweepResult, p: AntiPitchParams) -> SweepResult:
    """The sweep with the channels ``anti_brake`` and ``anti_drive`` [%] added (section 3.4.5).

    Virtual work of the longitudinal tire force F_x on the wheel travel z adds
    ``(dx/dz) F_x`` to the spring force (cf. Eq. (3.52), ``∂x/∂z F_x``).  In steady braking
    or driving with the acceleration a the wheel load of the front axle changes by
    ``+m a h / l``, of the rear axle by ``−m a h / l``, while the axle's longitudinal force is
    ``fraction · m a``.  The spring force stays unchanged (100 %) if
    ``σ (dx/dz) = h / (l · fraction)``, σ = +1 front, −1 rear, so

        anti = 100 · σ · (dx/dz) · (l / h) · fraction       [%],

    with ``dx/dz = tan_pitch_P`` or ``tan_pitch_C`` (see :class:`AntiPitchParams`); σ (dx/dz)
    is the tangent of the side-view angle of the line from the force's point to the pitch pole
    (Fig. 3.9), i.e. :func:`~vehdyn.kinematics.geometry.anti_pitch_percent` with the signed
    slope.  Front axle: anti-dive (braking) and anti-lift (driving); rear axle: anti-lift
    (braking) and anti-squat (driving).  Values and slopes along the sweep are the same
    linear map of the (exact) ``tan_pitch_*`` values and their slopes.
    """
    if sweep.variable != "travel":
        from vehdyn.core.errors import ParameterError

        raise ParameterError(
            f"with_anti_pitch: expected a wheel-travel sweep, got variable {sweep.variable!r}"
        )
    sigma = 1.0 if p.axle == "front" else -1.0
    channel = {"contact_point": "tan_pitch_P", "wheel_centre": "tan_pitch_C"}
    values, slopes = dict(sweep.values), dict(sweep.slopes)
    for name, point, frac in (
        ("anti_brake", p.brake_point, p.brake_fraction),
        ("anti_drive", p.drive_point, p.drive_fraction),
    ):
        k = float(geo.anti_pitch_percent(sigma, p.wheelbase, p.cg_height, frac))
        values[name] = k * sweep.values[channel[point]]
        slopes[name] = k * sweep.slopes[channel[point]]
    names = tuple(n for n in sweep.channels if n not in ("anti_brake", "anti_drive"))
    return dataclasses.replace(
        sweep, channels=(*names, "anti_brake", "anti_drive"), values=values, slopes=slopes
    )
