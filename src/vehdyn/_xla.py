"""XLA:CPU tuning applied when :mod:`vehdyn` is imported (before JAX creates its CPU backend).

XLA:CPU runs a ``while`` loop (a ``lax.scan``) as one compiled kernel only if its
``SmallWhileLoopHoistingPass`` accepts it: no custom call inside and an estimated
bytes-accessed *per iteration* below ``xla_cpu_small_while_loop_byte_threshold`` (default 1024
bytes in jaxlib 0.10).  Otherwise every fused operation of every step is a separately dispatched
kernel (~30-40 ns each), which dominates small models.  vehdyn raises the threshold to
:data:`THRESHOLD` bytes per iteration (chosen by measurement, see docs/benchmarks.md, "XLA loop
threshold"): every single run measured, including the full 3-D vehicle (XLA's estimate
0.25-0.5 MiB per RK4 step) and the straight-line car with driveline, brakes, ABS and TCS,
becomes one kernel per loop.  Batches, whose bytes
per iteration grow with the batch size, stay on XLA's per-operation path (which spreads each
operation over the CPU cores) from about 400 variants of a small model up (a vehicle batch from
a few variants up, by that estimate);
batches of a small model between ~20 and ~400 variants are hoisted as well and cost ~1.2x more
CPU time than on the per-operation path (measured) -- who runs many such batches may set
``VEHDYN_NO_XLA_TUNING=1`` or an own ``XLA_FLAGS`` threshold (e.g. 65536).

Rules:

* the option is added to ``XLA_FLAGS`` (merged into an existing
  ``--xla_backend_extra_options=...`` entry) only if the user has not set
  ``xla_cpu_small_while_loop_byte_threshold`` already;
* ``VEHDYN_NO_XLA_TUNING=1`` turns it off;
* if JAX's CPU backend is already running when vehdyn is imported, the option cannot take
  effect any more: one ``RuntimeWarning`` says so (import vehdyn before running JAX code).

This module imports nothing heavy (no JAX): the command line imports it too.
"""

from __future__ import annotations

import os
import sys
import warnings

__all__ = ["ENV_OFF", "OPTION", "THRESHOLD", "configure", "merged_flags"]

OPTION = "xla_cpu_small_while_loop_byte_threshold"
THRESHOLD = 1 << 20
"""Bytes per loop iteration below which XLA:CPU compiles a whole loop into one kernel."""
ENV_OFF = "VEHDYN_NO_XLA_TUNING"
_EXTRA = "--xla_backend_extra_options="
_warned = False


def merged_flags(flags: str, threshold: int = THRESHOLD) -> str | None:
    """``flags`` with the option added, or ``None`` where the user has set it already."""
    if OPTION in flags:
        return None
    entry = f"{OPTION}={threshold}"
    tokens = flags.split()
    for i, tok in enumerate(tokens):
        if tok.startswith(_EXTRA):
            existing = tok[len(_EXTRA) :]
            tokens[i] = _EXTRA + (f"{existing},{entry}" if existing else entry)
            return " ".join(tokens)
    return " ".join([*tokens, _EXTRA + entry])


def _backend_started() -> bool:
    if "jax" not in sys.modules:
        return False
    try:
        from jax._src import xla_bridge

        return bool(getattr(xla_bridge, "_backends", {}))
    except Exception:  # pragma: no cover - private API moved
        return False


def configure() -> None:
    """Apply the tuning (see module docstring); idempotent."""
    global _warned
    if os.environ.get(ENV_OFF, "").strip() not in ("", "0"):
        return
    new = merged_flags(os.environ.get("XLA_FLAGS", ""))
    if new is None:
        return
    if _backend_started():
        if not _warned:
            _warned = True
            warnings.warn(
                "vehdyn: JAX's backend started before vehdyn was imported, so the XLA:CPU loop "
                f"option {OPTION}={THRESHOLD} cannot take effect (step loops run several times "
                f"slower); import vehdyn first, or set {ENV_OFF}=1 to silence this",
                RuntimeWarning,
                stacklevel=3,
            )
        return
    os.environ["XLA_FLAGS"] = new
