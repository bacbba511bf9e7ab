"""The vehicle reproduces its golden trajectories (``data/vehicle_golden.npz``).

The file holds trajectories computed with main's formulation at commit 7c47883 (generic jvp
kinematics of both axles, dense 10 x 10 assembly; see ``make_golden.py`` for the scenarios and
provenance).  The reformulations for speed (closed-form strut kinematics, per-axle derivatives,
block-structured mass matrix) must give the same motion up to round-off.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.vehicle import make_golden
from vehdyn.models import vehicle as veh

GOLD = np.load(Path(__file__).parent / "data" / "vehicle_golden.npz")


def _scale(ref):
    # per-state scale: the largest magnitude of that state over the run, floored where a state
    # stays near zero (1e-3 of its unit: m, rad, m/s, rad/s)
    return np.maximum(np.max(np.abs(ref), axis=0), 1e-3)


# the axle-table case compiles for ~70 s of CPU (2-D table interpolation with its derivatives)
# and builds its table for ~15 s: outside make test (pytest -m manual); its per-axle AD path is
# checked in make test against the closed-form strut (test_vehicle_corner_motion) and its
# assembly against the general assembler (tests/multibody/test_floating_base.py)
@pytest.mark.parametrize("case", ["strut", pytest.param("table", marks=pytest.mark.manual)])
def test_trajectory_matches_golden(case):
    data = veh.load_vehicle("lfdm_sedan") if case == "strut" else make_golden.table_data()
    t_end = 1.2 if case == "strut" else 0.4
    x0, x, y = make_golden.run_case(data, t_end)
    np.testing.assert_allclose(x0, GOLD[f"{case}_x0"], rtol=1e-12, atol=1e-14)
    ref = GOLD[f"{case}_x"]
    # the reformulated sums differ from the reference by round-off (~1e-16 relative per
    # operation); over 1200 RK4 steps of a stable, non-chaotic manoeuvre it grows to 1.8e-13 of
    # a state's range and 1.2e-12 of an output's (measured: susp_rate[rr], a_z); 1e-9 leaves
    # room for other orderings, while a modelling change (a dropped term, a sign) moves states
    # by far more than 1e-6 of their range
    err = np.max(np.abs(x - ref) / _scale(ref), axis=0)
    assert np.max(err) < 1e-9, (np.argmax(err), np.max(err))
    yref = GOLD[f"{case}_y"]
    erry = np.max(np.abs(y - yref) / np.maximum(np.max(np.abs(yref), axis=0), 1e-3), axis=0)
    assert np.max(erry) < 1e-9, (np.argmax(erry), np.max(erry))
