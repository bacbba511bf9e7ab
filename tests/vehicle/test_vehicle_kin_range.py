"""A wheel travel outside the corner kinematics ends a strict run with a one-line error.

Issue 13: "kinematic table out of range during a run -> a clear error with the corner and the
travel, not NaN".  :attr:`vehdyn.Model.result_check` of the vehicle model runs
:func:`~vehdyn.models.vehicle.checks.check_travel_range` after a strict ``simulate``.
"""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn import simulate
from vehdyn.core.errors import SimulationError
from vehdyn.models import vehicle as veh
from vehdyn.road.base import FlatRoad

DATA = veh.load_vehicle("lfdm_sedan")
T_END, DT = 0.4, 1e-3


def _run(data: veh.VehicleData, *, strict: bool = True):  # type: ignore[no-untyped-def]
    p = veh.vehicle_params(data, road=FlatRoad(mu=1.0))
    eq = veh.static_equilibrium(veh.MODEL, p, v=15.0)
    # a steering-wheel step of 90 deg at 15 m/s rolls the body by a few centimetres of travel
    u = veh.input_table(
        veh.MODEL, [0.0, 0.05, 0.1, 10.0], delta_sw=[0.0, 0.0, np.pi / 2, np.pi / 2]
    )
    return simulate(veh.MODEL, p, eq["x0"], u, t_end=T_END, dt=DT, save_every=10, strict=strict)


def test_travel_outside_the_kinematics_is_named() -> None:
    ok = _run(DATA)
    s_max = float(np.abs(np.asarray(ok["travel"])).max())
    assert 2e-3 < s_max < 0.15  # within lfdm_sedan's +-0.15 m
    # the same car with kinematics valid only to half the travel it reaches
    kin = DATA.front.kin.replace(s_min=-s_max / 2, s_max=s_max / 2)
    narrow = DATA.replace(front=DATA.front.replace(kin=kin))
    with pytest.raises(SimulationError) as err:
        _run(narrow)
    msg = str(err.value)
    assert "\n" not in msg
    assert msg.startswith("corner f"), msg
    assert "outside the kinematics range" in msg
    assert "at t = " in msg
    # a non-strict run returns the result for inspection, as for any other failure
    assert np.isfinite(np.asarray(_run(narrow, strict=False)["travel"])).all()
