"""Float64 is enabled deliberately; nothing comes out in float32."""

import jax
import jax.numpy as jnp
import numpy as np

from tests.core.models import OSCILLATOR, OscParams
from vehdyn import simulate, simulate_batch, vary


def test_x64_enabled() -> None:
    assert jax.config.jax_enable_x64
    assert jnp.zeros(3).dtype == jnp.float64


def test_simulation_arrays_are_float64() -> None:
    p = OscParams(m=1.0, c=10.0, d=0.1)
    res = simulate(OSCILLATOR, p, {"z": 1.0, "v": 0.0}, {"F": 0.0}, t_end=0.1, dt=0.01)
    for arr in (res.t, res.x, res.u, res.y):
        assert np.asarray(arr).dtype == np.float64
    b = simulate_batch(
        OSCILLATOR,
        vary(p, c=[1.0, 2.0]),
        [1.0, 0.0],
        {"F": 0.0},
        t_end=0.1,
        dt=0.01,
        batch_params=True,
    )
    assert np.asarray(b.x).dtype == np.float64


def test_params_stored_as_float64() -> None:
    p = OscParams(m=1, c=10, d=0)
    assert p.m.dtype == np.float64
