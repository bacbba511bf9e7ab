"""Planar pitch model: partial velocities of tables 3.1/3.2, mass matrix, forces, tire, kinematics."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn import tire
from vehdyn.core.errors import ParameterError, SimulationError
from vehdyn.core.multibody import assemble, body_from_velocities, check_system
from vehdyn.models import pitch_plane as pp


def _kinematic_variant(car, kind):
    if kind == "none":
        return car
    if kind == "grade":  # 20 % uphill, linear kinematics
        return car.replace(
            grade=0.2, kin1=pp.linear_kinematics(0.2, 0.5), kin2=pp.linear_kinematics(-0.3, -0.4)
        )
    if kind == "linear":
        return car.replace(
            kin1=pp.linear_kinematics(0.2, 0.5), kin2=pp.linear_kinematics(-0.3, -0.4)
        )
    z = np.linspace(-0.1, 0.1, 6)
    return car.replace(
        kin1=pp.SuspensionKinematics(z=z, x=0.15 * z + 2.0 * z**2, beta=0.4 * z - 3.0 * z**3),
        kin2=pp.SuspensionKinematics(z=z, x=-0.25 * z + 1.0 * z**2, beta=-0.3 * z + 5.0 * z**2),
    )


def _random_state(rng):
    q = rng.normal(size=7) * np.array([10, 0.02, 0.02, 0.04, 3, 0.04, 3])
    q[1] -= 0.018  # tires loaded
    zs = rng.normal(size=7) * np.array([5, 0.2, 0.2, 0.4, 20, 0.4, 20])
    zs[0] += 20.0
    zs[4] += 66.0
    zs[6] += 66.0
    z_B = rng.normal(size=2) * 2e-3  # brake deflections (c z_B ~ 400 N m: near the limits)
    x_e = rng.normal(size=2) * 3e-3  # tread deflections (c_x x_e ~ 570 N per tire)
    return jnp.asarray(np.concatenate([q, zs, z_B, x_e]))


@jax.jit
def _both(x, u, p):
    q, zs = x[:7], x[7:14]
    f = pp.forces(q, zs, u, p, x[14:16], x[16:18])
    M_asm, Q_asm = assemble(pp.bodies(p, f["kin"], f, zs))
    M_cf = pp.mass_matrix(p, f["kin"])
    Q_cf = pp.generalized_forces(p, f, zs)
    zdot, _ = pp.dynamics(x, u, p)
    zdot_cf, _ = pp.dynamics_closed_form(x, u, p)
    return M_asm, Q_asm, M_cf, Q_cf, zdot, zdot_cf, f


@pytest.mark.parametrize("kind", ["none", "linear", "table", "grade"])
def test_assembler_reproduces_tables(car, kind):
    """General assembler on the bodies of tables 3.1/3.2 == closed-form M (3.45), Q (3.46),
    and the reduced 5x5 solve of the model == M^-1 Q of the full 7x7 system."""
    p = _kinematic_variant(car, kind)
    rng = np.random.default_rng(3)
    u = jnp.array([300.0, -200.0, 800.0, 400.0])
    for _ in range(4):
        x = _random_state(rng)
        M_asm, Q_asm, M_cf, Q_cf, zdot, zdot_cf, _ = _both(x, u, p)
        M_asm = np.asarray(M_asm)
        np.testing.assert_allclose(M_asm, M_cf, rtol=1e-13, atol=1e-10)
        np.testing.assert_allclose(Q_asm, Q_cf, rtol=1e-11, atol=1e-8)
        np.testing.assert_allclose(M_asm, M_asm.T, atol=1e-12)
        assert np.linalg.eigvalsh(M_asm)[0] > 0
        np.testing.assert_allclose(zdot, np.linalg.solve(M_asm, Q_asm), rtol=1e-9, atol=1e-9)
        # the model's assembled path (7 x 7 unrolled Cholesky) == the hand-derived reduced 5 x 5
        # solve: the 1e-10, relative to the largest acceleration (round-off ~1e-13)
        scale = float(np.max(np.abs(zdot_cf)))
        np.testing.assert_allclose(zdot, zdot_cf, rtol=0, atol=1e-10 * scale)


def test_generalized_forces_equal_eqs_3_50_to_3_52(car):
    """Q of the tables, written out in the notes as Eqs. (3.50)-(3.52) (linear kinematics)."""
    p = _kinematic_variant(car, "linear")
    x = _random_state(np.random.default_rng(7))
    u = jnp.array([300.0, -200.0, 800.0, 400.0])
    *_, Q, _, _, f = _both(x, u, p)
    g, m1, m2 = 9.81, 80.0, 80.0
    mG = 1200.0 + m1 + m2
    a1, a2, h = 1.2, 1.4, 0.25 + 0.30
    x1, b1, x2, b2 = 0.2, 0.5, -0.3, -0.4
    F = {k: float(v) for k, v in f.items() if k not in ("kin", "dz_B", "dx_e")}
    ref = [
        F["F_x1"] + F["F_x2"],
        F["F_z1"] + F["F_z2"] - mG * g,
        -a1 * F["F_z1"] + a2 * F["F_z2"] - h * (F["F_x1"] + F["F_x2"]) + a1 * m1 * g - a2 * m2 * g,
        F["F_z1"] - F["F_F1"] + x1 * F["F_x1"] - m1 * g + b1 * (F["M_A1"] - 0.3 * F["F_x1"]),
        F["M_A1"] - F["T_B1"] - 0.3 * F["F_x1"],
        F["F_z2"] - F["F_F2"] + x2 * F["F_x2"] - m2 * g + b2 * (F["M_A2"] - 0.3 * F["F_x2"]),
        F["M_A2"] - F["T_B2"] - 0.3 * F["F_x2"],
    ]
    np.testing.assert_allclose(Q, ref, rtol=1e-12, atol=1e-8)
    # on a grade: Eq. (3.7), the gravity of every body along (-m g sin) and normal to the road
    # (-m g cos); the pitch equation is unchanged about the chassis centre of gravity apart
    # from the wheels' along-road weight acting at the wheel centres (lever h_R)
    pg = p.replace(grade=0.2)
    *_, Qg, _, _, fg = _both(x, u, pg)
    sa, ca = 0.2 / np.hypot(1.0, 0.2), 1.0 / np.hypot(1.0, 0.2)
    Fg = {k: float(v) for k, v in fg.items() if k not in ("kin", "dz_B", "dx_e")}
    np.testing.assert_allclose(Qg[0], Fg["F_x1"] + Fg["F_x2"] - mG * g * sa, rtol=1e-12)
    np.testing.assert_allclose(Qg[1], Fg["F_z1"] + Fg["F_z2"] - mG * g * ca, rtol=1e-12)
    beta_ref = (
        -a1 * Fg["F_z1"] + a2 * Fg["F_z2"] - h * (Fg["F_x1"] + Fg["F_x2"])
        + (a1 * m1 - a2 * m2) * g * ca + 0.25 * (m1 + m2) * g * sa
    )  # fmt: skip
    np.testing.assert_allclose(Qg[2], beta_ref, rtol=1e-12, atol=1e-8)


def test_partial_velocities_by_autodiff_equal_tables(car):
    """Differentiating the velocities (3.38)-(3.42) w.r.t. the speeds (3.43) gives tables 3.1/3.2."""
    p = _kinematic_variant(car, "linear")
    x = _random_state(np.random.default_rng(11))
    q, zs = x[:7], x[7:14]
    f = pp.forces(q, zs, jnp.zeros(4), p)
    table = {b.name: b for b in pp.bodies(p, f["kin"], f, zs)}
    hR, a1, a2 = 0.25, 1.2, 1.4
    x1, b1, x2, b2 = 0.2, 0.5, -0.3, -0.4

    def v_wheel(i):
        lever, dx = (-a1, x1) if i == 1 else (a2, x2)
        j = 3 if i == 1 else 5

        def v(q, z, t):  # Eqs. (3.39), (3.40)
            return jnp.stack([z[0] - hR * z[2] + dx * z[j], 0.0 * z[0], z[1] + lever * z[2] + z[j]])

        return v

    def w(i, spin):
        db = b1 if i == 1 else b2
        j, k = (3, 4) if i == 1 else (5, 6)

        def om(q, z, t):  # Eqs. (3.41), (3.42)
            return jnp.stack([0.0 * z[0], z[2] + db * z[j] + (z[k] if spin else 0.0), 0.0 * z[0]])

        return om

    cases = {
        "chassis": (
            lambda q, z, t: jnp.stack([z[0], 0.0 * z[0], z[1]]),
            lambda q, z, t: jnp.stack([0.0 * z[0], z[2], 0.0 * z[0]]),
        ),  # Eq. (3.38)
        "wheel body front": (v_wheel(1), w(1, False)),
        "wheel front": (v_wheel(1), w(1, True)),
        "wheel body rear": (v_wheel(2), w(2, False)),
        "wheel rear": (v_wheel(2), w(2, True)),
    }
    for name, (vel, om) in cases.items():
        b = body_from_velocities(
            name, mass=1.0, inertia=np.ones(3), velocity=vel, angular_velocity=om, q=q, z=zs
        )
        np.testing.assert_allclose(b.J_v, table[name].J_v, atol=1e-15, err_msg=name)
        np.testing.assert_allclose(b.J_w, table[name].J_w, atol=1e-15, err_msg=name)


@given(st.floats(-1.0, 1.0), st.floats(-2.0, 2.0), st.floats(-1.0, 1.0), st.floats(-2.0, 2.0))
@settings(max_examples=15, deadline=None)
def test_mass_matrix_spd_for_any_kinematics(car, x1, b1, x2, b2):
    M = np.asarray(pp.mass_matrix(car, {"dx1": x1, "db1": b1, "dx2": x2, "db2": b2}))
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.linalg.eigvalsh(M)[0] > 0


def test_singular_and_negative_inertia_messages(car):
    with pytest.raises(ParameterError, match=r"PitchPlaneParams.Theta_A = -1 \[kg m\^2\]"):
        car.replace(Theta_A=-1.0)
    x = _random_state(np.random.default_rng(1))
    q, zs = x[:7], x[7:14]
    f = pp.forces(q, zs, jnp.zeros(4), car)
    bs = pp.bodies(car.replace(Theta_R1=1e-30), f["kin"], f, zs)
    # a wheel without spin inertia leaves the wheel rotation without inertia
    with pytest.raises(SimulationError, match=r"singular.*'phid_R1'"):
        check_system(bs, pp.SPEEDS)
    check_system(pp.bodies(car, f["kin"], f, zs), pp.SPEEDS)  # the preset is fine


# ------------------------------------------------------------------ kinematics tables
def test_linear_table_is_exactly_linear():
    kin = pp.linear_kinematics(0.3, -0.7)
    for z in (-0.5, -0.05, 0.0, 0.13, 0.4):
        x, b, dx, db, ddx, ddb = (float(v) for v in kin.evaluate(jnp.asarray(z)))
        assert (x, b, dx, db, ddx, ddb) == pytest.approx((0.3 * z, -0.7 * z, 0.3, -0.7, 0, 0))


def test_tabulated_kinematics_smooth_and_consistent():
    z = np.array([-0.1, -0.04, 0.0, 0.05, 0.1])
    kin = pp.SuspensionKinematics(z=z, x=0.2 * z + 3 * z**2, beta=np.sin(5 * z))
    ev = jax.jit(kin.evaluate)
    # interpolates the nodes
    for zi, xi in zip(z, 0.2 * z + 3 * z**2, strict=True):
        np.testing.assert_allclose(ev(zi)[0], xi, atol=1e-15)
    # slopes are the derivatives of the values (autodiff), and continuous at the nodes
    grad_x = jax.grad(lambda s: ev(s)[0])
    for s in (-0.07, 0.01, 0.08):
        np.testing.assert_allclose(grad_x(s), ev(s)[2], rtol=1e-10)
    for node in z[1:-1]:
        lo, hi = ev(node - 1e-9), ev(node + 1e-9)
        np.testing.assert_allclose(lo[2], hi[2], atol=1e-6)  # C1
    # a quadratic is reproduced to O(h^2) by three-point slopes: slope error < 3 * h * curvature
    np.testing.assert_allclose(ev(0.02)[2], 0.2 + 6 * 0.02, atol=3 * 0.06 * 6)


def test_kinematics_validation():
    with pytest.raises(ParameterError, match=r"SuspensionKinematics.z .*strictly increasing"):
        pp.SuspensionKinematics(z=[0.0, 0.1, 0.05], x=[0, 0, 0], beta=[0, 0, 0])
    with pytest.raises(ParameterError, match=r"SuspensionKinematics.x .*table of 3 values"):
        pp.SuspensionKinematics(z=[0.0, 0.1, 0.2], x=[0, 0], beta=[0, 0, 0])


# ------------------------------------------------------------------ tire
def test_road_friction_is_relative(car):
    """``mu`` of the model is relative to the tire's reference friction (docs/conventions.md):
    its peak force at the nominal load is ``tire.peak_friction(tp, mu) F_z^N = mu FMx_N``."""
    tp = car.tire1
    Fz = float(tp.Fz_N)
    F = jax.jit(lambda s, mu: pp.longitudinal_force(s, Fz, mu, tp))
    for mu in (1.0, 0.5, 0.1):
        s_peak = float(tp.sMx_N) * mu  # TMeasy friction scaling moves the peak slip too
        peak = float(tire.peak_friction(tp, mu)) * Fz
        np.testing.assert_allclose(peak, mu * float(tp.FMx_N), rtol=1e-15)
        np.testing.assert_allclose(F(-s_peak, mu), -peak, rtol=1e-12)
        grid = np.linspace(-1.0, 1.0, 2001)
        assert np.max(np.abs(np.asarray(jax.vmap(F, (0, None))(grid, mu)))) <= peak * (1 + 1e-12)
    # relative_friction inverts peak_friction: the notes' mu = 1 road
    mu1 = float(tire.relative_friction(1.0, tp))
    np.testing.assert_allclose(F(-float(tp.sMx_N) * mu1, mu1), -Fz, rtol=1e-12)


def test_friction_same_as_tire_module(car):
    """One convention: the pitch model's force equals the tire module's combined force (used by
    the tire rig, the straight-line model and the vehicle on a road of the same ``mu``) at pure
    longitudinal slip, to rounding."""
    tp = car.tire1
    s = np.linspace(-1.0, 1.0, 41)
    for mu in (1.0, 0.6, 0.1):
        for Fz in (1500.0, 3800.0, 6000.0):
            ref = tire.combined_forces(s, 0.0 * s, Fz, tp, mu=mu).F_x
            np.testing.assert_allclose(
                pp.longitudinal_force(s, Fz, mu, tp), ref, rtol=1e-12, atol=1e-9
            )
