"""The outcome of a manoeuvre: runs (standard channels), characteristic values, verdict.

:meth:`ManoeuvreResult.save` writes, into one folder, ``results.csv`` (one row per sample and
run, the standard channel names; units in ``results.json``), ``metrics.json`` (options,
characteristic values, verdict), ``metrics.csv`` (the table of characteristic values, one row per
run or per frequency) and the ISO-style plots (PNG).  Everything is computed before the first
file is written, and files go to a temporary folder that is moved into place at the end, so an
error never leaves a half-written output folder.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from vehdyn.manoeuvres.vehicle import STANDARD_UNITS

__all__ = ["ManoeuvreResult"]


def _plain(v: Any) -> Any:
    if isinstance(v, Mapping):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_plain(x) for x in v]
    if hasattr(v, "to_dict"):
        return _plain(v.to_dict())
    if isinstance(v, np.ndarray):
        return _plain(v.tolist())
    if isinstance(v, np.generic):
        return _plain(v.item())
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


@dataclasses.dataclass
class ManoeuvreResult:
    """Runs, metrics and verdict of one manoeuvre (module docstring).

    ``runs`` maps a run label to its channels (``name -> array (n_t,)``, ``F_z`` may be
    ``(n_t, 4)``); ``table`` holds one row (a mapping) per run or frequency; ``metrics`` the
    summary values; ``passed`` the verdict where the standard has one (else ``None``).
    """

    name: str
    vehicle: str
    options: dict[str, Any]
    runs: dict[str, dict[str, np.ndarray]]
    table: list[dict[str, Any]]
    metrics: dict[str, Any]
    passed: bool | None = None
    extra: dict[str, Any] = dataclasses.field(default_factory=dict)

    def to_pandas(self) -> Any:
        """Long table of all runs: columns ``run``, ``t`` and the standard channels."""
        import pandas as pd

        frames = []
        for label, ch in self.runs.items():
            cols: dict[str, Any] = {}
            for k, v in ch.items():
                a = np.asarray(v)
                if a.ndim == 2:
                    for j in range(a.shape[1]):
                        cols[f"{k}[{j}]"] = a[:, j]
                else:
                    cols[k] = a
            df = pd.DataFrame(cols)
            df.insert(0, "run", label)
            frames.append(df)
        return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()

    def summary(self) -> str:
        """A few lines for the terminal."""
        lines = [f"{self.name} with {self.vehicle}"]
        for k, v in self.metrics.items():
            if isinstance(v, float):
                lines.append(f"  {k}: {v:.6g}")
            elif isinstance(v, int | str | bool) or v is None:
                lines.append(f"  {k}: {v}")
        if self.passed is not None:
            lines.append(f"  verdict: {'PASS' if self.passed else 'FAIL'}")
        return "\n".join(lines)

    def save(
        self,
        out: str | Path,
        *,
        overwrite: bool = False,
        plots: bool = True,
        report: bool = True,
        geometry: Mapping[str, float] | None = None,
    ) -> list[Path]:
        """Write results, metrics and plots into ``out`` (module docstring); returns the files.

        With ``report`` (and plotly installed, the ``report`` extra) also ``report.html``, the
        interactive page of :func:`vehdyn.plot.report.manoeuvre_report_html` (vehicle outline
        ``geometry``: ``length``, ``width`` [m]); without plotly it is skipped with a log line.
        """
        import json
        import shutil
        import tempfile

        import pandas as pd

        from vehdyn.io.paths import prepare_output_dir

        out = prepare_output_dir(out, overwrite=overwrite)
        df = self.to_pandas()
        units = {c: STANDARD_UNITS.get(c.split("[")[0], "") for c in df.columns if c != "run"}
        meta = {
            "format": "vehdyn-manoeuvre/1",
            "manoeuvre": self.name,
            "vehicle": self.vehicle,
            "options": _plain(self.options),
            "metrics": _plain(self.metrics),
            "passed": self.passed,
            "table": _plain(self.table),
        }
        figures: list[tuple[str, Any]] = []
        if plots:
            from vehdyn.plot.manoeuvres import figures_for

            figures = figures_for(self)
        page = None
        if report:
            try:
                import plotly  # noqa: F401
            except ImportError:
                logging.getLogger(__name__).info(
                    "no report.html: pip install 'vehdyn[report]' for the interactive report"
                )
            else:
                from vehdyn.plot.report import manoeuvre_report_html

                page = manoeuvre_report_html(self, geometry=geometry)
        written = []
        with tempfile.TemporaryDirectory(dir=out, prefix=".partial-") as tmp:
            tmpd = Path(tmp)
            df.to_csv(tmpd / "results.csv", index=False)
            (tmpd / "results.json").write_text(
                json.dumps({"units": units, "runs": list(self.runs)}, indent=2) + "\n"
            )
            (tmpd / "metrics.json").write_text(json.dumps(meta, indent=2) + "\n")
            pd.DataFrame([_plain(r) for r in self.table]).to_csv(tmpd / "metrics.csv", index=False)
            from vehdyn.plot.style import save

            for fname, fig in figures:
                save(fig, tmpd / fname)
            if page is not None:
                (tmpd / "report.html").write_text(page, encoding="utf-8")
            for f in sorted(tmpd.iterdir()):
                target = out / f.name
                shutil.move(str(f), str(target))
                written.append(target)
        return written


def rows(items: Sequence[Any], **common: Any) -> list[dict[str, Any]]:
    """Table rows from metric dataclasses (``to_dict``), each with ``common`` columns first."""
    return [{**common, **(it.to_dict() if hasattr(it, "to_dict") else dict(it))} for it in items]
