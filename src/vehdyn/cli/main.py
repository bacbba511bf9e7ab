"""Entry point of the ``vehdyn`` command.

Start-up: this module and every command's ``configure`` import only the standard library and
light vehdyn modules, so ``vehdyn --help``, ``vehdyn list`` and argument errors answer without
loading JAX, matplotlib or pandas (commands import what they need inside ``run``).  Commands that
compile use JAX's persistent compilation cache (:mod:`vehdyn.cache`; ``--no-cache`` or
``VEHDYN_NO_CACHE=1`` turn it off).
"""

from __future__ import annotations

import argparse
import contextlib
import contextvars
import importlib
import logging
import os
import pkgutil
import sys
import threading
import typing
from collections.abc import Callable, Sequence
from types import ModuleType
from typing import Any, TypeVar

from vehdyn.cli.options import Parser
from vehdyn.core.errors import VehdynError
from vehdyn.core.textfile import printable

__all__ = ["build_parser", "console_main", "interruptible", "main"]

T = TypeVar("T")


def _commands() -> list[ModuleType]:
    import vehdyn.cli.commands as pkg

    mods = [
        importlib.import_module(f"vehdyn.cli.commands.{i.name}")
        for i in pkgutil.iter_modules(pkg.__path__)
        if not i.name.startswith("_")
    ]
    return sorted(mods, key=lambda m: m.NAME)


_OUT_OF_RANGE_HELP = (
    "admit parameter values outside their plausible ranges (research; see docs/conventions.md)"
)


def _leaves(p: argparse.ArgumentParser) -> list[argparse.ArgumentParser]:
    subs = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        return [p]
    return [leaf for a in subs for child in a.choices.values() for leaf in _leaves(child)]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every sub-command (discovered in :mod:`vehdyn.cli.commands`)."""
    parser = Parser(
        prog="vehdyn",
        description="Road-vehicle dynamics after G. Rill's lecture notes: simulate, reproduce, check.",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks and debug logging")
    parser.add_argument(
        "--no-cache",
        action="store_true",
        help="do not use the compilation cache (default: ~/.cache/vehdyn/jax, or "
        "$VEHDYN_CACHE_DIR; VEHDYN_NO_CACHE=1 turns it off too)",
    )
    parser.add_argument("--allow-out-of-range", action="store_true", help=_OUT_OF_RANGE_HELP)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for mod in _commands():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.configure(p)
        p.set_defaults(_run=mod.run)
        for leaf in _leaves(p):
            leaf.add_argument(
                "--allow-out-of-range",
                action="store_true",
                default=argparse.SUPPRESS,
                help=_OUT_OF_RANGE_HELP,
            )
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``vehdyn`` command line; returns the exit status (2 for bad input)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help (0) or a one-line usage error (2)
        return exc.code if isinstance(exc.code, int) else 2
    logging.basicConfig(
        level=logging.DEBUG if args.debug else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    if not args.no_cache:
        from vehdyn.cache import enable_compilation_cache

        enable_compilation_cache()
    where = " ".join(["vehdyn", *_command_path(args)])
    try:
        with _out_of_range_context(bool(args.allow_out_of_range)):
            # the command in a worker thread: Ctrl-C reaches this thread at once, also while a
            # compiled JAX call runs (interruptible)
            return int(interruptible(lambda: args._run(args)) or 0)
    except (VehdynError, OSError) as exc:
        if args.debug:
            raise
        text = _os_message(exc) if isinstance(exc, OSError) else str(exc)
        print(f"{where}: error: {_one_line(text)}", file=sys.stderr)
        return 2
    except UnicodeDecodeError as exc:
        if args.debug:
            raise
        print(f"{where}: error: an input file is not UTF-8 text ({exc.reason})", file=sys.stderr)
        return 2
    except MemoryError:
        if args.debug:
            raise
        print(f"{where}: error: out of memory (choose a smaller problem)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        from vehdyn.io.paths import remove_partial_outputs

        remove_partial_outputs()  # the abandoned work's temporary outputs
        print(
            f"{where}: interrupted (Ctrl-C); no output was written or moved into place",
            file=sys.stderr,
        )
        return 130
    except Exception as exc:  # a bug: one line, the traceback with --debug
        if args.debug:
            raise
        print(
            f"{where}: internal error: {type(exc).__name__}: {_one_line(str(exc))} "
            "(please report it; --debug shows the traceback)",
            file=sys.stderr,
        )
        return 1


def interruptible(fn: Callable[[], T]) -> T:
    """``fn()`` in a worker thread, the calling thread waiting in short slices.

    A compiled JAX call (and its compilation) does not return to the interpreter until it ends,
    so a Ctrl-C (SIGINT) would wait for the whole run; waiting here lets ``KeyboardInterrupt``
    reach the main thread at once (:func:`main` then removes the temporary outputs and returns
    130; :func:`console_main` ends the process without waiting for the abandoned work).
    Context variables (``allow_out_of_range``) are carried into the worker; its exceptions are
    re-raised here.
    """
    ctx = contextvars.copy_context()
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["value"] = ctx.run(fn)
        except BaseException as exc:  # re-raised in the caller's thread
            box["error"] = exc

    worker = threading.Thread(target=work, name="vehdyn-command", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(0.1)
    if "error" in box:
        raise box["error"]
    return typing.cast(T, box["value"])


def _out_of_range_context(allow: bool) -> contextlib.AbstractContextManager[None]:
    """``allow_out_of_range()`` when asked for; imported then only (it imports JAX)."""
    if not allow:
        return contextlib.nullcontext()  # the default: plausible ranges enforced
    from vehdyn.core.params import allow_out_of_range

    return allow_out_of_range(True)


def _command_path(args: argparse.Namespace) -> list[str]:
    parts = [args.command]
    for key in ("road_command", "tire_command", "fmu_command"):
        if getattr(args, key, None):
            parts.append(getattr(args, key))
    return parts


def _one_line(text: str) -> str:
    return " ".join(printable(text, 600).split())


def _os_message(exc: OSError) -> str:
    names = [n for n in (exc.filename, exc.filename2) if n]
    where = ", ".join(printable(n) for n in names)
    return f"{where}: {exc.strerror}" if where and exc.strerror else str(exc)


def console_main() -> None:
    """Entry point of the ``vehdyn`` script: :func:`main`, then exit with its status.

    After a Ctrl-C (status 130) a computation may still run in a worker thread
    (:func:`interruptible`); the process then ends at once, without waiting
    for it (its temporary output is already removed).
    """
    try:
        rc = main()
    except KeyboardInterrupt:  # before main's own handler (start-up)
        print("vehdyn: interrupted (Ctrl-C)", file=sys.stderr)
        rc = 130
    if rc == 130:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(130)
    sys.exit(rc)


if __name__ == "__main__":  # pragma: no cover
    console_main()
