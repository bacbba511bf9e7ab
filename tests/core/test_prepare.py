"""Derived parameters (``Model.prepare``, :mod:`vehdyn.core.prepare`).

A damped oscillator whose natural frequency and damping ratio are "derived" from (m, c, d):
the prepared and the plain right-hand side must give the same trajectories and gradients, the
derived work must sit outside the step loop, and a composition must prepare its blocks.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np

import vehdyn
from vehdyn.core.block import Block, compose
from vehdyn.core.model import Model
from vehdyn.core.params import param, parameters
from vehdyn.core.prepare import Prepared, derived, prepare_params
from vehdyn.core.signals import SignalLayout


@parameters
class OscP:
    m: float = param("kg", "mass", gt=0)
    c: float = param("N/m", "spring rate", gt=0)
    d: float = param("N s/m", "damping", ge=0)


def _derive(p):
    # cosh(0) = 1: an otherwise unused primitive that marks the derived work in the jaxpr
    w2 = p.c / p.m * jnp.cosh(0.0 * p.c)
    return {"w2": w2, "two_zeta_w": p.d / p.m}


def _rhs(t, x, u, p):
    dv = derived(p, _derive)
    return jnp.stack([x[1], u[0] / p.m - dv["w2"] * x[0] - dv["two_zeta_w"] * x[1]])


STATES = SignalLayout.of("OscPrepState", ("z", "m", "position"), ("v", "m/s", "velocity"))
INPUTS = SignalLayout.of("OscPrepInput", ("F", "N", "force"))
OUTS = SignalLayout.of("OscPrepOut", ("w2_out", "1/s^2", "derived w^2"))


def _out(t, x, u, p):
    return {"w2_out": derived(p, _derive)["w2"]}


PREP = Model(
    "osc_prepared", STATES, INPUTS, OUTS, OscP, _rhs, _out,
    prepare=lambda p: Prepared(p, _derive(p)),
)  # fmt: skip
PLAIN = dataclasses.replace(PREP, name="osc_plain", prepare=None)
P = OscP(m=2.0, c=50.0, d=0.8)
X0 = {"z": 0.01, "v": 0.0}


def test_prepared_attributes_forward_to_the_params():
    pp = PREP.prepare(P)
    assert pp.m == 2.0
    assert pp.params is P
    assert prepare_params(PREP, pp) is pp  # never prepared twice
    assert prepare_params(PLAIN, P) is P
    leaves, tree = jax.tree_util.tree_flatten(pp)
    back = jax.tree_util.tree_unflatten(tree, leaves)
    assert isinstance(back, Prepared)
    assert float(back.values["w2"]) == 25.0


def test_simulate_and_batch_equal_to_the_plain_model():
    kw = {"t_end": 0.5, "dt": 1e-3, "save_every": 10}
    a = vehdyn.simulate(PREP, P, X0, {"F": 1.0}, **kw)
    b = vehdyn.simulate(PLAIN, P, X0, {"F": 1.0}, **kw)
    # the same operations on the same numbers: equal to the last bit
    np.testing.assert_array_equal(a.x, b.x)
    assert np.allclose(a["w2_out"], 25.0, rtol=1e-15)
    pb = vehdyn.stack_params([P, P.replace(c=80.0)])
    bb = vehdyn.simulate_batch(PREP, pb, X0, {"F": 1.0}, batch_params=True, **kw)
    np.testing.assert_array_equal(bb.x[0], a.x)
    assert np.allclose(bb["w2_out"][1], 40.0, rtol=1e-15)
    ref = vehdyn.simulate(PREP, P, X0, {"F": 1.0}, t_end=0.5, dt=1e-3, save_every=10,
                          method="reference")  # fmt: skip
    np.testing.assert_allclose(ref.x, a.x, atol=1e-9)  # RK4 at 1 ms vs DOP853: ~1e-12


def test_gradient_flows_through_prepare():
    run_p = vehdyn.make_simulator(PREP, t_end=0.3, dt=1e-3)
    run_q = vehdyn.make_simulator(PLAIN, t_end=0.3, dt=1e-3)
    x0 = jnp.array([0.01, 0.0])
    src = vehdyn.core.inputs.as_input_source(INPUTS, {"F": 1.0})

    def cost(run):
        return lambda c: jnp.sum(run(P.replace(c=c), x0, src).x[:, 0] ** 2)

    g_p = jax.grad(cost(run_p))(50.0)
    g_q = jax.grad(cost(run_q))(50.0)
    h = 1e-4
    fd = (cost(run_p)(50.0 + h) - cost(run_p)(50.0 - h)) / (2 * h)
    assert g_p != 0.0
    np.testing.assert_allclose(g_p, g_q, rtol=1e-13)  # same math, other association at most
    np.testing.assert_allclose(g_p, fd, rtol=1e-6)  # central difference: O(h^2) ~ 1e-8


def _scan_bodies(jaxpr):
    """All jaxprs nested in ``jaxpr`` (scan/while bodies, pjit calls)."""
    for eqn in jaxpr.eqns:
        for v in eqn.params.values():
            for sub in v if isinstance(v, list | tuple) else [v]:
                inner = getattr(sub, "jaxpr", None)
                if inner is not None and hasattr(inner, "eqns"):
                    yield eqn.primitive.name, inner
                    yield from _scan_bodies(inner)


def test_derived_work_is_outside_the_step_loop():
    run = vehdyn.make_simulator(PREP, t_end=0.1, dt=1e-3)
    src = vehdyn.core.inputs.as_input_source(INPUTS, {"F": 1.0})
    jx = jax.make_jaxpr(run)(P, jnp.array([0.01, 0.0]), src).jaxpr

    def has_cosh(j):
        return any(e.primitive.name == "cosh" for e in j.eqns)

    in_loops = [has_cosh(body) for prim, body in _scan_bodies(jx) if prim == "scan"]
    assert in_loops
    assert not any(in_loops)
    outside = has_cosh(jx) or any(has_cosh(b) for prim, b in _scan_bodies(jx) if prim != "scan")
    assert outside


def test_composition_prepares_its_blocks():
    blk = Block("osc", STATES, INPUTS, OUTS, OscP, _rhs, _out, vector_io=True,
                prepare=lambda p: Prepared(p, _derive(p)))  # fmt: skip
    sys_ = compose("test_prepared_pair", blocks={"a": blk, "b": PLAIN})
    assert sys_.prepare is not None
    pc = sys_.params_type(a=P, b=P.replace(c=80.0))
    pp = sys_.prepare(pc)
    assert isinstance(pp.a, Prepared)
    assert float(pp.a.values["w2"]) == 25.0
    assert pp.b is pc.b  # a block without prepare gets its plain parameters
    x0 = np.array([0.01, 0.0, 0.02, 0.0])
    res = vehdyn.simulate(sys_, pc, x0, {"a.F": 1.0, "b.F": 0.0}, t_end=0.2, dt=1e-3)
    solo = vehdyn.simulate(PLAIN, P, X0, {"F": 1.0}, t_end=0.2, dt=1e-3)
    np.testing.assert_allclose(res.x[:, :2], solo.x, rtol=1e-14, atol=1e-18)
