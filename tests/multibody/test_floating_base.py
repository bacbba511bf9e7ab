"""``assemble_floating_base`` (block-structured assembly) against the general ``assemble``."""

from __future__ import annotations

import dataclasses

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.core.multibody import RigidBody, assemble, assemble_floating_base


def _skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _spd(rng, scale):
    a = rng.normal(size=(3, 3))
    return scale * (a @ a.T + 3.0 * np.eye(3))


@settings(max_examples=6, deadline=None)  # eager assembly: ~5 s per example
@given(st.integers(1, 5), st.integers(0, 5), st.integers(0, 2**31 - 1))
def test_floating_base_equals_general_assembler(k, n, seed):
    rng = np.random.default_rng(seed)
    base = {
        "mass": 900.0 * (1 + rng.random()),
        "inertia": _spd(rng, 300.0),
        "force": rng.normal(size=3) * 1e3,
        "torque": rng.normal(size=3) * 1e2,
        "a_rem": rng.normal(size=3),
        "alpha_rem": rng.normal(size=3),
        "omega": rng.normal(size=3),
    }
    m = 30.0 * (1 + rng.random(k))
    Th = np.stack([_spd(rng, 1.0) for _ in range(k)])
    p = rng.normal(size=(k, 3))
    D = rng.normal(size=(k, 3, n))
    W = rng.normal(size=(k, 3, n))
    F, T = rng.normal(size=(k, 3)) * 1e3, rng.normal(size=(k, 3)) * 1e2
    a, al, om = rng.normal(size=(k, 3)), rng.normal(size=(k, 3)), rng.normal(size=(k, 3))
    eye, z3 = np.eye(3), np.zeros((3, 3))
    bodies = [
        RigidBody(
            name="base", mass=base["mass"], inertia=base["inertia"],
            J_v=np.hstack([eye, z3, np.zeros((3, n))]), J_w=np.hstack([z3, eye, np.zeros((3, n))]),
            force=base["force"], torque=base["torque"], a_rem=base["a_rem"],
            alpha_rem=base["alpha_rem"], omega=base["omega"],
        )
    ] + [
        RigidBody(
            name=f"b{i}", mass=m[i], inertia=Th[i], J_v=np.hstack([eye, -_skew(p[i]), D[i]]),
            J_w=np.hstack([z3, eye, W[i]]), force=F[i], torque=T[i], a_rem=a[i],
            alpha_rem=al[i], omega=om[i],
        )
        for i in range(k)
    ]  # fmt: skip
    M_ref, Q_ref = assemble(bodies)
    M, Q = assemble_floating_base(
        **{f"base_{key}": val for key, val in base.items()},
        mass=m, inertia=Th, position=p, D=D, W=W, force=F, torque=T, a_rem=a,
        alpha_rem=al, omega=om,
    )  # fmt: skip
    # the same sums in another order: round-off only (entries up to ~1e4 kg m^2)
    np.testing.assert_allclose(M, M_ref, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(Q, Q_ref, rtol=1e-12, atol=1e-8)
    np.testing.assert_allclose(M, np.asarray(M).T, atol=1e-9)
    # W = None stands for zero partial angular velocities
    bodies0 = [b if i == 0 else dataclasses.replace(b, J_w=np.hstack([z3, eye, 0 * W[i - 1]]))
               for i, b in enumerate(bodies)]  # fmt: skip
    M0_ref, Q0_ref = assemble(bodies0)
    M0, Q0 = assemble_floating_base(
        **{f"base_{key}": val for key, val in base.items()},
        mass=m, inertia=Th, position=p, D=D, W=None, force=F, torque=T, a_rem=a,
        alpha_rem=al, omega=om,
    )  # fmt: skip
    np.testing.assert_allclose(M0, M0_ref, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(Q0, Q0_ref, rtol=1e-12, atol=1e-8)
