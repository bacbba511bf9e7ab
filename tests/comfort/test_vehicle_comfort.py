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


pytestmark = pytest.mark.slow  # two compiled 3-D vehicles: ~2 min (4 min on a loaded machine)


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
    negative (the elements never add energy)."""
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
