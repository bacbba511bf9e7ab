"""The five-variant study of section 5.5.2 (``vehdyn.analysis.ride_study``), shortened.

``manual``: the study's composition (vehicle with the comfort corner, two seats, the powertrain
on mounts) compiles for ~3 min on the 2-core machine; ``vehdyn figures --chapter 5`` runs the
full 20 s study.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from vehdyn.analysis import ride_study as rs

pytestmark = pytest.mark.manual


def test_each_variant_switches_exactly_its_sub_system():
    """The parameters of the five variants differ from the standard car's in the switched
    sub-system only (and the rigid merge of the mass it removes)."""
    v = {n: rs.variant(n)["params"] for n in rs.VARIANTS}
    c = {n: p.vehicle.comfort for n, p in v.items()}
    assert float(c["standard"].friction.F_c) > 0.0
    assert float(c["- friction"].friction.F_c) == 0.0
    assert float(c["- comfort bushings"].bushing.on) == 0.0
    assert float(c["standard"].bushing.on) == 1.0
    for n in rs.VARIANTS:
        assert float(c[n].top_mount) == 1.0  # elastic top mounts in every variant
    assert float(v["- seat model"].seat_driver.on) == 0.0
    assert float(v["- engine mounts"].engine.on) == 0.0
    # the powertrain on mounts takes the drive reaction; merged, the chassis does
    assert float(c["standard"].chassis_reaction) == 0.0
    assert float(c["- engine mounts"].chassis_reaction) == 1.0
    m = {n: float(p.vehicle.vehicle.chassis.m) for n, p in v.items()}
    assert m["- friction"] == m["standard"] == m["- comfort bushings"]
    assert m["- engine mounts"] > m["standard"]  # the powertrain merged into the chassis


def test_short_study_runs_all_variants_in_one_batch():
    """3 s of the study: every variant finite, the same static wheel loads (the spring preloads
    carry the attached loads in every variant), and each switched sub-system changes the
    seat-rail accelerations."""
    res = rs.run_study(dataclasses.replace(rs.StudySetup(), t_end=3.0, t_settle=1.0))
    assert res.names == rs.VARIANTS
    assert np.all(np.isfinite(res.a_rail))
    assert np.all(np.isfinite(res.F_z))
    # 1 %: the variants' masses differ only by where the occupants and the powertrain sit
    # (merged rigidly or on seats and mounts); the static axle loads stay the same
    tot = res.F_z_static.sum(axis=1)
    np.testing.assert_allclose(tot, tot[0], rtol=0.01)
    ref = res.a_rail[0]
    for k in range(1, len(rs.VARIANTS)):
        d = np.max(np.abs(res.a_rail[k] - ref)) / np.max(np.abs(ref))
        assert d > 1e-3, (res.names[k], d)  # every sub-system acts
