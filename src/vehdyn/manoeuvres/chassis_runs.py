"""Runs of the full vehicle with its chassis systems (:mod:`vehdyn.control.chassis`) and their
evaluation: straight braking with ABS, µ-split braking, the ``acc10`` launch, sine with dwell.

:class:`ChassisRig` compiles one fixed-step simulator of a chunk length (default 5 s) and runs
any horizon as consecutive chunks from the last state (the driver inputs are tables sampled
every ``dt_in`` on each chunk, so every chunk, test and parameter set reuses the one compiled
simulator: the parameters -- road friction, select-low, ESC gains -- are values, not structure).

Evaluation helpers (NumPy, on the channel mapping :meth:`ChassisRig.run` returns):
:func:`stopping_distance`, :func:`locked_wheels`, :func:`launch_metrics`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from vehdyn.core.errors import SimulationError

__all__ = ["ChassisRig", "launch_metrics", "locked_wheels", "stopping_distance"]

KMH = 1.0 / 3.6


class ChassisRig:
    """One compiled simulator of ``model`` for chunks of ``t_chunk`` [s] at ``dt`` [s] (RK4),
    outputs every ``save_every`` steps; inputs sampled every ``dt_in`` [s]."""

    def __init__(
        self,
        model: Any,
        *,
        t_chunk: float = 5.0,
        dt: float = 1e-3,
        save_every: int = 10,
        dt_in: float = 0.01,
    ) -> None:
        import jax

        from vehdyn.core.simulate import make_simulator

        self.model = model
        self.t_chunk = float(t_chunk)
        self.dt_in = float(dt_in)
        self._n_in = round(self.t_chunk / self.dt_in) + 1
        self._run = jax.jit(make_simulator(model, t_end=t_chunk, dt=dt, save_every=save_every))

    def _table(self, t0: float, inputs: Mapping[str, Callable[[Any], Any]]) -> Any:
        from vehdyn.models.vehicle import input_table

        tt = np.linspace(0.0, self.t_chunk, self._n_in)
        return input_table(self.model, tt, **{k: np.asarray(f(t0 + tt)) for k, f in inputs.items()})

    def run(
        self,
        p: Any,
        x0: Any,
        inputs: Mapping[str, Callable[[Any], Any]],
        *,
        t_end: float,
        until: Callable[[dict[str, np.ndarray]], bool] | None = None,
    ) -> dict[str, np.ndarray]:
        """Channels ``{"t": ..., "vehicle.v_x": ..., ...}`` (every state and output signal by
        its name, structured ones as arrays ``(n_t, *shape)``; ``"x_final"`` the last state) from ``x0`` over ``t_end`` [s] (rounded up to
        whole chunks; ``until(channels)`` true after a chunk stops early).  ``inputs``: driver
        input name -> function of the absolute time [s] (array in, array out)."""
        unknown = [k for k in inputs if k not in self.model.inputs.names]
        if unknown:
            raise SimulationError(
                f"ChassisRig.run: unknown input {unknown[0]!r}; known: "
                f"{', '.join(self.model.inputs.names)}"
            )
        n = max(1, int(np.ceil(t_end / self.t_chunk - 1e-9)))
        ts, ys, xs, x = [], [], [], np.asarray(x0, float)
        for k in range(n):
            t0 = k * self.t_chunk
            tr = self._run(p, x, self._table(t0, inputs))
            if int(tr.fail_step) >= 0:
                raise SimulationError(
                    f"ChassisRig.run: chunk {k} failed at step {int(tr.fail_step)}"
                )
            t = np.asarray(tr.t) + t0
            y = np.asarray(tr.y)
            keep = slice(1, None) if k else slice(None)  # the chunk's first sample repeats
            ts.append(t[keep])
            ys.append(y[keep])
            xs.append(np.asarray(tr.x)[keep])
            x = np.asarray(tr.x)[-1]
            if until is not None and until(self._channels(*map(np.concatenate, (ts, ys, xs)))):
                break
        out = self._channels(*map(np.concatenate, (ts, ys, xs)))
        out["x_final"] = x
        return out

    def _channels(self, t: np.ndarray, y: np.ndarray, x: np.ndarray) -> dict[str, np.ndarray]:
        out: dict[str, np.ndarray] = {"t": t}
        for lay, v in ((self.model.states, x), (self.model.output_layout, y)):
            for s in lay.signals:  # outputs win where a name is both
                out[s.name] = v[:, lay.slice(s.name)].reshape((t.size, *s.shape))
        return out


def stopping_distance(
    ch: Mapping[str, np.ndarray], t_brake: float, *, v_stop: float = 0.1
) -> float:
    """Distance [m] from the brake onset ``t_brake`` [s] until the speed falls below ``v_stop``
    [m/s] (straight braking: the CG's earth-x travel); ``nan`` if the car did not stop."""
    t, x, v = ch["t"], ch["vehicle.x"], ch["vehicle.v"]
    after = t >= t_brake
    stopped = after & (v < v_stop)
    if not stopped.any():
        return float("nan")
    k = int(np.argmax(stopped))
    return float(x[k] - np.interp(t_brake, t, x))


def locked_wheels(
    ch: Mapping[str, np.ndarray], r_D: float, *, v_cut: float, slip_lock: float = 0.5
) -> np.ndarray:
    """Per wheel (4,), the time [s] it ran with a brake slip beyond ``slip_lock`` (``r_D omega
    < (1 - slip_lock) v_x``) while the car was faster than ``v_cut`` [m/s]."""
    t, v = ch["t"], ch["vehicle.v_x"]
    w = r_D * ch["vehicle.omega"]
    fast = v > v_cut
    locked = (w < (1.0 - slip_lock) * v[:, None]) & fast[:, None]
    dt = np.gradient(t)
    return np.sum(locked * dt[:, None], axis=0)


def launch_metrics(ch: Mapping[str, np.ndarray], *, t_tip_in: float = 0.0) -> dict[str, Any]:
    """Standing start: times [s] at which 100 km/h is passed (absolute and after the tip-in
    ``t_tip_in``), the upshift times (the continuous gear crossing each half-integer), the
    distance [m] at the end of the run and the largest speed [m/s]."""
    t, v, x = ch["t"], ch["vehicle.v_x"], ch["vehicle.x"]
    fast = v >= 100.0 * KMH
    t100 = float(np.interp(100.0 * KMH, v[: int(np.argmax(fast)) + 1], t[: int(np.argmax(fast)) + 1])) if fast.any() else float("nan")  # fmt: skip
    g = ch.get("driveline.gear")
    shifts: list[tuple[int, float]] = []
    if g is not None:
        for n in range(1, int(np.nanmax(g)) + 1):
            up = np.flatnonzero((g[:-1] < n + 0.5) & (g[1:] >= n + 0.5))
            if up.size:
                shifts.append((n, float(t[up[0] + 1])))
    return {
        "t_100": t100,
        "t_100_after_tip_in": t100 - t_tip_in,
        "upshifts": shifts,
        "distance": float(x[-1] - x[0]),
        "v_max": float(np.max(v)),
    }
