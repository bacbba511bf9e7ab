"""The partial-velocity assembler against closed-form rigid-body systems."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.core.errors import ParameterError, SimulationError
from vehdyn.core.multibody import (
    assemble,
    body,
    body_from_velocities,
    check_mass_matrix,
    check_system,
    generalized_accelerations,
    kinetic_energy,
    solve_spd,
)

G = 9.81

# ---------------------------------------------------------------- physical pendulum (autodiff)
M_P, L_P, TH_P = 2.0, 0.7, 0.05  # kg, m (pivot - centre of mass), kg m^2 about the centre


def pendulum_body(q, z):
    # centre of mass at l (sin th, 0, -cos th); the body turns about -y as th grows
    def vel(q, z, t):
        return L_P * z[0] * jnp.array([jnp.cos(q[0]), 0.0, jnp.sin(q[0])])

    def omega(q, z, t):
        return jnp.array([0.0, -z[0], 0.0])

    return body_from_velocities(
        "pendulum",
        mass=M_P,
        inertia=jnp.diag(jnp.array([TH_P, TH_P, TH_P])),
        velocity=vel,
        angular_velocity=omega,
        q=q,
        z=z,
        force=(0.0, 0.0, -M_P * G),
    )


@pytest.mark.parametrize(("th", "om"), [(0.3, 0.0), (1.2, 2.5), (-2.0, -4.0)])
def test_pendulum_closed_form(th, om):
    M, Q, a_rem = _pendulum(jnp.array([th]), jnp.array([om]))
    # (Theta_S + m l^2) th'' = -m g l sin th; centripetal remainder is orthogonal to J
    np.testing.assert_allclose(M[0, 0], TH_P + M_P * L_P**2, rtol=1e-14)
    np.testing.assert_allclose(Q[0], -M_P * G * L_P * np.sin(th), rtol=1e-12, atol=1e-13)
    # the remainder is the centripetal acceleration l om^2 towards the pivot
    np.testing.assert_allclose(
        a_rem, L_P * om**2 * np.array([-np.sin(th), 0.0, np.cos(th)]), atol=1e-12
    )


@jax.jit
def _pendulum(q, z):
    b = pendulum_body(q, z)
    M, Q = assemble([b])
    return M, Q, b.a_rem


# ---------------------------------------------------------------- double pendulum (Coriolis)
M1, M2, L1, L2 = 1.0, 0.6, 0.8, 0.5


def double_pendulum(q, z):
    """Two point masses, absolute angles from the downward vertical."""

    def v1(q, z, t):
        return L1 * z[0] * jnp.array([jnp.cos(q[0]), 0.0, jnp.sin(q[0])])

    def v2(q, z, t):
        return v1(q, z, t) + L2 * z[1] * jnp.array([jnp.cos(q[1]), 0.0, jnp.sin(q[1])])

    def no_rotation(q, z, t):
        return jnp.zeros(3) * z[0]

    kw = {"inertia": jnp.zeros(3), "angular_velocity": no_rotation, "q": q, "z": z}
    return [
        body_from_velocities("m1", mass=M1, velocity=v1, force=(0, 0, -M1 * G), **kw),
        body_from_velocities("m2", mass=M2, velocity=v2, force=(0, 0, -M2 * G), **kw),
    ]


@given(
    st.floats(-3.0, 3.0),
    st.floats(-3.0, 3.0),
    st.floats(-5.0, 5.0),
    st.floats(-5.0, 5.0),
)
@settings(max_examples=25, deadline=None)
def test_double_pendulum_lagrange(t1, t2, w1, w2):
    M, Q = _dp_assemble(jnp.array([t1, t2]), jnp.array([w1, w2]))
    c, s = np.cos(t1 - t2), np.sin(t1 - t2)
    # Lagrange's equations of the double pendulum (textbook form)
    M_ref = np.array([[(M1 + M2) * L1**2, M2 * L1 * L2 * c], [M2 * L1 * L2 * c, M2 * L2**2]])
    Q_ref = np.array(
        [
            -M2 * L1 * L2 * w2**2 * s - (M1 + M2) * G * L1 * np.sin(t1),
            M2 * L1 * L2 * w1**2 * s - M2 * G * L2 * np.sin(t2),
        ]
    )
    np.testing.assert_allclose(M, M_ref, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(Q, Q_ref, rtol=1e-11, atol=1e-11)


@jax.jit
def _dp_assemble(q, z):
    return assemble(double_pendulum(q, z))


def _energy_dp(q, z):
    T = kinetic_energy(double_pendulum(q, z), z)
    V = -(M1 + M2) * G * L1 * jnp.cos(q[0]) - M2 * G * L2 * jnp.cos(q[1])
    return T + V


def test_double_pendulum_conserves_energy():
    """RK4 on M z' = Q: a wrong Coriolis term would pump energy in or out at O(1)."""

    def f(y):
        q, z = y[:2], y[2:]
        return jnp.concatenate([z, generalized_accelerations(double_pendulum(q, z))])

    @jax.jit
    def run(y0):
        def step(y, _):
            h = 1e-3
            k1 = f(y)
            k2 = f(y + 0.5 * h * k1)
            k3 = f(y + 0.5 * h * k2)
            k4 = f(y + h * k3)
            return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), None

        return jax.lax.scan(step, y0, None, length=3000)[0]

    y0 = jnp.array([2.0, -1.0, 0.0, 3.0])
    y1 = run(y0)
    e0, e1 = _energy_dp(y0[:2], y0[2:]), _energy_dp(y1[:2], y1[2:])
    # chaotic but smooth: RK4 at 1 ms keeps the energy to ~1e-9 relative over 3 s
    assert abs(float(e1 - e0)) < 1e-7 * abs(float(e0))
    assert abs(float(y1[0] - y0[0])) > 0.1  # it did move


# ---------------------------------------------------------------- free rigid body (gyroscopic)
THETA = np.array([1.0, 2.0, 3.5])


def free_body(w):
    # generalised speeds = body-frame angular velocity components
    return body(
        "top",
        mass=1.0,
        inertia=THETA,
        J_v=np.eye(3),
        J_w=np.eye(3),
        omega=w,
    )


def test_free_body_gives_euler_equations():
    w = np.array([0.3, -1.1, 2.0])
    M, Q = assemble([free_body(w)])
    np.testing.assert_allclose(M, np.eye(3) + np.diag(THETA))  # m J_v^T J_v + Theta
    euler = -np.cross(w, THETA * w)
    np.testing.assert_allclose(Q, euler, rtol=1e-14)


def test_free_body_conserves_energy_and_momentum():
    def f(w):
        b = body("top", mass=1.0, inertia=THETA, J_v=np.zeros((3, 3)), J_w=np.eye(3), omega=w)
        return generalized_accelerations([b])

    @jax.jit
    def run(w0):
        def step(w, _):
            h = 1e-3
            k1 = f(w)
            k2 = f(w + 0.5 * h * k1)
            k3 = f(w + 0.5 * h * k2)
            k4 = f(w + h * k3)
            return w + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), None

        return jax.lax.scan(step, w0, None, length=5000)[0]

    w0 = jnp.array([0.05, 2.0, 0.05])  # near the unstable intermediate axis: it tumbles
    w1 = np.asarray(run(w0))
    E = lambda w: 0.5 * np.sum(THETA * w**2)  # noqa: E731
    L = lambda w: np.linalg.norm(THETA * w)  # noqa: E731
    np.testing.assert_allclose(E(w1), E(np.asarray(w0)), rtol=1e-9)
    np.testing.assert_allclose(L(w1), L(np.asarray(w0)), rtol=1e-9)
    assert w1[1] < 0  # the intermediate axis flipped (the gyroscopic term is active)


# ---------------------------------------------------------------- rolling disc on a slope
@pytest.mark.parametrize("alpha", [0.1, 0.5])
def test_rolling_disc_on_slope(alpha):
    m, r, th = 3.0, 0.25, 0.5 * 3.0 * 0.25**2  # solid disc
    # one generalised speed z = phi_dot; the centre moves r phi_dot down the slope
    e = np.array([np.cos(alpha), 0.0, -np.sin(alpha)])
    b = body(
        "disc",
        mass=m,
        inertia=np.array([th / 2, th, th / 2]),
        J_v=(r * e)[:, None],
        J_w=np.array([[0.0], [1.0], [0.0]]),
        force=(0.0, 0.0, -m * G),
    )
    acc = float(generalized_accelerations([b])[0]) * r
    np.testing.assert_allclose(acc, G * np.sin(alpha) / (1 + th / (m * r**2)), rtol=1e-13)
    np.testing.assert_allclose(acc, 2 / 3 * G * np.sin(alpha), rtol=1e-13)  # solid disc


# ---------------------------------------------------------------- properties of M and solve
@given(st.integers(1, 6), st.integers(0, 10_000))
@settings(max_examples=12, deadline=None)
def test_random_systems_spd_and_solve(n, seed):
    rng = np.random.default_rng(seed)
    bodies = []
    for k in range(n + 1):
        A = rng.normal(size=(3, 3))
        bodies.append(
            body(
                f"b{k}",
                mass=rng.uniform(0.5, 5.0),
                inertia=A @ A.T + 0.1 * np.eye(3),
                J_v=rng.normal(size=(3, n)),
                J_w=rng.normal(size=(3, n)),
                force=rng.normal(size=3),
                torque=rng.normal(size=3),
            )
        )
    M, Q = assemble(bodies)
    M = np.asarray(M)
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.linalg.eigvalsh(M)[0] > 0
    np.testing.assert_allclose(solve_spd(jnp.asarray(M), Q), np.linalg.solve(M, Q), rtol=1e-8)
    z = rng.normal(size=n)
    np.testing.assert_allclose(kinetic_energy(bodies, z), 0.5 * z @ M @ z, rtol=1e-12)
    # virtual power: Q.z equals the power of the applied loads
    power = sum(b.force @ (b.J_v @ z) + b.torque @ (b.J_w @ z) for b in bodies)
    np.testing.assert_allclose(Q @ z, power, rtol=1e-10, atol=1e-12)


def test_solve_spd_differentiable():
    A = jnp.array([[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]])
    b = jnp.array([1.0, -2.0, 0.5])
    g = jax.grad(lambda s: jnp.sum(solve_spd(A * s, b)))(1.0)
    # d/ds (sA)^-1 b = -A^-1 b / s^2
    np.testing.assert_allclose(g, -np.sum(np.linalg.solve(np.asarray(A), np.asarray(b))))


# ---------------------------------------------------------------- bad input
def test_wrong_shape_names_body():
    with pytest.raises(SimulationError, match=r"body 'wheel'.*J_v has shape \(2, 7\)"):
        body("wheel", mass=1.0, inertia=np.ones(3), J_v=np.zeros((2, 7)), J_w=np.zeros((2, 7)))
    with pytest.raises(SimulationError, match=r"body 'hub'.*J_w has shape \(3, 6\)"):
        body("hub", mass=1.0, inertia=np.ones(3), J_v=np.zeros((3, 7)), J_w=np.zeros((3, 6)))
    a = body("a", mass=1.0, inertia=np.ones(3), J_v=np.zeros((3, 2)), J_w=np.zeros((3, 2)))
    b = body("b", mass=1.0, inertia=np.ones(3), J_v=np.zeros((3, 3)), J_w=np.zeros((3, 3)))
    with pytest.raises(SimulationError, match=r"body 'b'.*3 columns, expected 2"):
        assemble([a, b])
    with pytest.raises(SimulationError, match=r"body 'a'.*inertia has shape \(2, 2\)"):
        body("a", mass=1.0, inertia=np.eye(2), J_v=np.zeros((3, 2)), J_w=np.zeros((3, 2)))


def test_negative_inertia_names_body():
    b = body("chassis", mass=1.0, inertia=np.array([1.0, -2.0, 1.0]), J_v=np.eye(3), J_w=np.eye(3))
    with pytest.raises(ParameterError, match=r"body 'chassis'.*negative principal moment"):
        check_system([b])
    b = body("hub", mass=-1.0, inertia=np.ones(3), J_v=np.eye(3), J_w=np.eye(3))
    with pytest.raises(ParameterError, match=r"body 'hub': mass = -1 \[kg\]"):
        check_system([b])


def test_singular_mass_matrix_names_speed():
    # the second speed moves nothing
    b = body(
        "block",
        mass=1.0,
        inertia=np.ones(3),
        J_v=np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 0.0]]),
        J_w=np.zeros((3, 2)),
    )
    with pytest.raises(SimulationError, match=r"singular.*'phi_R1'"):
        check_system([b], ["x_A", "phi_R1"])
    with pytest.raises(SimulationError, match="not symmetric"):
        check_mass_matrix(np.array([[1.0, 0.5], [0.0, 1.0]]))
