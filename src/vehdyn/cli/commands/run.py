"""``vehdyn run SCENARIO``: simulate a scenario file and write results, plot and summary."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from vehdyn.cli.options import integer
from vehdyn.io.catalog import MAX_STEPS

NAME = "run"
HELP = "simulate a scenario (a YAML file or a built-in name) into --out"


def configure(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", help="SCENARIO.yaml or the name of a built-in scenario")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument(
        "--format",
        choices=("csv", "mf4", "parquet"),
        default="csv",
        help="result file: csv (+ json metadata, default), mf4 (ASAM MDF 4) or parquet",
    )
    p.add_argument(
        "--no-report", action="store_true", help="do not write the interactive HTML report"
    )
    p.add_argument(
        "--overwrite", action="store_true", help="write into an existing non-empty folder"
    )
    p.add_argument(
        "--max-steps",
        type=integer(1, 10**12),
        default=MAX_STEPS,
        help="largest number of integration steps accepted (default: %(default)s)",
    )


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from vehdyn.cli.progress import status
    from vehdyn.io.paths import atomic_output_dir, check_output_path
    from vehdyn.io.scenario import load_scenario

    check_output_path(args.out, kind="folder")
    sc = load_scenario(
        args.scenario,
        max_steps=args.max_steps,
        max_result_bytes=max(1 << 30, 80 * args.max_steps),
        allow_out_of_range=bool(getattr(args, "allow_out_of_range", False)),
    )
    final = args.out
    with (
        atomic_output_dir(args.out, overwrite=args.overwrite) as out,
        status(f"vehdyn run {sc.name}") as update,
    ):
        update(f"simulating {sc.model.name}, {sc.t_end} s at dt = {sc.dt} s ({sc.method})")
        res = sc.simulate(strict=True)  # in the CLI's worker thread: Ctrl-C answers at once
        update("writing results")
        data = res.save(out / f"{sc.name}.{args.format}")
        names = [data.name] + ([data.with_suffix(".json").name] if args.format == "csv" else [])
        from vehdyn.plot.style import save

        png = save(res.plot(sc.plot, title=sc.description or sc.name), out / f"{sc.name}.png")
        names.append(png.name)
        if not args.no_report:
            report = _write_report(res, sc, out / "report.html", update)
            if report is not None:
                names.append(report.name)
        units = res.units
        lines = [
            f"scenario: {sc.name} ({sc.description})",
            f"model: {sc.model.name}; t = 0 ... {sc.t_end} s, dt = {sc.dt} s, method {sc.method}",
            "channel, unit, final, min, max",
        ]
        for name in res.channel_names:
            v = np.asarray(res[name])
            lines.append(f"{name}, {units[name]}, {v[-1]:.6g}, {v.min():.6g}, {v.max():.6g}")
        (out / "summary.txt").write_text("\n".join(lines) + "\n")
        names.append("summary.txt")
    print("\n".join(lines))
    print("written: " + ", ".join(str(final / n) for n in names))
    return 0


def _write_report(res: Any, sc: Any, path: Path, update: Any) -> Path | None:
    """The HTML report when plotly is installed; otherwise one line saying how to get it."""
    try:
        import plotly  # noqa: F401
    except ImportError:
        update("no report.html: pip install 'vehdyn[report]' for the interactive report")
        return None
    from vehdyn.plot.report import write_report

    update("writing report.html")
    geometry = {}
    a1, a2 = getattr(sc.params, "a1", None), getattr(sc.params, "a2", None)
    if a1 is not None and a2 is not None:
        geometry = {"length": float(a1 + a2) + 1.6, "wheelbase": float(a1 + a2)}
    speed = getattr(sc.params, "v", None)
    return write_report(
        res,
        path,
        title=sc.description or sc.name,
        channels=list(dict.fromkeys([*sc.plot, *res.outputs.names])),
        speed=float(speed) if speed is not None else None,
        geometry=geometry or None,
        overwrite=True,
    )
