"""Planar pitch model of section 3.4: five rigid bodies, seven degrees of freedom.

Bodies (Fig. 3.8): chassis ``A`` (``x_A``, ``z_A``, pitch ``beta_A``), front and rear wheel bodies
``RK1``, ``RK2`` (knuckle, brake calliper, axle parts) with the vertical travel ``z_1``, ``z_2``
relative to the chassis, and the wheels ``R1``, ``R2`` turning by ``phi_R1``, ``phi_R2`` relative
to their wheel bodies.  The suspension kinematics ``x_i(z_i)``, ``beta_i(z_i)`` (Eq. (3.37)) move
the wheel centre longitudinally and turn the wheel body during jounce and rebound
(:class:`SuspensionKinematics`: linear coefficients or a general table).

Generalised speeds, Eq. (3.43) (the notes print ``beta_1``, ``beta_2`` there; the tables and the
text use the travels ``z_1``, ``z_2``, which is what is meant)::

    z = [xd_A, zd_A, betad_A, zd_1, phid_R1, zd_2, phid_R2]

The partial velocities and angular velocities are those of tables 3.1 and 3.2 (small rotations of
the chassis), built as :class:`vehdyn.core.multibody.RigidBody` objects by :func:`bodies`, and the
equations of motion ``M zdot = Q`` (Eqs. (3.45)-(3.47)) come from the general assembler
:func:`vehdyn.core.multibody.assemble`.  Reading notes on the tables: the rear-wheel row of
table 3.2 prints the entries of the ``zd_2`` and ``phid_R2`` columns shifted; the rear wheel turns
with ``dbeta_2/dz_2`` in the ``zd_2`` column and with 1 in the ``phid_R2`` column, symmetric to
the front.  With tabulated (curved) kinematics the wheel-body accelerations get the remainder
terms ``x_i'' zd_i^2`` and ``beta_i'' zd_i^2``, which the assembler carries (they vanish for the
linear kinematics of the notes).

Forces (last columns of tables 3.1, 3.2):

* suspension forces ``F_Fi = F_Fi0 + c_Ai z_i + d_Ai zd_i`` (compression positive, pushing the
  chassis up and the wheel body down; ``F_Fi0`` is the spring force at ``z_i = 0``, the static
  value of Eq. (3.54) makes ``z_i = 0`` the equilibrium, see :func:`static_preloads`);
* drive torques ``M_Ai`` act on the wheels and react on the chassis (drive shafts);
* brake torques are supported by the wheel bodies: the wheel gets ``-T_Bi``, its wheel body
  ``+T_Bi``, where ``T_Bi`` is the stick-slip friction torque of the brake
  (:class:`vehdyn.elements.FrictionContact`, parameter ``brake``: a stiff torsional contact with
  the friction limit ``M_Bi >= 0``, the commanded magnitude, and the deflection states
  ``z_B1``, ``z_B2``), so that a held brake holds: a locked wheel does not creep and a parked
  car does not roll (the former law ``M_Bi tanh(phid_Ri / omega_B)`` crept at about
  ``omega_B``: ~1 km/h at 1 rad/s);
* tire forces at the contact point, a distance ``R`` below the wheel centre, from the TMeasy
  tire of :mod:`vehdyn.tire`: ``F_zi`` from the tire deflection (Eqs. (2.34)-(2.39)) and
  ``F_xi`` from the dynamic tire of :func:`vehdyn.tire.dynamic_forces` (the one the 3-D vehicle
  uses): the contact patch is tied to the rim by the longitudinal spring-damper ``c_x``,
  ``d_x`` of the tire data, its deflection ``x_ei`` is a state (``x_e1``, ``x_e2``, per tire),
  and ``F_xi = c_x x_ei + d_x xd_ei`` with ``xd_ei = (F_xi^S - c_x x_ei) / (d_x + G_xi / v_Ti)``,
  where ``F_xi^S`` is the steady-state force of the longitudinal characteristic (Fig. 2.7, see
  :func:`longitudinal_force`), ``G_xi = F_xi^S / s_i`` its global slope and ``v_Ti = R |Omega_i|
  + v_N`` the transport velocity of the slip (2.51).  The notes name these dynamic tire forces
  (section 5.5.1: TMeasy in VeDynA, "calculated dynamically with respect to the tire
  deformation") but print no equations for them; the law is the tread-particle picture of Eqs.
  (2.40)-(2.46) with the patch as one particle, derived in :mod:`vehdyn.tire.dynamics`.  In
  steady state ``F_xi = F_xi^S`` (the former steady-state tire exactly); at standstill the patch
  sticks and the tire is a spring ``c_x``: a braked car on a grade creeps only with
  ``v_N F_x / G_x`` (0.7 mm in 60 s on a 20 % grade at ``v_N`` = 1 mm/s, which the bounded
  stiffness of the patch spring allows with explicit steps of 1 ms), where the
  steady-state tire acted as a damper ``G_x / v_N`` at rest and let a held car creep at
  ``v_N F_x / G_x`` with the ``v_N`` of 0.5 m/s its explicit step needed (2.9 m in 60 s under
  the 1667 N push of issue 19); each axle carries ``n_tires`` equal tires.
* gravity on a road of constant grade ``tan(alpha)`` (parameter ``grade``, section 3.1.2,
  Eq. (3.7)): ``-m g sin(alpha)`` along the road and ``-m g cos(alpha)`` normal to it on every
  body, in the road-fixed frame of the coordinates (``x`` along the road, ``z`` normal to it).

Vertical positions: ``z_A`` is the vertical displacement of the chassis centre of gravity from the
position in which the tires just touch the flat road with ``z_i = 0``, ``beta_A = 0``; the tire
deflection is ``dz_1 = -(z_A - a1 beta_A + z_1)`` front and ``dz_2 = -(z_A + a2 beta_A + z_2)`` rear
(as in Eq. (3.62)).  One radius ``R`` (loaded radius, parameter) is the lever arm of ``F_x`` and
the dynamic rolling radius of the slip, as in the notes; its change with the deflection (a few
mm) is neglected.

Slip: ``s_i = -(v_xi - R Omega_i) / (R |Omega_i| + v_N)`` (Eq. (2.51) regularised), with the
wheel-centre velocity ``v_xi`` from table 3.1 and the absolute wheel angular velocity
``Omega_i = betad_A + beta_i' zd_i + phid_Ri`` from Eqs. (3.41), (3.42).

Left out: the lateral and roll motions (roll plane and full vehicle models), aerodynamic forces,
rolling resistance, road profiles (a plane road of friction ``mu`` and grade ``grade``).
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn import tire
from vehdyn.core.errors import ParameterError
from vehdyn.core.model import Model
from vehdyn.core.multibody import RigidBody, body, generalized_accelerations, solve_small
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import SignalLayout
from vehdyn.elements.friction import FrictionContact

__all__ = [
    "INPUTS",
    "MODEL",
    "OUTPUTS",
    "SPEEDS",
    "STATES",
    "PitchPlaneParams",
    "SuspensionKinematics",
    "bodies",
    "dynamics",
    "dynamics_closed_form",
    "gravity",
    "linear_kinematics",
    "longitudinal_force",
    "rhs",
    "rhs_closed_form",
    "static_loads",
    "static_preloads",
]

POSITIONS = ("x_A", "z_A", "beta_A", "z_1", "phi_R1", "z_2", "phi_R2")
SPEEDS = ("xd_A", "zd_A", "betad_A", "zd_1", "phid_R1", "zd_2", "phid_R2")
"""Names of the generalised speeds, Eq. (3.43)."""


# --------------------------------------------------------------------------- kinematics
@parameters
class SuspensionKinematics(ParamsBase):
    """Suspension kinematics ``x_i(z_i)``, ``beta_i(z_i)`` of one axle, Eq. (3.37).

    A table over the wheel travel ``z`` (relative to the chassis, jounce positive), interpolated
    by a C1 cubic Hermite spline (three-point slopes inside, secant slopes at the ends) and
    extended linearly outside the table.  Two points give exactly linear kinematics (the linear
    coefficients of the notes, see :func:`linear_kinematics`).
    """

    z: Any = param("m", "wheel travel grid (strictly increasing, >= 2 points)")
    x: Any = param("m", "longitudinal wheel-centre displacement x_i(z) (forward positive)")
    beta: Any = param("rad", "wheel-body rotation beta_i(z) about the lateral axis")

    def _validate(self) -> None:
        z = np.atleast_1d(self.z)
        if z.ndim != 1 or z.size < 2:
            self._fail("z", "a 1-D table of at least 2 wheel travels")
        if np.any(np.diff(z) <= 0):
            self._fail("z", "strictly increasing wheel travels")
        for name in ("x", "beta"):
            if np.shape(getattr(self, name)) != z.shape:
                self._fail(
                    name, f"a table of {z.size} values like z", np.shape(getattr(self, name))
                )

    def evaluate(self, zt: Any) -> tuple[Any, Any, Any, Any, Any, Any]:
        """``(x, beta, dx/dz, dbeta/dz, d2x/dz2, d2beta/dz2)`` at travel ``zt`` [m]."""
        zg = jnp.asarray(self.z)
        out = []
        for y in (jnp.asarray(self.x), jnp.asarray(self.beta)):
            out.append(_hermite(zg, y, zt))
        (x, dx, ddx), (b, db, ddb) = out
        return x, b, dx, db, ddx, ddb


def _hermite(zg: Any, y: Any, zt: Any) -> tuple[Any, Any, Any]:
    h = jnp.diff(zg)
    d = jnp.diff(y) / h
    if zg.shape[0] == 2:  # linear kinematics: constant slopes (state-independent mass matrix)
        return y[0] + d[0] * (zt - zg[0]), d[0], jnp.zeros_like(zt)
    if zg.shape[0] > 2:
        inner = (h[:-1] * d[1:] + h[1:] * d[:-1]) / (h[:-1] + h[1:])
        m = jnp.concatenate([d[:1], inner, d[-1:]])
    else:
        m = jnp.concatenate([d, d])
    n = zg.shape[0]
    k = jnp.clip(jnp.searchsorted(zg, zt, side="right") - 1, 0, n - 2)
    hk = h[k]
    t = (zt - zg[k]) / hk
    inside = (zt >= zg[0]) & (zt <= zg[-1])
    tc = jnp.clip(t, 0.0, 1.0)
    h00, h10, h01, h11 = (
        2 * tc**3 - 3 * tc**2 + 1,
        tc**3 - 2 * tc**2 + tc,
        -2 * tc**3 + 3 * tc**2,
        tc**3 - tc**2,
    )
    d00, d10, d01, d11 = (
        6 * tc**2 - 6 * tc,
        3 * tc**2 - 4 * tc + 1,
        -6 * tc**2 + 6 * tc,
        3 * tc**2 - 2 * tc,
    )
    e00, e10, e01, e11 = 12 * tc - 6, 6 * tc - 4, -12 * tc + 6, 6 * tc - 2
    yk, yk1, mk, mk1 = y[k], y[k + 1], m[k], m[k + 1]
    val = h00 * yk + h10 * hk * mk + h01 * yk1 + h11 * hk * mk1
    der = (d00 * yk + d10 * hk * mk + d01 * yk1 + d11 * hk * mk1) / hk
    sec = (e00 * yk + e10 * hk * mk + e01 * yk1 + e11 * hk * mk1) / hk**2
    # linear extension outside the table with the end slope
    below, above = zt < zg[0], zt > zg[-1]
    val = jnp.where(below, y[0] + m[0] * (zt - zg[0]), val)
    val = jnp.where(above, y[-1] + m[-1] * (zt - zg[-1]), val)
    der = jnp.where(below, m[0], jnp.where(above, m[-1], der))
    sec = jnp.where(inside, sec, 0.0)
    return val, der, sec


def linear_kinematics(dx_dz: float, dbeta_dz: float, travel: float = 0.2) -> SuspensionKinematics:
    """Linear kinematics ``x_i = dx_dz z``, ``beta_i = dbeta_dz z`` (the notes' coefficients).

    ``dx_dz`` [-] (forward motion of the wheel centre per metre of jounce), ``dbeta_dz``
    [rad/m] (wheel-body rotation per metre of jounce, positive about +y, i.e. the top of the
    wheel body moving forward).  ``travel`` [m] only sets the table ends (the line is extended
    beyond them anyway).
    """
    z = np.array([-travel, travel])
    return SuspensionKinematics(z=z, x=dx_dz * z, beta=dbeta_dz * z)


# --------------------------------------------------------------------------- tire
def _check_regularised(tp: tire.TMeasyParams) -> None:
    if tp.low_speed != "regularised":  # a static option: refused, not ignored
        raise ParameterError(
            f"PitchPlaneParams: tire low_speed = {tp.low_speed!r}: the pitch model's tire takes "
            "'regularised' (the Coulomb blend is an option of vehdyn.tire.wheel_forces)"
        )


def longitudinal_force(s_x: Any, F_z: Any, mu: Any, tp: tire.TMeasyParams) -> Any:
    """Longitudinal TMeasy force ``F_x(s_x)`` [N] of one tire on a road of friction ``mu``.

    The 1-D characteristic of :mod:`vehdyn.tire` (Fig. 2.7) with the load- and friction-dependent
    curve values (:func:`vehdyn.tire.characteristics_at`).  ``mu`` is the road friction relative
    to the tire's reference (vehdyn's one convention, docs/conventions.md): ``mu = 1`` is the
    road of the tire data, and the peak coefficient of the notes' bound ``v^2 / (2 mu g)`` is
    :func:`vehdyn.tire.peak_friction` ``(tp, mu) = mu FMx_N / Fz_N``.
    """
    _check_regularised(tp)
    c = tire.characteristics_at(F_z, tp, mu)
    return tire.characteristic(s_x, c.dF0x, c.sMx, c.FMx, c.sSx, c.FSx, transition=tp.transition)


# --------------------------------------------------------------------------- parameters
@parameters
class PitchPlaneParams(ParamsBase):
    """Parameters of the planar pitch model (Fig. 3.8, tables 3.1, 3.2).

    Wheel bodies and wheels stand for a whole axle (both sides together); ``n_tires`` tires per
    axle share the axle load.
    """

    m_A: float = param("kg", "chassis mass", gt=0)
    Theta_A: float = param("kg m^2", "chassis pitch inertia about its centre of gravity", gt=0)
    m_RK1: float = param("kg", "front wheel-body (axle) mass", gt=0)
    Theta_RK1: float = param("kg m^2", "front wheel-body pitch inertia", ge=0)
    m_R1: float = param("kg", "front wheel mass (axle)", gt=0)
    Theta_R1: float = param("kg m^2", "front wheel spin inertia (axle)", gt=0)
    m_RK2: float = param("kg", "rear wheel-body (axle) mass", gt=0)
    Theta_RK2: float = param("kg m^2", "rear wheel-body pitch inertia", ge=0)
    m_R2: float = param("kg", "rear wheel mass (axle)", gt=0)
    Theta_R2: float = param("kg m^2", "rear wheel spin inertia (axle)", gt=0)
    a1: float = param("m", "chassis centre of gravity - front axle", gt=0)
    a2: float = param("m", "chassis centre of gravity - rear axle", gt=0)
    h_R: float = param("m", "height of the chassis centre of gravity above the wheel centres", gt=0)
    R: float = param("m", "loaded tire radius (lever arm and rolling radius)", gt=0)
    c_A1: float = param("N/m", "front suspension spring rate (axle)", gt=0)
    d_A1: float = param("N s/m", "front suspension damping (axle)", ge=0)
    c_A2: float = param("N/m", "rear suspension spring rate (axle)", gt=0)
    d_A2: float = param("N s/m", "rear suspension damping (axle)", ge=0)
    F_F1_0: float = param("N", "front suspension force at z_1 = 0 (preload)", ge=0)
    F_F2_0: float = param("N", "rear suspension force at z_2 = 0 (preload)", ge=0)
    kin1: SuspensionKinematics = param("", "front suspension kinematics x_1(z_1), beta_1(z_1)")
    kin2: SuspensionKinematics = param("", "rear suspension kinematics x_2(z_2), beta_2(z_2)")
    tire1: tire.TMeasyParams = param("", "front tire (TMeasy, longitudinal part used)")
    tire2: tire.TMeasyParams = param("", "rear tire (TMeasy, longitudinal part used)")
    n_tires: float = param("-", "tires per axle", gt=0)
    mu: float = param(
        "-",
        "road friction relative to the tires' reference (1 = the tire data's road; peak "
        "coefficient: vehdyn.tire.peak_friction)",
        gt=0,
    )
    brake: FrictionContact = param(
        "", "stick-slip law of the brake contacts (per axle: both wheels' brakes together)"
    )
    g: float = param("m/s^2", "gravity (the notes use 9.81)", gt=0)
    grade: float = param(
        "-",
        "road grade tan(alpha), section 3.1.2 (0.2 = 20 % uphill in +x; 0 = the flat road)",
        plausible=(-1.0, 1.0),
    )


def gravity(p: PitchPlaneParams) -> tuple[Any, Any]:
    """``(g sin(alpha), g cos(alpha))`` [m/s^2]: gravity along (pointing downhill, -x) and
    normal to the road of grade ``tan(alpha) = p.grade`` (section 3.1.2, Eq. (3.7))."""
    c = 1.0 / jnp.sqrt(1.0 + jnp.asarray(p.grade, dtype=float) ** 2)
    return p.g * p.grade * c, p.g * c


def static_loads(p: PitchPlaneParams) -> dict[str, Any]:
    """Static spring forces and wheel loads on the flat road, Eq. (3.54), with (3.48).

    ``F_F1 = a2/(a1+a2) m_A g``, ``F_F2 = a1/(a1+a2) m_A g``, ``F_z1 = m_1 g + F_F1``,
    ``F_z2 = m_2 g + F_F2`` (the notes write ``a``, ``b`` for ``a1``, ``a2`` there).
    """
    wheelbase = p.a1 + p.a2
    F_F1 = p.a2 / wheelbase * p.m_A * p.g
    F_F2 = p.a1 / wheelbase * p.m_A * p.g
    m1, m2 = p.m_RK1 + p.m_R1, p.m_RK2 + p.m_R2
    return {
        "F_F1": F_F1,
        "F_F2": F_F2,
        "F_z1": m1 * p.g + F_F1,
        "F_z2": m2 * p.g + F_F2,
        "F_x1": 0.0,
        "F_x2": 0.0,
    }


def static_preloads(p: PitchPlaneParams) -> PitchPlaneParams:
    """``p`` with the spring preloads of Eq. (3.54): the static position is then ``z_i = 0``."""
    s = static_loads(p)
    return p.replace(F_F1_0=float(s["F_F1"]), F_F2_0=float(s["F_F2"]))


# --------------------------------------------------------------------------- signals
STATES = SignalLayout.of(
    "PitchPlaneState",
    ("x_A", "m", "chassis longitudinal position"),
    ("z_A", "m", "chassis vertical displacement (0: tires just touching, z_i = 0)"),
    ("beta_A", "rad", "chassis pitch angle (about +y: nose down positive)"),
    ("z_1", "m", "front wheel travel relative to the chassis (jounce positive)"),
    ("phi_R1", "rad", "front wheel rotation relative to its wheel body"),
    ("z_2", "m", "rear wheel travel relative to the chassis (jounce positive)"),
    ("phi_R2", "rad", "rear wheel rotation relative to its wheel body"),
    ("xd_A", "m/s", "chassis longitudinal speed"),
    ("zd_A", "m/s", "chassis vertical speed"),
    ("betad_A", "rad/s", "chassis pitch rate"),
    ("zd_1", "m/s", "front wheel travel rate"),
    ("phid_R1", "rad/s", "front wheel speed relative to its wheel body"),
    ("zd_2", "m/s", "rear wheel travel rate"),
    ("phid_R2", "rad/s", "rear wheel speed relative to its wheel body"),
    ("z_B1", "rad", "front brake contact deflection (stick-slip, vehdyn.elements.friction)"),
    ("z_B2", "rad", "rear brake contact deflection"),
    ("x_e1", "m", "front tire tread (contact patch) longitudinal deflection, per tire"),
    ("x_e2", "m", "rear tire tread longitudinal deflection, per tire"),
)
INPUTS = SignalLayout.of(
    "PitchPlaneInput",
    ("M_A1", "N m", "front drive torque (axle)"),
    ("M_A2", "N m", "rear drive torque (axle)"),
    ("M_B1", "N m", "front brake torque magnitude (axle, >= 0)"),
    ("M_B2", "N m", "rear brake torque magnitude (axle, >= 0)"),
)
OUTPUTS = SignalLayout.of(
    "PitchPlaneOutput",
    ("a_x", "m/s^2", "chassis longitudinal acceleration"),
    ("F_x1", "N", "front longitudinal tire force (axle)"),
    ("F_x2", "N", "rear longitudinal tire force (axle)"),
    ("F_z1", "N", "front wheel load (axle)"),
    ("F_z2", "N", "rear wheel load (axle)"),
    ("F_F1", "N", "front suspension force"),
    ("F_F2", "N", "rear suspension force"),
    ("s_1", "-", "front longitudinal slip"),
    ("s_2", "-", "rear longitudinal slip"),
    ("Omega_1", "rad/s", "front wheel absolute angular speed"),
    ("Omega_2", "rad/s", "rear wheel absolute angular speed"),
    ("T_B1", "N m", "front brake torque acting"),
    ("T_B2", "N m", "rear brake torque acting"),
    ("v_w1", "m/s", "front wheel-speed sensor: R phid_R1 (wheel speed relative to its wheel body)"),
    ("v_w2", "m/s", "rear wheel-speed sensor: R phid_R2"),
    ("a_w1", "m/s^2", "front wheel circumferential acceleration R dphid_R1/dt"),
    ("a_w2", "m/s^2", "rear wheel circumferential acceleration R dphid_R2/dt"),
    ("F_xS1", "N", "front steady-state tire force F_x^S(s_1) (axle; F_x1 lags it)"),
    ("F_xS2", "N", "rear steady-state tire force F_x^S(s_2) (axle)"),
)


# --------------------------------------------------------------------------- equations
def _split(x: Any) -> tuple[Any, Any]:
    """Generalised coordinates ``q`` and speeds ``z`` (the brake deflections follow them)."""
    return x[:7], x[7:14]


def _brake_deflections(x: Any) -> Any:
    return x[14:16]


def _tread_deflections(x: Any) -> Any:
    return x[16:18]


def wheel_kinematics(q: Any, zs: Any, p: PitchPlaneParams) -> dict[str, Any]:
    """Suspension kinematics, wheel-centre speeds, wheel speeds and tire deflections."""
    s = dict(zip(POSITIONS, q, strict=True))
    v = dict(zip(SPEEDS, zs, strict=True))
    _, _, dx1, db1, ddx1, ddb1 = p.kin1.evaluate(s["z_1"])
    _, _, dx2, db2, ddx2, ddb2 = p.kin2.evaluate(s["z_2"])
    vx1 = v["xd_A"] - p.h_R * v["betad_A"] + dx1 * v["zd_1"]
    vx2 = v["xd_A"] - p.h_R * v["betad_A"] + dx2 * v["zd_2"]
    Om1 = v["betad_A"] + db1 * v["zd_1"] + v["phid_R1"]
    Om2 = v["betad_A"] + db2 * v["zd_2"] + v["phid_R2"]
    dz1 = -(s["z_A"] - p.a1 * s["beta_A"] + s["z_1"])
    dz2 = -(s["z_A"] + p.a2 * s["beta_A"] + s["z_2"])
    dzd1 = -(v["zd_A"] - p.a1 * v["betad_A"] + v["zd_1"])
    dzd2 = -(v["zd_A"] + p.a2 * v["betad_A"] + v["zd_2"])
    return {
        "dx1": dx1, "db1": db1, "ddx1": ddx1, "ddb1": ddb1,
        "dx2": dx2, "db2": db2, "ddx2": ddx2, "ddb2": ddb2,
        "vx1": vx1, "vx2": vx2, "Om1": Om1, "Om2": Om2,
        "dz1": dz1, "dz2": dz2, "dzd1": dzd1, "dzd2": dzd2,
    }  # fmt: skip


def forces(
    q: Any, zs: Any, u: Any, p: PitchPlaneParams, z_B: Any = None, x_e: Any = None
) -> dict[str, Any]:
    """Applied forces of tables 3.1, 3.2 at state ``(q, z)``, brake deflections ``z_B`` (2,)
    [rad], tread deflections ``x_e`` (2,) [m] (None: unloaded brakes, undeflected treads) and
    input ``u``; ``dz_B`` and ``dx_e`` are the deflections' rates."""
    k = wheel_kinematics(q, zs, p)
    s = dict(zip(POSITIONS, q, strict=True))
    v = dict(zip(SPEEDS, zs, strict=True))
    inp = INPUTS.unpack(u)
    n = p.n_tires
    # per tire: deflection -> wheel load (Eqs. (2.34)-(2.39)), slip (2.51), force (Fig. 2.7)
    # both axles at once on stacked arrays (fewer, larger kernels in the compiled step)
    tp = jax.tree_util.tree_map(lambda a, b: jnp.stack([a, b]), p.tire1, p.tire2)
    pair = lambda key: jnp.stack([k[key + "1"], k[key + "2"]])  # noqa: E731
    F_z = n * tire.wheel_load(pair("dz"), pair("dzd"), tp)
    s_x = tire.slips(pair("vx"), 0.0, pair("Om"), p.R, tp)[0]
    # dynamic tire (tread deflection x_e per tire), the vehicle's law at pure longitudinal slip:
    # its steady force is that of longitudinal_force (the combined characteristic at s_y = 0,
    # equal to rounding; tests/pitch/test_model.py)
    _check_regularised(p.tire1)
    _check_regularised(p.tire2)
    xe = jnp.zeros(2) if x_e is None else x_e
    dyn = tire.dynamic_forces(xe, 0.0 * xe, s_x, 0.0 * s_x, pair("Om"), p.R, F_z / n, tp, p.mu)
    F_x = n * dyn.F_x
    F_z1, F_z2, s1, s2, F_x1, F_x2 = F_z[0], F_z[1], s_x[0], s_x[1], F_x[0], F_x[1]
    F_F = (
        jnp.stack([p.F_F1_0, p.F_F2_0])
        + jnp.stack([p.c_A1, p.c_A2]) * jnp.stack([s["z_1"], s["z_2"]])
        + jnp.stack([p.d_A1, p.d_A2]) * jnp.stack([v["zd_1"], v["zd_2"]])
    )
    # stick-slip brakes: the wheel slides on its wheel body at phid_Ri (the body gets +T_B)
    zb = jnp.zeros(2) if z_B is None else z_B
    M_B = jnp.maximum(jnp.stack([inp.M_B1, inp.M_B2]), 0.0)
    phid = jnp.stack([v["phid_R1"], v["phid_R2"]])
    T_B = p.brake.force(zb, phid, M_B)
    dz_B = p.brake.rate(zb, phid, M_B)
    F_F1, F_F2, T_B1, T_B2 = F_F[0], F_F[1], T_B[0], T_B[1]
    return {
        "F_x1": F_x1, "F_x2": F_x2, "F_z1": F_z1, "F_z2": F_z2, "F_F1": F_F1, "F_F2": F_F2,
        "T_B1": T_B1, "T_B2": T_B2, "M_A1": inp.M_A1, "M_A2": inp.M_A2, "s_1": s1, "s_2": s2,
        "Omega_1": k["Om1"], "Omega_2": k["Om2"], "kin": k, "dz_B": dz_B, "dx_e": dyn.dx_e,
        "F_xS1": n * dyn.steady.F_x[0], "F_xS2": n * dyn.steady.F_x[1],
    }  # fmt: skip


def bodies(p: PitchPlaneParams, k: dict[str, Any], f: dict[str, Any], zs: Any) -> list[RigidBody]:
    """The five bodies with the partial velocities of tables 3.1, 3.2 and their applied loads.

    ``k`` from :func:`wheel_kinematics` (slopes of the kinematics), ``f`` a mapping with the
    forces ``F_x1, F_x2, F_z1, F_z2, F_F1, F_F2``, the torques ``M_A1, M_A2, T_B1, T_B2``.
    """
    gx, g = gravity(p)
    zero = jnp.zeros(7)

    def row(**entries: Any) -> Any:
        r = zero
        for name, val in entries.items():
            r = r.at[SPEEDS.index(name)].set(val)
        return r

    ex, ez = row(xd_A=1.0), row(zd_A=1.0)
    Jv_A = jnp.stack([ex, zero, ez])
    Jw_A = jnp.stack([zero, row(betad_A=1.0), zero])

    def wheel_rows(i: int) -> tuple[Any, Any, Any]:
        lever = -p.a1 if i == 1 else p.a2
        dx, db = k[f"dx{i}"], k[f"db{i}"]
        zi = f"zd_{i}"
        Jv = jnp.stack(
            [
                row(xd_A=1.0, betad_A=-p.h_R, **{zi: dx}),
                zero,
                row(zd_A=1.0, betad_A=lever, **{zi: 1.0}),
            ]
        )
        Jw_RK = jnp.stack([zero, row(betad_A=1.0, **{zi: db}), zero])
        Jw_R = jnp.stack([zero, row(betad_A=1.0, **{zi: db, f"phid_R{i}": 1.0}), zero])
        return Jv, Jw_RK, Jw_R

    Jv1, Jw_RK1, Jw_R1 = wheel_rows(1)
    Jv2, Jw_RK2, Jw_R2 = wheel_rows(2)
    zd1, zd2 = zs[SPEEDS.index("zd_1")], zs[SPEEDS.index("zd_2")]
    # remainder terms of curved kinematics: d/dt (x_i' zd_i) = x_i' zdd_i + x_i'' zd_i^2
    ar1 = jnp.array([k["ddx1"] * zd1**2, 0.0, 0.0])
    ar2 = jnp.array([k["ddx2"] * zd2**2, 0.0, 0.0])
    al1 = jnp.array([0.0, k["ddb1"] * zd1**2, 0.0])
    al2 = jnp.array([0.0, k["ddb2"] * zd2**2, 0.0])

    def inertia(th: Any) -> Any:
        # planar: only the pitch/spin component enters (the partial angular velocities are along y)
        return jnp.diag(jnp.stack([th, th, th]))

    def vec(x: Any = 0.0, y: Any = 0.0, z: Any = 0.0) -> Any:
        return jnp.stack([jnp.asarray(x, float), jnp.asarray(y, float), jnp.asarray(z, float)])

    F_F1, F_F2 = f["F_F1"], f["F_F2"]
    return [
        body("chassis", mass=p.m_A, inertia=inertia(p.Theta_A), J_v=Jv_A, J_w=Jw_A,
             force=vec(x=-p.m_A * gx, z=F_F1 + F_F2 - p.m_A * g),
             torque=vec(y=-f["M_A1"] - f["M_A2"] - p.a1 * F_F1 + p.a2 * F_F2)),
        body("wheel body front", mass=p.m_RK1, inertia=inertia(p.Theta_RK1), J_v=Jv1, J_w=Jw_RK1,
             force=vec(x=-p.m_RK1 * gx, z=-F_F1 - p.m_RK1 * g), torque=vec(y=f["T_B1"]),
             a_rem=ar1, alpha_rem=al1),
        body("wheel front", mass=p.m_R1, inertia=inertia(p.Theta_R1), J_v=Jv1, J_w=Jw_R1,
             force=vec(x=f["F_x1"] - p.m_R1 * gx, z=f["F_z1"] - p.m_R1 * g),
             torque=vec(y=f["M_A1"] - f["T_B1"] - p.R * f["F_x1"]), a_rem=ar1, alpha_rem=al1),
        body("wheel body rear", mass=p.m_RK2, inertia=inertia(p.Theta_RK2), J_v=Jv2, J_w=Jw_RK2,
             force=vec(x=-p.m_RK2 * gx, z=-F_F2 - p.m_RK2 * g), torque=vec(y=f["T_B2"]),
             a_rem=ar2, alpha_rem=al2),
        body("wheel rear", mass=p.m_R2, inertia=inertia(p.Theta_R2), J_v=Jv2, J_w=Jw_R2,
             force=vec(x=f["F_x2"] - p.m_R2 * gx, z=f["F_z2"] - p.m_R2 * g),
             torque=vec(y=f["M_A2"] - f["T_B2"] - p.R * f["F_x2"]), a_rem=ar2, alpha_rem=al2),
    ]  # fmt: skip


def mass_matrix(p: PitchPlaneParams, k: dict[str, Any]) -> Any:
    """Mass matrix of Eq. (3.45) with the partial velocities of tables 3.1, 3.2, in closed form.

    ``k`` holds the kinematic slopes ``dx1, db1, dx2, db2`` (:func:`wheel_kinematics`).  With
    linear kinematics it depends on the parameters only (then the simulation inverts it once).
    The test suite checks it against the general assembler applied to :func:`bodies`.
    """
    m1, m2 = p.m_RK1 + p.m_R1, p.m_RK2 + p.m_R2
    mG = p.m_A + m1 + m2
    T1, T2 = p.Theta_RK1 + p.Theta_R1, p.Theta_RK2 + p.Theta_R2
    x1, b1, x2, b2 = k["dx1"], k["db1"], k["dx2"], k["db2"]
    hR, a1, a2 = p.h_R, p.a1, p.a2
    Mxb = -hR * (m1 + m2)
    Mzb = -a1 * m1 + a2 * m2
    Mbb = p.Theta_A + T1 + T2 + (m1 + m2) * hR**2 + m1 * a1**2 + m2 * a2**2
    Mb1 = -hR * m1 * x1 - a1 * m1 + T1 * b1
    Mb2 = -hR * m2 * x2 + a2 * m2 + T2 * b2
    M11 = m1 * (1.0 + x1**2) + T1 * b1**2
    M22 = m2 * (1.0 + x2**2) + T2 * b2**2
    P1, P2 = p.Theta_R1, p.Theta_R2
    zero = 0.0 * mG
    rows = [
        [mG, zero, Mxb, m1 * x1, zero, m2 * x2, zero],
        [zero, mG, Mzb, m1, zero, m2, zero],
        [Mxb, Mzb, Mbb, Mb1, P1, Mb2, P2],
        [m1 * x1, m1, Mb1, M11, P1 * b1, zero, zero],
        [zero, zero, P1, P1 * b1, P1, zero, zero],
        [m2 * x2, m2, Mb2, zero, zero, M22, P2 * b2],
        [zero, zero, P2, zero, zero, P2 * b2, P2],
    ]
    return jnp.stack([jnp.stack([jnp.asarray(e, dtype=float) for e in r]) for r in rows])


def generalized_forces(p: PitchPlaneParams, f: dict[str, Any], zs: Any) -> Any:
    """Generalised forces of Eq. (3.46) in closed form (Eqs. (3.50)-(3.52) plus the remainder terms
    ``x_i'' zd_i^2``, ``beta_i'' zd_i^2`` of curved kinematics)."""
    k = f["kin"]
    gx, g = gravity(p)
    m1, m2 = p.m_RK1 + p.m_R1, p.m_RK2 + p.m_R2
    T1, T2 = p.Theta_RK1 + p.Theta_R1, p.Theta_RK2 + p.Theta_R2
    zd1, zd2 = zs[3], zs[5]
    al1, al2 = k["ddb1"] * zd1**2, k["ddb2"] * zd2**2
    X1 = f["F_x1"] - m1 * k["ddx1"] * zd1**2 - m1 * gx
    X2 = f["F_x2"] - m2 * k["ddx2"] * zd2**2 - m2 * gx
    Z1 = f["F_z1"] - f["F_F1"] - m1 * g
    Z2 = f["F_z2"] - f["F_F2"] - m2 * g
    W1 = f["M_A1"] - f["T_B1"] - p.R * f["F_x1"] - p.Theta_R1 * al1  # wheel spin
    W2 = f["M_A2"] - f["T_B2"] - p.R * f["F_x2"] - p.Theta_R2 * al2
    C1 = f["M_A1"] - p.R * f["F_x1"] - T1 * al1  # wheel body + wheel about y
    C2 = f["M_A2"] - p.R * f["F_x2"] - T2 * al2
    Qx = X1 + X2 - p.m_A * gx
    Qz = f["F_z1"] + f["F_z2"] - (p.m_A + m1 + m2) * g
    Qb = (
        -f["M_A1"] - f["M_A2"] - p.a1 * f["F_F1"] + p.a2 * f["F_F2"]
        - p.h_R * (X1 + X2) - p.a1 * Z1 + p.a2 * Z2 + C1 + C2
    )  # fmt: skip
    Q1 = k["dx1"] * X1 + Z1 + k["db1"] * C1
    Q2 = k["dx2"] * X2 + Z2 + k["db2"] * C2
    return jnp.stack([Qx, Qz, Qb, Q1, W1, Q2, W2])


def dynamics_closed_form(x: Any, u: Any, p: PitchPlaneParams) -> tuple[Any, dict[str, Any]]:
    """Generalised accelerations ``zdot`` (Eq. (3.47)) and the applied forces at ``x``, ``u``,
    from the hand-derived equations (the test oracle of the assembled :func:`dynamics`).

    Solved with the absolute wheel speeds ``Omega_i = betad_A + beta_i' zd_i + phid_Ri`` in
    place of ``phid_Ri`` (a regular change of the generalised speeds): the wheel-spin equations
    then decouple, ``Theta_Ri dOmega_i/dt = M_Ai - T_Bi - R F_xi``, and a 5 x 5 system in
    ``(xdd_A, zdd_A, betadd_A, zdd_1, zdd_2)`` remains (unrolled Cholesky, fused by XLA).
    The result equals ``M^-1 Q`` of the full 7 x 7 system (checked in the tests against the
    general assembler).
    """
    q, zs = _split(x)
    f = forces(q, zs, u, p, _brake_deflections(x), _tread_deflections(x))
    k = f["kin"]
    gx, g = gravity(p)
    m1, m2 = p.m_RK1 + p.m_R1, p.m_RK2 + p.m_R2
    x1, b1, x2, b2 = k["dx1"], k["db1"], k["dx2"], k["db2"]
    hR, a1, a2 = p.h_R, p.a1, p.a2
    # reduced mass matrix (wheel spin inertia moved to the decoupled spin equations)
    S1, S2 = p.Theta_RK1, p.Theta_RK2
    Mxb = -hR * (m1 + m2)
    Mzb = -a1 * m1 + a2 * m2
    Mbb = p.Theta_A + S1 + S2 + (m1 + m2) * hR**2 + m1 * a1**2 + m2 * a2**2
    Mb1 = -hR * m1 * x1 - a1 * m1 + S1 * b1
    Mb2 = -hR * m2 * x2 + a2 * m2 + S2 * b2
    mG = p.m_A + m1 + m2
    zero = 0.0 * mG
    M5 = [
        [mG, zero, Mxb, m1 * x1, m2 * x2],
        [zero, mG, Mzb, m1, m2],
        [Mxb, Mzb, Mbb, Mb1, Mb2],
        [m1 * x1, m1, Mb1, m1 * (1.0 + x1**2) + S1 * b1**2, zero],
        [m2 * x2, m2, Mb2, zero, m2 * (1.0 + x2**2) + S2 * b2**2],
    ]
    zd1, zd2 = zs[3], zs[5]
    al1, al2 = k["ddb1"] * zd1**2, k["ddb2"] * zd2**2
    X1 = f["F_x1"] - m1 * k["ddx1"] * zd1**2 - m1 * gx  # gravity along the road, Eq. (3.7)
    X2 = f["F_x2"] - m2 * k["ddx2"] * zd2**2 - m2 * gx
    Z1 = f["F_z1"] - f["F_F1"] - m1 * g
    Z2 = f["F_z2"] - f["F_F2"] - m2 * g
    B1 = f["T_B1"] - S1 * al1  # brake torque on the wheel body
    B2 = f["T_B2"] - S2 * al2
    Q5 = [
        X1 + X2 - p.m_A * gx,
        f["F_z1"] + f["F_z2"] - mG * g,
        -f["M_A1"] - f["M_A2"] - a1 * f["F_F1"] + a2 * f["F_F2"]
        - hR * (X1 + X2) - a1 * Z1 + a2 * Z2 + B1 + B2,
        x1 * X1 + Z1 + b1 * B1,
        x2 * X2 + Z2 + b2 * B2,
    ]  # fmt: skip
    M5a = jnp.stack([jnp.stack([jnp.asarray(e, dtype=float) for e in r]) for r in M5])
    acc = solve_small(M5a, jnp.stack(Q5))
    xdd, zdd, bdd, z1dd, z2dd = (acc[i] for i in range(5))
    Om1_dot = (f["M_A1"] - f["T_B1"] - p.R * f["F_x1"]) / p.Theta_R1
    Om2_dot = (f["M_A2"] - f["T_B2"] - p.R * f["F_x2"]) / p.Theta_R2
    p1dd = Om1_dot - bdd - b1 * z1dd - al1
    p2dd = Om2_dot - bdd - b2 * z2dd - al2
    f["Omega_1_dot"], f["Omega_2_dot"] = Om1_dot, Om2_dot
    return jnp.stack([xdd, zdd, bdd, z1dd, p1dd, z2dd, p2dd]), f


def dynamics(x: Any, u: Any, p: PitchPlaneParams) -> tuple[Any, dict[str, Any]]:
    """Generalised accelerations ``zdot`` (Eq. (3.47)) and the applied forces at ``x``, ``u``.

    ``M`` (Eq. (3.45)) and ``Q`` (Eq. (3.46) with the remainder terms of curved kinematics) come
    from the general partial-velocity assembler applied to the five :func:`bodies`; the 7 x 7
    system is solved by the unrolled Cholesky :func:`~vehdyn.core.multibody.solve_spd` inside the
    step loop (no LAPACK call).  :func:`dynamics_closed_form` is the hand-derived oracle (equal
    to 1e-10 in the tests).
    """
    q, zs = _split(x)
    f = forces(q, zs, u, p, _brake_deflections(x), _tread_deflections(x))
    return generalized_accelerations(bodies(p, f["kin"], f, zs)), f


dynamics_assembled = dynamics  # the name of the assembled path before it became the default


def kinematic_rates(x: Any) -> Any:
    """``dq/dt = z``: the generalised speeds are the time derivatives of the coordinates."""
    return x[7:14]


def _derivative(x: Any, zdot: Any, f: dict[str, Any]) -> Any:
    return jnp.concatenate([kinematic_rates(x), zdot, f["dz_B"], f["dx_e"]])


def rhs(t: Any, x: Any, u: Any, p: PitchPlaneParams) -> Any:
    """State derivative ``[dq/dt, dz/dt, dz_B/dt, dx_e/dt] = [z, M^-1 Q, brake rates, tread
    deflection rates]`` (the assembled :func:`dynamics`)."""
    return _derivative(x, *dynamics(x, u, p))


def rhs_closed_form(t: Any, x: Any, u: Any, p: PitchPlaneParams) -> Any:
    """:func:`rhs` with the hand-derived :func:`dynamics_closed_form` (the test oracle and the
    speed reference of the assembled path, ``benchmarks/bench_pitch.py``)."""
    return _derivative(x, *dynamics_closed_form(x, u, p))


def outputs(t: Any, x: Any, u: Any, p: PitchPlaneParams) -> dict[str, Any]:
    zdot, f = dynamics(x, u, p)
    out = {name: f[name] for name in OUTPUTS.names if name in f}
    acc = dict(zip(SPEEDS, zdot, strict=True))
    sv = STATES.unpack(x)
    out["a_x"] = acc["xd_A"]
    out["v_w1"], out["v_w2"] = p.R * sv.phid_R1, p.R * sv.phid_R2
    out["a_w1"], out["a_w2"] = p.R * acc["phid_R1"], p.R * acc["phid_R2"]
    return out


MODEL = Model(
    name="pitch_plane",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=PitchPlaneParams,
    rhs=rhs,
    output_fn=outputs,
    description="planar 7-DOF pitch model of section 3.4 (5 bodies, partial velocities, TMeasy)",
)
