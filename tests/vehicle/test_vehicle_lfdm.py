"""Validation of the full vehicle (issue 13) on the ``lfdm_sedan`` preset.

All runs share one compiled simulator (3 s at 1 ms, RK4); roads are a µ-split over a cosine bump
(height 0 where a flat road is meant), so that only parameter *values* change between tests.
"""

from __future__ import annotations

from types import SimpleNamespace

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn import tire
from vehdyn.analysis import single_track as st
from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh
from vehdyn.models.single_track import LinearSingleTrackParams
from vehdyn.models.vehicle.corner import static_wheel_loads
from vehdyn.models.vehicle.model import input_table
from vehdyn.road.analytic import Bump, MuSplit

MODEL = veh.MODEL
T_END, DT, SAVE = 3.0, 1e-3, 10
RUN = jax.jit(make_simulator(MODEL, t_end=T_END, dt=DT, save_every=SAVE))
DATA = veh.load_vehicle("lfdm_sedan")
STEER_RATIO = 15.0  # delta = delta_sw / 15 in the preset (r_pinion * steer_gain)
T_IN = np.array([0.0, 0.3, 0.8, 10.0])


def road(mu_left: float = 1.0, mu_right: float = 1.0, bump: float = 0.0) -> MuSplit:
    return MuSplit(
        base=Bump(x0=8.0, length=0.4, bump_height=bump, mu=1.0),
        y_split=0.0, mu_left=mu_left, mu_right=mu_right, edge=0.1,
    )  # fmt: skip


def params(data: veh.VehicleData = DATA, **kw: float) -> veh.VehicleParams:
    return veh.vehicle_params(data, road=road(**kw))


def out(traj, name: str) -> np.ndarray:
    return np.asarray(traj.y[:, MODEL.output_layout.index(name)])


def rr_torque(v: float) -> float:
    """Drive torque per wheel that balances the rolling resistance (keeps the speed)."""
    return float(DATA.front.tire.f_r) * float(static_wheel_loads(DATA)[0]) * 0.3166


@pytest.fixture(scope="module")
def eq20():
    return veh.static_equilibrium(MODEL, params(), v=20.0)


def test_static_wheel_loads_equal_statics():
    # level road at rest: the wheel loads of the Newton equilibrium equal the lever rule to
    # round-off (1e-9 relative is the bound; the residual is ~1e-13 m/s^2)
    fronts = []
    for data in (DATA, DATA.replace(chassis=DATA.chassis.replace(a1=1.2, a2=1.576))):
        p = params(data)
        eq = veh.static_equilibrium(MODEL, p)
        y = jax.jit(MODEL.output_fn)(0.0, eq["x0"], eq["inputs"], p)
        Fz = np.asarray(y["F_z"])
        c = data.chassis
        L = float(c.a1 + c.a2)
        m_u, g = float(data.front.m_u), float(data.g)
        front = float(c.m) * g * float(c.a2) / L / 2 + m_u * g
        rear = float(c.m) * g * float(c.a1) / L / 2 + m_u * g
        np.testing.assert_allclose(Fz, [front, front, rear, rear], rtol=1e-9)
        np.testing.assert_allclose(Fz.sum(), (float(c.m) + 4 * m_u) * g, rtol=1e-12)
        fronts.append(Fz[0])
    # the peer's number: m g/4 + m_u g = 4633.8 N
    assert abs(fronts[0] - 4633.8) < 0.05


def test_symmetric_straight_run_keeps_zero_sideslip_and_yaw(eq20):
    src = input_table(MODEL, T_IN, M_drive=rr_torque(20.0))
    tr = RUN(params(), eq20["x0"], src)
    assert int(tr.fail_step) < 0
    # a mirror-symmetric vehicle on a symmetric road: beta and yaw rate stay zero to round-off
    assert np.max(np.abs(out(tr, "beta"))) < 1e-12
    assert np.max(np.abs(out(tr, "yaw_rate"))) < 1e-12
    assert np.max(np.abs(out(tr, "y"))) < 1e-12
    # and the speed holds (rolling resistance balanced by the drive torque): within 1 %
    assert abs(out(tr, "v_x")[-1] - 20.0) < 0.2


def test_low_speed_radius_matches_ackermann():
    p = params()
    eq = veh.static_equilibrium(MODEL, p, v=1.0)
    delta = 0.02
    src = input_table(
        MODEL, T_IN, delta_sw=STEER_RATIO * delta * np.array([0.0, 1.0, 1.0, 1.0]),
        M_drive=rr_torque(1.0),
    )  # fmt: skip
    tr = RUN(p, eq["x0"], src)
    L, a2 = float(DATA.chassis.a1 + DATA.chassis.a2), float(DATA.chassis.a2)
    R_rear = L / np.tan(delta)  # Eq. (4.2), rear-axle centre
    R_cg = np.hypot(R_rear, a2)
    R = out(tr, "v")[-1] / out(tr, "yaw_rate")[-1]
    assert abs(R / R_cg - 1.0) < 0.01, (R, R_cg)


def _single_track(v: float) -> LinearSingleTrackParams:
    Fz = np.asarray(static_wheel_loads(DATA))
    tp = DATA.front.tire
    cs = np.asarray(tire.characteristics_at(jnp.asarray(Fz), tp, 1.0).dF0y)
    c = DATA.chassis
    m = float(c.m) + 4 * float(DATA.front.m_u)
    return LinearSingleTrackParams(
        m=m, Theta=float(c.Theta[2, 2]), a1=float(c.a1), a2=float(c.a2),
        c_S1=cs[0] + cs[1], c_S2=cs[2] + cs[3], v=v,
    )  # fmt: skip


def _linear_variant() -> veh.VehicleData:
    """The preset without the tire effects the linear single-track model (4.3) leaves out.

    Pneumatic trail (n/L)_0 -> 1e-6 (aligning torque), tire width 5 mm (bore torque), no rolling
    resistance (its load dependence gives a yaw moment in a turn).
    """
    tp = DATA.front.tire.replace(nL0_N=1e-6, nL0_2N=1e-6, b=0.005, f_r=0.0)
    return DATA.replace(front=DATA.front.replace(tire=tp), rear=DATA.rear.replace(tire=tp))


DELTA_LIN = 0.004  # rad: a_y about 0.06 g at 20 m/s


def _steady_turn(data: veh.VehicleData):
    p = params(data)
    eq = veh.static_equilibrium(MODEL, p, v=20.0)
    src = input_table(
        MODEL, T_IN, delta_sw=STEER_RATIO * DELTA_LIN * np.array([0.0, 1.0, 1.0, 1.0]),
        M_drive=rr_torque(20.0) if float(data.front.tire.f_r) > 0 else 0.0,
    )  # fmt: skip
    return RUN(p, eq["x0"], src)


def _gains(tr) -> tuple[float, float, float]:
    v = float(out(tr, "v")[-1])
    r_ref = float(st.yaw_rate_gain(_single_track(v)))
    ay = float(out(tr, "a_y")[-1])
    return out(tr, "yaw_rate")[-1] / DELTA_LIN / r_ref, ay / DELTA_LIN / (r_ref * v), ay


@pytest.fixture(scope="module")
def linear_turn():
    return _steady_turn(_linear_variant())


def test_linear_range_gains_match_single_track(linear_turn):
    # the single-track model's assumptions: 2 % (the bound); what is left is the camber
    # of the rolling body and the lateral load transfer (second order in a_y)
    g_r, g_ay, ay = _gains(linear_turn)
    assert abs(ay) < 0.1 * 9.81
    assert abs(g_r - 1.0) < 0.02, g_r
    assert abs(g_ay - 1.0) < 0.02, g_ay
    # the full preset: aligning, bore and rolling-resistance torques make this (neutral) car
    # understeer by a few per cent more than the single-track model (measured 6.9 %)
    g_r_full, _, _ = _gains(_steady_turn(DATA))
    assert 0.85 < g_r_full < g_r


def test_steady_roll_gradient_matches_roll_model(linear_turn):
    """Roll gradient vs the roll-plane model (4.2) of each axle with the same data.

    Both axles carry their share of the sprung mass at the CG height, with the spring rate, the
    lateral (tread) and radial tire stiffnesses and the strut's lateral motion dy/dz = k_y
    (roll centre); with equal roll stiffness front and rear the rigid chassis rolls by the mean
    of the two axle roll angles.
    """
    from vehdyn.models import roll_plane as rp

    ay = float(out(linear_turn, "a_y")[-1])
    roll = float(out(linear_turn, "roll")[-1])
    c, tp = DATA.chassis, DATA.front.tire
    L = float(c.a1 + c.a2)
    r_w = float(tp.r0) - float(tire.static_deflection(static_wheel_loads(DATA)[0], tp))
    angles = []
    for ax, share in ((DATA.front, float(c.a2) / L), (DATA.rear, float(c.a1) / L)):
        pr = rp.RollPlaneParams(
            m_A=float(c.m) * share, m_R=float(ax.m_u), h0=float(c.h_cg), r0=r_w,
            b=2 * float(ax.kin.half_track), c_A=float(ax.spring.F_R / ax.spring.x_R), c_S=0.0,
            c_Q=float(ax.tire.c_y), c_R=float(ax.tire.cz_N), dy_dz=float(ax.kin.k_y), dalpha_dz=0.0,
        )  # fmt: skip
        angles.append(abs(float(rp.solve(pr, 1.0)["alpha_A"])))
    grad_ref = np.mean(angles)
    # 3 %: the bound (load-dependent tire forces and jacking are outside the roll model)
    assert abs(abs(roll / ay) / grad_ref - 1.0) < 0.03, (roll / ay, grad_ref)


def test_mu_split_braking_yaws_towards_high_mu(eq20):
    p = params(mu_left=1.0, mu_right=0.3)
    src = input_table(
        MODEL, T_IN, M_brake=np.array([0.0, 800.0, 800.0, 800.0])[:, None] * np.ones(4)
    )
    tr = RUN(p, eq20["x0"], src)
    i = int(1.5 / (DT * SAVE))
    assert int(tr.fail_step) < 0
    assert out(tr, "yaw_rate")[i] > 0.02  # left (high mu) = positive yaw
    assert out(tr, "psi")[i] > 0.0


def test_obstacle_lift_off_runs_without_nan():
    p = params(bump=0.10)
    eq = veh.static_equilibrium(MODEL, p, v=15.0)
    tr = RUN(p, eq["x0"], input_table(MODEL, T_IN))
    assert int(tr.fail_step) < 0
    assert np.all(np.isfinite(np.asarray(tr.x)))
    assert np.all(np.isfinite(np.asarray(tr.y)))
    assert np.min(out(tr, "F_z[fl]")) == 0.0  # the front wheels leave the road
    assert out(tr, "F_z[fl]")[-1] > 3000.0  # ... and land again


def test_straight_braking_matches_pitch_plane_model():
    """Pitch angle and axle loads in steady braking vs the planar pitch model (3.4), same data.

    Variant without rolling resistance (the pitch model has none); 800 N m on every wheel from
    20 m/s; compared at t = 2 s (steady deceleration about 0.55 g, still rolling at ~12 m/s).
    """
    from vehdyn import simulate
    from vehdyn.analysis.pitch import equilibrium, rolling_state
    from vehdyn.elements import FrictionContact
    from vehdyn.models import pitch_plane as pp

    data = _linear_variant()
    ax, c, tp = data.front, data.chassis, data.front.tire
    r_w = float(tp.r0) - float(tire.static_deflection(static_wheel_loads(data)[0], tp))
    k = float(ax.spring.F_R / ax.spring.x_R)
    d = float(ax.damper.p1)
    kin = pp.linear_kinematics(0.0, 0.0)
    m_u = float(ax.m_u)
    p_pp = pp.PitchPlaneParams(
        m_A=float(c.m), Theta_A=float(c.Theta[1, 1]), m_RK1=m_u, Theta_RK1=0.0, m_R1=m_u,
        Theta_R1=2 * float(ax.Theta_w), m_RK2=m_u, Theta_RK2=0.0, m_R2=m_u,
        Theta_R2=2 * float(ax.Theta_w), a1=float(c.a1), a2=float(c.a2), h_R=float(c.h_cg) - r_w,
        R=r_w, c_A1=2 * k, d_A1=2 * d, c_A2=2 * k, d_A2=2 * d, F_F1_0=0.0, F_F2_0=0.0,
        kin1=kin, kin2=kin, tire1=tp, tire2=tp, n_tires=2.0, mu=1.0, g=float(data.g), grade=0.0,
        brake=FrictionContact(c=2 * float(ax.brake.c), d=2 * float(ax.brake.d), w=0.05,
                              tau=float(ax.brake.tau)),  # the vehicle's two brakes of an axle
    )  # fmt: skip
    p_pp = pp.static_preloads(p_pp)
    x0 = rolling_state(p_pp, 20.0, equilibrium(p_pp))
    t_b = np.array([0.0, 0.3, 0.8, 10.0])
    mb = 800.0 * np.array([0.0, 0.0, 1.0, 1.0])
    res = simulate(
        pp.MODEL, p_pp, x0,
        {"M_A1": 0.0, "M_A2": 0.0, "M_B1": (t_b, 2 * mb), "M_B2": (t_b, 2 * mb)},
        t_end=T_END, dt=DT, save_every=SAVE,
    )  # fmt: skip
    p = params(data)
    eq = veh.static_equilibrium(MODEL, p, v=20.0)
    tr = RUN(p, eq["x0"], input_table(MODEL, t_b, M_brake=mb[:, None] * np.ones(4)))
    i = round(2.0 / (DT * SAVE))
    pitch_pp = float(np.asarray(res["beta_A"])[i] - np.asarray(res["beta_A"])[0])
    pitch_v = float(out(tr, "pitch")[i] - out(tr, "pitch")[0])  # from the static pitch
    assert pitch_pp > 0.002  # nose down (measured 0.0042 rad)
    # 2 %: the bound
    assert abs(pitch_v / pitch_pp - 1.0) < 0.02, (pitch_v, pitch_pp)
    for cv, name in (("fl", "F_z1"), ("rl", "F_z2")):
        fz_pp = float(np.asarray(res[name])[i]) / 2
        assert abs(out(tr, f"F_z[{cv}]")[i] / fz_pp - 1.0) < 0.02, (
            cv,
            out(tr, f"F_z[{cv}]")[i],
            fz_pp,
        )


def test_feedthrough_declaration_holds(eq20):
    # d outputs / d inputs (compiled; vehdyn.core.block.check_feedthrough does the same eagerly)
    blk = veh.VEHICLE_BLOCK
    u = jnp.asarray(input_table(MODEL, T_IN, delta_sw=0.1, M_drive=20.0, M_brake=100.0)(1.0))
    p = params()
    jac = np.asarray(jax.jit(jax.jacfwd(lambda uu: blk.flat_outputs(0.0, eq20["x0"], uu, p)))(u))
    deps = blk.output_deps()
    for name in blk.outputs.names:
        rows = list(blk.outputs.indices(name))
        allowed = [i for n in deps[name] for i in blk.inputs.indices(n)]
        others = np.delete(jac[rows], allowed, axis=1)
        assert np.all(others == 0.0), name
    assert np.any(jac[list(blk.outputs.indices("a_y"))] != 0.0)  # the accelerations feed through


def test_coasting_energy_balance():
    """Work-energy balance of the equations of motion: dE/dt = P_tire - P_damper.

    Coasting (no drive, no brakes, no steering: no work of prescribed motions) over a 5 cm
    bump with an initial roll/pitch/yaw rate, so that every inertial term (gyroscopic,
    remainders of the moving frame, travel coupling) takes part.  ``E`` is the vehicle's kinetic
    energy (chassis, unsprung bodies, wheel spin), gravity and suspension potentials;
    ``P_tire`` the power of the contact forces and torques on the wheels; ``P_damper`` the
    dampers' dissipation.
    """
    from vehdyn.models.vehicle.dynamics import evaluate

    t_end = 1.0
    run = jax.jit(make_simulator(MODEL, t_end=t_end, dt=DT, save_every=1))
    p = params(bump=0.05)
    eq = veh.static_equilibrium(MODEL, p, v=20.0)
    x0 = MODEL.states.unpack(eq["x0"])._replace(w_b=jnp.array([0.2, 0.1, 0.1]))
    x0 = MODEL.states.pack(x0)
    src = input_table(MODEL, T_IN)
    tr = run(p, x0, src)
    assert int(tr.fail_step) < 0

    @jax.jit
    def energy(x, t):
        u = veh.MODEL.inputs.unpack(src(t))
        ui = dict(u._asdict(), F_attach=jnp.zeros((0, 3)))
        e = evaluate(t, MODEL.states.unpack(x), SimpleNamespace(**ui), p, jnp.zeros((0, 3)))
        e = e["energy"]
        return e["E"], e["P_tire"] - e["P_damper"]

    E, P = jax.vmap(energy)(tr.x, tr.t)
    E, P = np.asarray(E), np.asarray(P)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (P[1:] + P[:-1]) * DT)])
    scale = np.sum(np.abs(P)) * DT  # total power throughput
    assert scale > 100.0  # the bump and the rates do something
    # trapezoidal quadrature of P at 1 ms against the RK4 solution: 1e-3 of the throughput
    assert np.max(np.abs((E - E[0]) - work)) < 1e-3 * scale, (
        np.max(np.abs((E - E[0]) - work)),
        scale,
    )
