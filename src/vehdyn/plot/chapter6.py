"""Figures of chapter 6.1 of the notes: steady-state cornering (Fig. 6.1), the real step input
(Fig. 6.2), the step steer (Fig. 6.3) and the steering activity (Fig. 6.5)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

__all__ = ["fig6_1", "fig6_2", "fig6_3", "fig6_5"]

_DEG = 180.0 / math.pi
_STYLES = ("-", "--", ":", "-.")


def fig6_1(runs: Mapping[str, Mapping[str, np.ndarray]], *, title: str) -> Any:
    """Steering-wheel angle, side slip, roll and wheel loads over a_y, one line style per run."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    ax_d, ax_b, ax_r, ax_f = axes.ravel()
    for (label, ch), ls in zip(runs.items(), _STYLES, strict=False):
        ay = np.abs(ch["a_y"])
        ax_d.plot(ay, ch["delta_sw"] * _DEG, ls, color="C0", label=label)
        ax_b.plot(ay, ch["beta"] * _DEG, ls, color="C0", label=label)
        ax_r.plot(ay, ch["roll"] * _DEG, ls, color="C0", label=label)
        for j, (c, col) in enumerate(zip(("fl", "fr", "rl", "rr"), ("C0", "C1", "C2", "C3"),
                                         strict=True)):  # fmt: skip
            ax_f.plot(ay, ch["F_z"][:, j] / 1e3, ls, color=col, label=f"{c}, {label}")
    ax_d.set_ylabel("steering-wheel angle [deg]")
    ax_b.set_ylabel("side-slip angle [deg]")
    ax_r.set_ylabel("roll angle [deg]")
    ax_f.set_ylabel("wheel loads [kN]")
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("lateral acceleration [m/s$^2$]")
    ax_d.legend(fontsize=7)
    ax_f.legend(fontsize=6, ncol=2)
    fig.suptitle(title)
    return fig


def fig6_2(t: np.ndarray, delta_sw: np.ndarray, *, t_start: float, title: str) -> Any:
    """The real step input against the ideal step."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, delta_sw * _DEG, label="real step (finite steering rate)")
    ideal = np.where(t >= t_start, float(delta_sw[-1]), 0.0)
    ax.plot(t, ideal * _DEG, "--", color="0.5", label="ideal step")
    ax.set_xlim(t_start - 0.3, t_start + 1.0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("steering-wheel angle [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(title)
    return fig


def fig6_3(ch: Mapping[str, np.ndarray], *, title: str) -> Any:
    """Yaw rate, lateral acceleration, side slip and roll over time."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    spec = (
        ("yaw_rate", "yaw rate [deg/s]", _DEG),
        ("a_y", "lateral acceleration [m/s$^2$]", 1.0),
        ("beta", "side-slip angle [deg]", _DEG),
        ("roll", "roll angle [deg]", _DEG),
    )
    for ax, (n, label, scale) in zip(axes.ravel(), spec, strict=True):
        ax.plot(ch["t"], np.asarray(ch[n]) * scale)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title)
    return fig


def fig6_5(rows: Sequence[Mapping[str, Any]], *, title: str) -> Any:
    """Steering-activity histograms, one panel per road."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(rows), figsize=(4 * len(rows), 3.6), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, row in zip(axes, rows, strict=True):
        edges = np.asarray(row["edges"]) * _DEG
        ax.bar(0.5 * (edges[1:] + edges[:-1]), row["share_percent"], width=np.diff(edges),
               edgecolor="k", linewidth=0.4)  # fmt: skip
        ax.set_title(row["label"], fontsize=9)
        ax.set_xlabel("steering-wheel angle [deg]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("share [%]")
    fig.suptitle(title)
    return fig
