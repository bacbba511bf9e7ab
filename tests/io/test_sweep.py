"""Sweeps: design tables, serial runs, resume, failed chunks, and dask with a killed worker."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import vehdyn
from vehdyn.core.errors import ConfigError

pytest.importorskip("pyarrow", reason="needs the 'sweep' extra")

from vehdyn.sweeps import load_sweep, sweep, sweep_spec

# a short scenario keeps compilation and runs cheap (the step is at 0.5 s in step_steer)
SCENARIO = """\
description: short step steer for sweep tests
model: single_track_lag
preset: compact_car
x0: {v_y: 0.0, r: 0.0, F_y1: 0.0, F_y2: 0.0}
inputs:
  delta: {step: {t: 0.1, before: 0.0, after: 0.03}}
simulation: {t_end: 0.5, dt: 0.001, save_every: 10}
"""


def _spec(tmp_path: Path, design: str, chunk_size: int = 2) -> Path:
    (tmp_path / "short.yaml").write_text(SCENARIO)
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"scenarios: [short.yaml]\nchunk_size: {chunk_size}\nchannels: [r, a_y]\n{design}"
    )
    return path


GRID = """\
design:
  kind: grid
  parameters:
    v: [15.0, 20.0, 25.0]
    c_alpha1: {linspace: [6.0e4, 1.0e5, 3]}
"""


def test_grid_and_monte_carlo_designs(tmp_path: Path) -> None:
    spec = load_sweep(_spec(tmp_path, GRID))
    assert spec.paths == ("v", "c_alpha1")
    assert spec.points.shape == (9, 2)
    np.testing.assert_array_equal(spec.points[:3, 1], [6.0e4, 8.0e4, 1.0e5])  # last varies fastest
    assert spec.n_chunks_per_scenario == 5
    mc = {
        "scenarios": ["step_steer"],
        "design": {
            "kind": "monte_carlo",
            "n": 500,
            "seed": 3,
            "parameters": {"v": {"uniform": [10.0, 30.0]}, "m": {"normal": [1300.0, 50.0]}},
        },
    }
    a, b = sweep_spec(mc), sweep_spec(mc)
    np.testing.assert_array_equal(a.points, b.points)  # same seed, same design
    assert a.digest == b.digest
    assert a.points[:, 0].min() >= 10.0
    assert a.points[:, 0].max() < 30.0
    assert abs(a.points[:, 1].mean() - 1300.0) < 4 * 50.0 / np.sqrt(500)  # 4 standard errors
    with pytest.raises(ConfigError, match="n and seed"):
        sweep_spec(
            {**mc, "design": {"kind": "monte_carlo", "parameters": {"v": {"uniform": [1, 2]}}}}
        )
    with pytest.raises(ConfigError, match="unknown key"):
        sweep_spec({**mc, "chunks": 3})


def test_serial_sweep_resume_and_failed_chunk(tmp_path: Path) -> None:
    design = GRID.replace("v: [15.0, 20.0, 25.0]", "v: [15.0, 20.0, -25.0]")  # last 3: invalid
    path = _spec(tmp_path, design, chunk_size=3)
    events: list[dict] = []
    res = sweep(path, tmp_path / "out", scheduler="serial", progress=events.append)
    assert res.completed == ["00/0000", "00/0001"]
    (fail,) = res.failures
    assert fail["points"] == [6, 7, 8]
    assert fail["parameters"][0] == {"v": -25.0, "c_alpha1": 6.0e4}
    assert "v" in fail["error"]
    assert [e["kind"] for e in events] == ["done", "done", "failed"]
    assert (tmp_path / "out" / "failures.json").is_file()
    # each chunk equals a direct simulate_batch of its points (the padding changes nothing)
    from vehdyn.io.scenario import load_scenario

    sc = load_scenario(tmp_path / "short.yaml")
    spec = res.spec
    direct = vehdyn.simulate_batch(
        sc.model,
        vehdyn.vary(sc.params, v=spec.points[3:5, 0], c_alpha1=spec.points[3:5, 1]),
        sc.x0,
        sc.inputs,
        t_end=sc.t_end,
        dt=sc.dt,
        save_every=sc.save_every,
        batch_params=True,
    )
    from vehdyn.io.parquet import load_parquet

    chunk1 = load_parquet(res.chunk_files()[1])
    np.testing.assert_allclose(np.asarray(chunk1["r"])[:2], np.asarray(direct["r"]), rtol=1e-12)
    assert chunk1.channel_names == ("r", "a_y")
    # resume: finished chunks are skipped, the failed one is tried again (and fails again)
    res.chunk_files()[0].unlink()
    again = sweep(path, tmp_path / "out", scheduler="serial", resume=True)
    assert again.completed == ["00/0000"]
    assert again.skipped == ["00/0001"]
    assert len(again.failures) == 1
    (tmp_path / "b").mkdir()
    bad = _spec(tmp_path / "b", GRID)
    bad.write_text(bad.read_text().replace("channels: [r, a_y]", "channels: [r, nope]"))
    with pytest.raises(ConfigError, match="not signals of model"):
        sweep(bad, tmp_path / "out_bad", scheduler="serial")
    with pytest.raises(ConfigError, match="--resume"):
        sweep(path, tmp_path / "out", scheduler="serial")
    other = _spec(tmp_path, GRID)
    with pytest.raises(ConfigError, match="different sweep"):
        sweep(other, tmp_path / "out", scheduler="serial", resume=True)


async def _die() -> None:
    """Runs on a dask worker: end its process at once (as a crash or an OOM kill would)."""
    os._exit(1)


@pytest.mark.slow
def test_dask_sweep_with_a_killed_worker_equals_serial(tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed", reason="needs the 'sweep' extra")
    path = _spec(tmp_path, GRID, chunk_size=1)  # 9 chunks: time to kill a worker in between
    serial = sweep(path, tmp_path / "serial", scheduler="serial")
    killed: list[tuple[str, list]] = []
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as client:

        def kill_one(ev: dict) -> None:
            if killed or ev["kind"] != "done":
                return
            busy = {w: keys for w, keys in client.processing().items() if keys}
            if busy:
                worker, keys = next(iter(busy.items()))
                killed.append((worker, list(keys)))
                client.run(_die, workers=[worker], wait=False)

        res = sweep(path, tmp_path / "dask", client=client, progress=kill_one)
        alive = set(client.scheduler_info()["workers"])
    cluster.close()
    assert killed[0][0] not in alive  # the process really died (its nanny started a new one)
    assert killed, "no worker was busy after the first chunk: nothing was killed"
    assert killed[0][1], "the killed worker held no task"
    assert res.failures == []
    assert sorted(res.completed) == sorted(serial.completed)
    a, b = serial.load(), res.load()
    for field in ("x", "u", "y", "fail_step"):
        np.testing.assert_array_equal(np.asarray(getattr(a, field)), np.asarray(getattr(b, field)))


def test_cli_sweep(tmp_path: Path) -> None:
    from vehdyn.cli.main import main

    path = _spec(tmp_path, GRID, chunk_size=5)
    out = tmp_path / "cli"
    assert main(["sweep", str(path), "--out", str(out), "--scheduler", "serial"]) == 0
    assert sorted(p.name for p in (out / "chunks" / "00_short").iterdir()) == [
        "chunk_0000.parquet",
        "chunk_0001.parquet",
    ]
    assert main(["sweep", str(path), "--out", str(out), "--scheduler", "serial"]) == 2
    assert main(["sweep", str(path), "--out", str(out), "--scheduler", "nope"]) == 2
    code = main(["sweep", str(path), "--out", str(out), "--scheduler", "serial", "--resume"])
    assert code == 0


def test_dotted_parameter_path(tmp_path: Path) -> None:
    """A nested parameter (``tire.dF0y_N`` of the tire test rig) swept by its dotted path."""
    import yaml

    from vehdyn.io.config import load_preset
    from vehdyn.tire.params import TMeasyParams

    tire = load_preset(TMeasyParams, "tire", "passenger_car_205_55R16")
    (tmp_path / "rig.yaml").write_text(
        yaml.safe_dump(
            {
                "type": "TireRigParams",
                "provenance": "test",
                "params": {"tire": tire.to_dict(), "v": 10.0, "mu": 1.0},
            }
        )
    )
    (tmp_path / "rig_run.yaml").write_text(
        "model: tire_rig\nparams_file: rig.yaml\nx0: {x_e: 0.0, y_e: 0.0}\n"
        "inputs: {alpha: 0.02, kappa: 0.0, gamma: 0.0, F_z: 3800.0}\n"
        "simulation: {t_end: 0.05, dt: 0.0005, save_every: 10}\n"
    )
    path = tmp_path / "sweep.yaml"
    path.write_text(
        "scenarios: [rig_run.yaml]\nchunk_size: 4\nchannels: [F_y_ss]\n"
        "design: {kind: grid, parameters: {tire.dF0y_N: [4.0e4, 6.0e4, 8.0e4]}}\n"
    )
    res = sweep(path, tmp_path / "out", scheduler="serial")
    assert res.failures == []
    f_ss = np.asarray(res.load()["F_y_ss"])[:, -1]
    # a stiffer initial slope gives a larger side force at the same small slip angle
    assert np.all(np.diff(np.abs(f_ss)) > 0)
    from vehdyn.io.scenario import load_scenario

    sc = load_scenario(tmp_path / "rig_run.yaml")
    direct = vehdyn.simulate_batch(
        sc.model,
        vehdyn.vary(sc.params, **{"tire.dF0y_N": [4.0e4, 6.0e4, 8.0e4]}),
        sc.x0,
        sc.inputs,
        t_end=sc.t_end,
        dt=sc.dt,
        save_every=sc.save_every,
        batch_params=True,
    )
    # same points, one padded to the chunk size: equal to round-off of a different batch width
    np.testing.assert_allclose(f_ss, np.asarray(direct["F_y_ss"])[:, -1], rtol=1e-12)


VEHICLE_SCENARIO = """\
description: the sedan rolling straight on, for a sweep of its spring
model: vehicle
vehicle: lfdm_sedan
road: {type: FlatRoad, mu: 1.0}
initial: {v: 10.0}
inputs: {M_drive: 22.0}
simulation: {t_end: 0.2, dt: 0.001, save_every: 20}
"""


@pytest.mark.slow
def test_vehicle_sweep_starts_each_point_in_its_equilibrium(tmp_path: Path) -> None:
    """A sweep of the full vehicle's front tire stiffness: every design point settles into its
    own static equilibrium (``Scenario.initial_state``: tire deflection, rolling radius, wheel
    spin) instead of starting from the nominal car's state."""
    (tmp_path / "veh.yaml").write_text(VEHICLE_SCENARIO)
    path = tmp_path / "sweep.yaml"
    path.write_text(
        "scenarios: [veh.yaml]\nchunk_size: 2\nchannels: [omega]\n"
        "design: {kind: grid, parameters: {vehicle.front.tire.cz_N: [3.5e5, 4.5e5]}}\n"
    )
    res = sweep(path, tmp_path / "out", scheduler="serial")
    assert res.failures == []
    om = np.asarray(res.load()["omega"])[:, :, 0]  # front-left wheel spin, (2 points, n_t)
    # the softer tire rolls on a smaller radius: it spins faster at the same 10 m/s
    # (measured 31.11 vs 30.92 rad/s; from the nominal state both would start at 30.92)
    assert om[0, 0] > om[1, 0] + 0.1
    # and it starts settled: the spin moves by < 0.1 rad/s in 0.2 s (measured 0.06; from the
    # nominal state 0.29, the wheel spinning up to its rolling radius)
    assert np.abs(om - om[:, :1]).max() < 0.1
