"""Progress display for long CLI runs (rich, on stderr)."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator

from rich.console import Console

_console = Console(stderr=True)


@contextlib.contextmanager
def status(title: str) -> Iterator[Callable[[str], None]]:
    """Spinner with a changing message; yields ``update(message)``."""
    with _console.status(title) as st:

        def update(msg: str) -> None:
            st.update(f"{title}: {msg}")
            if _console.is_terminal:  # a log for people; piped stderr carries errors only
                _console.log(msg)

        yield update
