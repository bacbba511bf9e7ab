"""``vehdyn manoeuvre``: files written, scenario YAML, one-line errors with exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from vehdyn.cli import main


def test_step_steer_files(tmp_path: Path) -> None:
    out = tmp_path / "step"
    args = ["manoeuvre", "iso7401-step", "--vehicle", "midsize_planar", "--speed", "80",
            "--set", "a_y=1.0", "--out", str(out)]  # fmt: skip
    assert main(args) == 0
    for f in ("results.csv", "results.json", "metrics.json", "metrics.csv", "step_steer.png"):
        assert (out / f).is_file()
    meta = json.loads((out / "metrics.json").read_text())
    assert meta["manoeuvre"] == "iso7401_step"
    assert meta["options"]["v"] == pytest.approx(80 / 3.6)
    assert meta["metrics"]["a_y_steady"] == pytest.approx(1.0, rel=0.01)
    df = pd.read_csv(out / "results.csv")
    assert {"run", "t", "delta_sw", "yaw_rate", "a_y", "beta"} <= set(df.columns)
    units = json.loads((out / "results.json").read_text())["units"]
    assert units["yaw_rate"] == "rad/s"
    assert not list(out.glob(".partial-*"))  # the temporary folder is gone
    try:
        import plotly  # noqa: F401
    except ImportError:  # the 'report' extra is optional
        assert not (out / "report.html").exists()
    else:
        page = (out / "report.html").read_text()
        assert "iso7401_step: midsize_planar" in page
        assert '"name": "yaw_rate"' in page
    assert main(args) == 2  # an existing, non-empty folder is not overwritten silently


def test_scenario_yaml_and_list(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["manoeuvre", "--list"]) == 0
    listed = capsys.readouterr().out
    assert "iso3888-2-highest-speed" in listed
    assert "midsize_planar" in listed
    cfg = tmp_path / "s.yaml"
    cfg.write_text("manoeuvre: braking-straight\nvehicle: midsize_planar\noptions: {v: 20.0}\n")
    assert (
        main(["manoeuvre", "--config", str(cfg), "--out", str(tmp_path / "b"), "--no-plots"]) == 0
    )
    meta = json.loads((tmp_path / "b" / "metrics.json").read_text())
    assert meta["metrics"]["stopping_distance"] > 0


@pytest.mark.parametrize(
    ("argv", "text"),
    [
        (["manoeuvre", "nope", "--vehicle", "midsize_planar"], "manoeuvre 'nope' not found"),
        (["manoeuvre", "iso7401-step", "--vehicle", "nope"], "vehicle 'nope' not found"),
        (
            ["manoeuvre", "iso7401-step", "--vehicle", "midsize_planar", "--set", "bogus=1"],
            "unknown option(s) bogus",
        ),
        (
            ["manoeuvre", "iso7401-step", "--vehicle", "midsize_planar", "--speed", "-5"],
            "--speed = -5",
        ),
        (["manoeuvre", "iso7401-step", "--vehicle", "midsize_planar", "--set", "a_y=0"], "a_y = 0"),
        (
            [
                "manoeuvre",
                "iso4138-constant-radius",
                "--vehicle",
                "midsize_planar",
                "--set",
                "R=-100",
            ],
            "R = -100",
        ),
    ],
)
def test_bad_input_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], text: str
) -> None:
    out = tmp_path / "x"
    assert main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    # the error is one line (the last one; progress messages may precede it), no traceback
    assert text in err.splitlines()[-1]
    assert err.splitlines()[-1].startswith("vehdyn manoeuvre: error:")
    assert "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())  # nothing half-written
