"""Run every ``benchmarks/bench_*.py`` and print the tables (``make bench``).

Usage: ``python benchmarks/run.py [--quick] [NAME ...]`` (names without ``bench_``).  Results are
also written to ``benchmarks/results/latest.json`` (ignored by git); the reviewed table lives in
``docs/benchmarks.md``.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _load(path: Path):
    sys.path.insert(0, str(HERE))
    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _fmt(v: object, spec: str = ".3g") -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return format(v, spec)
    return str(v)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("names", nargs="*")
    ap.add_argument("--quick", action="store_true", help="smaller sizes, for smoke testing")
    args = ap.parse_args()
    import vehdyn  # noqa: F401  (float64)

    files = sorted(HERE.glob("bench_*.py"))
    if args.names:
        files = [f for f in files if f.stem.removeprefix("bench_") in args.names]
    rows = []
    for f in files:
        print(f"# {f.stem} ...", flush=True)
        rows.extend(_load(f).run(args.quick))
    sims = [r for r in rows if r["kind"] == "simulation"]
    mets = [r for r in rows if r["kind"] == "metric"]
    print(f"\nmachine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores")
    if sims:
        print(
            "\n| model | states | steps | compile [s] | warm [ms] | RTF | batch | vehicle-steps/s |"
        )
        print("|---|---|---|---|---|---|---|---|")
        for r in sims:
            rtf = _fmt(r["rtf"], ".0f") + (f" (>= {r['target_rtf']:g})" if r["target_rtf"] else "")
            bt = _fmt(r["batch_steps_per_s"], ".3g")
            if r["target_batch"]:
                bt += f" (>= {r['target_batch']:g})"
            print(
                f"| {r['model']} | {r['states']} | {r['steps']} | {r['compile_s']:.2f} | "
                f"{r['warm_s'] * 1e3:.3f} | {rtf} | {r['batch'] or '-'} | {bt} |"
            )
    if mets:
        print("\n| benchmark | metric | value | unit | target |")
        print("|---|---|---|---|---|")
        for r in mets:
            print(
                f"| {r['benchmark']} | {r['metric']} | {r['value']:.4g} | {r['unit']} | {r['target']} |"
            )
    out = HERE / "results"
    out.mkdir(exist_ok=True)
    (out / "latest.json").write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
