"""The chapter-5 reproduction: registration and its fast parts (the 24 optimisations run in
``vehdyn figures --chapter 5`` and in benchmarks/bench_vertical.py, not here)."""

from __future__ import annotations

import csv

import pytest

from vehdyn.textbook.registry import Reproduction, chapters


def test_chapter_5_is_registered():
    assert 5 in chapters()


def test_basic_tuning_rows_and_figures(tmp_path):
    from vehdyn.textbook import ch5_vertical

    rep = Reproduction(tmp_path)
    ch5_vertical._basic_tuning(rep)
    ch5_vertical._track(rep)
    rows = {r["item"]: r for r in rep.rows}
    assert rows["spring rate c = F_R/x_R, loaded"]["computed"] == "400000"
    assert rows["spring rate c = F_R/x_R, unloaded"]["computed"] == "225000"
    checked = [r for k, r in rows.items() if k.startswith(("comfort integral", "safety integral"))]
    assert len(checked) == 10
    for r in checked:  # numerical criteria against (5.21)/(5.22): trapezoid error < 1e-4
        assert float(r["computed"]) == pytest.approx(float(r["reference"]), rel=1e-4)
    for name in ("fig_5_2_free_vibration.png", "fig_5_4_track.png"):
        assert (tmp_path / name).stat().st_size > 1000
    path = rep.write_csv()
    with path.open() as fh:
        assert len(list(csv.DictReader(fh))) == len(rep.rows)
