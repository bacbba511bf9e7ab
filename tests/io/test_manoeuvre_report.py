"""The interactive report of a manoeuvre result (runs, metrics, verdict, the vehicle's pose)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("plotly", reason="needs the 'report' extra")

from tests.io.test_report import _errors, browser  # noqa: F401  (the chromium fixture)
from vehdyn.core.errors import ConfigError
from vehdyn.manoeuvres.result import ManoeuvreResult
from vehdyn.plot.report import manoeuvre_report_html, write_manoeuvre_report


def _result() -> ManoeuvreResult:
    """Two runs of a steady circle (R = 50 m) at two speeds, with a 3-D pose and wheel loads."""
    runs = {}
    for v in (15.0, 20.0):
        t = np.linspace(0.0, 5.0, 101)
        psi = v / 50.0 * t
        runs[f"v={v:g}"] = {
            "t": t,
            "x": 50 * np.sin(psi), "y": 50 * (1 - np.cos(psi)), "z": np.full_like(t, 0.55),
            "psi": psi, "roll": np.full_like(t, 0.01 * v / 15), "pitch": np.zeros_like(t),
            "v": np.full_like(t, v), "a_y": np.full_like(t, v**2 / 50), "yaw_rate": v / 50 + 0 * t,
            "delta_sw": np.full_like(t, 0.5), "F_z": np.tile([3000.0, 4000.0, 3200.0, 4200.0], (t.size, 1)),
        }  # fmt: skip
    return ManoeuvreResult(
        name="iso4138_constant_radius", vehicle="test_car", options={"R": 50.0}, runs=runs,
        table=[], metrics={"a_y_max": 7.9, "understeer_gradient": 0.0021, "note": "hand-made"},
        passed=True,
    )  # fmt: skip


def _payload(page: str) -> dict:
    m = re.search(r'<script type="application/json" id="vehdyn-data">(.*?)</script>', page, re.S)
    assert m is not None
    return json.loads(m.group(1).replace("<\\/", "</"))


def test_content_runs_metrics_pose() -> None:
    res = _result()
    page = manoeuvre_report_html(res, run="v=20", geometry={"length": 4.6, "width": 1.8})
    d = _payload(page)
    assert d["title"] == "iso4138_constant_radius: test_car"
    names = [p["name"] for p in d["panels"]]
    assert names == ["delta_sw", "v", "a_y", "yaw_rate", "roll", "y", "F_z"]
    a_y = next(p for p in d["panels"] if p["name"] == "a_y")
    # the shown run first, the other run of the same length overlaid
    assert [v[0] for v in a_y["traces"][0]["values"]] == [pytest.approx(8.0), pytest.approx(4.5)]
    fz = next(p for p in d["panels"] if p["name"] == "F_z")
    assert [tr["label"] for tr in fz["traces"]] == ["F_z[fl]", "F_z[fr]", "F_z[rl]", "F_z[rr]"]
    assert fz["unit"] == "N"
    metrics = {row[0]: row[1] for row in d["metrics"]}
    assert metrics["verdict"] == "passed"
    assert float(metrics["a_y_max"]) == pytest.approx(7.9)
    assert metrics["note"] == "hand-made"
    views = [b["view"] for b in d["bodies"]]
    assert views == ["plan", "3d"]  # the vehicle's roll/pitch channels give the 3-D pose
    body3d = d["bodies"][1]
    assert body3d["roll"][0] == pytest.approx(0.01 * 20 / 15)
    assert body3d["front"] - body3d["rear"] == pytest.approx(4.6)


def test_bad_run_and_channel_are_one_line_errors(tmp_path: Path) -> None:
    res = _result()
    with pytest.raises(ConfigError, match=r"run 'v=99' not in manoeuvre .* runs: v=15, v=20$"):
        manoeuvre_report_html(res, run="v=99")
    with pytest.raises(ConfigError, match=r"channel 'nope' not in run 'v=15'"):
        manoeuvre_report_html(res, channels=["a_y", "nope"])
    path = write_manoeuvre_report(res, tmp_path / "r.html")
    with pytest.raises(ConfigError):
        write_manoeuvre_report(res, path)  # exists, no overwrite
    assert not list(tmp_path.glob("*.part"))


def test_manoeuvre_report_in_browser(browser, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]  # noqa: F811
    res = _result()
    path = write_manoeuvre_report(res, tmp_path / "manoeuvre.html")
    browser.get(path.as_uri())
    js = browser.execute_script
    traces = js("return document.getElementById('histories').data.map(d => d.name)")
    assert "a_y" in traces
    assert "F_z[rr]" in traces
    js("window.vehdynReport.setCursor(50)")
    x = js("return document.getElementById('view3d').data[0].x")
    assert np.mean(x) == pytest.approx(float(res.runs["v=15"]["x"][50]), abs=1e-9)
    browser.save_screenshot(str(tmp_path / "manoeuvre.png"))
    assert _errors(browser) == []
