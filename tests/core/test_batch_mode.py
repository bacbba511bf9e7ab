"""``simulate_batch(batch_mode=...)``: variants side by side (``vmap``) or one after the other
(``lax.map``) give the same results; ``"auto"`` picks by backend and state count."""

from __future__ import annotations

import jax
import numpy as np
import pytest

from tests.core.models import BLOW_UP, DECAY, OSCILLATOR, BlowUpParams, DecayParams, OscParams
from vehdyn import SimulationError, StopWhen, simulate, simulate_batch, vary
from vehdyn.core.simulate import MAP_MIN_STATES, batch_mode_for

P = OscParams(m=1.0, c=100.0, d=2.0)
KW = {"t_end": 0.5, "dt": 1e-3, "save_every": 10}


def test_map_and_vmap_equal_the_single_runs() -> None:
    pb = vary(P, c=[50.0, 100.0, 400.0])
    x0 = np.array([[0.01, 0.0], [0.0, 0.1], [-0.02, 0.3]])
    runs = {
        mode: simulate_batch(OSCILLATOR, pb, x0, {"F": 1.0}, batch_params=True, batch_x0=True,
                             batch_mode=mode, **KW)
        for mode in ("vmap", "map")
    }  # fmt: skip
    for i, c in enumerate([50.0, 100.0, 400.0]):
        one = simulate(OSCILLATOR, P.replace(c=c), x0[i], {"F": 1.0}, **KW)
        for mode, res in runs.items():
            # the same RK4 steps on the same numbers; only XLA's choice of fusion differs
            # between the programs (a few ulp after 500 steps)
            np.testing.assert_allclose(res.x[i], one.x, rtol=1e-13, atol=1e-16, err_msg=mode)
            np.testing.assert_allclose(res["E"][i], one["E"], rtol=1e-13, atol=1e-16)
    np.testing.assert_allclose(runs["map"].x, runs["vmap"].x, rtol=1e-13, atol=1e-16)


def test_map_locates_events_and_failures_per_variant_like_vmap() -> None:
    lams = np.array([0.5, 1.0, 2.0, 0.1])
    ev = {
        mode: simulate_batch(DECAY, vary(DecayParams(lam=-1.0), lam=-lams), [1.0], None,
                             t_end=2.0, dt=1e-3, save_every=100, batch_params=True,
                             stop_when=StopWhen("y", below=0.5), batch_mode=mode)
        for mode in ("vmap", "map")
    }  # fmt: skip
    reached = np.log(2) / lams < 2.0
    # events interpolated to 1e-9 in both (closed form t = ln 2 / lam)
    np.testing.assert_allclose(ev["map"].t_event[reached, 0], np.log(2) / lams[reached], atol=1e-9)
    np.testing.assert_array_equal(ev["map"].status, ev["vmap"].status)
    np.testing.assert_array_equal(ev["map"].n_valid, ev["vmap"].n_valid)
    blow = {
        mode: simulate_batch(BLOW_UP, vary(BlowUpParams(k=2.0), k=[2.0, 0.1, 4.0]), [1.0, 1.0],
                             None, t_end=1.0, dt=1e-3, save_every=25, batch_params=True,
                             batch_mode=mode)
        for mode in ("vmap", "map")
    }  # fmt: skip
    assert blow["map"].fail_step[1] == -1
    assert blow["map"].fail_step[0] > 0
    np.testing.assert_array_equal(blow["map"].fail_step, blow["vmap"].fail_step)
    np.testing.assert_array_equal(blow["map"].fail_mask, blow["vmap"].fail_mask)


def test_auto_rule_and_bad_mode() -> None:
    from vehdyn.models import vehicle as veh

    assert OSCILLATOR.n_states < MAP_MIN_STATES <= veh.MODEL.n_states
    # small model side by side; the vehicle one after the other on the CPU only
    assert batch_mode_for(OSCILLATOR) == "vmap"
    assert batch_mode_for(veh.MODEL) == ("map" if jax.default_backend() == "cpu" else "vmap")
    assert batch_mode_for(veh.MODEL, "vmap") == "vmap"
    with pytest.raises(SimulationError, match="batch_mode = 'loop', expected one of") as info:
        simulate_batch(OSCILLATOR, vary(P, c=[1.0, 2.0]), [0.0, 0.0], {"F": 0.0},
                       batch_params=True, batch_mode="loop", **KW)  # fmt: skip
    assert "\n" not in str(info.value)
