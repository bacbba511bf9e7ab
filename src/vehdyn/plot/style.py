"""Common figure set-up for all vehdyn plots."""

from __future__ import annotations

import os
from typing import Any


def pyplot() -> Any:
    """Import matplotlib's pyplot with a non-interactive backend when there is no display."""
    import matplotlib as mpl

    if not os.environ.get("DISPLAY") and "MPLBACKEND" not in os.environ:
        mpl.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig: Any, path: Any, *, dpi: int = 120) -> Any:
    """Save ``fig`` as PNG and close it; returns the path."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return path
