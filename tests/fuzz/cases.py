"""Fuzz cases for bad input (issue 19): mutated YAML files and CLI options, and their checker.

A case is built from a ``random.Random`` (hypothesis draws it, derandomised, in
``tests/fuzz/test_fuzz.py``; ``tests/fuzz/profile.py`` draws many for ``make fuzz``).  Every
mutation is invalid by construction (a wrong type, NaN/inf, +-1e300 -- outside every plausible
range --, +-1e9 for CLI options -- outside every option's range --, duplicate or unknown keys,
alias bombs, non-UTF-8 or binary bytes, an output path below a file ...).  :func:`check` runs the
command in-process and returns a failure description, or None when the CLI (or loader) answered
as it must: exit code 2, one line on stderr, no traceback, the offending key or option named,
nothing written.
"""

from __future__ import annotations

import contextlib
import copy
import io
import random
import re
import signal
import sys
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

#: CPU seconds (of this process, all threads) a case may take before it counts as runaway work:
#: CPU time, not wall time, so that a niced profile on a loaded machine (2 cores, load 10: a few
#: per cent of a core) does not count starved cases as runaways (4 of 200 did at 30 s wall)
CASE_TIMEOUT_S = 30
#: wall-clock backstop, a multiple of the CPU limit (a case that waits without using CPU)
WALL_FACTOR = 20


@dataclass
class Case:
    kind: str  # a short class of the mutation, for the counts
    argv: list[str] | None  # CLI call; None: an API call (``api``)
    files: dict[str, bytes] = field(default_factory=dict)  # written into the work folder
    dirs: list[str] = field(default_factory=list)  # folders created in the work folder
    key: str | None = None  # the key or option the message must name (None: no check)
    api: Callable[[Path], Any] | None = None
    new_option: bool = False  # uses an option that did not exist before issue 19

    def describe(self) -> str:
        return f"{self.kind}: {' '.join(self.argv) if self.argv else 'api'} (key {self.key})"


# ------------------------------------------------------------------------------------- sources
def _data(*parts: str) -> Path:
    return Path(str(resources.files("vehdyn").joinpath("data", *parts)))


def _yaml(path: Path) -> Any:
    return yaml.safe_load(path.read_text())


def _models() -> set[str]:
    from vehdyn.models.registry import all_models

    return set(all_models())


def _param_class(name: str) -> type | None:
    if name not in _CLASSES:
        _CLASSES[name] = _find_class(name)
    return _CLASSES[name]


_CLASSES: dict[str, type | None] = {}


def _find_class(name: str) -> type | None:
    import importlib
    import pkgutil

    import vehdyn

    for m in pkgutil.walk_packages(vehdyn.__path__, "vehdyn."):
        if any(x in m.name for x in (".cli", ".plot", ".demos", ".textbook")):
            continue
        try:
            mod = importlib.import_module(m.name)
        except Exception:  # pragma: no cover - optional modules
            continue
        obj = getattr(mod, name, None)
        if isinstance(obj, type):
            return obj
    return None


_CACHE: dict[str, Any] = {}


def _sources() -> dict[str, Any]:
    """Base documents: scenarios, preset files, kinematics files (loaded once)."""
    if _CACHE:
        return _CACHE
    scen = {p.stem: _yaml(p) for p in sorted(_data("scenarios").glob("*.yaml"))}
    presets = {
        f"{d.name}/{p.stem}": (d.name, _yaml(p))
        for d in sorted(_data("presets").iterdir())
        if d.is_dir()
        for p in sorted(d.glob("*.yaml"))
    }
    # parameter files (with a ``type``); axle_tables.yaml is an index of table presets
    kin = {p.stem: _yaml(p) for p in sorted(_data("kinematics").glob("*.yaml"))}
    kin = {k: v for k, v in kin.items() if isinstance(v, dict) and "type" in v}
    _CACHE.update(scenarios=scen, presets=presets, kinematics=kin, models=_models())
    return _CACHE


# ---------------------------------------------------------------------------------- mutations
def _leaves(doc: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[tuple[Any, ...], Any]]:
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(doc, list) and doc and all(not isinstance(x, dict | list) for x in doc):
        yield path, doc  # a vector / table leaf
        for i, x in enumerate(doc):
            yield (*path, i), x
    elif isinstance(doc, list):
        for i, x in enumerate(doc):
            yield from _leaves(x, (*path, i))
    else:
        yield path, doc


_BAD_SCALARS: list[Any] = [True, False, "1500", "0x5DC", [], None, {}, float("nan"), float("inf")]
_BAD_NUMBERS: list[Any] = [1e300, -1e300, float("-inf")]
# keys whose None / absence is legitimate (optional in the file format)
_OPTIONAL = {"preset", "params_file", "params", "plot", "description", "inputs", "save_every"}
_FREE_TEXT = {"description", "provenance", "method", "type", "model", "link_names", "channels"}


def _bad_value(rng: random.Random, old: Any, key: Any) -> Any:
    pool: list[Any] = [v for v in _BAD_SCALARS if not (v is None and key in _OPTIONAL)]
    if isinstance(old, str):
        pool = [v for v in pool if not isinstance(v, str)] + _BAD_NUMBERS
    elif isinstance(old, bool):  # a flag: the other boolean is a valid value, not a bad one
        pool = [v for v in pool if not isinstance(v, bool)] + [1, 0.5]
    elif isinstance(old, list):
        # an empty list of an optional key (``plot: []``) means its default: not bad input
        empty: list[Any] = [] if key in _OPTIONAL else [[]]
        pool = [v for v in pool if v != []] + [*empty, ["a"], [True], 1e300]
    else:
        pool = [*pool, *_BAD_NUMBERS, [1, 2]]
    return copy.deepcopy(rng.choice(pool))


def _set(doc: Any, path: tuple[Any, ...], value: Any) -> None:
    for p in path[:-1]:
        doc = doc[p]
    doc[path[-1]] = value


def _named_key(path: tuple[Any, ...]) -> str:
    return next(str(p) for p in reversed(path) if isinstance(p, str))


def _dump(doc: Any) -> bytes:
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True).encode()


def _mutate_value(
    rng: random.Random, doc: Any, *, skip: Callable[[tuple], bool]
) -> tuple[Any, str]:
    doc = copy.deepcopy(doc)
    leaves = [(p, v) for p, v in _leaves(doc) if p and not skip(p)]
    path, old = rng.choice(leaves)
    if isinstance(path[-1], int) and isinstance(old, str):
        raise LookupError  # a list of names: any string is a name
    key = path[-1]
    if isinstance(key, str) and key in _FREE_TEXT and isinstance(old, str):
        value = rng.choice([True, 1e300, [], {}, [1, 2]])
    else:
        value = _bad_value(rng, old, key)
    _set(doc, path, value)
    return doc, _named_key(path)


def _structural(rng: random.Random, text: bytes) -> tuple[bytes, str | None, str]:
    """A structural corruption of a YAML file: (bytes, key to name or None, kind)."""
    lines = text.decode().splitlines()
    choice = rng.randrange(7)
    top = [i for i, ln in enumerate(lines) if re.match(r"^[A-Za-z_]\w*:", ln)]
    if choice == 0 and top:  # duplicate a top-level key
        i = rng.choice(top)
        key = lines[i].split(":", 1)[0]
        return ("\n".join([*lines, f"{key}: 1"]) + "\n").encode(), key, "yaml-duplicate-key"
    if choice == 1:  # an unknown key at the top level
        key = rng.choice(["bogus_key", "colour", "mass_kg"])
        return (text.decode() + f"{key}: 1\n").encode(), key, "yaml-unknown-key"
    if choice == 2:  # a "billion laughs" alias bomb
        bomb = ["laughs:", "  - &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]"]
        bomb += [f"  - &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]
        return (text.decode() + "\n".join(bomb) + "\n").encode(), None, "yaml-alias-bomb"
    if choice == 3:  # a non-UTF-8 byte
        pos = rng.randrange(len(text) + 1)
        return text[:pos] + b"\xff\xfe" + text[pos:], None, "non-utf8"
    if choice == 4:  # a binary file
        return bytes(rng.randrange(256) for _ in range(64)) + b"\x00", None, "binary"
    if choice == 5:  # not a mapping at the top
        body = rng.choice([b"", b"- 1\n- 2\n", b"42\n", b"just text\n", b"[" * 5000 + b"]" * 5000])
        return body, None, "yaml-top-level"
    return text.replace(b": ", b": !!python/name:os.system ", 1), None, "yaml-unsafe-tag"


# -------------------------------------------------------------------------------------- cases
def _scenario_from_preset(group: str, doc: dict, models: set[str]) -> dict | None:
    """A complete scenario document for the model ``group`` with the preset's params inline."""
    if group not in models:
        return None
    from vehdyn.models.registry import get_model

    model = get_model(group)
    return {
        "description": f"fuzz base for {group}",
        "model": group,
        "params": copy.deepcopy(doc["params"]),
        "x0": dict.fromkeys(model.states.names, 0.0),
        "inputs": dict.fromkeys(model.inputs.names, 0.0),
        "simulation": {"t_end": 0.01, "dt": 0.001, "method": "rk4", "save_every": 1},
    }


def yaml_case(rng: random.Random) -> Case:
    """A scenario, preset or kinematics file with one value, type or structure corrupted."""
    src = _sources()
    pick = rng.randrange(3)
    extra: dict[str, bytes] = {}  # further files the case needs, unmutated
    if pick == 0:  # a scenario: built-in, or synthesised from a model's preset
        bases = [("scenario", d) for d in src["scenarios"].values()]
        for group, doc in src["presets"].values():
            if group == "vehicle":  # the vehicle scenario format has no params: (pick 1 below)
                continue
            sc = _scenario_from_preset(group, doc, src["models"])
            if sc is not None:
                bases.append((f"scenario[{group}]", sc))
        label, base = rng.choice(bases)
        name, argv = "s.yaml", ["run", "s.yaml", "--out", "out"]
    elif pick == 1:  # a preset file
        label, (group, base) = rng.choice(list(src["presets"].items()))
        name = "p.yaml"
        if group == "tire":
            argv = ["tire", "check", "--params", "p.yaml"]
        elif group == "vehicle":  # a vehicle file, run from a vehicle scenario that names it
            scen = next(
                d for d in src["scenarios"].values()
                if isinstance(d, dict) and d.get("model") == "vehicle"
            )  # fmt: skip
            extra = {"s.yaml": _dump({**scen, "vehicle": "p.yaml"})}
            argv = ["run", "s.yaml", "--out", "out"]
        elif group in src["models"]:
            base = _scenario_from_preset(group, base, src["models"])
            name, argv = "s.yaml", ["run", "s.yaml", "--out", "out"]
        else:
            argv = None
    else:  # a kinematics file
        label, base = rng.choice(list(src["kinematics"].items()))
        name = "k.yaml"
        if base.get("type") == "RackPinionParams":
            argv = ["kinematics", "midsize_front_double_wishbone", "--steering", "k.yaml"]
            argv += ["--out", "out"]
        elif base.get("type", "").endswith(("Hardpoints", "BusSteeringParams")):
            argv = ["kinematics", "k.yaml", "--out", "out"]
        else:
            argv = None
    api = None
    if argv is None:
        cls = _param_class(base["type"])

        def api(work: Path, cls: Any = cls, name: str = name) -> Any:
            from vehdyn.io.config import load_params

            return load_params(cls, work / name)

    if rng.random() < 0.75:
        try:
            doc, key = _mutate_value(rng, base, skip=lambda p: False)
        except LookupError:
            doc, key = copy.deepcopy(base), None
            data, key, kind = _structural(rng, _dump(doc))
            return Case(kind, argv, {**extra, name: data}, key=key, api=api)
        return Case(
            f"yaml-value[{label.split('/')[0]}]",
            argv,
            {**extra, name: _dump(doc)},
            key=key,
            api=api,
        )
    data, key, kind = _structural(rng, _dump(base))
    return Case(kind, argv, {**extra, name: data}, key=key, api=api)


# CLI: (base argv, numeric options with a valid value each, whether the command writes --out)
_ROAD_FILE = "s,z\n" + "".join(f"{0.05 * k:.2f},{0.001 * (k % 7):.4f}\n" for k in range(400))
_COMMANDS: list[tuple[list[str], dict[str, str], dict[str, bytes]]] = [
    (["run", "step_steer", "--out", "out"], {"--max-steps": "100000"}, {}),
    (["figures", "--chapter", "6", "--out", "out"], {"--chapter": "6"}, {}),
    (
        ["kinematics", "midsize_front_double_wishbone", "--out", "out"],
        {"--travel": "0.05", "--points": "11", "--rack-points": "11"},
        {},
    ),
    (
        ["road", "generate", "--class", "C", "--length", "20", "--out", "r.csv"],
        {
            "--S0": "1e-5",
            "--w": "2",
            "--seed": "1",
            "--length": "20",
            "--spacing": "0.05",
            "--track-width": "1.5",
            "--width": "2",
            "--max-points": "1000000",
        },
        {},
    ),
    (
        ["road", "inspect", "road.csv"],
        {"--segment": "5", "--w": "2", "--S0": "1e-5"},
        {"road.csv": _ROAD_FILE.encode()},
    ),
    (
        ["road", "plot", "road.csv", "--out", "out"],
        {"--segment": "5", "--w": "2"},
        {"road.csv": _ROAD_FILE.encode()},
    ),
    (
        ["tire", "rig", "--preset", "passenger_car_205_55R16", "--out", "out"],
        {
            "--speed": "20",
            "--load": "3000",
            "--alpha-deg": "4",
            "--kappa": "0",
            "--camber-deg": "0",
        },
        {},
    ),
    (
        ["tire", "guess", "--size", "205/55R16", "--out", "t.yaml"],
        {"--load-index": "91", "--pressure-bar": "2.5", "--nominal-load": "4000"},
        {},
    ),
]
_NEW_OPTIONS = {"--max-steps", "--max-points"}
_BAD_OPTION_VALUES = [
    "nan", "inf", "-inf", "1e300", "-1e300", "1e9", "-1e9", "abc", "", "0x10", "true", "1e",
]  # fmt: skip


def cli_case(rng: random.Random) -> Case:
    """A CLI call with one numeric option set to an invalid value, or a bad --out."""
    base, options, files = rng.choice(_COMMANDS)
    argv = list(base)
    if "guess" in argv:
        argv[2:2] = ["--load-index", "91", "--pressure-bar", "2.5"]
    if rng.random() < 0.8:
        opt = rng.choice(sorted(options))
        bad = rng.choice(_BAD_OPTION_VALUES)
        argv = [a for i, a in enumerate(argv) if not (a == opt or (i and argv[i - 1] == opt))]
        argv += [f"{opt}={bad}"] if rng.random() < 0.5 else [opt, bad]
        return Case("cli-option", argv, dict(files), key=opt, new_option=opt in _NEW_OPTIONS)
    if "--out" not in argv:
        argv += ["--out", "out"]  # road inspect takes no --out: an unknown option
        return Case("cli-unknown-option", argv, dict(files), key="--out")
    i = argv.index("--out") + 1
    target = argv[i]
    writes_file = target.endswith((".csv", ".yaml"))
    how = rng.randrange(3)
    if how == 0:  # --out below a regular file
        argv[i] = f"blocker/{target}"
        return Case("cli-out-below-file", argv, {**files, "blocker": b"x"}, key="--out")
    if how == 1 and writes_file:  # a folder where a file is expected, also with --overwrite
        return Case("cli-out-is-dir", [*argv, "--overwrite"], dict(files), [target], key="--out")
    if writes_file:  # the file exists: refused without --overwrite
        return Case("cli-out-exists", argv, {**files, target: b"keep"}, key="--overwrite")
    return Case("cli-out-is-file", argv, {**files, target: b"keep"}, key="--out")


def any_case(rng: random.Random) -> Case:
    return yaml_case(rng) if rng.random() < 0.6 else cli_case(rng)


# -------------------------------------------------------------------------------------- check
def _snapshot(root: Path) -> dict[str, bytes | None]:
    return {
        str(p.relative_to(root)): (p.read_bytes() if p.is_file() else None)
        for p in sorted(root.rglob("*"))
    }


class _TimeoutError(BaseException):
    """The case's time limit: a ``BaseException`` so that the CLI's catch-all for bugs
    (``except Exception`` -> "internal error", exit 1) does not report a runaway as a bug."""


@contextlib.contextmanager
def _alarm(seconds: int) -> Iterator[None]:
    """Raise :class:`_TimeoutError` after ``seconds`` of CPU time (``ITIMER_PROF``: user +
    system time of the process) or ``WALL_FACTOR * seconds`` of wall time, whichever first."""

    def handler(signum: int, frame: Any) -> None:
        raise _TimeoutError

    old = {s: signal.signal(s, handler) for s in (signal.SIGPROF, signal.SIGALRM)}
    signal.setitimer(signal.ITIMER_PROF, seconds)
    signal.setitimer(signal.ITIMER_REAL, WALL_FACTOR * seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.setitimer(signal.ITIMER_REAL, 0)
        for s, h in old.items():
            signal.signal(s, h)


_WARM: list[bool] = []


def _warm() -> None:
    """Import what the commands import, once and without the alarm (an import interrupted by
    the alarm would leave a half-initialised module behind for every later case)."""
    if _WARM:
        return
    import matplotlib as mpl

    mpl.use("Agg")
    import vehdyn.io.config
    import vehdyn.plot.style  # noqa: F401
    from vehdyn.cli.main import build_parser

    build_parser()
    _sources()
    _WARM.append(True)


def run_case(case: Case, work: Path) -> tuple[int | None, str, str]:
    """Run in-process in ``work`` (the current directory); (exit code, stdout, stderr)."""
    import os

    _warm()

    out, err = io.StringIO(), io.StringIO()
    cwd = os.getcwd()
    os.chdir(work)
    try:
        with (
            contextlib.redirect_stdout(out),
            contextlib.redirect_stderr(err),
            _alarm(CASE_TIMEOUT_S),
        ):
            try:
                if case.argv is not None:
                    from vehdyn.cli.main import main

                    rc: int | None = main(case.argv)
                else:
                    assert case.api is not None
                    case.api(work)
                    rc = 0
            except SystemExit as exc:
                rc = exc.code if isinstance(exc.code, int) else 2
            except _TimeoutError:
                rc, _ = None, err.write("TIMEOUT\n")
            except Exception as exc:
                from vehdyn.core.errors import VehdynError

                if case.argv is None and isinstance(exc, VehdynError):
                    rc = 2
                    err.write(f"{exc}\n")
                else:
                    import traceback

                    rc = -1
                    err.write(traceback.format_exc())
    finally:
        os.chdir(cwd)
    return rc, out.getvalue(), err.getvalue()


def check(case: Case) -> str | None:
    """None if the command answered as it must (module docstring), else what went wrong."""
    with tempfile.TemporaryDirectory(prefix="vehdyn-fuzz-") as tmp:
        work = Path(tmp)
        for d in case.dirs:
            (work / d).mkdir(parents=True)
        for name, data in case.files.items():
            (work / name).write_bytes(data)
        before = _snapshot(work)
        rc, _, err = run_case(case, work)
        after = _snapshot(work)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    if rc is None:
        return f"runaway (> {CASE_TIMEOUT_S} s CPU)"
    if "Traceback" in err or rc == -1:
        last = lines[-1] if lines else ""
        return f"traceback: {last[:160]}"
    if rc != 2:
        return f"exit code {rc}, expected 2"
    if len(lines) != 1:
        return f"{len(lines)} lines on stderr, expected 1: {' | '.join(lines)[:200]}"
    if any(ord(c) < 32 and c not in "\t" for c in lines[0]):
        return "raw control characters in the message"
    if case.key is not None and not re.search(
        rf"(?<![A-Za-z0-9_]){re.escape(case.key)}(?![A-Za-z0-9_])", lines[0]
    ):
        return f"message does not name {case.key!r}: {lines[0][:200]}"
    if after != before:
        changed = sorted(set(after) ^ set(before)) or ["(a file's contents)"]
        return f"wrote or changed {', '.join(changed)[:120]}"
    return None


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - used by profile.py
    n = int((argv or sys.argv[1:] or ["100"])[0])
    fails = 0
    for i in range(n):
        case = any_case(random.Random(i))
        why = check(case)
        if why:
            fails += 1
            print(f"{i}: {case.describe()}: {why}")
    print(f"{fails} of {n} cases failed")
    return 1 if fails else 0
