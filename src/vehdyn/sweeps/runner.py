"""Running a sweep: vmapped chunks as dask.distributed tasks, one Parquet file per chunk.

Output folder::

    DIR/sweep.json                     the spec (design table included) and its digest
    DIR/design.csv                     point index and parameter values, one row per point
    DIR/chunks/<scenario>/chunk_0000.parquet   results of points 0 .. chunk_size-1, ...
    DIR/failures.json                  failed chunks: error, point indices and parameters

A chunk is one task: the worker builds the chunk's parameter sets with
:func:`vehdyn.vary` (dotted paths), runs them with :func:`vehdyn.simulate_batch` (one ``vmap``
over the chunk; the last chunk is padded to the chunk size so that each worker compiles once),
and writes the Parquet file (:mod:`vehdyn.io.parquet`, the point indices and parameter values in
the schema metadata) to ``*.part`` first and renames it when complete.  So a file that exists is
a finished chunk: a restarted sweep (``resume=True``) skips it.  A chunk that raises (e.g. a
design point outside a parameter's bounds) is reported with its points and parameters, and the
other chunks go on.  Workers that die are dask's business: their tasks are rescheduled on the
remaining workers (a chunk that takes a worker down three times is reported as failed).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import logging
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from vehdyn.core.errors import ConfigError
from vehdyn.core.result import SimResult
from vehdyn.sweeps.spec import SweepSpec, load_sweep

__all__ = ["ChunkTask", "SweepResult", "run_chunk", "sweep"]

log = logging.getLogger(__name__)


@dataclasses.dataclass(frozen=True)
class ChunkTask:
    """One chunk: scenario, point range, parameter values, output file."""

    key: str
    scenario: str
    scenario_index: int
    chunk: int
    start: int
    values: np.ndarray  # (n_points_in_chunk, n_paths)
    paths: tuple[str, ...]
    chunk_size: int
    channels: tuple[str, ...] | None
    path: Path

    def parameters(self) -> list[dict[str, float]]:
        return [dict(zip(self.paths, map(float, row), strict=True)) for row in self.values]


@functools.lru_cache(maxsize=8)
def _scenario(name: str) -> Any:
    from vehdyn.io.scenario import load_scenario

    return load_scenario(name)


def _select(res: SimResult, channels: tuple[str, ...] | None) -> SimResult:
    """Keep the named signals only (whole signals; states, inputs and outputs alike)."""
    if channels is None:
        return res
    from vehdyn.core.signals import SignalLayout

    known = set(res.signal_names)
    unknown = [c for c in channels if c not in known]
    if unknown:
        raise ConfigError(f"sweep channels {unknown} unknown; known: {', '.join(sorted(known))}")

    def keep(layout: SignalLayout, data: Any) -> tuple[SignalLayout, np.ndarray]:
        sigs = [s for s in layout.signals if s.name in channels]
        arr = np.asarray(data)
        cols = [arr[..., layout.slice(s.name)] for s in sigs]
        out = np.concatenate(cols, axis=-1) if cols else arr[..., :0]
        return SignalLayout(tuple(sigs), layout.typename), out

    states, x = keep(res.states, res.x)
    inputs, u = keep(res.inputs, res.u)
    outputs, y = keep(res.outputs, res.y)
    _, fail_mask = keep(res.states, res.fail_mask)
    return dataclasses.replace(
        res,
        x=x,
        u=u,
        y=y,
        fail_mask=fail_mask,
        states=states,
        inputs=inputs,
        outputs=outputs,
    )


def _simulate_chunk(task: ChunkTask) -> SimResult:
    import vehdyn

    sc = _scenario(task.scenario)
    n = task.values.shape[0]
    padded = np.concatenate([task.values, np.repeat(task.values[-1:], task.chunk_size - n, 0)])
    params = vehdyn.vary(sc.params, **{p: padded[:, j] for j, p in enumerate(task.paths)})
    x0: Any = sc.x0
    if sc.initial_state is not None:  # each point in its equilibrium (the vehicle)
        x0 = np.stack(
            [
                sc.model.state_vector(
                    sc.initial_state(
                        sc.params.replace(**{p: float(row[j]) for j, p in enumerate(task.paths)})
                    )
                )
                for row in padded
            ]
        )
    res = vehdyn.simulate_batch(
        sc.model,
        params,
        x0,
        sc.inputs or None,
        t_end=sc.t_end,
        dt=sc.dt,
        method=sc.method,
        save_every=sc.save_every,
        batch_params=True,
        batch_x0=np.ndim(x0) == 2,
    )
    res = dataclasses.replace(
        res,
        x=np.asarray(res.x)[:n],
        u=np.asarray(res.u)[:n],
        y=np.asarray(res.y)[:n],
        fail_step=np.asarray(res.fail_step)[:n],
        fail_mask=np.asarray(res.fail_mask)[:n],
    )
    return _select(res, task.channels)


def run_chunk(task: ChunkTask) -> dict[str, Any]:
    """Simulate one chunk and write its Parquet file (runs on a dask worker)."""
    from vehdyn.io.parquet import save_parquet

    t0 = time.perf_counter()
    res = _simulate_chunk(task)
    extra = {
        "sweep": {
            "scenario": task.scenario,
            "chunk": task.chunk,
            "points": list(range(task.start, task.start + task.values.shape[0])),
            "paths": list(task.paths),
            "values": task.values.tolist(),
        }
    }
    task.path.parent.mkdir(parents=True, exist_ok=True)
    save_parquet(res, task.path, overwrite=True, extra=extra)
    return {
        "key": task.key,
        "n": int(task.values.shape[0]),
        "seconds": time.perf_counter() - t0,
        "failed_runs": int(np.sum(np.asarray(res.fail_step) >= 0)),
    }


@dataclasses.dataclass
class SweepResult:
    """What a sweep left in its folder, with loaders."""

    out: Path
    spec: SweepSpec
    completed: list[str]
    skipped: list[str]
    failures: list[dict[str, Any]]
    seconds: float

    @property
    def ok(self) -> bool:
        return not self.failures

    def design(self) -> Any:
        """Design table (pandas): ``point`` and one column per parameter path."""
        import pandas as pd

        df = pd.DataFrame(self.spec.points, columns=list(self.spec.paths))
        df.index.name = "point"
        return df

    def chunk_files(self, scenario: int | str = 0) -> list[Path]:
        i = scenario if isinstance(scenario, int) else self.spec.scenarios.index(scenario)
        return [
            _chunk_path(self.out, i, self.spec.scenarios[i], k)
            for k in range(self.spec.n_chunks_per_scenario)
        ]

    def load(self, scenario: int | str = 0) -> SimResult:
        """All points of one scenario as one batch (design order); needs every chunk."""
        from vehdyn.io.parquet import load_parquet

        files = self.chunk_files(scenario)
        missing = [str(f) for f in files if not f.is_file()]
        if missing:
            raise ConfigError(f"sweep {self.out}: chunks missing: {', '.join(missing)}")
        parts = [load_parquet(f) for f in files]
        first = parts[0]

        def cat(field: str) -> np.ndarray:
            return np.concatenate([np.asarray(getattr(p, field)) for p in parts])

        return dataclasses.replace(
            first,
            x=cat("x"),
            u=cat("u"),
            y=cat("y"),
            fail_step=cat("fail_step"),
            fail_mask=cat("fail_mask"),
        )


def _chunk_path(out: Path, i: int, scenario: str, k: int) -> Path:
    label = Path(scenario).stem if scenario.endswith((".yaml", ".yml")) else scenario
    return out / "chunks" / f"{i:02d}_{label}" / f"chunk_{k:04d}.parquet"


def _tasks(spec: SweepSpec, out: Path) -> list[ChunkTask]:
    tasks = []
    for i, scenario in enumerate(spec.scenarios):
        for k, sl in enumerate(spec.chunk_slices()):
            tasks.append(
                ChunkTask(
                    key=f"{i:02d}/{k:04d}",
                    scenario=scenario,
                    scenario_index=i,
                    chunk=k,
                    start=sl.start,
                    values=spec.points[sl],
                    paths=spec.paths,
                    chunk_size=spec.chunk_size,
                    channels=spec.channels,
                    path=_chunk_path(out, i, scenario, k),
                )
            )
    return tasks


def _prepare(spec: SweepSpec, out: Path, *, resume: bool, overwrite: bool) -> None:
    meta = out / "sweep.json"
    if out.exists() and any(out.iterdir()):
        if resume and meta.is_file():
            old = json.loads(meta.read_text()).get("digest")
            if old != spec.digest:
                raise ConfigError(
                    f"{out}: holds a different sweep (digest {old}, this one {spec.digest}); "
                    "choose another folder or pass --overwrite"
                )
            return
        if not overwrite:
            raise ConfigError(
                f"output directory {out} exists and is not empty; pass --resume to continue the "
                "sweep in it or --overwrite to start again"
            )
        import shutil

        shutil.rmtree(out / "chunks", ignore_errors=True)
        (out / "failures.json").unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    meta.write_text(json.dumps({**spec.to_json(), "digest": spec.digest}, indent=1))
    design = ["point," + ",".join(spec.paths)]
    design += [f"{i}," + ",".join(f"{v:.17g}" for v in row) for i, row in enumerate(spec.points)]
    (out / "design.csv").write_text("\n".join(design) + "\n")


def _check_scenarios(spec: SweepSpec) -> None:
    """Fail before any task runs: scenarios load, paths exist, chunk 0's points validate."""
    import vehdyn

    for s in spec.scenarios:
        sc = _scenario(s)
        try:
            vehdyn.vary(sc.params, **{p: spec.points[:1, j] for j, p in enumerate(spec.paths)})
        except vehdyn.VehdynError as exc:
            raise ConfigError(f"{spec.source}: scenario {s}: {exc}") from None
        m = sc.model
        known = m.states.names + m.inputs.names + m.output_layout.names
        unknown = [c for c in spec.channels or () if c not in known]
        if unknown:
            raise ConfigError(
                f"{spec.source}: channels {unknown} are not signals of model {m.name!r} "
                f"(scenario {s}); known: {', '.join(known)}"
            )


_SCHEMES = ("tcp://", "tls://", "ws://", "wss://", "inproc://", "ucx://")
Progress = Callable[[dict[str, Any]], None]


def sweep(
    spec: SweepSpec | str | Path,
    out: str | Path,
    *,
    scheduler: str | None = None,
    client: Any = None,
    n_workers: int = 2,
    resume: bool = False,
    overwrite: bool = False,
    progress: Progress | None = None,
) -> SweepResult:
    """Run a sweep (a :class:`SweepSpec` or a sweep file) into the folder ``out``.

    Parameters
    ----------
    scheduler
        ``None``: a ``LocalCluster`` of ``n_workers`` single-threaded worker processes;
        ``"tcp://HOST:PORT"``: that dask scheduler; ``"serial"``: no dask, the chunks run one
        after another in this process (the reference for checks and timings).
    client
        An existing ``distributed.Client`` (overrides ``scheduler``).
    resume
        Continue a sweep in ``out``: chunks whose files exist are skipped (the folder must hold
        the same sweep).
    overwrite
        Start again in a non-empty ``out`` (its chunk files are removed).
    progress
        Called with one event per finished, skipped or failed chunk: ``{"kind": "done" |
        "skipped" | "failed", "key", "done", "total", ...}``.

    Returns
    -------
    SweepResult
        Completed, skipped and failed chunks (``failures``: key, scenario, points, parameters,
        error); :meth:`SweepResult.load` gives a scenario's batch.
    """
    if scheduler not in (None, "serial") and not str(scheduler).startswith(_SCHEMES):
        raise ConfigError(
            f"scheduler {scheduler!r}: expected an address like tcp://HOST:PORT, or 'serial'"
        )
    spec = spec if isinstance(spec, SweepSpec) else load_sweep(spec)
    out = Path(out)
    _prepare(spec, out, resume=resume, overwrite=overwrite)
    _check_scenarios(spec)
    tasks = _tasks(spec, out)
    todo = [t for t in tasks if not t.path.is_file()]
    skipped = [t.key for t in tasks if t.path.is_file()]
    total = len(tasks)
    n_done = len(skipped)
    emit = progress or (lambda ev: None)
    for key in skipped:
        emit({"kind": "skipped", "key": key, "done": n_done, "total": total})
    completed: list[str] = []
    failures: list[dict[str, Any]] = []
    t_start = time.perf_counter()

    def failed(task: ChunkTask, exc: BaseException) -> None:
        nonlocal n_done
        n_done += 1
        rec = {
            "key": task.key,
            "scenario": task.scenario,
            "points": list(range(task.start, task.start + task.values.shape[0])),
            "parameters": task.parameters(),
            "error": f"{type(exc).__name__}: {exc}",
        }
        failures.append(rec)
        log.warning("sweep chunk %s failed: %s", task.key, rec["error"])
        emit({"kind": "failed", "done": n_done, "total": total, **rec})

    def finished(info: dict[str, Any]) -> None:
        nonlocal n_done
        n_done += 1
        completed.append(info["key"])
        log.info("sweep chunk %s done (%d/%d, %.2f s)", info["key"], n_done, total, info["seconds"])
        emit({"kind": "done", "done": n_done, "total": total, **info})

    if scheduler == "serial" and client is None:
        for task in todo:
            try:
                info = run_chunk(task)
            except Exception as exc:  # reported with its parameters; the others go on
                failed(task, exc)
            else:
                finished(info)
    else:
        _run_dask(todo, scheduler, client, n_workers, finished, failed)
    if failures:
        (out / "failures.json").write_text(json.dumps(failures, indent=1))
    else:
        (out / "failures.json").unlink(missing_ok=True)
    return SweepResult(
        out, spec, completed, skipped, failures, seconds=time.perf_counter() - t_start
    )


def _run_dask(
    todo: list[ChunkTask],
    scheduler: str | None,
    client: Any,
    n_workers: int,
    finished: Callable[[dict[str, Any]], None],
    failed: Callable[[ChunkTask, BaseException], None],
) -> None:
    from vehdyn.io.optional import require

    distributed = require("distributed", "sweep")
    own = None
    if client is None:
        if scheduler is None:
            cluster = distributed.LocalCluster(
                n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None
            )
            own = distributed.Client(cluster)
        else:
            own = distributed.Client(scheduler)
        client = own
    try:
        futures = {
            client.submit(run_chunk, task, key=f"vehdyn-chunk-{task.path}", pure=False): task
            for task in todo
        }
        for fut in distributed.as_completed(list(futures)):
            task = futures[fut]
            try:
                info = fut.result()
            except Exception as exc:  # the chunk's own error, or KilledWorker after retries
                failed(task, exc)
            else:
                finished(info)
    finally:
        if own is not None:
            cluster = getattr(own, "cluster", None)
            own.close()
            if cluster is not None:
                cluster.close()
