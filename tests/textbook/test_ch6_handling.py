"""Chapter 6.1 with the 3-D vehicle (issue 17): the helpers that read the statements off the
runs, and (``manual``: three vehicle compiles of minutes each) the whole chapter, whose rows
must each hold the notes' statement they stand for."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from vehdyn.textbook import ch6_handling as ch6


def _ramp() -> dict[str, np.ndarray]:
    ay = np.linspace(0.5, 8.0, 200)
    fz = np.stack([4000 - 200 * ay, 4000 + 200 * ay, 3500 - 150 * ay, 3500 + 150 * ay], -1)
    return {"a_y": ay, "F_z": fz, "delta": 0.027 + 1e-3 * ay + 2e-4 * ay**2}


def test_value_at_lateral_acceleration_and_load_difference() -> None:
    ch = _ramp()
    assert ch6._at(ch, "delta", 6.0) == pytest.approx(0.027 + 6e-3 + 2e-4 * 36, rel=1e-4)
    # outer (right) minus inner (left) wheel in a left turn: 2 * 200 * a_y at the front
    assert ch6._load_difference(ch, 0, 6.0) == pytest.approx(2400.0, rel=1e-9)
    assert ch6._load_difference(ch, 1, 6.0) == pytest.approx(1800.0, rel=1e-9)
    # the local gradient of a quadratic: its slope near the middle of the fitted range (the
    # samples in [4, 6] are not exactly centred on 5: 1 %)
    assert ch6._local_gradient(ch, 4.0, 6.0) == pytest.approx(1e-3 + 4e-4 * 5.0, rel=1e-2)


@pytest.mark.manual
def test_chapter_6_1_statements(tmp_path) -> None:
    from vehdyn.textbook.registry import Reproduction

    rep = Reproduction(tmp_path)
    ch6.reproduce(rep)
    rep.write_csv()
    with (tmp_path / "reproduction.csv").open() as fh:
        rows = {r["item"]: r for r in csv.DictReader(fh)}
    assert all(r["kind"] == "computed" for r in rows.values())
    for item, r in rows.items():
        ref = r["reference"]
        if ref.startswith(("> 0", "> 1")):
            assert float(r["computed"]) > float(ref[2]), item
        elif ref.startswith("< 1"):
            assert float(r["computed"]) < 1.0, item
