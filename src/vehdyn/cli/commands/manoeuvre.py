"""``vehdyn manoeuvre NAME --vehicle V [options] --out DIR``: run a standard manoeuvre.

Options: ``--speed`` [km/h] (the test speed ``v``), ``--set NAME=VALUE`` for any other option of
the procedure (SI units, radians; ``vehdyn manoeuvre NAME --list-options`` shows them), or a
scenario file ``--config FILE.yaml`` with ``manoeuvre``, ``vehicle`` and ``options`` keys (the
command line wins).  Writes results.csv/json, metrics.json/csv, the plots and report.html into ``--out``.
"""

from __future__ import annotations

import argparse
import ast
from pathlib import Path
from typing import Any

from vehdyn.core.errors import ConfigError

NAME = "manoeuvre"
HELP = "run a standard manoeuvre (ISO 7401, ISO 4138, ISO 3888, sine with dwell, braking, ...)"


def configure(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", nargs="?", help="manoeuvre name (see --list)")
    p.add_argument("--vehicle", help="test vehicle (see --list)")
    p.add_argument("--speed", type=float, help="test speed [km/h]")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="procedure option in SI units (repeatable)",
    )
    p.add_argument("--config", type=Path, help="scenario YAML: manoeuvre, vehicle, options")
    p.add_argument("--out", type=Path, help="output folder")
    p.add_argument("--overwrite", action="store_true", help="write into a non-empty folder")
    p.add_argument("--no-plots", action="store_true", help="skip the figures")
    p.add_argument("--no-report", action="store_true", help="skip the interactive report.html")
    p.add_argument("--list", action="store_true", help="list manoeuvres and vehicles")
    p.add_argument("--list-options", action="store_true", help="list the options of NAME")


def _value(text: str, key: str) -> Any:
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        if text.replace("_", "").isalnum():
            return text
        raise ConfigError(f"--set {key}={text}: expected a number, a string or a tuple") from None


def run(args: argparse.Namespace) -> int:
    from vehdyn.manoeuvres.registry import MANOEUVRES, manoeuvre_options, run_manoeuvre
    from vehdyn.manoeuvres.vehicle import get_vehicle, list_vehicles

    if args.list:
        print("manoeuvres:")
        for k, (_, _, _, desc) in sorted(MANOEUVRES.items()):
            print(f"  {k:24s} {desc}")
        print("vehicles:", ", ".join(list_vehicles()))
        return 0
    name, vehicle = args.name, args.vehicle
    options: dict[str, Any] = {}
    if args.config is not None:
        from vehdyn.io.config import load_yaml

        data = load_yaml(args.config)
        if not isinstance(data, dict):
            raise ConfigError(f"{args.config}: expected a mapping with manoeuvre, vehicle, options")
        extra = sorted(set(data) - {"manoeuvre", "vehicle", "options", "description"})
        if extra:
            raise ConfigError(
                f"{args.config}: unknown key(s) {', '.join(extra)}; allowed: manoeuvre, vehicle, "
                "options, description"
            )
        name = name or data.get("manoeuvre")
        vehicle = vehicle or data.get("vehicle")
        options.update(data.get("options") or {})
    if not name:
        raise ConfigError("manoeuvre: expected a NAME (or --config with 'manoeuvre'); see --list")
    if args.list_options:
        for k, v in manoeuvre_options(name).items():
            print(f"  {k} = {v!r}")
        return 0
    if not vehicle:
        raise ConfigError(f"--vehicle: expected one of {', '.join(list_vehicles())}")
    if args.out is None:
        raise ConfigError("--out: expected an output folder")
    for item in args.set:
        if "=" not in item:
            raise ConfigError(f"--set {item}: expected NAME=VALUE")
        k, v = item.split("=", 1)
        options[k.strip()] = _value(v.strip(), k)
    if args.speed is not None:
        if not args.speed > 0:
            raise ConfigError(f"--speed = {args.speed:g} [km/h]: expected > 0")
        options["v"] = args.speed / 3.6
    from vehdyn.cli.progress import status
    from vehdyn.io.paths import prepare_output_dir

    allowed = manoeuvre_options(name)  # unknown names and options: refused before the run
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ConfigError(
            f"manoeuvre {name}: unknown option(s) {', '.join(unknown)}; allowed: "
            f"{', '.join(allowed)}"
        )
    veh = get_vehicle(vehicle)
    prepare_output_dir(args.out, overwrite=args.overwrite)
    with status(f"vehdyn manoeuvre {name}") as update:
        update(f"running with {veh.name}")
        res = run_manoeuvre(name, veh, **options)
        update("writing results and plots")
        files = res.save(
            args.out,
            overwrite=True,
            plots=not args.no_plots,
            report=not args.no_report,
            geometry={
                "length": veh.front + veh.rear,
                "width": veh.width,
                "wheelbase": veh.wheelbase,
            },
        )
    print(res.summary())
    print("written:", ", ".join(str(f) for f in files))
    return 0
