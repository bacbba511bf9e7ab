"""FMU of the full 3-D vehicle (a vehicle scenario), run by fmpy in a separate process.

pythonfmu 0.7's binary instantiates one slave per process (see tests/io/test_fmu.py), and the
step-steer FMU of that module holds it, so this FMU is simulated by fmpy in a child process and
compared with :func:`vehdyn.simulate` of the same scenario here.
"""

from __future__ import annotations

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import vehdyn

fmpy = pytest.importorskip("fmpy", reason="needs the 'fmu' extra")
pytest.importorskip("pythonfmu", reason="needs the 'fmu' extra")

from vehdyn.fmu import export_fmu  # noqa: E402
from vehdyn.io.scenario import load_scenario  # noqa: E402

T_END = 0.3
H = 0.01
DELTA_SW = 0.4  # [rad] steering-wheel angle held from t = 0 (a left turn at 10 m/s)
CHANNELS = ("yaw_rate", "a_y", "roll", "F_z[fl]", "F_z[rr]", "v_x")

_CHILD = """
import json, sys
import fmpy
import numpy as np
fmu, t_end, h, delta, names = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5].split(",")
inp = np.array([(0.0, delta), (t_end, delta)], dtype=[("time", float), ("delta_sw", float)])
res = fmpy.simulate_fmu(fmu, stop_time=t_end, step_size=h, output_interval=h, input=inp, output=names)
print(json.dumps({n: res[n].tolist() for n in ("time", *names)}))
"""


@pytest.fixture(scope="module")
def fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return export_fmu(
        "vehicle_lfdm_sine_steer", tmp_path_factory.mktemp("fmu") / "vehicle.fmu", t_end=T_END
    )


def test_vehicle_fmu_equals_simulate(fmu: Path) -> None:
    md = fmpy.read_model_description(str(fmu))
    by_name = {v.name: v for v in md.modelVariables}
    # structured signals are one FMI scalar per entry, named like the result columns
    assert by_name["M_brake[rl]"].causality == "input"
    assert by_name["F_z[fl]"].causality == "output"
    assert by_name["F_z[fl]"].unit == "N"
    assert by_name["vehicle.chassis.m"].causality == "parameter"
    with zipfile.ZipFile(fmu) as z:
        spec = json.loads(z.read("resources/vehdyn_fmu.json"))
    assert spec["params"]["road"]["type"] == "FlatRoad"  # the road surface's class travels along

    proc = subprocess.run(
        [sys.executable, "-c", _CHILD, str(fmu), str(T_END), str(H), str(DELTA_SW),
         ",".join(CHANNELS)],
        capture_output=True, text=True, check=False, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    got = json.loads(proc.stdout.strip().splitlines()[-1])

    sc = load_scenario("vehicle_lfdm_sine_steer")
    u0 = dict(
        zip(
            sc.model.inputs.names,
            sc.model.inputs.unpack(np.zeros(len(sc.model.inputs))),
            strict=True,
        )
    )
    u0 |= {"delta_sw": DELTA_SW, "M_drive": np.full(4, 22.0)}
    ref = vehdyn.simulate(sc.model, sc.params, sc.x0, u0, t_end=T_END, dt=sc.dt)
    every = round(H / sc.dt)
    np.testing.assert_allclose(got["time"], np.arange(len(got["time"])) * H, atol=1e-12)
    for name in CHANNELS:
        want = np.asarray(ref[name])[::every]
        # same integrator, same step times t0 + k dt, constant inputs: equal to round-off
        np.testing.assert_allclose(
            got[name], want, rtol=1e-9, atol=1e-9 * max(np.abs(want).max(), 1.0), err_msg=name
        )
    # and the run is not trivial: the car turns left
    assert got["yaw_rate"][-1] > 0.05
