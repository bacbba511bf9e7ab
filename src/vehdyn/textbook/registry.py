"""Discovery and bookkeeping of the notes' reproduction (see package docstring)."""

from __future__ import annotations

import csv
import dataclasses
import importlib
import logging
import math
import pkgutil
import re
from pathlib import Path
from types import ModuleType
from typing import Any

from vehdyn.core.errors import ConfigError

__all__ = [
    "COLUMNS",
    "KINDS",
    "Reproduction",
    "chapter_modules",
    "chapters",
    "not_reproduced",
    "run_chapter",
    "summary",
]

log = logging.getLogger(__name__)

COLUMNS = ("item", "kind", "reference", "computed", "unit", "source")
KINDS: dict[str, str] = {
    "computed": "a model or analysis run of vehdyn (only these count as reproductions)",
    "input": "a value the notes (or a preset, a standard) give that vehdyn only echoes",
    "identity": "true by construction (a trace, a zero or a fit point that a formula forces)",
    "derived": "arithmetic on given numbers (the notes' own), no model",
}
"""The ``kind`` column of ``reproduction.csv``: what a row is."""
_MODULE_RE = re.compile(r"^ch(\d+)_\w+$")


def _fmt(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    v = float(value)
    if math.isnan(v):
        raise ConfigError("reproduction: computed value is NaN")
    return f"{v:.6g}"


@dataclasses.dataclass
class Reproduction:
    """Collects the rows of ``reproduction.csv`` and the figure/table files of one chapter."""

    out_dir: Path
    rows: list[dict[str, str]] = dataclasses.field(default_factory=list)
    files: list[Path] = dataclasses.field(default_factory=list)

    def add(
        self,
        item: str,
        *,
        computed: Any,
        unit: str,
        source: str,
        kind: str,
        reference: Any = None,
    ) -> None:
        """Record one number of the notes (``reference``; ``None`` if the notes print none).

        ``kind`` says what the row is, one of :data:`KINDS`: ``"computed"`` (a model or analysis
        run), ``"input"`` (an echoed given value), ``"identity"`` (true by construction),
        ``"derived"`` (arithmetic on given numbers).  Only ``computed`` rows are reproductions.
        """
        from vehdyn.core.params import check_choice  # here: `vehdyn list` must not import JAX

        check_choice(f"reproduction row {item!r}: kind", kind, tuple(KINDS), error=ConfigError)
        self.rows.append(
            {
                "item": item,
                "kind": kind,
                "reference": _fmt(reference),
                "computed": _fmt(computed),
                "unit": unit,
                "source": source,
            }
        )

    def counts(self) -> dict[str, int]:
        """Number of rows per kind (every kind of :data:`KINDS`, zeros included)."""
        out = dict.fromkeys(KINDS, 0)
        for r in self.rows:
            out[r["kind"]] += 1
        return out

    def path(self, name: str) -> Path:
        """Path for an output file ``name`` inside the chapter folder (recorded)."""
        p = self.out_dir / name
        self.files.append(p)
        return p

    def save_figure(self, fig: Any, name: str) -> Path:
        """Save a matplotlib figure as ``<name>.png``."""
        from vehdyn.plot.style import save

        return save(fig, self.path(f"{name}.png"))

    def save_table(
        self, name: str, header: list[str], rows: list[list[Any]], *, title: str = ""
    ) -> Path:
        """Write a table as ``<name>.csv`` and as an aligned text table ``<name>.txt``."""
        with self.path(f"{name}.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            w.writerows(rows)
        cells = [[str(h) for h in header]] + [
            [f"{c:.4g}" if isinstance(c, float) else str(c) for c in r] for r in rows
        ]
        widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
        lines = [title] if title else []
        for k, r in enumerate(cells):
            lines.append("  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)))
            if k == 0:
                lines.append("  ".join("-" * w for w in widths))
        txt = self.path(f"{name}.txt")
        txt.write_text("\n".join(lines) + "\n")
        return txt

    def write_csv(self) -> Path:
        p = self.out_dir / "reproduction.csv"
        with p.open("w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(self.rows)
        return p

    def write_not_reproduced(self, items: list[str]) -> Path:
        """``not_reproduced.txt``: one printed number or figure of the notes per line."""
        p = self.out_dir / "not_reproduced.txt"
        head = "Printed in the notes, not reproduced by vehdyn (one item a line):\n"
        p.write_text(head + "".join(f"- {s}\n" for s in items))
        return p


def _all_modules() -> list[ModuleType]:
    import vehdyn.textbook as pkg

    mods = []
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if _MODULE_RE.match(info.name):
            mods.append(importlib.import_module(f"vehdyn.textbook.{info.name}"))
    return mods


def chapters() -> dict[int, list[str]]:
    """Chapter number -> titles of the registered modules."""
    out: dict[int, list[str]] = {}
    for m in _all_modules():
        out.setdefault(int(m.CHAPTER), []).append(getattr(m, "TITLE", m.__name__))
    return dict(sorted(out.items()))


def chapter_modules(chapter: int) -> list[ModuleType]:
    """The modules that reproduce chapter ``chapter`` (``vehdyn figures``)."""
    return [m for m in _all_modules() if int(m.CHAPTER) == chapter]


def not_reproduced(chapter: int) -> list[str]:
    """What chapter ``chapter`` prints that vehdyn does not reproduce (the modules'
    ``NOT_REPRODUCED`` tuples, in module order)."""
    return [s for m in chapter_modules(chapter) for s in getattr(m, "NOT_REPRODUCED", ())]


def summary(chapter: int, rep: Reproduction) -> str:
    """One line: the computed rows (the reproductions), the other kinds, what is left out."""
    c = rep.counts()
    others = ", ".join(f"{c[k]} {k}" for k in KINDS if k != "computed")
    n_out = len(not_reproduced(chapter))
    return (
        f"chapter {chapter}: {c['computed']} numbers reproduced (computed; besides {others}), "
        f"{len(rep.files)} files, {n_out} printed items not reproduced (not_reproduced.txt)"
    )


def run_chapter(chapter: int, out_dir: Path) -> Reproduction:
    """Run every module of ``chapter``; writes figures, tables, ``reproduction.csv`` and
    ``not_reproduced.txt`` (what the chapter prints that vehdyn does not reproduce)."""
    mods = chapter_modules(chapter)
    if not mods:
        known = ", ".join(str(c) for c in chapters()) or "none"
        raise ConfigError(
            f"chapter {chapter}: nothing implemented yet (chapters available: {known})"
        )
    rep = Reproduction(out_dir)
    for m in mods:
        log.info("chapter %d: %s", chapter, getattr(m, "TITLE", m.__name__))
        m.reproduce(rep)
    rep.write_csv()
    rep.write_not_reproduced(not_reproduced(chapter))
    return rep
