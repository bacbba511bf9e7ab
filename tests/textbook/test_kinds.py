"""The honest report (issue 17): every row of ``reproduction.csv`` says what it is (``kind``),
only ``computed`` rows count as reproductions, and every chapter lists what it leaves out.

The known echo rows (issue 17: hydro-mount data, Ω0, ISO class C Gd(n0), the Fig. 4.14 δ0, the
eigenvalue sum, the Ackermann drive-force zeros, the random road's mean and mean square) are
checked by name.  The expensive parts of chapters 4 and 5 (simulations, the 24 optimisations)
are cut short or replaced by stand-ins: the kinds do not depend on the computed values.
"""

from __future__ import annotations

import ast
import csv
import dataclasses
from pathlib import Path
from typing import Any

import pytest

from vehdyn.core.errors import ConfigError
from vehdyn.textbook import KINDS, Reproduction, chapters, not_reproduced, summary
from vehdyn.textbook import registry as reg

TEXTBOOK = Path(reg.__file__).parent


class _StopError(Exception):
    """Raised by a stand-in to end a chapter function after the rows of interest."""


class _NoFiles(Reproduction):
    """Records rows, draws nothing (figures are not what these tests are about)."""

    def save_figure(self, fig: Any, name: str) -> Path:
        return self.path(f"{name}.png")


class _NoFigures:
    """Stand-in for a ``vehdyn.plot`` chapter module: every figure function returns None."""

    def __getattr__(self, name: str) -> Any:
        return lambda *a, **k: None


def _kinds(rep: Reproduction) -> dict[str, str]:
    return {r["item"]: r["kind"] for r in rep.rows}


# -- the registry -------------------------------------------------------------------------------


def test_kind_is_required_and_validated(tmp_path):
    rep = Reproduction(tmp_path)
    with pytest.raises(TypeError, match="kind"):
        rep.add("x", computed=1.0, unit="-", source="s")  # type: ignore[call-arg]
    with pytest.raises(ConfigError) as e:
        rep.add("x", computed=1.0, unit="-", source="s", kind="echo")
    assert "'echo'" in str(e.value)
    assert "computed" in str(e.value)
    assert "\n" not in str(e.value)
    assert rep.rows == []  # nothing half-recorded


def test_kind_column_and_counts(tmp_path):
    rep = Reproduction(tmp_path)
    for k, n in (("computed", 3), ("input", 2), ("identity", 1)):
        for i in range(n):
            rep.add(f"{k} {i}", computed=float(i), unit="-", source="s", kind=k)
    assert rep.counts() == {"computed": 3, "input": 2, "identity": 1, "derived": 0}
    with rep.write_csv().open() as fh:
        rows = list(csv.DictReader(fh))
    assert [r["kind"] for r in rows] == ["computed"] * 3 + ["input"] * 2 + ["identity"]


def test_summary_counts_only_computed_rows(tmp_path):
    rep = Reproduction(tmp_path)
    rep.add("a", computed=1.0, unit="-", source="s", kind="computed")
    rep.add("b", computed=1.0, unit="-", source="s", kind="input")
    rep.add("c", computed=1.0, unit="-", source="s", kind="identity")
    rep.add("d", computed=1.0, unit="-", source="s", kind="derived")
    line = summary(6, rep)
    assert line.startswith("chapter 6: 1 numbers reproduced (computed;")
    assert "1 input, 1 identity, 1 derived" in line
    assert f"{len(not_reproduced(6))} printed items not reproduced" in line


# -- every call site in the chapter modules -----------------------------------------------------


def _add_calls(path: Path) -> list[ast.Call]:
    tree = ast.parse(path.read_text())
    return [
        n
        for n in ast.walk(tree)
        if isinstance(n, ast.Call)
        and isinstance(n.func, ast.Attribute)
        and n.func.attr == "add"
        and isinstance(n.func.value, ast.Name)
        and n.func.value.id == "rep"
    ]


def _literal_kinds(node: ast.expr) -> set[str]:
    """The kinds a ``kind=`` expression can take: a string or a conditional of strings."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return {node.value}
    if isinstance(node, ast.IfExp):
        return _literal_kinds(node.body) | _literal_kinds(node.orelse)
    raise AssertionError(f"line {node.lineno}: kind must be a literal, not {ast.unparse(node)}")


@pytest.mark.parametrize("path", sorted(TEXTBOOK.glob("ch*_*.py")), ids=lambda p: p.name)
def test_every_call_site_names_a_valid_kind(path):
    calls = _add_calls(path)
    assert calls, path.name
    for c in calls:
        kw = {k.arg: k.value for k in c.keywords}
        assert "kind" in kw, f"{path.name}:{c.lineno}: rep.add without kind"
        assert _literal_kinds(kw["kind"]) <= set(KINDS), f"{path.name}:{c.lineno}"


@pytest.mark.parametrize("chapter", sorted(chapters()))
def test_every_chapter_lists_what_it_does_not_reproduce(chapter, tmp_path):
    items = not_reproduced(chapter)
    assert items
    assert all(isinstance(s, str) and s.strip() and "\n" not in s for s in items)
    p = Reproduction(tmp_path).write_not_reproduced(items)
    assert p.read_text().count("\n- ") == len(items)


# -- the known echo rows, by name ---------------------------------------------------------------


def test_chapter6_rows_and_cli_summary(tmp_path, capsys, monkeypatch):
    from vehdyn.cli.main import main
    from vehdyn.textbook import ch6_axles, ch6_coach, ch6_handling

    # the 3-D vehicle runs of 6.1-6.3 (compiles of minutes) are tested in
    # tests/textbook/test_ch6_handling.py and test_ch6_coach_axles.py; here the random-road
    # rows, the coach's Table 6.1 echo rows and the summary line
    monkeypatch.setattr(ch6_handling, "reproduce", lambda rep: None)
    monkeypatch.setattr(ch6_axles, "reproduce", lambda rep: None)
    monkeypatch.setattr(ch6_coach, "reproduce", ch6_coach._table_6_1)
    out = tmp_path / "f6"
    assert main(["figures", "--chapter", "6", "--out", str(out)]) == 0
    with (out / "reproduction.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    kinds = {r["item"]: r["kind"] for r in rows}
    assert all(k in KINDS for k in kinds.values())
    assert kinds["reference frequency Ω0"] == "input"
    assert kinds["ISO class C: Gd(n0)"] == "input"
    assert kinds["mean square, Eq. (6.8), band 0.063-62.8 rad/m"] == "identity"
    assert kinds["mean value, Eq. (6.3)"] == "identity"
    assert kinds["fitted waviness w"] == "computed"
    assert kinds["6.2.1 Table 6.1, laden coach: Theta_xz"] == "input"
    n_computed = sum(k == "computed" for k in kinds.values())
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith(f"chapter 6: {n_computed} numbers reproduced (computed;")
    assert n_computed < len(rows)  # the other kinds are not counted as reproductions
    listed = (out / "not_reproduced.txt").read_text()
    assert all(f"- {s}\n" in listed for s in not_reproduced(6))


def test_chapter3_limits_all_computed(tmp_path):
    from vehdyn.textbook import ch3_limits

    rep = _NoFiles(tmp_path)
    ch3_limits.reproduce(rep)
    assert rep.counts() == {"computed": 25, "input": 0, "identity": 0, "derived": 0}


def test_chapter2_echo_rows(tmp_path):
    from vehdyn.io.config import load_preset
    from vehdyn.textbook import ch2_tire
    from vehdyn.tire import TMeasyParams

    rep = Reproduction(tmp_path)
    p = load_preset(TMeasyParams, "tire", ch2_tire.TIRES["car"])
    ch2_tire._numbers(rep, "car", p)
    kinds = _kinds(rep)
    assert kinds["car: tire width b"] == "input"
    # the TMeasy laws pass through their own parameters
    for item in (
        "car: radial stiffness of the wheel-load law at F_z^N",
        "car: radial stiffness of the wheel-load law at 2 F_z^N",
        "car: bore torque limit B F_x^S / 4 at F_z^N",
        "car: pure-slip F_x^M at s_x^M, F_z^N (combined model)",
        "car: pure-slip F_y^M at s_y^M, F_z^N (combined model)",
    ):
        assert kinds[item] == "identity", item
    assert kinds["car: static deflection at F_z^N"] == "computed"


def test_chapter4_echo_rows(tmp_path, monkeypatch):
    from vehdyn.textbook import ch4_lateral

    rep = _NoFiles(tmp_path)
    ch4_lateral._steady_cornering(rep, _NoFigures())
    kinds = _kinds(rep)
    for name in ("RWD", "AWD k=0.5", "FWD"):
        assert kinds[f"drive force at the Ackermann side slip, {name}"] == "identity"
        assert kinds[f"drive force at beta = 0, {name} (m=1200 kg, v=7 m/s, R=12 m)"] == "computed"
    assert kinds["overturning limit, c_W* = 5"] == "computed"

    def stop(*a: Any, **k: Any) -> Any:
        raise _StopError

    # the step-steer simulations come after the rows of interest
    monkeypatch.setattr(ch4_lateral, "simulate", stop)
    rep = _NoFiles(tmp_path)
    with pytest.raises(_StopError):
        ch4_lateral._single_track(rep, _NoFigures())
    kinds = _kinds(rep)
    assert kinds["Fig. 4.14 steering angle for R0 = 100 m at v -> 0 (a1 + a2 = 2.5 m)"] == (
        "derived"
    )
    assert kinds["Fig. 4.14 driven radius at v -> 0 (linear model: R = (a1+a2)/δ0)"] == ("identity")
    assert kinds["low-speed eigenvalues at 1 m/s: (4.102) sum vs exact sum"] == "identity"
    assert kinds["characteristic speed v_ch (preset fig4_14_car)"] == "computed"


def test_chapter5_hydromount_rows_are_input(tmp_path, monkeypatch):
    import vehdyn.analysis.frequency as fq
    from vehdyn.textbook import ch5_vertical

    def stop(*a: Any, **k: Any) -> Any:
        raise _StopError

    monkeypatch.setattr(fq, "stepped_sine", stop)  # the simulations follow the data rows
    rep = Reproduction(tmp_path)
    with pytest.raises(_StopError):
        ch5_vertical._frequency(rep)
    kinds = _kinds(rep)
    for name in ("m_F", "c_T", "d_F", "c_F", "s_F"):
        assert kinds[f"hydro-mount {name}"] == "input", name
    assert kinds["sweep sine q"] == "computed"


@dataclasses.dataclass
class _FakeOptimum:
    """Stand-in for one optimisation result (the kinds depend on the table only)."""

    p: dict[str, float]
    comfort: float = 1e-3
    safety: float = 1e-3
    travel: float = 1e-2
    converged: bool = True
    message: str = ""

    def row(self) -> list[float]:
        return [self.p[k] for k in ("p1", "p2", "p3", "p4", "p5")]


def test_chapter5_linear_tables_forced_parameters_are_identity(tmp_path, monkeypatch):
    import vehdyn.analysis.damper_optimisation as do
    from vehdyn.textbook import ch5_vertical

    def fake_tables(**kw: Any) -> dict[str, Any]:
        out = {}
        for name, rows in ch5_vertical.NOTES_TABLES.items():
            lin = do.TABLES[name]["linear"]
            p = (
                {"p1": 3e4, "p2": 0.0, "p3": 3e4, "p4": 0.0, "p5": 0.0}
                if lin
                else {"p1": 3e4, "p2": 1.0, "p3": 4e4, "p4": 1.0, "p5": 0.5}
            )
            out[name] = [(r[0], r[1], _FakeOptimum(p)) for r in rows]
        return out

    monkeypatch.setattr(do, "notes_tables", fake_tables)
    rep = Reproduction(tmp_path)
    ch5_vertical._optimisation(rep)
    kinds = _kinds(rep)
    for table in ("5.3", "5.5"):
        tag = f"table {table}, road 2, load +"
        assert kinds[f"{tag}: p1"] == "computed"
        for pn in ("p2", "p3", "p4", "p5"):  # p3 = p1, p2 = p4 = p5 = 0 by construction
            assert kinds[f"{tag}: {pn}"] == "identity", (table, pn)
        assert kinds[f"{tag}: comfort"] == "computed"
    for table in ("5.4", "5.6"):
        for pn in ("p1", "p2", "p3", "p4", "p5"):
            assert kinds[f"table {table}, road 1, load -: {pn}"] == "computed"
    assert rep.counts() == {"computed": 132, "input": 0, "identity": 48, "derived": 0}
