"""Regenerate ``data/vehicle_golden.npz``: reference trajectories of the full vehicle.

Provenance: generated once from main at commit 7c47883 (before the vehicle speed work, the
``evaluate`` of that commit: generic jvp kinematics, dense 10 x 10 assembly and Cholesky) by
``PYTHONPATH=src python tests/vehicle/make_golden.py``.  Do NOT regenerate it after changing the
dynamics: ``test_vehicle_golden.py`` checks that later formulations reproduce it.

Exception (branch ``presets``, merged with ``vspeed`` e099c59): the ``table`` case was
regenerated once with the merged code, because the presets work corrected the statics of
cambered/toed table corners (contact points off the wheel centres in ``static_wheel_loads``,
wheel-centre height ``r0 cos(gamma) - dz``, spring preloads with the contact lever and the
coupled travels of solid axles): the static equilibrium the run starts from moved by ~1e-6.
The ``strut`` case is unchanged (those corrections vanish without toe and camber; it still
matches the 7c47883 trajectory to 1e-9).

Two scenarios of ``lfdm_sedan`` (RK4, 1 ms, saved every 20 ms):

* ``strut``: the preset (vertical struts) from the static equilibrium at 20 m/s, a steering
  sine (lane change), a brake pulse on the left wheels and drive torque on the front, a side
  wind, 1.2 s;
* ``table``: the same with the mid-size car's double-wishbone front axle table (coarse grid),
  0.4 s (the 2-D table path of the kinematics).
"""

from __future__ import annotations

from pathlib import Path

import jax
import numpy as np

from vehdyn.core.simulate import make_simulator
from vehdyn.models import vehicle as veh

OUT = Path(__file__).parent / "data" / "vehicle_golden.npz"
DT, SAVE = 1e-3, 20


def scenario_inputs(model, t_end):
    t = np.linspace(0.0, t_end, 61)
    steer = 0.6 * np.sin(2 * np.pi * t / 1.2) * (t > 0.1)
    brake = np.where((t > 0.3) & (t < 0.8), 600.0, 0.0)
    m_b = np.stack([brake, 0 * brake, 0.5 * brake, 0 * brake], axis=1)
    m_d = np.stack([60 + 0 * t, 60 + 0 * t, 0 * t, 0 * t], axis=1)
    return veh.input_table(model, t, delta_sw=steer, M_brake=m_b, M_drive=m_d, wind=[0.0, 3.0])


def table_data():
    from vehdyn.io.config import load_params
    from vehdyn.io.kinematics import load_hardpoints
    from vehdyn.kinematics.axle_table import build_axle_table
    from vehdyn.kinematics.data import STEERING, hardpoint_path
    from vehdyn.kinematics.steering import RackPinionParams

    name = "midsize_front_double_wishbone"
    hp = load_hardpoints(name)
    rack = load_params(RackPinionParams, hardpoint_path(STEERING[name]))
    stroke = float(rack.rack_stroke)
    table = build_axle_table(hp, travel=(-0.08, 0.08), n_s=9, rack=(-stroke, stroke), n_u=5)
    data = veh.load_vehicle("lfdm_sedan")
    return data.replace(front=data.front.replace(kin=table))


def run_case(data, t_end):
    m = veh.MODEL
    p = veh.vehicle_params(data)
    eq = veh.static_equilibrium(m, p, v=20.0)
    run = jax.jit(make_simulator(m, t_end=t_end, dt=DT, save_every=SAVE))
    tr = run(p, eq["x0"], scenario_inputs(m, t_end))
    assert int(tr.fail_step) < 0
    return np.asarray(eq["x0"]), np.asarray(tr.x), np.asarray(tr.y)


def main() -> None:
    out = {}
    for name, data, t_end in (
        ("strut", veh.load_vehicle("lfdm_sedan"), 1.2),
        ("table", table_data(), 0.4),
    ):
        x0, x, y = run_case(data, t_end)
        out[f"{name}_x0"], out[f"{name}_x"], out[f"{name}_y"] = x0, x, y
    np.savez_compressed(OUT, **out)


if __name__ == "__main__":
    main()
