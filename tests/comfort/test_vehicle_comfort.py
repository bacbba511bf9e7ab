"""Comfort sub-systems in the vehicle's corners (vehdyn.models.vehicle.comfort).

One compiled simulator of the comfort vehicle (parameters and initial state are arguments) and
one of the plain vehicle, 3 s at 1 ms (RK4), every step saved; a ``lfdm_sedan`` with a comfort
suspension (32 kN/m, digressive dampers: the study's car, ``vehdyn.analysis.ride_study``).
"""

from __future__ import annotations

from types import SimpleNamespace

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.core.simulate import make_simulator
from vehdyn.elements import DigressiveDamper
from vehdyn.elements.friction import saturated_spring_force
from vehdyn.models import vehicle as veh
from vehdyn.models.vehicle import comfort as vc
from vehdyn.models.vehicle.dynamics import evaluate
from vehdyn.models.vehicle.model import input_table
from vehdyn.road.analytic import Bump

T_END, DT = 3.0, 1e-3  # 3 s: the stick-phase heave (zeta ~ 0.1 at 3.5 Hz) settles to 0.1 %
PLAIN = veh.vehicle_model(())
COMFORT = veh.vehicle_model((), comfort=True)


def _data(F_0: float = 0.0) -> veh.VehicleData:
    d = veh.load_vehicle("lfdm_sedan")
    damper = DigressiveDamper(p1=2500.0, p2=2.0, p3=5000.0, p4=2.5)

    def axle(a):
        return a.replace(spring=a.spring.replace(F_R=3200.0, x_R=0.1, F_0=F_0), damper=damper)

    return d.replace(front=axle(d.front), rear=axle(d.rear))


DATA = _data()
OFF = vc.midsize_comfort(friction=False, bushings=False, top_mount=False)
ON = vc.midsize_comfort()


def _vp(bump: float = 0.03, data: veh.VehicleData = DATA) -> veh.VehicleParams:
    return veh.vehicle_params(data, road=Bump(x0=6.0, length=0.4, bump_height=bump, mu=1.0))


# two compiled 3-D vehicles: ~4 min of CPU (90 s for the first test alone on an idle machine):
# too long for the 10-minute suite; run with pytest -m manual
pytestmark = pytest.mark.manual


@pytest.fixture(scope="module")
def runs():
    return {
        "plain": jax.jit(make_simulator(PLAIN, t_end=T_END, dt=DT)),
        "comfort": jax.jit(make_simulator(COMFORT, t_end=T_END, dt=DT)),
    }


# a drive-torque step and a steering ramp: every input path of the corner takes part
T_IN = np.array([0.0, 0.2, 0.4, 2.0])
DRIVE = np.array([[0.0] * 4, [0.0] * 4, [400.0, 400.0, 0.0, 0.0], [400.0, 400.0, 0.0, 0.0]])
STEER = np.array([0.0, 0.0, 0.3, 0.3])


def _outputs(model, p, tr, src):
    f = jax.jit(jax.vmap(lambda x, t: model.output_fn(t, x, src(t), p)))
    return {k: np.asarray(v) for k, v in f(tr.x, tr.t).items()}


def test_switched_off_is_exactly_the_plain_vehicle(runs):
    """Bushings, friction and top mounts off: the comfort vehicle is the plain vehicle (same
    code path), to 1e-12 of each state's and output's range over a bump, a drive-torque step
    and a steering ramp; the switched-off states stay exactly at rest."""
    vp = _vp()
    pc = vc.comfort_params(vp, OFF)
    eq = veh.static_equilibrium(PLAIN, vp, v=20.0)
    eqc = veh.static_equilibrium(COMFORT, pc, v=20.0)
    n = len(PLAIN.states)
    np.testing.assert_allclose(np.asarray(eqc["x0"])[:n], np.asarray(eq["x0"]), atol=1e-12)
    src0 = input_table(PLAIN, T_IN, M_drive=DRIVE, delta_sw=STEER)
    src1 = input_table(COMFORT, T_IN, M_drive=DRIVE, delta_sw=STEER)
    a = runs["plain"](vp, eq["x0"], src0)
    b = runs["comfort"](pc, jnp.concatenate([eq["x0"], jnp.zeros(16)]), src1)  # same start
    assert int(a.fail_step) < 0
    assert int(b.fail_step) < 0
    xa, xb = np.asarray(a.x), np.asarray(b.x)
    rng = np.maximum(np.ptp(xa, axis=0), 1e-3)  # 1e-3: floor for states that stay constant
    assert np.max(np.abs(xb[:, :n] - xa) / rng) < 1e-12
    st = COMFORT.states.unpack(xb)
    assert np.all(np.asarray(st.bushing_x) == 0.0)
    assert np.all(np.asarray(st.bushing_v) == 0.0)
    assert np.all(np.asarray(st.strut)[..., 0] == 0.0)  # rigid top mount: u_T stays 0
    ya, yb = _outputs(PLAIN, vp, a, src0), _outputs(COMFORT, pc, b, src1)
    for k, v in ya.items():
        scale = max(float(np.ptp(v)), 1e-3)
        assert np.max(np.abs(yb[k] - v)) < 1e-12 * scale * 10, k  # outputs: 10x (products)
    np.testing.assert_array_equal(yb["M_react"], 0.0)  # the chassis reacts everything
    # and switched on, the sub-systems act: the wheel centre moves on the bushings, the strut
    # force differs from the plain damper's
    pon = vc.comfort_params(vp, ON)
    eqon = veh.static_equilibrium(COMFORT, pon, v=20.0)
    c = runs["comfort"](pon, eqon["x0"], src1)
    yc = _outputs(COMFORT, pon, c, src1)
    assert np.max(np.abs(yc["v_wheel"] - ya["v_wheel"])) > 0.01
    assert np.max(np.abs(yc["F_damper"] - ya["F_damper"])) > 50.0
    assert np.ptp(np.asarray(COMFORT.states.unpack(c.x).bushing_x)) > 1e-4


def test_energy_balance_and_passive_elements(runs):
    """Coasting over a 3 cm bump with initial body rates, all comfort sub-systems on:
    ``dE/dt = P_tire - P_in`` with ``E`` including the carriers on their bushings and the
    struts' top mounts and friction contacts; the struts' dissipation ``F v - dE_s/dt`` is never
    negative (the elements never add energy), and neither is what is left of it without the
    seal friction's share, which is positive over the bump."""
    vp = vc.comfort_params(_vp(), ON)
    eq = veh.static_equilibrium(COMFORT, vp, v=20.0)
    x0 = COMFORT.states.unpack(eq["x0"])._replace(w_b=jnp.array([0.2, 0.1, 0.1]))
    x0 = COMFORT.states.pack(x0)
    src = input_table(COMFORT, T_IN)
    tr = runs["comfort"](vp, x0, src)
    assert int(tr.fail_step) < 0

    @jax.jit
    def energy(x, t):
        u = COMFORT.inputs.unpack(src(t))
        ui = SimpleNamespace(**u._asdict(), F_attach=jnp.zeros((0, 3)))
        e = evaluate(t, COMFORT.states.unpack(x), ui, vp, jnp.zeros((0, 3)))["energy"]
        return e["E"], e["P_tire"] - e["P_damper"], e["P_diss_strut"]

    E, P, Pd = (np.asarray(a) for a in jax.vmap(energy)(tr.x, tr.t))
    work = np.concatenate([[0.0], np.cumsum(0.5 * (P[1:] + P[:-1]) * DT)])
    scale = np.sum(np.abs(P)) * DT
    assert scale > 100.0
    # trapezoidal quadrature at 1 ms against RK4, as for the plain vehicle (test_vehicle_lfdm);
    # the neglected shift of the lever arms by x_B (mm) is far below it
    assert np.max(np.abs((E - E[0]) - work)) < 1e-3 * scale
    # dissipation of every strut: >= 0 up to round-off of the force x speed products (1e-9 W)
    assert np.min(Pd) > -1e-9, np.min(Pd)
    assert np.max(Pd) > 1.0  # the bump works the dampers
    # the seal friction's share (no own stick damping, d = 0): F_s(z) e(z) / (c tau) with the
    # excess e beyond the limit; the rest, damper and top mount, must be >= 0 on its own
    fr = ON.friction
    f = float(fr.c) * np.asarray(COMFORT.states.unpack(tr.x).strut)[..., 1]
    F_s = np.asarray(saturated_spring_force(f, fr.F_c, fr.w))
    exc = np.sign(f) * np.maximum(np.abs(f) - (1.0 + float(fr.w)) * float(fr.F_c), 0.0)
    P_f = F_s * exc / (float(fr.c) * float(fr.tau))
    assert np.sum(P_f) * DT > 1.0  # the bump makes the seals slide (> 1 J dissipated)
    assert np.min(Pd - P_f) > -1e-9, np.min(Pd - P_f)


def _rolling(runs, dF0: float):
    """Rolling at 20 m/s on the flat road, the spring preloads changed by ``dF0`` after the
    equilibrium: the springs push the body up with ``dF0`` per corner against the struts'
    friction.  Rolling, not parked: at standstill the kinematic track change of the travel is
    held by the tires' lateral stiffness (about 55 kN/m more at the travel of the lfdm sedan);
    rolling, the lateral tread deflection relaxes and the travel sees the springs and struts
    only.  Returned: the travel rates, the friction spring forces and the travel change
    against the same run with ``dF0 = 0`` (the coasting drift of speed and aero lift cancels)."""
    vp = vc.comfort_params(_vp(0.0), ON)
    eq = veh.static_equilibrium(COMFORT, vp, v=20.0)
    src = input_table(COMFORT, T_IN)

    def run(df):
        tr = runs["comfort"](vc.comfort_params(_vp(0.0, _data(df)), ON), eq["x0"], src)
        assert int(tr.fail_step) < 0
        return COMFORT.states.unpack(tr.x)

    st, ref = run(dF0), run(0.0)
    fr = ON.friction
    F_f = np.asarray(fr.c) * np.asarray(st.strut)[..., 1]  # friction spring force c z
    ds = np.asarray(st.susp_travel)[-1] - np.asarray(ref.susp_travel)[-1]
    return np.asarray(st.susp_rate), F_f, ds


def test_damper_friction_holds_below_and_releases_above_the_seal_force(runs):
    """Below the seal force the friction holds the damper (stick all the time: the spring
    imbalance is shared with the friction contact, the body rises by the elastic share only);
    above it the damper slides and then comes to rest on the friction limit, without chatter at
    the 1 ms step."""
    F_c, w = float(ON.friction.F_c), float(ON.friction.w)
    k_s = 32e3  # the comfort spring, dl/ds = -1 for spring and damper of the lfdm sedan
    # stick: friction branch c k_T / (c + k_T) = 160 kN/m in parallel with the 32 kN/m spring:
    # it takes 5/6 of the 60 N imbalance, 50 N < (1 - w) F_c = 108 N
    sd, F_f, ds = _rolling(runs, 60.0)
    assert np.max(np.abs(F_f)) < (1.0 - w) * F_c
    # 1 %: the heave oscillation left after 3 s (0.1 % of the step) and the tires' vertical
    # compliance under the pitch of the coasting car
    np.testing.assert_allclose(ds, -60.0 / (k_s + 160e3), rtol=0.01)
    # slide: 600 N imbalance; the body rises until the spring imbalance falls to the friction
    # limit: travel change between -(600 - (1 + w) F_c) / k and -600 / k
    sd, F_f, ds = _rolling(runs, 600.0)
    assert np.max(np.abs(F_f)) > (1.0 - w) * F_c  # it slid
    assert np.all(ds < -(600.0 - (1.0 + w) * F_c) / k_s * 0.95)  # 5 %: as above, and the stick
    assert np.all(ds > -600.0 / k_s * 1.05)  # stiffness of the branch after the slide
    # at rest after the slide, held by the friction: no chatter (no step-to-step sign flips)
    tail = sd[-300:]
    assert np.max(np.abs(tail)) < 1e-4
    flips = np.sum(np.diff(np.sign(np.diff(F_f[-300:], axis=0)), axis=0) != 0)
    assert flips < 10, flips


def test_equilibrium_with_comfort_on_is_the_plain_equilibrium():
    """Rolling at 20 m/s with all comfort sub-systems on, the equilibrium of the plain states is
    the plain vehicle's (the bushings carry in the equilibrium what the rigid guidance carries:
    the tire's ``F_x`` less the carrier's inertia), the struts rest unloaded (no damper speed,
    no friction deflection, no top-mount compression), and each bushing is preloaded by
    ``k_x x_B = F_x cos(theta) - F_z sin(theta) + m_c (g sin(theta) - a_x)`` (the bushing
    equation at rest, closed form: the road's tire forces and gravity along the chassis ``x``
    of the car pitched by ``theta``, less the carrier's inertia)."""
    vp = _vp(0.0)
    pon = vc.comfort_params(vp, ON)
    eq = veh.static_equilibrium(PLAIN, vp, v=20.0)
    eqc = veh.static_equilibrium(COMFORT, pon, v=20.0)
    n = len(PLAIN.states)
    xp, xc = np.asarray(eq["x0"]), np.asarray(eqc["x0"])
    # 1e-9 of each state's magnitude (floor 1e-6): the Newton tolerance 1e-11 on accelerations
    # over stiffnesses of ~1e5 N/m per kg leaves travels at 1e-12 m; 1e-9 is a safe margin
    np.testing.assert_allclose(xc[:n], xp, rtol=1e-9, atol=1e-9)
    st = COMFORT.states.unpack(xc)
    np.testing.assert_array_equal(np.asarray(st.strut), 0.0)
    y = COMFORT.output_fn(0.0, eqc["x0"], eqc["inputs"], pon)
    b = ON.bushing
    th = float(st.euler[1])  # pitch, > 0 nose down
    F_tx = np.asarray(y["F_x"]) * np.cos(th) - np.asarray(y["F_z"]) * np.sin(th)
    expect = F_tx + float(b.m_c) * (float(DATA.g) * np.sin(th) - float(y["a_x"]))
    assert np.max(np.abs(expect)) > 20.0  # rolling resistance and the coasting deceleration
    # 1e-6 relative: the corner's acceleration equals the CG's at rest up to the products of
    # the tiny equilibrium rates; round-off of the 1.5 MN/m bushing force below 1e-6 N
    np.testing.assert_allclose(b.k_x * np.asarray(st.bushing_x), expect, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(np.asarray(y["F_bushing"]), expect, rtol=1e-6, atol=1e-6)


def _stiffened(k: float, *, bushings: bool) -> vc.VehicleComfort:
    """Friction off; either the bushings on with stiffness ``k`` times the mid-size value (and
    damping ``sqrt(k)`` times: the same damping ratio) and a rigid top mount, or the bushings
    off and the top mount on, ``k`` times stiffer (its damping kept)."""
    c = vc.midsize_comfort(friction=False, bushings=bushings, top_mount=not bushings)
    if bushings:
        b = c.bushing
        return c.replace(bushing=b.replace(k_x=k * b.k_x, d_x=np.sqrt(k) * b.d_x))
    return c.replace(k_T=k * c.k_T)


@pytest.mark.parametrize("bushings", [True, False], ids=["bushings", "top_mount"])
def test_rigid_limit_converges_to_the_plain_vehicle(runs, bushings):
    """Stiffer comfort bushings (top mounts) give the trajectories of the rigid guidance (the
    plain vehicle) under the drive-torque step and the steering ramp, at first order in the
    compliance: the deviation of the wheel loads and wheel speeds falls like ``1 / k``.
    Smooth inputs (no bump): a bump of 20 ms excites the 29 Hz bushing mode impulsively, whose
    speed amplitude does not fall with ``k``.  Stiffness multipliers as far as RK4 at 1 ms
    stays accurate (the bushing mode at 16 x: 117 Hz, ``w dt = 0.73``; the top mount's
    relaxation ``k_T / (p1 + d_T)`` at 4 x: 1140/s, ``dt / tau = 1.1 < 2.78``)."""
    vp = _vp(0.0)
    src0 = input_table(PLAIN, T_IN, M_drive=DRIVE, delta_sw=STEER)
    src1 = input_table(COMFORT, T_IN, M_drive=DRIVE, delta_sw=STEER)
    a = runs["plain"](vp, veh.static_equilibrium(PLAIN, vp, v=20.0)["x0"], src0)
    ya = _outputs(PLAIN, vp, a, src0)
    ks = (1.0, 4.0, 16.0) if bushings else (1.0, 2.0, 4.0)
    err = []
    for k in ks:
        pc = vc.comfort_params(vp, _stiffened(k, bushings=bushings))
        b = runs["comfort"](pc, veh.static_equilibrium(COMFORT, pc, v=20.0)["x0"], src1)
        assert int(b.fail_step) < 0
        yb = _outputs(COMFORT, pc, b, src1)
        e_Fz = np.max(np.abs(yb["F_z"] - ya["F_z"])) / np.ptp(ya["F_z"])
        e_v = np.max(np.abs(yb["v_wheel"] - ya["v_wheel"])) / np.ptp(ya["v_wheel"])
        err.append(max(e_Fz, e_v))
    err = np.asarray(err)
    ratio = err[1:] / err[:-1]
    assert err[0] > 5e-4  # the compliance acts (1.6e-3 bushings, 2.5e-3 top mounts)
    # first order: the deviation falls with the stiffness ratio (4 or 2); measured 0.239, 0.247
    # (bushings, 1/4) and 0.503, 0.502 (top mounts, 1/2): within a factor 1.25 of 1/q
    q = ks[1] / ks[0]
    assert np.all(ratio < 1.25 / q), ratio
    assert np.all(ratio > 1.0 / (1.25 * q)), ratio


def test_drive_reaction_goes_to_the_powertrain_output():
    """``chassis_reaction = 0``: the output ``M_react`` is the sum of the drive torques about the
    wheels' spin axes projected on chassis ``y`` (straight ahead: the plain sum), for the
    powertrain on its mounts; ``chassis_reaction = 1`` leaves it 0 (the first test)."""
    vp = _vp(0.0)
    pc = vc.comfort_params(vp, vc.midsize_comfort(chassis_reaction=0.0))
    M_d = np.array([300.0, 260.0, 0.0, 0.0])
    eq = veh.static_equilibrium(COMFORT, pc, v=20.0, inputs={"M_drive": M_d})
    y = COMFORT.output_fn(0.0, eq["x0"], eq["inputs"], pc)
    # 1e-5: the spin axes tilt with the static camber and toe of the travel (~1e-3 rad)
    np.testing.assert_allclose(float(y["M_react"]), np.sum(M_d), rtol=1e-5)
