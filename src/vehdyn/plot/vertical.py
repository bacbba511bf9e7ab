"""Figures of chapter 5 (vertical dynamics).  Every function returns a matplotlib figure."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

__all__ = [
    "characteristics_figure",
    "dynamic_stiffness_figure",
    "free_vibration_figure",
    "time_history_figure",
    "track_figure",
]


def free_vibration_figure(
    t: np.ndarray, curves: Sequence[tuple[str, np.ndarray]], *, title: str = ""
) -> Any:
    """Fig. 5.2: ``z(t)/z_0`` of the damped single-mass oscillator for several dampings."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    for label, z in curves:
        ax.plot(t, z, label=label)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("z / z0 [-]")
    ax.set_title(title or "Fig. 5.2: damped vibration")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def track_figure(s: np.ndarray, z: np.ndarray, *, title: str = "") -> Any:
    """Fig. 5.4: track profile ``z(s)`` [mm over m]."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 2.8))
    ax.plot(s, 1e3 * np.asarray(z), lw=1.0)
    ax.set_xlabel("s [m]")
    ax.set_ylabel("z_R [mm]")
    ax.set_title(title or "Fig. 5.4: track profile 1")
    ax.grid(alpha=0.3)
    return fig


def time_history_figure(
    t: np.ndarray,
    curves: Sequence[tuple[str, np.ndarray, str]],
    *,
    ylabel: str,
    title: str,
) -> Any:
    """Time histories (Figs. 5.5, 5.7): ``curves`` = ``(label, values, linestyle)``."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 3.2))
    for label, y, ls in curves:
        ax.plot(t, y, ls, label=label, lw=1.0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def characteristics_figure(
    curves: Sequence[tuple[str, np.ndarray, np.ndarray]],
    *,
    xlabel: str,
    ylabel: str,
    title: str,
) -> Any:
    """Force characteristics (Figs. 5.6, 5.8): ``curves`` = ``(label, x, F)``."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    for label, x, F in curves:
        ax.plot(x, F, label=label)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def dynamic_stiffness_figure(response: Any, *, sweep: Any = None, title: str = "") -> Any:
    """Fig. 5.10: dynamic stiffness [N/mm] and dissipation angle [deg] over frequency, one line
    per amplitude (:class:`~vehdyn.analysis.frequency.FrequencyResponse`); an optional sweep
    response is drawn dashed."""
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True)
    for j, A in enumerate(response.A):
        lab = f"A = {1e3 * A:g} mm"
        a1.plot(response.f, response.c_dyn[j] / 1e3, label=lab)
        a2.plot(response.f, response.psi_deg[j], label=lab)
    if sweep is not None:
        for j, A in enumerate(sweep.A):
            lab = f"sweep, A = {1e3 * A:g} mm"
            a1.plot(sweep.f, sweep.c_dyn[j] / 1e3, "k--", lw=0.8, label=lab)
            a2.plot(sweep.f, sweep.psi_deg[j], "k--", lw=0.8, label=lab)
    a1.set_ylabel("dynamic stiffness [N/mm]")
    a2.set_ylabel("dissipation angle [deg]")
    a2.set_xlabel("f [Hz]")
    a1.set_title(title or "Fig. 5.10: hydro-mount")
    a1.legend(fontsize=7)
    for a in (a1, a2):
        a.grid(alpha=0.3)
    return fig
