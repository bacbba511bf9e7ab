"""Engine and gearbox on elastic mounts: a 6-DOF rigid body (notes sections 5.4.2, 5.5.1).

The powertrain unit (engine + gearbox, mass ``m``, inertia ``inertia`` (``I``) about its centre of gravity in
chassis axes) sits on ``n`` mounts (3 or 4).  Coordinates are the **small** displacement ``r``
(3,) and rotation ``theta`` (3,) of the unit relative to the chassis, in chassis axes (x forward,
y left, z up), measured from the unloaded geometry.  Mount ``i`` connects the chassis point
``r_mount[i]`` (chassis coordinates relative to the vehicle's centre of gravity; the same rows
as the vehicle's ``attach_points``) with the coincident point of the unit at
``s_i = r_mount[i] - c_E`` from its centre of gravity; its deflection is
``d_i = r + theta x s_i`` and its rate ``d_i' = v + omega x s_i``.

Mount laws (``vehdyn.elements``, one per mount and chassis direction): rubber springs
(:class:`~vehdyn.elements.LinearSpring`) and dampers (:class:`~vehdyn.elements.LinearDamper`)
with stiffness and damping per direction; optionally a hydro-mount
(:class:`~vehdyn.elements.HydroMount`, section 5.4.2, Eqs. (5.57)-(5.61)) in the vertical
direction of each mount, selected by ``hydro[i]`` in ``[0, 1]``: the vertical law is
``(1 - hydro) k_z u + hydro F_H(u, s)`` plus the rubber damping.  The hydro-mount's fluid states
``(u_F, v_F)`` are integrated for every mount; with ``hydro[i] = 0`` they do not act (exactly the
rubber mount, same code path).  Element convention: ``u = -d`` (the unit moving towards ``-e``
compresses the mount in that direction), the element force ``F > 0`` pushes the unit along
``+e``.

Chassis motion: the inputs are the accelerations of the ``n`` chassis mount points ``a_mount``
(n, 3) (chassis axes, without gravity: the vehicle's ``attach_acc`` rows).  The unit's equations
in the chassis frame need the chassis acceleration at the unit's centre of gravity ``a_C`` and the
chassis angular acceleration ``alpha``; they are the least-squares rigid-body fit
``a_i = a_C + alpha x s_i`` (the centripetal terms ``omega x (omega x s_i)`` of the chassis, below
1e-3 g at ride-comfort body rates, are neglected like the Coriolis terms of the relative motion).
The fit's 6x6 normal equations are solved by the unrolled Cholesky
:func:`~vehdyn.core.multibody.solve_spd` (no LAPACK call inside a step loop), like the inertia.

``m (r'' + a_C) = sum F_i - m g e_z``, ``I (omega' + alpha) = sum s_i x F_i + M_react e_M``
(gyroscopic terms of the small relative rotation neglected).  ``M_react`` [N m] is the torque
reacting on the unit about the axis ``e_M`` -- for a transverse front-wheel-drive unit the sum
of the front wheels' drive torques with ``e_M = (0, -1, 0)`` (the wheels are driven about ``+y``,
the housing reacts about ``-y``).  The output ``F_mount`` (n, 3) is the force of the unit on the
chassis at each mount point (state-dependent only: no feed-through), ready for
``vehicle.F_attach``; at rest it carries the unit's weight.
"""

from __future__ import annotations

import functools
from typing import Any, NamedTuple

import jax.numpy as jnp
import numpy as np

from vehdyn.core.block import Block
from vehdyn.core.errors import ParameterError
from vehdyn.core.multibody import solve_spd
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import Signal, SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.elements.dampers import LinearDamper
from vehdyn.elements.hydromount import HydroMount, notes_hydromount
from vehdyn.elements.springs import LinearSpring
from vehdyn.models.attachment import effective_base_acceleration

__all__ = [
    "EngineParams",
    "EngineState",
    "engine_block",
    "engine_derivatives",
    "engine_energy",
    "engine_outputs",
    "engine_static_state",
    "fit_matrix",
    "midsize_engine",
]


@parameters
class EngineParams(ParamsBase):
    """Powertrain unit on mounts (see module doc).  ``n`` = number of mounts (3 or 4)."""

    m: float = param("kg", "mass of engine and gearbox", gt=0)
    inertia: Any = param("kg m^2", "inertia tensor (3, 3) about the CG, chassis axes")
    c_E: Any = param("m", "CG of the unit, chassis coords rel. to the vehicle CG (3,)")
    r_mount: Any = param("m", "mount points (n, 3), chassis coords rel. to the vehicle CG")
    rubber: LinearSpring = param("", "rubber stiffness per mount and direction, c (n, 3)")
    damping: LinearDamper = param("", "rubber damping per mount and direction, d (n, 3)")
    hydro_law: HydroMount = param("", "hydro-mount law (fields scalar or (n,)), vertical")
    hydro: Any = param("-", "hydro-mount share per mount (n,), 0 = rubber, 1 = hydro", ge=0, le=1)
    e_M: Any = param("-", "unit axis (3,) of the reaction torque M_react")
    g: float = param("m/s^2", "gravitational acceleration", gt=0)
    on: float = param(
        "-",
        "1: the unit acts on its mounts; 0: it passes no force (unit merged rigidly into "
        "the chassis, see vehdyn.models.attachment.merge_rigid_masses)",
        ge=0,
        le=1,
    )

    def _validate(self) -> None:
        n = np.asarray(self.r_mount).shape
        if len(n) != 2 or n[1] != 3 or n[0] not in (3, 4):
            self._fail("r_mount", "an array of shape (3, 3) or (4, 3)", np.asarray(self.r_mount))
        for name in ("c_E", "e_M"):
            if np.asarray(getattr(self, name)).shape != (3,):
                self._fail(name, "shape (3,)", np.asarray(getattr(self, name)))
        J = np.asarray(self.inertia)
        if J.shape != (3, 3) or not np.allclose(J, J.T) or np.any(np.linalg.eigvalsh(J) <= 0):
            self._fail("inertia", "a symmetric positive definite (3, 3) array", J)
        if abs(np.linalg.norm(np.asarray(self.e_M)) - 1.0) > 1e-9:
            self._fail("e_M", "a unit vector", np.asarray(self.e_M))
        if np.asarray(self.hydro).shape != (n[0],):
            self._fail("hydro", f"shape ({n[0]},)", np.asarray(self.hydro))
        for el, field in ((self.rubber, "c"), (self.damping, "d")):
            if np.broadcast_shapes(np.shape(getattr(el, field)), (n[0], 3)) != (n[0], 3):
                self._fail("rubber" if field == "c" else "damping", f"{field} of shape ({n[0]}, 3)")
        s = np.asarray(self.r_mount) - np.asarray(self.c_E)
        if np.linalg.matrix_rank(_fit_design(s)) < 6:
            self._fail("r_mount", "three mount points that are not collinear")

    @property
    def n_mounts(self) -> int:
        return int(np.asarray(self.r_mount).shape[0])


class EngineState(NamedTuple):
    """Relative pose and rates of the unit [m, rad, m/s, rad/s]; hydro fluid states (n,)."""

    r: Any
    theta: Any
    v: Any
    omega: Any
    u_F: Any
    v_F: Any


def _skew(s: Any) -> Any:
    s = jnp.asarray(s)
    z = jnp.zeros_like(s[..., 0])
    return jnp.stack(
        [
            jnp.stack([z, -s[..., 2], s[..., 1]], -1),
            jnp.stack([s[..., 2], z, -s[..., 0]], -1),
            jnp.stack([-s[..., 1], s[..., 0], z], -1),
        ],
        -2,
    )


def _fit_design(s: np.ndarray) -> np.ndarray:
    """Rows ``a_i = a_C + alpha x s_i = a_C - [s_i]x alpha`` stacked: (3n, 6)."""
    rows = []
    for si in s:
        S = np.array([[0, -si[2], si[1]], [si[2], 0, -si[0]], [-si[1], si[0], 0]])
        rows.append(np.hstack([np.eye(3), -S]))
    return np.vstack(rows)


def fit_matrix(p: EngineParams) -> np.ndarray:
    """Pseudo-inverse (6, 3n) mapping the stacked mount-point accelerations to ``(a_C, alpha)``."""
    s = np.asarray(p.r_mount) - np.asarray(p.c_E)
    return np.linalg.pinv(_fit_design(s))


def _mount_forces(s: EngineState, p: EngineParams) -> tuple[Any, Any, Any]:
    """Forces of the mounts on the unit (n, 3), chassis axes; mount deflections and rates."""
    sv = jnp.asarray(p.r_mount) - jnp.asarray(p.c_E)
    d = s.r + jnp.cross(s.theta, sv)  # (n, 3)
    dd = s.v + jnp.cross(s.omega, sv)
    u, v = -d, -dd  # element compressions
    F_rub = p.rubber.force(u) + p.damping.force(u, v)
    law = p.hydro_law
    hs = jnp.stack([s.u_F, s.v_F], axis=-1)
    F_h = law.force(u[:, 2], v[:, 2], hs)
    h = jnp.asarray(p.hydro)
    k_z = jnp.broadcast_to(jnp.asarray(p.rubber.c), u.shape)[:, 2]
    F_z = F_rub[:, 2] + h * (F_h - k_z * u[:, 2])
    F = F_rub.at[:, 2].set(F_z)
    return F, u, v


def engine_derivatives(s: EngineState, a_mount: Any, M_react: Any, p: EngineParams) -> EngineState:
    """Time derivatives for the mount-point accelerations ``a_mount`` (n, 3) [m/s^2] and the
    reaction torque ``M_react`` [N m]."""
    sv = jnp.asarray(p.r_mount) - jnp.asarray(p.c_E)
    F, u, v = _mount_forces(s, p)
    # least-squares rigid-body fit of the chassis motion: (G^T G) x = G^T a, G = [I, -[s_i]x]
    G = jnp.concatenate([jnp.broadcast_to(jnp.eye(3), (sv.shape[0], 3, 3)), -_skew(sv)], -1)
    G = jnp.reshape(G, (-1, 6))
    aa = solve_spd(G.T @ G, G.T @ jnp.reshape(jnp.asarray(a_mount), (-1,)))
    a_C, alpha = aa[:3], aa[3:]
    acc = jnp.sum(F, axis=0) / p.m - a_C - jnp.array([0.0, 0.0, 1.0]) * p.g
    M = jnp.sum(jnp.cross(sv, F), axis=0) + M_react * jnp.asarray(p.e_M)
    domega = solve_spd(jnp.asarray(p.inertia), M) - alpha
    law = p.hydro_law
    hs = jnp.stack([s.u_F, s.v_F], axis=-1)
    ds = law.state_rate(u[:, 2], v[:, 2], hs)
    return EngineState(r=s.v, theta=s.omega, v=acc, omega=domega, u_F=ds[:, 0], v_F=ds[:, 1])


def engine_outputs(s: EngineState, a_mount: Any, M_react: Any, p: EngineParams) -> dict[str, Any]:
    """``F_mount`` (n, 3) [N]: forces of the unit on the chassis mount points (chassis axes);
    ``deflection`` (n, 3) [m] mount deflections ``d_i`` (unit relative to chassis)."""
    F, u, _ = _mount_forces(s, p)
    return {"F_mount": -F, "deflection": -u}


def engine_energy(s: EngineState, p: EngineParams) -> Any:
    """Kinetic + rubber + gravitational + hydro-mount energy [J] relative to the chassis."""
    _, u, _ = _mount_forces(s, p)
    T = 0.5 * p.m * jnp.sum(s.v**2) + 0.5 * s.omega @ (jnp.asarray(p.inertia) @ s.omega)
    k = jnp.broadcast_to(jnp.asarray(p.rubber.c), u.shape)
    h = jnp.asarray(p.hydro)
    V_rub = 0.5 * jnp.sum(k * u**2) - 0.5 * jnp.sum(h * k[:, 2] * u[:, 2] ** 2)
    law = p.hydro_law
    e = u[:, 2] - s.u_F
    a = jnp.abs(e)
    two_s = 2.0 * law.s_F
    V_F = jnp.where(
        a <= two_s,
        law.c_F * a**3 / (12.0 * law.s_F),
        0.5 * law.c_F * (a - law.s_F) ** 2 + law.c_F * law.s_F**2 / 6.0,
    )
    V_h = jnp.sum(h * (0.5 * law.c_T * u[:, 2] ** 2 + V_F + 0.5 * law.m_F * s.v_F**2))
    return T + V_rub + V_h + p.m * p.g * s.r[2]


def engine_static_state(p: EngineParams) -> EngineState:
    """Static equilibrium on a chassis at rest (linear: the hydro fluid force vanishes at rest)."""
    sv = np.asarray(p.r_mount) - np.asarray(p.c_E)
    n = p.n_mounts
    k = np.broadcast_to(np.asarray(p.rubber.c, dtype=float), (n, 3)).copy()
    h = np.asarray(p.hydro, dtype=float)
    k[:, 2] = (1 - h) * k[:, 2] + h * np.broadcast_to(np.asarray(p.hydro_law.c_T, float), (n,))
    # d_i = J_i q, q = (r, theta); stiffness K = sum J_i^T diag(k_i) J_i; load: weight at CG
    K = np.zeros((6, 6))
    for i in range(n):
        S = np.array([[0, -sv[i, 2], sv[i, 1]], [sv[i, 2], 0, -sv[i, 0]], [-sv[i, 1], sv[i, 0], 0]])
        J = np.hstack([np.eye(3), -S])
        K += J.T @ np.diag(k[i]) @ J
    load = np.array([0.0, 0.0, -float(p.m) * float(p.g), 0.0, 0.0, 0.0])
    try:
        q = np.linalg.solve(K, load)
    except np.linalg.LinAlgError:  # pragma: no cover - rank checked in EngineParams
        raise ParameterError("EngineParams: mount stiffness matrix is singular") from None
    d = q[:3] + np.cross(q[3:], sv)
    zeros = jnp.zeros(3)
    return EngineState(
        r=jnp.asarray(q[:3]), theta=jnp.asarray(q[3:]), v=zeros, omega=zeros,
        u_F=jnp.asarray(-d[:, 2]), v_F=jnp.zeros(n),
    )  # fmt: skip


def midsize_engine(*, hydro: bool = False, g: float = G_NOTES) -> EngineParams:
    """Transverse 4-cylinder engine and gearbox of a mid-size car on three mounts (estimates).

    180 kg, ``I = diag(6.0, 4.5, 6.5) kg m^2``; CG 1.25 m ahead of and 0.05 m above the vehicle
    CG; engine-side mount (right, +y = left so y < 0) and gearbox mount on the body rails,
    torque-rod mount behind; rubber 250 / 200 / 30 kN/m vertically, damping ``0.002 s x k``
    (about 12 % loss factor at 10 Hz).  ``hydro=True`` puts the notes' hydro-mount (section
    5.4.2.2, :func:`~vehdyn.elements.notes_hydromount`) under the engine-side mount, with its
    main spring ``c_T`` in place of the rubber's vertical stiffness.
    """
    c_E = np.array([1.25, 0.0, 0.05])
    s = np.array([[0.05, -0.45, 0.15], [0.0, 0.40, 0.12], [-0.35, 0.0, -0.15]])
    k = np.array([[120e3, 100e3, 250e3], [120e3, 100e3, 200e3], [200e3, 30e3, 30e3]])
    hm = notes_hydromount()
    return EngineParams(
        m=180.0,
        inertia=np.diag([6.0, 4.5, 6.5]),
        c_E=c_E,
        r_mount=c_E + s,
        # per-mount, per-direction rates: (3, 3) arrays, broadcast by the laws (typed float)
        rubber=LinearSpring(c=k, F_0=0.0),  # type: ignore[arg-type]
        damping=LinearDamper(d=0.002 * k),  # type: ignore[arg-type]
        hydro_law=hm,
        hydro=np.array([1.0 if hydro else 0.0, 0.0, 0.0]),
        e_M=np.array([0.0, -1.0, 0.0]),
        g=g,
        on=1.0,
    )


# -- block ----------------------------------------------------------------------------------------

_XYZ = ("x", "y", "z")


def _effective(u: Any, p: EngineParams) -> Any:
    return effective_base_acceleration(u.a_mount, u.roll, u.pitch, u.psi, p.g)


@functools.cache
def engine_block(mounts: tuple[str, ...] = ("engine_1", "engine_2", "engine_3")) -> Block:
    """The powertrain unit on ``len(mounts)`` mounts as a block (labels = the vehicle's
    attachment-point names).

    Inputs: ``a_mount`` (n, 3) earth-axis accelerations of the chassis mount points (vehicle
    ``attach_acc`` rows), ``roll``, ``pitch``, ``psi`` of the chassis, ``M_react`` [N m];
    outputs: ``F_mount`` (n, 3) forces on the chassis (chassis axes) and ``deflection`` (n, 3)
    (states only: no feed-through).
    """
    mounts = tuple(mounts)
    n = len(mounts)
    if n not in (3, 4):
        raise ParameterError(f"engine_block: mounts = {mounts!r}: expected 3 or 4 names")
    lab = (mounts,)

    def rhs(t: Any, x: Any, u: Any, p: EngineParams) -> dict[str, Any]:
        s = EngineState(x.r, x.theta, x.v, x.omega, x.u_F, x.v_F)
        return engine_derivatives(s, _effective(u, p), u.M_react, p)._asdict()

    def out(t: Any, x: Any, u: Any, p: EngineParams) -> dict[str, Any]:
        s = EngineState(x.r, x.theta, x.v, x.omega, x.u_F, x.v_F)
        o = engine_outputs(s, _effective(u, p), u.M_react, p)
        return {"F_mount": p.on * o["F_mount"], "deflection": o["deflection"]}

    return Block(
        name=f"engine_on_{n}_mounts",
        states=SignalLayout.of(
            "EngineStates",
            Signal("r", "m", "unit displacement rel. to the chassis", (3,), (_XYZ,)),
            Signal("theta", "rad", "unit rotation rel. to the chassis", (3,), (_XYZ,)),
            Signal("v", "m/s", "unit velocity rel. to the chassis", (3,), (_XYZ,)),
            Signal("omega", "rad/s", "unit angular velocity rel. to the chassis", (3,), (_XYZ,)),
            Signal("u_F", "m", "hydro-mount fluid displacement", (n,), lab),
            Signal("v_F", "m/s", "hydro-mount fluid velocity", (n,), lab),
        ),
        inputs=SignalLayout.of(
            "EngineInputs",
            Signal(
                "a_mount", "m/s^2", "mount-point accelerations, earth axes", (n, 3), (mounts, _XYZ)
            ),
            Signal("roll", "rad", "chassis roll angle"),
            Signal("pitch", "rad", "chassis pitch angle"),
            Signal("psi", "rad", "chassis yaw angle"),
            Signal("M_react", "N m", "reaction torque on the unit about e_M"),
        ),
        outputs=SignalLayout.of(
            "EngineOutputs",
            Signal("F_mount", "N", "forces of the unit on the chassis", (n, 3), (mounts, _XYZ)),
            Signal("deflection", "m", "mount deflections", (n, 3), (mounts, _XYZ)),
        ),
        params_type=EngineParams,
        rhs=rhs,
        output_fn=out,
        feedthrough=(),
        description="engine and gearbox on elastic (rubber / hydro) mounts, 6-DOF",
    )
