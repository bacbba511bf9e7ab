"""The reproduction of sections 3.1-3.3 and chapter 4: every printed number is listed beside what
vehdyn computes, and agrees to the precision the notes print it with -- except the rows that
document a typo or a deliberately different reading (listed here, each with its reason)."""

import csv
from decimal import Decimal

import pytest

from vehdyn.textbook import Reproduction, ch3_limits, ch4_lateral

# rows whose reference is printed for comparison but is known not to match (reason)
EXPECTED_DIFFERENT = {
    "as printed (1/c_R* in m, typo)": "Eq. (4.51) as printed is dimensionally wrong",
    "with a2 = 1.40 m (consistent)": "the notes' -257.55 uses 1.45 m",
    "final steering angle arctan(a k_C) vs small-angle": "compares (4.24) with (4.29)",
    "K(4,4) as printed": "Eq. (4.61) typo",
}
# "about" values: the notes round to one figure
TOLERANCE = {"roll angle at the overturning limit": 1.0}


def _tol(item: str, ref: str) -> float:
    for key, tol in TOLERANCE.items():
        if key in item:
            return tol
    if float(ref) == 0.0:
        return 1e-9
    exp = Decimal(ref).as_tuple().exponent
    return 0.5 * 10.0 ** int(exp) * 1.0001  # half a unit of the last printed digit


def _rows(module, tmp_path):
    rep = Reproduction(tmp_path)
    module.reproduce(rep)
    rep.write_csv()
    with (tmp_path / "reproduction.csv").open() as fh:
        return list(csv.DictReader(fh)), rep


def _check(rows):
    checked = 0
    for r in rows:
        if not r["reference"]:
            continue
        if any(k in r["item"] for k in EXPECTED_DIFFERENT):
            assert abs(float(r["computed"]) - float(r["reference"])) > 1e-6, r["item"]
            continue
        tol = _tol(r["item"], r["reference"])
        assert float(r["computed"]) == pytest.approx(float(r["reference"]), abs=tol), r["item"]
        checked += 1
    return checked


def test_chapter3_reproduction(tmp_path):
    rows, rep = _rows(ch3_limits, tmp_path)
    assert _check(rows) == 8  # the eight printed limits of 3.3.1 and 3.3.2
    names = {p.name for p in rep.files}
    for fig in ("fig3_4", "fig3_5", "fig3_6", "fig3_7"):
        assert any(n.startswith(fig) for n in names), fig


@pytest.mark.slow
def test_chapter4_reproduction(tmp_path):
    rows, rep = _rows(ch4_lateral, tmp_path)
    items = " | ".join(r["item"] for r in rows)
    for printed in (
        "space requirement",
        "overturning limit, c_W* = 5",
        "Fig. 4.14",
        "centre of gravity a1",
        "as printed with 1.45 m",
    ):
        assert printed in items, printed
    assert _check(rows) >= 15
    names = {p.name for p in rep.files}
    for fig in (
        "fig4_1_",
        "fig4_3",
        "fig4_5",
        "fig4_7",
        "fig4_9_camber",
        "fig4_9_roll",
        "fig4_11",
        "fig4_12",
        "fig4_14",
        "fig4_trailer",
        "fig4_eigen",
        "fig4_step",
        "fig4_under",
        "fig4_cornering",
    ):
        assert any(n.startswith(fig) for n in names), fig
