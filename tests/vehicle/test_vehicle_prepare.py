"""The vehicle's derived parameters (``vehicle_block().prepare``, :mod:`vehdyn.core.prepare`).

The spring preloads from the statics (a ``jax.jacfwd`` of the kinematics), the design wheel
positions and the design geometry are computed once per run by the simulators: the prepared
right-hand side must equal the plain one, gradients must flow through the preparation, and
neither the step loop nor the right-hand side may compute the preloads again.
"""

from __future__ import annotations

import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from vehdyn.core.prepare import Prepared, prepare_params
from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh
from vehdyn.models.vehicle import dynamics

M = veh.MODEL
P = veh.vehicle_params("lfdm_sedan")


def _state():
    """A moving, slightly rolled and compressed state (not an equilibrium: all terms act)."""
    d = P.vehicle
    r0 = float(d.front.tire.r0)
    st = {s.name: np.zeros(s.shape) for s in M.states.signals}
    st["r_cg"] = np.array([0.0, 0.0, float(d.chassis.h_cg) - 0.01])
    st["euler"] = np.array([0.01, -0.005, 0.1])
    st["v_b"] = np.array([20.0, 0.3, 0.0])
    st["w_b"] = np.array([0.02, 0.01, 0.1])
    st["susp_travel"] = np.array([0.01, -0.005, 0.004, 0.0])
    st["susp_rate"] = np.array([0.05, -0.02, 0.0, 0.01])
    st["wheel_spin"] = np.full(4, 20.0 / r0) * np.array([1.0, 1.01, 0.99, 1.0])
    st["tire_defl"] = np.full((4, 2), 1e-3)
    st["rack"] = np.array(0.002)
    return M.states.pack(st)


X = _state()
U = M.inputs.pack({"delta_sw": 0.02, "M_drive": np.full(4, 30.0), "M_brake": np.zeros(4),
                   "wind": np.array([0.0, 2.0])})  # fmt: skip


@pytest.fixture(scope="module")
def both():
    rhs = jax.jit(lambda x, u, p: M.rhs(0.0, x, u, p))
    out = jax.jit(lambda x, u, p: M.evaluate_outputs(0.0, x, u, p))
    pp = jax.jit(lambda p: prepare_params(M, p))(P)
    return rhs, out, pp


@pytest.mark.slow  # four compilations of the vehicle RHS/outputs (~47 s wall at load 9)
def test_prepared_rhs_and_outputs_equal_the_plain_ones(both):
    rhs, out, pp = both
    assert isinstance(pp, Prepared)
    dx_p, dx = np.asarray(rhs(X, U, pp)), np.asarray(rhs(X, U, P))
    # the same formulas on the same derived numbers; only XLA's fusion choices differ between
    # the two compiled functions (~1 ulp per operation, ~1e-13 of the largest derivative)
    np.testing.assert_allclose(dx_p, dx, rtol=1e-12, atol=1e-12 * np.max(np.abs(dx)))
    y_p, y = np.asarray(out(X, U, pp)), np.asarray(out(X, U, P))
    np.testing.assert_allclose(y_p, y, rtol=1e-12, atol=1e-9)  # outputs up to ~1e4 (forces)


# spring rate (reaches the spring force; the preload depends on masses and geometry only),
# chassis mass (preload and inertia), tire stiffness (design positions through the static
# deflection; the preset's tire is linear, cz_2N = cz_N, so both move together), unsprung mass
# (preload and inertia)
GRAD_FIELDS = (
    ("front.spring.F_R",),
    ("chassis.m",),
    ("front.tire.cz_N", "front.tire.cz_2N"),
    ("rear.m_u",),
)


def _tangent(fields):
    """A tangent of the parameters: 1 at each ``vehicle.<field>``, 0 elsewhere."""
    keys = {"".join(f".{k}" for k in ("vehicle", *f.split("."))) for f in fields}

    def leaf(path, v):
        return jnp.ones_like(v) if jax.tree_util.keystr(path) in keys else jnp.zeros_like(v)

    t = jax.tree_util.tree_map_with_path(leaf, P)
    # every field found
    assert sum(float(jnp.sum(x)) for x in jax.tree_util.tree_leaves(t)) == len(fields)
    return t


def _shifted(fields, h):
    """``P`` with each ``vehicle.<field>`` moved by ``h`` (relative)."""
    vals = {f: float(functools.reduce(getattr, f.split("."), P.vehicle)) for f in fields}
    return P.replace(**{"vehicle." + f: v * (1.0 + h) for f, v in vals.items()}), vals


@pytest.mark.slow  # forward-mode compilation of the vehicle RHS (~35 s CPU, 75 s wall at load 9)
def test_gradient_through_the_preparation_matches_finite_differences(both):
    rhs, _, _ = both
    prep = jax.jit(lambda p: prepare_params(M, p))
    w = jnp.asarray(np.random.default_rng(0).normal(size=len(M.states)))

    def cost(p):
        return jnp.sum(w * M.rhs(0.0, X, U, prepare_params(M, p)))

    tangents = jax.tree_util.tree_map(lambda *ts: jnp.stack(ts), *map(_tangent, GRAD_FIELDS))
    jvps = jax.jit(jax.vmap(lambda t: jax.jvp(cost, (P,), (t,))[1]))(tangents)

    def fd_cost(p):  # the compiled prepared RHS of the fixture: no further compilation
        return float(jnp.sum(w * rhs(X, U, prep(p))))

    for fields, g in zip(GRAD_FIELDS, np.asarray(jvps), strict=True):
        h = 1e-5
        p_up, vals = _shifted(fields, h)
        p_dn, _ = _shifted(fields, -h)
        v = next(iter(vals.values()))  # the moved fields share one value (cz_2N = cz_N)
        fd = (fd_cost(p_up) - fd_cost(p_dn)) / (2 * h * v)
        assert np.isfinite(g), fields
        assert g != 0.0, fields
        # central difference at h = 1e-5 of the value: truncation ~1e-10, round-off
        # ~1e-16 |cost| / h ~ 1e-9 relative to the derivative
        np.testing.assert_allclose(g, fd, rtol=1e-6, err_msg=str(fields))


@pytest.mark.slow  # traces the vehicle simulator three times (~23 s wall at load 9)
def test_preloads_are_computed_once_per_run(monkeypatch):
    calls = []
    orig = dynamics.static_spring_forces

    def counting(d):
        calls.append(1)
        return orig(d)

    monkeypatch.setattr(dynamics, "static_spring_forces", counting)
    pp = prepare_params(M, P)
    assert len(calls) == 1
    jax.make_jaxpr(lambda x, u, p: M.rhs(0.0, x, u, p))(X, U, pp)
    assert len(calls) == 1  # the prepared right-hand side does not compute them
    jax.make_jaxpr(lambda x, u, p: M.rhs(0.0, x, u, p))(X, U, P)
    assert len(calls) == 2  # the plain one does (other callers keep working)
    calls.clear()
    run = make_simulator(M, t_end=0.01, dt=1e-3, save_every=5)
    src = veh.input_table(M, [0.0, 1.0])
    jax.make_jaxpr(run)(P, X, src)  # trace the whole simulator: loop, outputs, everything
    assert len(calls) == 1
