"""Road benchmark: height + normal lookups on a height map; generating random profiles.

Targets (issue 4): >= 1e7 height+normal points/s on a height map; 1 km of profile at 0.05 m in
< 1 s.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from common import best_time, compile_time, metric_row
from vehdyn.road import RoughnessPSD, random_parallel_tracks, random_profile, random_surface


def run(quick: bool) -> list[dict[str, Any]]:
    rows = []
    psd = RoughnessPSD.from_iso("C")
    # 200 m x 4 m isotropic surface at 0.05 m: a (4001, 81) grid
    hm = random_surface(psd, length=200.0, width=4.0, spacing=0.05, seed=1)
    n_pts = 200_000 if quick else 2_000_000
    rng = np.random.default_rng(0)
    x = jnp.asarray(rng.uniform(0.0, 200.0, n_pts))
    y = jnp.asarray(rng.uniform(-2.0, 2.0, n_pts))
    for method in ("bilinear", "bicubic"):
        road = hm.replace(method=method)
        f = jax.jit(lambda r, a, b: r.height_and_normal(a, b))
        compile_time(lambda f=f, road=road: f(road, x, y))
        t = best_time(lambda f=f, road=road: f(road, x, y), repeat=3)
        rows.append(
            metric_row(
                "road", f"height+normal, HeightMap {method}", n_pts / t, "points/s", ">= 1e7"
            )
        )
    rep = 3 if quick else 5
    t = best_time(
        lambda: random_profile(psd, length=1000.0, spacing=0.05, seed=1).heights, repeat=rep
    )
    rows.append(metric_row("road", "1 km profile at 0.05 m (fft)", t, "s", "< 1"))
    t = best_time(
        lambda: (
            random_profile(psd, length=1000.0, spacing=0.05, seed=1, method="harmonics").heights
        ),
        repeat=rep,
    )
    rows.append(metric_row("road", "1 km profile at 0.05 m (400 harmonics)", t, "s", "< 1"))
    t = best_time(
        lambda: (
            random_parallel_tracks(psd, length=1000.0, spacing=0.05, track_width=1.5, seed=1).z_left
        ),
        repeat=rep,
    )
    rows.append(metric_row("road", "1 km two tracks at 0.05 m", t, "s", "< 1"))
    t = best_time(
        lambda: random_surface(psd, length=1000.0, width=4.0, spacing=0.05, seed=1).z,
        repeat=1,
        min_time=0.0,
    )
    rows.append(metric_row("road", "1 km x 4 m isotropic surface at 0.05 m", t, "s", ""))
    return rows
