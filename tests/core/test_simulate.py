"""simulate / simulate_batch: grids, inputs, batches, gradients, divergence, reference path."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from tests.core.models import BLOW_UP, OSCILLATOR, BlowUpParams, OscParams
from vehdyn import (
    SimulationError,
    StepInput,
    TableInput,
    simulate,
    simulate_batch,
    stack_params,
    vary,
)

P = OscParams(m=1.0, c=100.0, d=2.0)
X0 = {"z": 0.01, "v": 0.0}
KW = {"t_end": 1.0, "dt": 1e-3}


def test_names_shapes_and_decimation() -> None:
    res = simulate(OSCILLATOR, P, X0, {"F": 0.0}, save_every=10, **KW)
    assert res.x.shape == (101, 2)
    assert res.u.shape == (101, 1)
    assert res.y.shape == (101, 2)
    np.testing.assert_allclose(res.t, np.linspace(0, 1, 101), atol=1e-15)
    assert res.units["v"] == "m/s"
    assert res["z"].shape == (101,)
    full = simulate(OSCILLATOR, P, X0, {"F": 0.0}, **KW)
    np.testing.assert_array_equal(full.x[::10], res.x)  # decimation does not change the result


def test_energy_output_matches_states() -> None:
    res = simulate(OSCILLATOR, P.replace(d=0.0), X0, {"F": 0.0}, **KW)
    e = np.asarray(res["E"])
    # RK4 at omega*dt = 0.01 dissipates ~ (omega dt)^6/144 per step: relative drift < 1e-10
    assert np.max(np.abs(e / e[0] - 1.0)) < 1e-10


def test_reference_path_agrees_with_rk4() -> None:
    rk4 = simulate(OSCILLATOR, P, X0, {"F": 1.0}, save_every=10, **KW)
    ref = simulate(OSCILLATOR, P, X0, {"F": 1.0}, save_every=10, method="reference", **KW)
    rad = simulate(OSCILLATOR, P, X0, {"F": 1.0}, save_every=10, method="reference_radau", **KW)
    # RK4 global error ~ (omega dt)^4 * amplitude ~ 1e-8 * 0.01; the reference is at rtol 1e-10
    np.testing.assert_allclose(rk4.x, ref.x, atol=1e-9)
    np.testing.assert_allclose(rad.x, ref.x, atol=1e-8)


def test_input_forms_agree() -> None:
    step = StepInput(0.3, 0.0, 5.0)
    forms = [
        {"F": step},
        {"F": lambda t: jnp.where(t >= 0.3, 5.0, 0.0)},
        lambda t: jnp.array([jnp.where(t >= 0.3, 5.0, 0.0)]),
    ]
    results = [simulate(OSCILLATOR, P, X0, f, save_every=100, **KW).x for f in forms]
    for r in results[1:]:
        np.testing.assert_allclose(r, results[0], atol=1e-15)
    table = {"F": TableInput(np.array([0.0, 1.0]), np.array([0.0, 2.0]))}
    res = simulate(OSCILLATOR, P, X0, table, save_every=100, **KW)
    np.testing.assert_allclose(res["F"], np.linspace(0, 2, 11), atol=1e-14)
    tup = simulate(OSCILLATOR, P, X0, {"F": ([0.0, 1.0], [0.0, 2.0])}, save_every=100, **KW)
    np.testing.assert_array_equal(tup.x, res.x)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"t_end": 1.0, "dt": 0.3}, "not a whole number of steps"),
        ({"t_end": 1.0, "dt": -1e-3}, "dt = -0.001"),
        ({"t_end": 1.0, "dt": 1e-3, "save_every": 7}, "save_every = 7"),
        ({"t_end": 1.0, "dt": 1e-3, "method": "rk45"}, "method = 'rk45'"),
    ],
)
def test_bad_grid_or_method(kwargs: dict, message: str) -> None:
    with pytest.raises(SimulationError, match=message):
        simulate(OSCILLATOR, P, X0, {"F": 0.0}, **kwargs)


def test_bad_x0_inputs_params() -> None:
    with pytest.raises(Exception, match="missing \\['v'\\]"):
        simulate(OSCILLATOR, P, {"z": 0.0}, {"F": 0.0}, **KW)
    with pytest.raises(SimulationError, match="missing \\['F'\\]"):
        simulate(OSCILLATOR, P, X0, {}, **KW)
    with pytest.raises(SimulationError, match="needs inputs F"):
        simulate(OSCILLATOR, P, X0, None, **KW)
    with pytest.raises(SimulationError, match="expected OscParams"):
        simulate(OSCILLATOR, BlowUpParams(k=1.0), X0, {"F": 0.0}, **KW)
    with pytest.raises(SimulationError, match=r"x0\.z = nan: expected a finite number"):
        simulate(OSCILLATOR, P, [np.nan, 0.0], {"F": 0.0}, **KW)


def test_batch_equals_loop_of_single_runs() -> None:
    cs = [50.0, 100.0, 200.0]
    x0s = np.array([[0.01, 0.0], [0.0, 0.1], [0.02, -0.1]])
    steps = StepInput(np.array([0.1, 0.2, 0.3]), np.zeros(3), np.array([1.0, 2.0, 3.0]))
    batch = simulate_batch(
        OSCILLATOR,
        vary(P, c=cs),
        x0s,
        {"F": steps},
        batch_params=True,
        batch_x0=True,
        batch_inputs=True,
        save_every=10,
        **KW,
    )
    assert batch.x.shape == (3, 101, 2)
    for i in range(3):
        single = simulate(
            OSCILLATOR,
            P.replace(c=cs[i]),
            x0s[i],
            {"F": StepInput(float(steps.t_step[i]), 0.0, float(steps.after[i]))},
            save_every=10,
            **KW,
        )
        np.testing.assert_allclose(batch.variant(i).x, single.x, rtol=1e-13, atol=1e-15)
    df = batch.to_pandas()
    assert df.index.names == ["variant", "t"]
    assert len(df) == 3 * 101


def test_batch_argument_errors() -> None:
    with pytest.raises(SimulationError, match="at least one"):
        simulate_batch(OSCILLATOR, P, X0, {"F": 0.0}, **KW)
    with pytest.raises(SimulationError, match="batch sizes differ"):
        simulate_batch(
            OSCILLATOR,
            stack_params([P, P]),
            np.zeros((3, 2)),
            {"F": 0.0},
            batch_params=True,
            batch_x0=True,
            **KW,
        )


def test_grad_matches_finite_differences() -> None:
    def final_z(c: jax.Array) -> jax.Array:
        return simulate(OSCILLATOR, P.replace(c=c), X0, {"F": 1.0}, **KW)["z"][-1]

    g = jax.grad(final_z)(100.0)
    h = 1e-3
    fd = (final_z(100.0 + h) - final_z(100.0 - h)) / (2 * h)
    # central differences: truncation ~ h^2 z''' ~ 1e-9, round-off ~ eps/h ~ 1e-13
    np.testing.assert_allclose(g, fd, rtol=1e-6)
    g_x0 = jax.grad(
        lambda z0: simulate(OSCILLATOR, P, jnp.array([z0, 0.0]), {"F": 0.0}, **KW)["z"][-1]
    )(0.01)
    exact = float(simulate(OSCILLATOR, P, [1.0, 0.0], {"F": 0.0}, **KW)["z"][-1])  # linear in z0
    np.testing.assert_allclose(g_x0, exact, rtol=1e-12)


def test_non_finite_states_are_reported_by_name_and_time() -> None:
    # wild' = k wild^2 with wild(0) = 1 blows up at t = 1/k = 0.5 s
    p = BlowUpParams(k=2.0)
    res = simulate(BLOW_UP, p, {"calm": 1.0, "wild": 1.0}, None, t_end=1.0, dt=1e-3)
    assert not res.success
    (msg,) = res.failure_messages()
    assert "non-finite states wild " in msg
    assert "calm" not in msg
    t_fail = float(msg.split("t = ")[1].split(" s")[0])
    assert 0.49 < t_fail < 0.52
    assert np.all(np.isfinite(res.x))  # frozen at the last finite state
    with pytest.raises(SimulationError, match="non-finite states wild"):
        simulate(BLOW_UP, p, {"calm": 1.0, "wild": 1.0}, None, t_end=1.0, dt=1e-3, strict=True)
    batch = simulate_batch(
        BLOW_UP, vary(p, k=[0.1, 2.0]), [1.0, 1.0], None, t_end=1.0, dt=1e-3, batch_params=True
    )
    np.testing.assert_array_equal(batch.success, [True, False])
    assert batch.failure_messages()[0].startswith("variant 1:")


def test_failure_refined_to_the_exact_step_with_decimation() -> None:
    # the check runs once per saved block; simulate() re-steps the failing block to find the
    # exact step, so decimated and undecimated runs report the same step and states
    p = BlowUpParams(k=2.0)
    x0 = {"calm": 1.0, "wild": 1.0}
    exact = simulate(BLOW_UP, p, x0, None, t_end=1.0, dt=1e-3)
    for se in (10, 50):
        dec = simulate(BLOW_UP, p, x0, None, t_end=1.0, dt=1e-3, save_every=se)
        assert int(dec.fail_step) == int(exact.fail_step)
        np.testing.assert_array_equal(dec.fail_mask, exact.fail_mask)
        assert np.all(np.isfinite(dec.x))
    batch = simulate_batch(
        BLOW_UP,
        vary(p, k=[2.0, 0.1, 4.0]),
        [1.0, 1.0],
        None,
        t_end=1.0,
        dt=1e-3,
        save_every=25,
        batch_params=True,
    )
    single4 = simulate(BLOW_UP, p.replace(k=4.0), x0, None, t_end=1.0, dt=1e-3)
    np.testing.assert_array_equal(
        batch.fail_step, [int(exact.fail_step), -1, int(single4.fail_step)]
    )


def test_jit_of_user_cost_over_simulate() -> None:
    @jax.jit
    def cost(c: jax.Array) -> jax.Array:
        res = simulate(OSCILLATOR, P.replace(c=c), X0, {"F": 0.0}, save_every=100, **KW)
        return jnp.sum(res["z"] ** 2)

    assert np.isfinite(float(cost(100.0)))


@pytest.mark.parametrize(
    "x0",
    [
        {"z": 0.01, "v": float("nan")},
        [0.01, float("inf")],
        np.array([0.01, float("nan")]),
        jnp.array([0.01, float("nan")]),
    ],
    ids=["mapping", "list", "numpy", "jax"],
)
def test_non_finite_x0_is_a_one_line_error_naming_the_state(x0) -> None:
    """Not a divergence reported at t = dt: refused before the run, naming the state."""
    with pytest.raises(
        SimulationError, match=r"^model 'oscillator': x0\.v = (nan|inf): expected a finite number$"
    ):
        simulate(OSCILLATOR, P, x0, {"F": 0.0}, **KW)
    with pytest.raises(SimulationError, match=r"x0\.v = (nan|inf)"):
        simulate(OSCILLATOR, P, x0, {"F": 0.0}, method="reference", **KW)
    bx0 = np.array([[0.01, 0.0], [0.01, 0.0], [float("nan"), 0.0]])
    with pytest.raises(SimulationError, match=r"x0\.z = nan \(variant \(2,\)\)"):
        simulate_batch(OSCILLATOR, P, bx0, {"F": 0.0}, batch_x0=True, **KW)
