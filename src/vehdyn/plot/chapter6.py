"""Figures of chapter 6 of the notes: steady-state cornering (Figs. 6.1, 6.7, 6.10), the real step
input (Fig. 6.2), the step steer (Figs. 6.3, 6.8), the steering activity (Fig. 6.5), the coach's
roll steer (Fig. 6.6) and the rear-axle kinematics (Fig. 6.9)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

CORNER_NAMES = ("fl", "fr", "rl", "rr")

__all__ = ["fig6_1", "fig6_2", "fig6_3", "fig6_5", "fig6_6", "fig6_8", "fig6_9"]

_DEG = 180.0 / math.pi
_STYLES = ("-", "--", ":", "-.")


def fig6_1(
    runs: Mapping[str, Mapping[str, np.ndarray]],
    *,
    title: str,
    styles: Mapping[str, str] | None = None,
    rear_load_difference: bool = False,
) -> Any:
    """Steering-wheel angle, side slip, roll and wheel loads over a_y, one line style per run
    (``styles``: run -> line style; default in order ``-``, ``--``, ``:``, ``-.``).  With
    ``rear_load_difference`` the last panel shows the rear axle's wheel-load difference (outer
    minus inner, Fig. 6.10) instead of the four wheel loads."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    ax_d, ax_b, ax_r, ax_f = axes.ravel()
    order = dict(zip(runs, _STYLES, strict=False))
    for label, ch in runs.items():
        ls = (styles or {}).get(label, order.get(label, "-"))
        ay = np.abs(ch["a_y"])
        ax_d.plot(ay, ch["delta_sw"] * _DEG, ls, color="C0", label=label)
        ax_b.plot(ay, ch["beta"] * _DEG, ls, color="C0", label=label)
        ax_r.plot(ay, ch["roll"] * _DEG, ls, color="C0", label=label)
        fz = np.asarray(ch["F_z"])
        if rear_load_difference:
            sgn = np.sign(np.mean(ch["a_y"]))  # outer minus inner in either turn direction
            ax_f.plot(ay, sgn * (fz[:, 3] - fz[:, 2]) / 1e3, ls, color="C0", label=label)
            continue
        for j, (c, col) in enumerate(zip(("fl", "fr", "rl", "rr"), ("C0", "C1", "C2", "C3"),
                                         strict=True)):  # fmt: skip
            ax_f.plot(ay, fz[:, j] / 1e3, ls, color=col, label=f"{c}, {label}")
    ax_d.set_ylabel("steering-wheel angle [deg]")
    ax_b.set_ylabel("side-slip angle [deg]")
    ax_r.set_ylabel("roll angle [deg]")
    ax_f.set_ylabel(
        "rear wheel-load difference, outer - inner [kN]" if rear_load_difference
        else "wheel loads [kN]"
    )  # fmt: skip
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


def fig6_6(rs: Mapping[str, np.ndarray], *, title: str) -> Any:
    """Roll steer: steer angle of the front (--) and rear (-) axle over the body roll angle."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    roll = np.asarray(rs["roll"]) * _DEG
    ax.plot(roll, np.asarray(rs["front"]) * _DEG, "--", color="C0", label="front axle")
    ax.plot(roll, np.asarray(rs["rear"]) * _DEG, "-", color="C0", label="rear axle")
    ax.set_xlabel("roll angle [deg]")
    ax.set_ylabel("roll steer angle [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(title)
    return fig


def fig6_8(
    runs: Mapping[str, Mapping[str, np.ndarray]],
    *,
    styles: Mapping[str, str],
    labels: Mapping[str, str],
    title: str,
) -> Any:
    """Step steer of several runs: a_y, roll, yaw rate, side slip and wheel loads over time."""
    plt = pyplot()
    fig, axes = plt.subplots(3, 2, figsize=(10, 8.5), sharex=True)
    spec = (
        ("a_y", "lateral acceleration [m/s$^2$]", 1.0),
        ("roll", "roll angle [deg]", _DEG),
        ("yaw_rate", "yaw rate [deg/s]", _DEG),
        ("beta", "side-slip angle [deg]", _DEG),
    )
    flat = axes.ravel()
    for key, ch in runs.items():
        ls = styles.get(key, "-")
        for ax, (n, label, scale) in zip(flat[:4], spec, strict=True):
            ax.plot(ch["t"], np.asarray(ch[n]) * scale, ls, color="C0", label=labels.get(key, key))
            ax.set_ylabel(label)
        for ax, axle in zip(flat[4:], ("front", "rear"), strict=True):
            j0 = 0 if axle == "front" else 2
            for j, (c, col) in enumerate(zip(CORNER_NAMES[j0 : j0 + 2], ("C0", "C3"), strict=True)):
                ax.plot(ch["t"], np.asarray(ch["F_z"])[:, j0 + j] / 1e3, ls, color=col,
                        label=f"{c}, {labels.get(key, key)}")  # fmt: skip
            ax.set_ylabel(f"wheel loads, {axle} [kN]")
    for ax in flat:
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    flat[0].legend(fontsize=7)
    flat[4].legend(fontsize=6, ncol=2)
    flat[5].legend(fontsize=6, ncol=2)
    fig.suptitle(title)
    return fig


def fig6_9(
    sweeps: Mapping[str, Mapping[str, np.ndarray]], *, styles: Mapping[str, str], title: str
) -> Any:
    """Rear-axle kinematics over the wheel travel: roll-centre height, camber, toe, track."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharey=True)
    spec = (
        ("roll_center_z", "roll-centre height [mm]", 1e3),
        ("camber", "camber [deg]", _DEG),
        ("toe", "toe-in [deg]", _DEG),
        ("cp_y", "track change 2 dy_P [mm]", 2e3),
    )
    for name, sw in sweeps.items():
        s = np.asarray(sw["travel"]) * 1e3
        for ax, (n, label, scale) in zip(axes.ravel(), spec, strict=True):
            y = np.asarray(sw[n], dtype=float)
            if n == "cp_y":
                y = y - y[int(np.argmin(np.abs(s)))]
            ax.plot(y * scale, s, styles.get(name, "-"), color="C0", label=name)
            ax.set_xlabel(label)
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel("wheel travel [mm] (+ = jounce)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    return fig
