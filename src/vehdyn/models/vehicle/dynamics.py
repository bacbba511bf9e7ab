"""Equations of motion of the full vehicle (section 5.5) by partial velocities (Jourdain/Kane).

Generalised coordinates: chassis CG position ``r_cg`` (earth axes), Cardan angles
(:mod:`.chassis`), the four wheel travels ``s``; the rack travel ``u`` is a prescribed
(rheonomic) coordinate driven by the steering.  Generalised speeds (10)::

    z = [v_b (3, chassis-axis CG velocity), w_b (3, chassis-axis angular velocity), s' (4)]

Bodies: the chassis (sprung mass, full inertia tensor) and four unsprung bodies (wheel carrier
plus the wheel without its spin), whose velocities in chassis axes are

    v_i = v_b + w_b x p_i(s, u) + dr_i/ds s' + dr_i/du u',   w_i = w_b + W_i(s, u) s' + w_u u'

(``p_i`` design position plus the kinematic displacement ``r_i``; ``W_i`` the partial angular
velocities of the carrier rotation, ``vee(dR/ds R^T)``).  Every translational and rotational
equation is projected in chassis components, which is exact when the accelerations are the
chassis-axis components of the *inertial* accelerations: the remainders are
``a^R = d/dt|_z v_i + w_b x v_i`` and ``alpha^R = d/dt|_z w_i + w_b x w_i`` (the second
derivatives of the kinematics along the motion: in closed form for straight struts, by
``jax.jvp`` for axle tables, :func:`~vehdyn.models.vehicle.corner.axle_motion`).
:func:`vehdyn.core.multibody.assemble_floating_base` gives ``M(q)`` (Eq. (3.45)) and ``Q``
(Eq. (3.46) with the velocity terms, Eq. (3.47)) from the block structure of a free chassis
carrying four bodies (the same matrices as :func:`vehdyn.core.multibody.assemble` of the five
bodies), and the 10 x 10 system is solved by the unrolled
:func:`vehdyn.core.multibody.solve_spd` (no LAPACK call in the step loop).

Wheel spin: with the *absolute* spin ``Omega_i`` (wheel angular velocity about its axle ``e_y``)
as coordinate, the axial Euler equation of the axisymmetric wheel decouples exactly,
``Theta_w Omega' = M_drive - T_brake + e_y . M_tire``; the spinning wheel acts on its carrier by
the gyroscopic torque ``-Theta_w Omega (w_i x e_y)``.  Drive torques react on the chassis (drive
shafts from a chassis-mounted final drive), brake torques on the carrier.

Suspension force elements act between chassis and carrier along their lengths ``l(s, u)``; they
enter as generalised forces ``Q_s += F dl/ds`` (virtual work, ``F > 0`` pushes apart).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp

from vehdyn import tire
from vehdyn.core.multibody import assemble_floating_base, solve_spd
from vehdyn.core.prepare import Prepared, derived
from vehdyn.models.vehicle import comfort as _comfort
from vehdyn.models.vehicle import springs as _springs
from vehdyn.models.vehicle import twin as _twin
from vehdyn.models.vehicle.aero import aero_loads
from vehdyn.models.vehicle.chassis import angle_rates, rotation, vee
from vehdyn.models.vehicle.corner import (
    SIDE,
    CornerGeometry,
    axle_motion,
    brake_torque,
    design_positions,
    design_toe,
    geometry,
    static_wheel_loads,
)
from vehdyn.models.vehicle.params import VehicleParams, per_corner

__all__ = ["N_SPEEDS", "SPEED_NAMES", "VehicleDerived", "evaluate", "prepare", "vehicle_derived"]

N_SPEEDS = 10
SPEED_NAMES = (
    "v_b_x", "v_b_y", "v_b_z", "w_b_x", "w_b_y", "w_b_z",
    "travel_rate_fl", "travel_rate_fr", "travel_rate_rl", "travel_rate_rr",
)  # fmt: skip


def _cross(a: Any, b: Any) -> Any:
    return jnp.cross(a, b)


# small products written as broadcasts and sums: XLA fuses them with their neighbours, while a
# `dot` is a kernel of its own in the compiled step loop (measured: 60 dots per RK4 step)
def _rows(v: Any, A: Any) -> Any:
    """``A v`` for every row ``v`` of ``(..., 3)``: ``(..., 3)``."""
    return jnp.sum(A * v[..., None, :], axis=-1)


def _mm(A: Any, B: Any) -> Any:
    """Matrix product of (broadcast) ``(..., 3, 3)`` stacks."""
    return jnp.sum(A[..., :, :, None] * B[..., None, :, :], axis=-2)


def _block_diag(a: Any, b: Any) -> Any:
    """Two axles' ``(2, ..., 2)`` blocks (corner first, travel last) as ``(4, ..., 4)``."""
    za, zb = jnp.zeros_like(a), jnp.zeros_like(b)
    return jnp.concatenate(
        [jnp.concatenate([a, za], axis=-1), jnp.concatenate([zb, b], axis=-1)], axis=0
    )


def kinematics(data: Any, s: Any, u: Any, sd: Any, ud: Any) -> dict[str, Any]:
    """Corner geometry, its partial derivatives and its second derivative along ``(s', u')``.

    Per axle (:func:`~vehdyn.models.vehicle.corner.axle_motion`: closed form for the straight
    strut, forward-mode AD for axle tables); an axle's travels do not move the other axle's
    corners, so the partial derivatives are block diagonal.  The rear axle is unsteered.
    """
    zero = jnp.zeros_like(u)
    f = axle_motion(data.front.kin, s[:2], u, sd[:2], ud)
    r = axle_motion(data.rear.kin, s[2:], zero, sd[2:], zero)
    geo = CornerGeometry(
        *(jnp.concatenate([a, b], axis=0) for a, b in zip(f.geo, r.geo, strict=True))
    )
    cat = lambda name: jnp.concatenate([getattr(f, name), getattr(r, name)], axis=0)  # noqa: E731
    bd = lambda name: _block_diag(getattr(f, name), getattr(r, name))  # noqa: E731
    if f.W is None and r.W is None:
        W = None  # no axle turns its carriers with the travel (straight struts): no terms
    else:
        zW = jnp.zeros((2, 3, 2))
        W = _block_diag(zW if f.W is None else f.W, zW if r.W is None else r.W)
    return {
        "geo": geo,
        "D": bd("D"),  # (4, 3, 4)
        "W": W,  # (4, 3, 4) or None
        "v_rel": cat("v_rel"),
        "w_rel": cat("w_rel"),
        "a_rel": cat("a_rel"),
        "al_rel": cat("al_rel"),
        "dspring": bd("dspring"),  # (4, 4)
        "ddamper": bd("ddamper"),
        "darb": bd("darb"),
        "spring_rate": cat("spring_rate"),
        "damper_rate": cat("damper_rate"),
    }


def static_spring_forces(data: Any) -> Any:
    """Spring forces (4,) [N] that carry the static loads in the design position.

    The travel equations at rest (the spring preload "from the static equilibrium", Eq. (3.54)
    in 3-D): ``sum_i F_s,i dl_i/ds_j + Q_j = 0`` with the generalised forces ``Q_j`` of the
    static tire loads ``F_z,i e_z`` at the contact points and of the unsprung weights,
    ``Q_j = sum_i (F_z,i e_z - m_u,i g e_z) . D_ij + T_i . W_ij`` (``D``, ``W`` the partial
    velocities of the carriers, ``T_i`` the load's torque about the wheel centre without its
    axial part, which acts on the wheel spin).  On an independent suspension only ``i = j``
    counts; on a solid axle each spring length depends on both travels and the 2 x 2 system of
    the axle is solved (Cramer's rule, written out: no linear-algebra call in the step loop).
    """
    s0 = jnp.zeros(4)

    def geo_of(s: Any) -> Any:
        return geometry(data, s, jnp.zeros(()))._replace(in_range=jnp.zeros(4))

    geo0 = geo_of(s0)
    jac = jax.jacfwd(geo_of)(s0)
    R = geo0.rot
    Rt = jnp.swapaxes(R, -1, -2)
    # partial angular velocities vee(dR/ds_j R^T): (4, 3, 4)
    W = vee(
        jnp.sum(jac.rot[:, :, :, None, :] * Rt[:, None, :, :, None], axis=2).transpose(0, 3, 1, 2)
    )
    W = W.transpose(0, 2, 1)
    e_y = R[:, :, 1]
    e_z = jnp.array([0.0, 0.0, 1.0])
    e_x = jnp.cross(e_y, e_z)
    e_x = e_x / jnp.linalg.norm(e_x, axis=-1, keepdims=True)
    e_zR = jnp.cross(e_x, e_y)
    e_zR = e_zR / jnp.linalg.norm(e_zR, axis=-1, keepdims=True)
    r_w = design_positions(data)[:, 2] + data.chassis.h_cg  # wheel-centre height
    lever = -(r_w / e_zR[:, 2])[:, None] * e_zR  # contact point - wheel centre (level road)
    Fz = static_wheel_loads(data)
    m_u = per_corner(data.front.m_u, data.rear.m_u)
    F = (Fz - m_u * data.g)[:, None] * e_z  # tire load and unsprung weight on each carrier
    T = jnp.cross(lever, Fz[:, None] * e_z)
    T = T - jnp.sum(T * e_y, axis=-1, keepdims=True) * e_y
    Q = jnp.einsum("ik,ikj->j", F, jac.r) + jnp.einsum("ik,ikj->j", T, W)
    b = -Q
    J = jac.spring_length  # J[i, j] = dl_i/ds_j
    out = []
    for k in (0, 2):
        a11, a12 = J[k, k], J[k + 1, k]  # equation of travel k: a11 F_k + a12 F_k+1 = b_k
        a21, a22 = J[k, k + 1], J[k + 1, k + 1]
        det = a11 * a22 - a12 * a21
        out += [(b[k] * a22 - a12 * b[k + 1]) / det, (a11 * b[k + 1] - a21 * b[k]) / det]
    return jnp.stack(out)


class VehicleDerived(NamedTuple):
    """Quantities of the vehicle data alone (:func:`vehicle_derived`), computed once per run."""

    design_pos: Any  # (4, 3) design wheel-centre positions, chassis axes [m]
    F_static: Any  # (4,) spring forces carrying the static loads [N]
    spring_length0: Any  # (4,) spring lengths in the design position [m]
    arb_angle0: Any  # (4,) anti-roll-bar lever angles in the design position [rad]
    damper_length0: Any  # (4,) damper lengths in the design position [m]
    toe: Any  # (4,) design toe of each corner's axle [rad]


def vehicle_derived(d: Any) -> VehicleDerived:
    """The derived quantities of the vehicle data ``d`` (a pure JAX function of the data)."""
    geo0 = geometry(d, jnp.zeros(4), jnp.zeros(()))
    return VehicleDerived(
        design_pos=design_positions(d),
        F_static=static_spring_forces(d),
        spring_length0=geo0.spring_length,
        arb_angle0=geo0.arb_angle,
        damper_length0=geo0.damper_length,
        toe=per_corner(design_toe(d.front.kin), design_toe(d.rear.kin)),
    )


def prepare(p: VehicleParams) -> Prepared:
    """The vehicle block's derived-parameter hook (:mod:`vehdyn.core.prepare`)."""
    return Prepared(p, vehicle_derived(p.vehicle))


def evaluate(t: Any, x: Any, u: Any, p: VehicleParams, attach_points: Any) -> dict[str, Any]:
    """All derivatives and outputs at state ``x`` and input ``u`` (structured named tuples).

    ``p`` the parameters or, from the simulators, the prepared parameters (:func:`prepare`).
    """
    d = p.vehicle
    dv = derived(p, lambda q: vehicle_derived(q.vehicle))
    road = p.road
    ch = d.chassis
    g = d.g
    phi, theta, psi = x.euler[0], x.euler[1], x.euler[2]
    A = rotation(phi, theta, psi)
    At = A.T
    v_b, w_b = x.v_b, x.w_b
    s, sd = x.susp_travel, x.susp_rate

    # steering: the rack follows the steering wheel with a first-order lag
    u_cmd = d.steering.r_pinion * u.delta_sw
    rack_rate = (u_cmd - x.rack) / d.steering.tau

    k = kinematics(d, s, x.rack, sd, rack_rate)
    geo = k["geo"]
    R = geo.rot
    Rt = jnp.swapaxes(R, -1, -2)
    p_i = dv.design_pos + geo.r  # (4,3)
    v_M = v_b + _cross(w_b, p_i) + k["v_rel"]
    w_c = w_b + k["w_rel"]

    # earth-frame wheel kinematics for the tire
    r_M_E = x.r_cg + _rows(p_i, A)
    # --- comfort engineer: comfort states (vehicle_block(comfort=True), .comfort); the
    # bushings move the wheel centre at v_M + x_B' e_x (the tire's slip sees it)
    comfort = hasattr(x, "strut")
    pc: Any = getattr(p, "comfort", None)  # ComfortVehicleParams.comfort when comfort
    v_wc = _comfort.wheel_centre_velocity(x, pc, v_M) if comfort else v_M
    v_M_E = _rows(v_wc, A)
    E = _mm(A, R)  # carrier axes in earth frame (columns)
    w_E = _rows(w_c, A)
    tp = per_corner(d.front.tire, d.rear.tire)
    xe, ye = x.tire_defl[:, 0], x.tire_defl[:, 1]

    def one(rM, vM, Ec, wE, om, tpc, xe_c, ye_c):
        return tire.wheel_forces(
            road, rM, vM, Ec[:, 1], Ec[:, 0], Ec[:, 2], wE, om, tpc, deflection=(xe_c, ye_c)
        )

    # --- presets engineer: twin tires (vehdyn.models.vehicle.twin). The tire of `tire_defl`
    # sits twin_spacing/2 outboard of the hub on twin corners (0 otherwise); the inner twins
    # are evaluated below and added. Static branch: the layout has `twin_defl` or not.
    twins = hasattr(x, "twin_defl")
    _twin.check_layout(d, twins)
    if twins:
        r_T_E, v_T_E = _twin.shift(r_M_E, v_M_E, E, w_E, _twin.outer_offset(d), SIDE)
    else:
        r_T_E, v_T_E = r_M_E, v_M_E
    # --- end twin tires
    wf = jax.vmap(one, in_axes=(0, 0, 0, 0, 0, 0, 0, 0))(
        r_T_E, v_T_E, E, w_E, x.wheel_spin, tp, xe, ye
    )
    F_t = _rows(wf.force, At)  # chassis axes (4,3)
    lever = _rows(wf.contact.P - r_M_E, At)
    T_M = _cross(lever, F_t) + _rows(wf.torque, At)  # tire torque about the wheel centre
    if twins:  # --- presets engineer: the inner twin tires of the rear corners
        rr_ = slice(2, 4)
        r_I, v_I = _twin.shift(
            r_M_E[rr_], v_M_E[rr_], E[rr_], w_E[rr_], _twin.inner_offset(d), SIDE[rr_]
        )
        tp_r = per_corner(d.front.tire, d.rear.tire)
        tp_r = jax.tree_util.tree_map(lambda a: a[rr_], tp_r)
        wi = jax.vmap(one)(
            r_I, v_I, E[rr_], w_E[rr_], x.wheel_spin[rr_], tp_r,
            x.twin_defl[:, 0], x.twin_defl[:, 1],
        )  # fmt: skip
        F_i = _rows(wi.force, At)
        T_i = _cross(_rows(wi.contact.P - r_M_E[rr_], At), F_i) + _rows(wi.torque, At)
        F_t = F_t.at[rr_].add(F_i)
        T_M = T_M.at[rr_].add(T_i)
    # --- end twin tires
    e_y = R[:, :, 1]
    T_ax = jnp.sum(T_M * e_y, axis=-1)

    # brakes (stick-slip) and wheel spin
    bp = per_corner(d.front.brake, d.rear.brake)
    om_rel = x.wheel_spin - jnp.sum(w_c * e_y, axis=-1)
    T_B, twist_rate = brake_torque(x.brake_twist, om_rel, u.M_brake, bp)
    Th_w = per_corner(d.front.Theta_w, d.rear.Theta_w)
    spin_dot = (u.M_drive - T_B + T_ax) / Th_w

    # loads on the bodies (chassis axes)
    g_b = -g * A[2, :]  # A^T (0, 0, -g)
    m_u = per_corner(d.front.m_u, d.rear.m_u)
    gyro = -(Th_w * x.wheel_spin)[:, None] * _cross(w_c, e_y)
    T_u = T_M - T_ax[:, None] * e_y + T_B[:, None] * e_y + gyro
    F_u = F_t + m_u[:, None] * g_b

    wind_E = jnp.concatenate([u.wind, jnp.zeros(1)])
    F_aero, M_aero = aero_loads(v_b - _rows(wind_E, At), d.aero, ch.a1, ch.a2, 0.0)
    F_att = u.F_attach  # (n_att, 3) chassis axes
    F_c = ch.m * g_b + F_aero + jnp.sum(F_att, axis=0)
    T_c = (
        M_aero
        + jnp.sum(_cross(attach_points, F_att), axis=0)
        - jnp.sum(u.M_drive[:, None] * e_y, axis=0)
    )
    if comfort:  # --- comfort engineer: the powertrain on mounts takes the drive reaction
        dT_c, M_react = _comfort.drive_reaction(pc, u.M_drive, e_y)
        T_c = T_c + dT_c

    # Jourdain/Kane: chassis (base) and four carriers, velocities in chassis axes
    Th_u = per_corner(d.front.Theta_u, d.rear.Theta_u)
    Th_uc = _mm(R * Th_u[:, None, :], Rt)
    a_rem_u = _cross(w_b, k["v_rel"]) + k["a_rel"] + _cross(w_b, v_M)
    al_rem_u = k["al_rel"] + _cross(w_b, w_c)
    if comfort:  # --- comfort engineer: the body sees the bushing force (.comfort)
        F_u = F_u + _comfort.carrier_force_correction(x, pc, F_t, g_b, a_rem_u, w_b)
    M, Q = assemble_floating_base(
        base_mass=ch.m, base_inertia=jnp.asarray(ch.Theta), base_force=F_c, base_torque=T_c,
        base_a_rem=_cross(w_b, v_b), base_alpha_rem=jnp.zeros(3), base_omega=w_b,
        mass=m_u, inertia=Th_uc, position=p_i, D=k["D"], W=k["W"], force=F_u, torque=T_u,
        a_rem=a_rem_u, alpha_rem=al_rem_u, omega=w_c,
    )  # fmt: skip
    if comfort:  # --- comfort engineer: carriers' longitudinal mass on the bushing speeds
        J_x = _comfort.longitudinal_rows(p_i, k["D"])
        M = _comfort.mass_correction(M, pc, J_x)

    # suspension force elements (generalised forces on the travels)
    spring = per_corner(d.front.spring, d.rear.spring)
    damper = per_corner(d.front.damper, d.rear.damper)
    bump = per_corner(d.front.bump_stop, d.rear.bump_stop)
    rebound = per_corner(d.front.rebound_stop, d.rear.rebound_stop)
    # spring compression from the design length (tables give absolute lengths, struts 0 at s = 0)
    u_s = dv.spring_length0 - geo.spring_length
    # presets engineer: steel springs carry the static preload plus Eq. (5.32); a
    # level-controlled air spring takes the static load as its levelled state (springs.py)
    F_spring = _springs.spring_force(spring, u_s, dv.F_static)
    F_stop = type(bump).force(bump, u_s) - type(rebound).force(rebound, -u_s)
    F_damp = type(damper).force(damper, 0.0, -k["damper_rate"])
    if comfort:  # --- comfort engineer: damper with seal friction and elastic top mount
        cc = _comfort.corner_comfort(pc, damper)
        u_D = dv.damper_length0 - geo.damper_length
        F_damp = cc.strut.force(u_D, -k["damper_rate"], x.strut)
    F_elem = F_spring + F_stop
    c_arb = per_corner(d.front.c_arb, d.rear.c_arb)
    th = geo.arb_angle - dv.arb_angle0
    twist_arb = th - th[jnp.array([1, 0, 3, 2])]  # own minus opposite corner of the axle
    M_arb = c_arb * twist_arb
    Q_s = (
        jnp.sum(F_elem[:, None] * k["dspring"], axis=0)
        + jnp.sum(F_damp[:, None] * k["ddamper"], axis=0)
        - jnp.sum(M_arb[:, None] * k["darb"], axis=0)
    )
    Q = jnp.concatenate([Q[:6], Q[6:] + Q_s])
    zdot = solve_spd(M, Q)
    v_b_dot, w_b_dot, s_dd = zdot[0:3], zdot[3:6], zdot[6:10]

    a_cg = v_b_dot + _cross(w_b, v_b)
    dx = {
        "r_cg": _rows(v_b, A),
        "euler": angle_rates(phi, theta, w_b),
        "v_b": v_b_dot,
        "w_b": w_b_dot,
        "susp_travel": sd,
        "susp_rate": s_dd,
        "wheel_spin": spin_dot,
        "tire_defl": wf.d_deflection,
        **({"twin_defl": wi.d_deflection} if twins else {}),  # presets engineer: twin tires
        "brake_twist": twist_rate,
        "rack": rack_rate,
    }
    if comfort:  # --- comfort engineer: bushing and strut states
        a_corner = jnp.sum(J_x * zdot[None, :], axis=1) + a_rem_u[:, 0]
        dx.update(_comfort.rates(x, pc, cc, u_D, -k["damper_rate"], F_t, g_b, a_corner))

    # outputs
    v_ax = v_b[0]
    speed = jnp.sqrt(v_b[0] ** 2 + v_b[1] ** 2)
    beta = jnp.arctan2(v_b[1], jnp.where(speed > 1e-3, v_b[0], 1.0))
    beta = jnp.where(speed > 1e-3, beta, 0.0)
    ex_w = E[:, :, 0]
    steer = jnp.arctan2(R[:, 1, 0], R[:, 0, 0]) + SIDE * dv.toe
    pa = attach_points
    att_pos = x.r_cg + _rows(pa, A)
    att_vel = _rows(v_b + _cross(w_b, pa), A)
    att_acc = _rows(a_cg + _cross(w_b_dot, pa) + _cross(w_b, _cross(w_b, pa)), A)
    body_xy = jnp.array(
        [[ch.a1 + 0.8, 0.9], [ch.a1 + 0.8, -0.9], [-ch.a2 - 0.9, 0.9], [-ch.a2 - 0.9, -0.9]]
    )
    corners_E = x.r_cg[:2] + _rows(jnp.concatenate([body_xy, jnp.zeros((4, 1))], axis=1), A)[:, :2]
    out = {
        "x": x.r_cg[0], "y": x.r_cg[1], "z": x.r_cg[2],
        "psi": psi, "roll": phi, "pitch": theta,
        "v_x": v_ax, "v_y": v_b[1], "v": speed, "beta": beta, "yaw_rate": w_b[2],
        "a_x": a_cg[0], "a_y": a_cg[1], "a_z": a_cg[2],
        "omega": x.wheel_spin, "F_z": wf.F_z, "F_x": wf.F_x, "F_y": wf.F_y,
        "slip_x": wf.s_x, "slip_y": wf.s_y, "travel": s, "steer": steer,
        "camber": -SIDE * wf.contact.gamma,
        "v_wheel": jnp.sum(v_M_E * ex_w, axis=-1),
        "mu": wf.contact.mu,
        "F_spring": F_spring, "F_damper": F_damp, "T_brake": T_B, "M_aligning": wf.M_z,
        "attach_pos": att_pos, "attach_vel": att_vel, "attach_acc": att_acc,
        "corner_xy": corners_E,
    }  # fmt: skip
    if comfort:  # --- comfort engineer
        b = pc.bushing
        F_el = b.k_x * x.bushing_x + b.d_x * x.bushing_v
        out["F_bushing"] = b.on * F_el + (1.0 - b.on) * F_t[:, 0]
        out["M_react"] = M_react
    if twins:  # presets engineer: corner outputs of a twin pair are sums over its two tires
        out["F_z_twin"] = jnp.stack([wf.F_z[2:], wi.F_z], axis=-1)
        for k_, a_, b_ in (("F_z", wf.F_z, wi.F_z), ("F_x", wf.F_x, wi.F_x),
                           ("F_y", wf.F_y, wi.F_y), ("M_aligning", wf.M_z, wi.M_z)):  # fmt: skip
            out[k_] = a_.at[2:].add(b_)
    # energy bookkeeping (tests, studies): vehicle energy and the powers that change it
    zv = jnp.concatenate([v_b, w_b, sd])
    E_kin = 0.5 * zv @ (M @ zv) + 0.5 * jnp.sum(Th_w * x.wheel_spin**2)
    E_grav = g * (ch.m * x.r_cg[2] + jnp.sum(m_u * r_M_E[:, 2]))
    E_spring = jnp.sum(
        _springs.spring_potential(spring, u_s, dv.F_static)
        + _stop_potential(u_s, bump) + _stop_potential(-u_s, rebound)
    ) + 0.25 * jnp.sum(c_arb * twist_arb**2)  # fmt: skip
    om_w = w_c + (x.wheel_spin - jnp.sum(w_c * e_y, axis=-1))[:, None] * e_y
    P_tire = jnp.sum(F_t * v_wc) + jnp.sum(T_M * om_w)
    P_damper = jnp.sum(F_damp * (-k["damper_rate"]))
    energy = {"E": E_kin + E_grav + E_spring, "P_tire": P_tire, "P_damper": P_damper}
    if comfort:  # --- comfort engineer: carriers, bushings and struts (.comfort.energy)
        Jz = jnp.sum(J_x * zv[None, :], axis=1)  # E_kin above used the reduced M
        ec = _comfort.energy(x, pc, cc, v_M, Jz, A, g, u_D, -k["damper_rate"], F_damp)
        energy = {
            "E": energy["E"] + ec["E"], "P_tire": P_tire, "P_damper": ec["P_in"],
            "P_diss_strut": ec["P_diss_strut"],
        }  # fmt: skip
    return {
        "dx": dx, "out": out, "in_range": geo.in_range, "M": M, "Q": Q, "wf": wf,
        "energy": energy,
    }  # fmt: skip


def _stop_potential(u: Any, st: Any) -> Any:
    """Potential of :class:`vehdyn.elements.BumpStop` at deflection ``u``."""
    e = jnp.maximum(u - st.s_0, 0.0)
    w, c = st.w, st.c
    return jnp.where(
        e < w, c * e**3 / (6 * w), c * w * w / 6 + 0.5 * c * (e * e - w * w) - 0.5 * c * w * (e - w)
    )
