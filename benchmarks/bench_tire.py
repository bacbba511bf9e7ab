"""TMeasy tire benchmarks (issue 3 targets).

* vectorised combined-slip force evaluations per second (target >= 1e7 on the 2-core CPU), for a
  cache-friendly batch of 262144 points and (full run only) a batch of 2e6 points, where memory
  traffic dominates;
* cost of the four-tire force evaluation inside a jitted vehicle right-hand side (target <= 2 us):
  slips, wheel load and combined forces of four tires per RHS call, measured as the difference
  between a ``lax.scan`` over RHS calls with and without the tires (so loop and dispatch
  overhead cancel);
* the same with the full 3-D wheel (contact geometry on a flat road, torques) and with the dynamic
  tire, for information;
* the tire test rig (2 states, semi-implicit Euler at 1 ms), real-time factor.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from common import best_time, block, metric_row, rng, simulation_row
from vehdyn.io.config import load_preset
from vehdyn.models.tire_rig import MODEL as RIG
from vehdyn.models.tire_rig import TireRigParams
from vehdyn.road.base import FlatRoad
from vehdyn.tire import (
    TMeasyParams,
    combined_forces,
    dynamic_forces,
    rolling_radius,
    slips,
    wheel_forces,
    wheel_load,
)


def _vectorised(p: TMeasyParams, n: int) -> float:
    g = rng(1)
    sx = jnp.asarray(g.uniform(-0.5, 0.5, n))
    sy = jnp.asarray(g.uniform(-0.5, 0.5, n))
    fz = jnp.asarray(g.uniform(0.0, 2.0 * float(p.Fz_N), n))

    @jax.jit
    def f(sx: Any, sy: Any, fz: Any) -> Any:
        r = combined_forces(sx, sy, fz, p)
        return r.F_x, r.F_y

    block(f(sx, sy, fz))
    t = best_time(lambda: f(sx, sy, fz), repeat=5, min_time=0.3)
    return n / t


def _per_call(step: Any, x0: Any, n: int) -> float:
    """Seconds per RHS call of ``step`` inside a jitted scan of ``n`` calls."""

    @jax.jit
    def loop(x: Any) -> Any:
        def body(c: Any, _: Any) -> Any:
            return step(c), None

        return jax.lax.scan(body, x, None, length=n)[0]

    block(loop(x0))
    return best_time(lambda: loop(x0), repeat=5, min_time=0.2) / n


def _four_tire_costs(p: TMeasyParams, n: int) -> dict[str, float]:
    # a vehicle-like state: per wheel (dz, dz_dot, v_x, v_y, omega, x_e, y_e)
    x0 = jnp.tile(jnp.array([0.018, 0.01, 20.0, 0.3, 64.0, 0.0, 0.0]), (4, 1))
    road = FlatRoad(mu=1.0)
    ey = jnp.array([0.0, 1.0, 0.0])
    ex = jnp.array([1.0, 0.0, 0.0])
    ez = jnp.array([0.0, 0.0, 1.0])

    def base(x: Any) -> Any:  # the rest of a "RHS": a cheap, non-removable update
        return x * (1.0 - 1e-9) + 1e-12

    def steady(x: Any) -> Any:
        dz, dzd, vx, vy, om = (x[:, i] for i in range(5))
        fz = wheel_load(dz, dzd, p)
        r_D = rolling_radius(dz, p)
        sx, sy = slips(vx, vy, om, r_D, p)
        f = combined_forces(sx, sy, fz, p)
        return base(x).at[:, 5].add(1e-12 * f.F_x).at[:, 6].add(1e-12 * f.F_y)

    def dynamic(x: Any) -> Any:
        dz, dzd, vx, vy, om, xe, ye = (x[:, i] for i in range(7))
        fz = wheel_load(dz, dzd, p)
        r_D = rolling_radius(dz, p)
        sx, sy = slips(vx, vy, om, r_D, p)
        d = dynamic_forces(xe, ye, sx, sy, om, r_D, fz, p)
        return base(x).at[:, 5].add(1e-9 * d.dx_e).at[:, 6].add(1e-9 * d.dy_e)

    def full(x: Any) -> Any:
        r_M = jnp.stack([jnp.zeros(4), jnp.zeros(4), p.r0 - x[:, 0]], axis=-1)
        v_M = jnp.stack([x[:, 2], x[:, 3], -x[:, 1]], axis=-1)
        w = wheel_forces(
            road,
            r_M,
            v_M,
            jnp.broadcast_to(ey, (4, 3)),
            jnp.broadcast_to(ex, (4, 3)),
            jnp.broadcast_to(ez, (4, 3)),
            jnp.zeros((4, 3)),
            x[:, 4],
            p,
            deflection=(x[:, 5], x[:, 6]),
        )
        return (
            base(x).at[:, 5].add(1e-9 * w.d_deflection[:, 0]).at[:, 6].add(1e-12 * w.torque[:, 2])
        )

    t0 = _per_call(base, x0, n)
    return {
        "steady": _per_call(steady, x0, n) - t0,
        "dynamic": _per_call(dynamic, x0, n) - t0,
        "full": _per_call(full, x0, n) - t0,
    }


def run(quick: bool) -> list[dict[str, Any]]:
    p = load_preset(TMeasyParams, "tire", "passenger_car_205_55R16")
    rate = _vectorised(p, 262_144)  # a cache-friendly batch
    rate_big = _vectorised(p, 2_000_000) if not quick else None
    costs = _four_tire_costs(p, 20_000 if quick else 200_000)
    rows = [
        metric_row(
            "tire", "combined force evaluations (vectorised, batch 262144)", rate, "1/s", ">= 1e7"
        ),
        metric_row(
            "tire",
            "4 tires in a jitted RHS: slips + wheel load + combined forces",
            costs["steady"] * 1e6,
            "us",
            "<= 2",
        ),
        metric_row("tire", "4 dynamic tires in a jitted RHS", costs["dynamic"] * 1e6, "us"),
        metric_row(
            "tire",
            "4 full wheels (contact geometry + torques) in a jitted RHS",
            costs["full"] * 1e6,
            "us",
        ),
    ]
    if rate_big is not None:
        rows.insert(
            1,
            metric_row(
                "tire", "combined force evaluations (batch 2e6, memory bound)", rate_big, "1/s"
            ),
        )
    rig = TireRigParams(tire=p, v=20.0, mu=1.0)
    t_end, dt = 2.0, 1e-3
    u = {"alpha": (np.array([0.0, 2.0]), np.deg2rad([-10.0, 10.0])), "kappa": 0.0, "gamma": 0.0}
    u["F_z"] = float(p.Fz_N)

    def single() -> Any:
        from vehdyn import simulate

        return simulate(
            RIG,
            rig,
            np.zeros(2),
            u,
            t_end=t_end,
            dt=dt,
            method="semi_implicit_euler",
            save_every=10,
        ).x

    rows.append(
        simulation_row(
            model="tire_rig (semi-implicit Euler)",
            states=2,
            steps=int(t_end / dt),
            t_sim=t_end,
            single=single,
        )
    )
    return rows
