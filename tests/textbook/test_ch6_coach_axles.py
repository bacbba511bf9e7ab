"""Chapter 6.2 (the coach of Table 6.1) and 6.3 (three rear axles), issue 17.

In the suite: the lift-off detection (closed forms), the Table 6.1 echo rows, the roll steer of
Fig. 6.6 from the coach's axle tables, the rear-axle kinematics of Fig. 6.9 from the hardpoints,
and the statement rows of Figs. 6.8 and 6.10 on stand-in runs (the 3-D vehicle runs are
minutes of compiles each).  ``manual``: both modules with the real runs, every row checked
against the notes' statement it stands for.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from vehdyn.textbook import ch6_axles, ch6_coach
from vehdyn.textbook.registry import Reproduction


class _NoFiles(Reproduction):
    """Records rows, draws nothing (the figures have their own test)."""

    def save_figure(self, fig: Any, name: str) -> Path:
        return self.path(f"{name}.png")


def _rows(rep: Reproduction) -> dict[str, dict[str, str]]:
    return {r["item"]: r for r in rep.rows}


# -- lift-off detection -------------------------------------------------------------------------


def test_lift_off_time_and_corner() -> None:
    t = np.linspace(0.0, 2.0, 201)
    fz = np.tile([30e3, 30e3, 40e3, 40e3], (t.size, 1))
    fz[:, 0] = 30e3 * (1.0 - t)  # fl reaches 1 % of its static load at t = 0.99 s
    fz[:, 2] = 40e3 * (1.0 - 0.5 * t)  # rl would only at t = 1.98 s
    assert ch6_coach.lift_off(t, fz) == (pytest.approx(1.0), "fl")  # first sample below 1 %
    assert ch6_coach.lift_off(t, np.tile([1.0, 1.0, 1.0, 1.0], (5, 1))) is None


# -- 6.2.1, 6.2.2 -------------------------------------------------------------------------------


def test_table_6_1_rows_echo_the_printed_data(tmp_path) -> None:
    rep = Reproduction(tmp_path)
    ch6_coach._table_6_1(rep)
    assert len(rep.rows) == 14
    for r in rep.rows:
        assert r["kind"] == "input", r["item"]
        assert float(r["computed"]) == pytest.approx(float(r["reference"]), abs=1e-9), r["item"]


def test_fig_6_6_roll_steer_rows(tmp_path, monkeypatch) -> None:
    import vehdyn.analysis.roll_steer as rsm
    from vehdyn.plot import chapter6

    # the roll steer itself is tested against the hardpoint loop closure in
    # tests/vehicle/test_vehicle_presets.py (a compile of a minute); here the rows, on the
    # slopes docs/vehicle.md gives (front -0.011, rear +0.173 rad/rad) and a cubic term
    def stand_in(data: Any, roll: Any) -> dict[str, np.ndarray]:
        phi = np.asarray(roll)
        return {"roll": phi, "front": -0.011 * phi, "rear": 0.173 * phi + 0.5 * phi**3}

    monkeypatch.setattr(rsm, "roll_steer", stand_in)
    monkeypatch.setattr(chapter6, "fig6_6", lambda *a, **k: None)
    rep = _NoFiles(tmp_path)
    ch6_coach._roll_steer(rep)
    rows = _rows(rep)
    front = float(rows["6.2.2 roll steer of the front axle, d delta / d roll"]["computed"])
    rear = float(rows["6.2.2 roll steer of the rear axle, d delta / d roll"]["computed"])
    assert front == pytest.approx(-0.011, rel=1e-6)  # linear: the fit is exact (6 digits)
    # the cubic's least-squares slope over |roll| <= 2 deg adds 0.5 * 0.6 * (2 deg)^2 ~ 4e-4
    assert rear == pytest.approx(0.173, abs=1e-3)
    assert float(rows["6.2.2 roll steer rear / front (magnitudes)"]["computed"]) > 10.0


# -- 6.2.4 on stand-in runs --------------------------------------------------------------


def _step_channels(scale: float, overshoot: float, lift: bool) -> dict[str, np.ndarray]:
    """A second-order-like step response: steady ``scale``, peak ``1 + overshoot`` times it."""
    t = np.linspace(0.0, 5.0, 501)
    d_sw = np.clip((t - 0.5) / 0.125, 0.0, 1.0)
    tau = np.clip(t - 0.6, 0.0, None)
    shape = 1.0 - np.exp(-3.0 * tau) * (np.cos(4.0 * tau) - overshoot * 3.0 * np.sin(4.0 * tau))
    shape[t < 0.6] = 0.0
    fz = np.tile([30e3, 30e3, 40e3, 40e3], (t.size, 1)).astype(float)
    fz[:, 0] -= 20e3 * shape * scale
    if lift:
        fz[:, 0] = np.maximum(fz[:, 0] - 10e3 * shape, 0.0)
    return {
        "t": t, "delta_sw": d_sw, "a_y": 3.5 * shape, "yaw_rate": 0.15 * shape * scale,
        "beta": -0.01 * shape, "roll": 0.03 * scale * shape, "F_z": fz,
    }  # fmt: skip


def test_step_steer_rows_on_stand_in_runs(tmp_path, monkeypatch) -> None:
    from vehdyn.plot import chapter6

    runs = {"empty": _step_channels(1.0, 0.1, False), "laden": _step_channels(1.5, 0.2, True)}
    monkeypatch.setattr(ch6_coach, "step_runs", lambda t_end=ch6_coach.T_END: runs)
    monkeypatch.setattr(chapter6, "fig6_8", lambda *a, **k: None)
    rep = _NoFiles(tmp_path)
    ch6_coach._step_steer(rep)
    rows = _rows(rep)
    assert float(rows["6.2.4 steady roll angle, laden / empty"]["computed"]) == pytest.approx(
        1.5, rel=1e-3
    )  # the stand-ins' roll scales by 1.5; their transients have decayed to ~4e-5 at t = 4 s
    assert rows["6.2.4 steady roll angle, laden / empty"]["reference"] == "1.5"
    for n in ("a_y", "yaw_rate", "beta"):
        assert float(rows[f"6.2.4 overshoot of {n}, laden minus empty"]["computed"]) > 0.0
    empty = "6.2.4 step steer 90 deg, empty: smallest wheel load / its static load (no wheel"
    assert empty + " lifts off)" in rows
    lifted = "6.2.4 step steer 135 deg, laden: first wheel lift-off (fl), time after the start"
    lifted += " of the step"
    assert 0.0 < float(rows[lifted]["computed"]) < 4.5
    assert all(r["kind"] == "computed" for r in rep.rows)


class _Result:
    """Stand-in for a manoeuvre result: the run and the metrics the rows use."""

    def __init__(self, ch: dict[str, np.ndarray], ug: float) -> None:
        self.runs = {"constant_radius": ch}
        self.metrics = {"understeer_gradient_deg_per_g": ug, "a_y_max": float(ch["a_y"][-1])}


# -- 6.3 ----------------------------------------------------------------------------------------


def test_fig_6_9_roll_support_of_the_three_arms(tmp_path) -> None:
    rep = _NoFiles(tmp_path)
    ch6_axles._kinematics(rep)
    rows = _rows(rep)
    rc = {
        v: float(rows[f"6.3 rear roll-centre height at the design position, {v}"]["computed"])
        for v in ch6_axles.AXLES
    }
    # trailing arm: axis along y at the wheel-centre height band -> roll centre on the ground
    # (the contact point moves vertically; 5 mm for the camber0/toe0 of the design position)
    assert abs(rc["trailing arm"]) < 5e-3
    # single wishbone: instant centre = the pivot axis (y 0.15, z 0.25): the pole line from the
    # contact point (y 0.74 + camber offset, z 0) through it meets y = 0 at 0.25 * 0.74 / 0.59
    # = 0.314 m (the static camber moves the contact point by ~3 mm: 5 mm)
    assert rc["single wishbone"] == pytest.approx(0.25 * 0.74 / 0.59, abs=5e-3)
    share = rows[
        "6.3 roll support of the semi-trailing arm between trailing arm (0) and single wishbone "
        "(1): roll-centre height share"
    ]
    assert 0.0 < float(share["computed"]) < 1.0
    cam = {
        v: float(rows[f"6.3 rear outer wheel's camber to the road per body roll, {v}"]["computed"])
        for v in ch6_axles.AXLES
    }
    # trailing arm: the wheel rolls with the body (axis along y: no camber gain; 1 %)
    assert cam["trailing arm"] == pytest.approx(1.0, abs=0.01)
    # NOT_REPRODUCED quotes these to two digits
    assert cam["semi-trailing arm"] == pytest.approx(0.51, abs=0.01)
    assert cam["single wishbone"] == pytest.approx(-0.26, abs=0.01)


def _car(ug: float, rear_share: float, roll: float) -> dict[str, np.ndarray]:
    """Stand-in quasi-steady run: linear steer, roll and load transfer, a rear-slip share."""
    ay = np.linspace(0.5, 8.0, 151)
    dfz = 400.0 * ay  # total load transfer [N]
    fz = np.stack([4e3 - (1 - rear_share) * dfz / 2, 4e3 + (1 - rear_share) * dfz / 2,
                   3.5e3 - rear_share * dfz / 2, 3.5e3 + rear_share * dfz / 2], -1)  # fmt: skip
    slip = np.stack([0.01 * ay] * 2 + [0.02 * ay * rear_share] * 2, -1)  # rear saturates if > 0.5
    return {"a_y": ay, "F_z": fz, "delta_sw": 16 * (0.027 + ug * ay), "roll": roll * ay,
            "beta": -0.002 * ay, "slip_y": slip}  # fmt: skip


def test_rear_axle_cornering_rows_on_stand_in_runs(tmp_path, monkeypatch) -> None:
    from vehdyn.plot import chapter6

    cars = {
        "semi-trailing arm": (_car(1.0e-3, 0.5, 0.010), 1.0),
        "single wishbone": (_car(0.8e-3, 0.6, 0.009), 0.8),
        "trailing arm": (_car(1.2e-3, 0.4, 0.012), 1.2),
    }
    res = {v: _Result(ch, ug) for v, (ch, ug) in cars.items()}
    monkeypatch.setattr(ch6_axles, "cornering_runs", lambda t_end=ch6_axles.T_END: res)
    monkeypatch.setattr(chapter6, "fig6_1", lambda *a, **k: None)
    rep = _NoFiles(tmp_path)
    ch6_axles._cornering(rep)
    rows = _rows(rep)
    assert _check_statements(rows) == []  # the stand-ins behave as the notes say
    r = rows["6.3 rear wheel-load difference at a_y = 6 m/s^2, single wishbone / semi-trailing arm"]
    assert float(r["computed"]) == pytest.approx(0.6 / 0.5, rel=1e-6)  # linear stand-ins
    r = rows["6.3 roll angle at a_y = 6 m/s^2, trailing arm / semi-trailing arm"]
    assert float(r["computed"]) == pytest.approx(1.2, rel=1e-6)


def test_rear_axle_variants_keep_the_wheel_rates() -> None:
    from vehdyn.io.kinematics import load_hardpoints
    from vehdyn.kinematics.sweep import sweep_travel

    s = np.linspace(-0.02, 0.02, 3)
    ratios = {
        v: (float(sw["spring_ratio"][1]), float(sw["damper_ratio"][1]))
        for v, (hp, _) in ch6_axles.AXLES.items()
        for sw in [sweep_travel(load_hardpoints(hp), s)]
    }
    ref = ratios["semi-trailing arm"]
    for v, r in ratios.items():  # seats moved for these ratios to 4 digits (provenance)
        np.testing.assert_allclose(r, ref, rtol=1e-3, err_msg=v)


def test_figures_draw(tmp_path) -> None:
    from vehdyn.plot.chapter6 import fig6_1, fig6_6, fig6_8, fig6_9

    rep = Reproduction(tmp_path)
    runs = {"empty": _step_channels(1.0, 0.1, False), "laden": _step_channels(1.5, 0.2, True)}
    rep.save_figure(fig6_8(runs, styles={"empty": "--"}, labels={}, title="t"), "f8")
    rs = {"roll": np.linspace(-0.1, 0.1, 5), "front": np.zeros(5), "rear": np.linspace(-1, 1, 5)}
    rep.save_figure(fig6_6(rs, title="t"), "f6")
    ch = _car(1e-3, 0.5, 0.01)
    rep.save_figure(fig6_1({"a": ch}, title="t", rear_load_difference=True), "f10")
    s = np.linspace(-0.08, 0.08, 5)
    sw = dict.fromkeys(("travel", "roll_center_z", "camber", "toe", "cp_y"), s)
    rep.save_figure(fig6_9({"a": sw}, styles={}, title="t"), "f9")
    assert all(p.stat().st_size > 1000 for p in rep.files)


# -- the real runs (manual: compiles of minutes) --------------------------------------------------


def _check_statements(rows: dict[str, dict[str, str]]) -> list[str]:
    """The rows whose computed value contradicts the notes' statement (reference)."""
    tests = {
        "> 0": lambda v: v > 0.0,
        "< 0": lambda v: v < 0.0,
        "> 1": lambda v: v > 1.0,
        "< 1": lambda v: v < 1.0,
        "between 0 and 1": lambda v: 0.0 < v < 1.0,
    }
    bad = []
    for item, r in rows.items():
        for head, ok in tests.items():
            if r["reference"].startswith(head) and not ok(float(r["computed"])):
                bad.append(item)
    return bad


NOT_MET = {
    # vehdyn's linear-range understeer order is the opposite of the notes' (the camber gain of
    # the axles; listed in ch6_axles.NOT_REPRODUCED)
    "6.3 understeer gradient, trailing arm minus semi-trailing arm",
    "6.3 understeer gradient, single wishbone minus semi-trailing arm",
    "6.3 steering-wheel angle at a_y = 6 m/s^2, trailing arm / semi-trailing arm",
    # the single wishbone spins past its limit, but at the peak a_y the front slips more
    "6.3 front / rear slip angle at the limit a_y_max, single wishbone",
}
"""Rows whose statement vehdyn does not reproduce (the report says so and why)."""


@pytest.mark.manual
def test_chapter_6_2_and_6_3_statements(tmp_path) -> None:
    rep = Reproduction(tmp_path)
    ch6_coach.reproduce(rep)
    ch6_axles.reproduce(rep)
    rep.write_csv()
    with (tmp_path / "reproduction.csv").open() as fh:
        rows = {r["item"]: r for r in csv.DictReader(fh)}
    assert all(math.isfinite(float(r["computed"])) for r in rows.values())
    assert set(_check_statements(rows)) == NOT_MET
