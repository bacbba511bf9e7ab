"""Where a kinematic sweep's first call goes (issue 12, item 5): trace, lowering, XLA compile.

Run ``python benchmarks/profile_sweep_compile.py [hardpoint set]`` (default: the mid-size
double wishbone).  For the sweep chunk of that suspension type (``sweep._sweep_chunk_impl``)
it prints, in CPU time of the process, the Python trace (jaxpr), the lowering to StableHLO and
the XLA compile with XLA's defaults and with ``solver.COMPILER_OPTIONS``, plus the compiled
module's fusions and custom calls, the run time of one chunk and the largest difference of the
results between the two compilations.  Not part of ``make bench``.
"""

from __future__ import annotations

import sys
import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.io.config import load_params, load_yaml
from vehdyn.kinematics import sweep as sw
from vehdyn.kinematics.data import hardpoint_path
from vehdyn.kinematics.solver import COMPILER_OPTIONS
from vehdyn.kinematics.suspensions import SUSPENSION_TYPES, mechanism_for


def main(name: str) -> None:
    path = hardpoint_path(name)
    hp = load_params(SUSPENSION_TYPES[load_yaml(path)["type"]], path)
    mech = mechanism_for(hp)
    hp = sw.unlabelled(hp)
    n = sw.SWEEP_CHUNK
    args: tuple[Any, ...] = (
        hp,
        jnp.zeros(6),
        jnp.linspace(0.0, 0.08, n),
        jnp.zeros(n, dtype=bool).at[0].set(True),
        jnp.zeros(2),
        jnp.array([1.0, 0.0]),
    )
    fn = jax.jit(sw._sweep_chunk_impl, static_argnums=(0,))
    c0 = time.process_time()
    traced = fn.trace(mech, *args)
    c1 = time.process_time()
    lowered = traced.lower()
    c2 = time.process_time()
    print(f"{name}: trace {c1 - c0:.2f} s, lower {c2 - c1:.2f} s (CPU)")
    print(f"  StableHLO: {lowered.as_text().count(chr(10))} lines")
    ref = None
    for label, opts in (("defaults", None), ("COMPILER_OPTIONS", COMPILER_OPTIONS)):
        c0 = time.process_time()
        compiled = lowered.compile(compiler_options=opts) if opts else lowered.compile()
        t_compile = time.process_time() - c0
        out = [np.asarray(x) for x in jax.tree.leaves(compiled(*args))]
        c0 = time.process_time()
        for _ in range(20):
            jax.block_until_ready(compiled(*args))
        t_run = (time.process_time() - c0) / 20
        ref = out if ref is None else ref
        diff = max(float(np.max(np.abs(a - b))) for a, b in zip(out, ref, strict=True))
        txt = compiled.as_text()
        print(
            f"  compile ({label}): {t_compile:.2f} s CPU; {txt.count('fusion(')} fusions, "
            f"{txt.count('custom-call(')} custom calls; one chunk runs {t_run * 1e3:.2f} ms; "
            f"max |difference| to defaults {diff:.3g}"
        )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "midsize_front_double_wishbone")
