"""Progress display for long CLI runs (rich, on stderr)."""

from __future__ import annotations

import contextlib
import contextvars
import threading
import typing
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

from rich.console import Console

_console = Console(stderr=True)
T = TypeVar("T")


@contextlib.contextmanager
def status(title: str) -> Iterator[Callable[[str], None]]:
    """Spinner with a changing message; yields ``update(message)``."""
    with _console.status(title) as st:

        def update(msg: str) -> None:
            st.update(f"{title}: {msg}")
            if _console.is_terminal:  # a log for people; piped stderr carries errors only
                _console.log(msg)

        yield update


def interruptible(fn: Callable[[], T]) -> T:
    """``fn()`` in a worker thread, the main thread waiting in short slices.

    A compiled JAX call (and its compilation) does not return to the interpreter until it ends,
    so a Ctrl-C (SIGINT) would wait for the whole run; waiting here lets ``KeyboardInterrupt``
    reach the main thread at once (the CLI then removes its temporary output and exits with 130,
    abandoning the computation: :func:`vehdyn.cli.main.console_main`).  Context variables (e.g.
    ``allow_out_of_range``) are carried into the worker; its exceptions are re-raised here.
    """
    ctx = contextvars.copy_context()
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["value"] = ctx.run(fn)
        except BaseException as exc:  # re-raised in the caller's thread
            box["error"] = exc

    worker = threading.Thread(target=work, name="vehdyn-run", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(0.1)
    if "error" in box:
        raise box["error"]
    return typing.cast(T, box["value"])
