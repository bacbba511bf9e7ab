"""Kinematics benchmark (issue 8).

* full sweep: 101 wheel-travel points for all four corners of the mid-size car (double wishbone
  front, five-link rear) plus 41 rack positions for both front corners, through the public
  API (``sweep_travel`` / ``sweep_rack``: Newton solves, design check, closure check, spline
  slopes); target < 1 s warm;
* table lookup inside a jitted right-hand side: a ``lax.scan`` of 100 000 steps that looks up
  the four corners' tables (all channels of the front table) each step; time per corner and
  step; target < 0.2 µs.
"""

from __future__ import annotations

import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from common import best_time, metric_row
from vehdyn.core.params import stack_params
from vehdyn.io.config import load_params, load_yaml
from vehdyn.kinematics import lookup, mirror, sweep_rack, sweep_travel, table_from_sweep
from vehdyn.kinematics.data import hardpoint_path
from vehdyn.kinematics.suspensions import SUSPENSION_TYPES


def _load(name: str) -> Any:
    path = hardpoint_path(name)
    return load_params(SUSPENSION_TYPES[load_yaml(path)["type"]], path)


def run(quick: bool) -> list[dict[str, Any]]:
    front = _load("midsize_front_double_wishbone")
    rear = _load("midsize_rear_multi_link")
    corners = [front, mirror(front), rear, mirror(rear)]
    travel = np.linspace(-0.08, 0.08, 101)
    rack = np.linspace(-0.07, 0.07, 41)

    def full_sweep() -> list[Any]:
        out = [sweep_travel(hp, travel) for hp in corners]
        out += [sweep_rack(hp, rack) for hp in corners[:2]]
        return [o.values["toe"] for o in out]

    t0 = time.perf_counter()
    sweeps = full_sweep()
    first = time.perf_counter() - t0
    warm = best_time(full_sweep, repeat=3 if quick else 5, min_time=0.0)

    table = table_from_sweep(sweep_travel(front, travel))
    tables = stack_params([table] * 4)
    n_steps = 10_000 if quick else 100_000

    @jax.jit
    def rhs_loop(tabs: Any, s0: jax.Array) -> jax.Array:
        def step(s: jax.Array, k: jax.Array) -> tuple[jax.Array, None]:
            ch = jax.vmap(lookup)(tabs, s)  # (4, n_channels)
            # feed back a tiny, state-dependent increment so that nothing is hoisted
            return s + 1e-9 * ch[:, 0] - 1e-9 * jnp.sin(k * 1e-3), None

        s, _ = jax.lax.scan(step, s0, jnp.arange(n_steps, dtype=float))
        return s

    @jax.jit
    def base_loop(tabs: Any, s0: jax.Array) -> jax.Array:
        def step(s: jax.Array, k: jax.Array) -> tuple[jax.Array, None]:
            return s + 1e-9 * s - 1e-9 * jnp.sin(k * 1e-3), None

        s, _ = jax.lax.scan(step, s0, jnp.arange(n_steps, dtype=float))
        return s

    s0 = jnp.array([-0.02, 0.0, 0.01, 0.03])
    jax.block_until_ready(rhs_loop(tables, s0))
    jax.block_until_ready(base_loop(tables, s0))
    t_look = best_time(lambda: rhs_loop(tables, s0), repeat=5, min_time=0.1)
    t_base = best_time(lambda: base_loop(tables, s0), repeat=5, min_time=0.1)
    per_corner = t_look / n_steps / 4 * 1e6
    per_corner_net = max(t_look - t_base, 0.0) / n_steps / 4 * 1e6
    n_ch = len(table.names)
    assert len(sweeps) == 6
    return [
        metric_row(
            "kinematics", "full sweep 4x101 travel + 2x41 rack, first call (compile)", first, "s"
        ),
        metric_row("kinematics", "full sweep 4x101 travel + 2x41 rack, warm", warm, "s", "< 1 s"),
        metric_row(
            "kinematics",
            f"table lookup in jitted scan, {n_ch} channels, per corner and step",
            per_corner,
            "µs",
            "< 0.2 µs",
        ),
        metric_row(
            "kinematics",
            "table lookup, per corner and step, net of the empty loop",
            per_corner_net,
            "µs",
            "< 0.2 µs",
        ),
    ]
