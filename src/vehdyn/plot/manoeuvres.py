"""ISO-report figures of the manoeuvres (:class:`~vehdyn.manoeuvres.result.ManoeuvreResult`).

Angles are drawn in degrees, as in the standards' reports and Figs. 6.1, 6.3, 6.5 of the notes.
:func:`figures_for` returns ``(file name, figure)`` pairs for a result.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

__all__ = ["figures_for"]

_DEG = 180.0 / math.pi
_LABEL = {
    "delta_sw": ("steering-wheel angle", "deg", _DEG),
    "yaw_rate": ("yaw rate", "deg/s", _DEG),
    "a_y": ("lateral acceleration", "m/s$^2$", 1.0),
    "a_x": ("longitudinal acceleration", "m/s$^2$", 1.0),
    "beta": ("side-slip angle", "deg", _DEG),
    "roll": ("roll angle", "deg", _DEG),
    "v": ("speed", "km/h", 3.6),
    "y": ("lateral position", "m", 1.0),
    "e_lat": ("path deviation", "m", 1.0),
}


def _panel(ax: Any, t: np.ndarray, ch: dict[str, np.ndarray], name: str, **kw: Any) -> None:
    label, unit, scale = _LABEL.get(name, (name, "", 1.0))
    ax.plot(t, np.asarray(ch[name]) * scale, **kw)
    ax.set_ylabel(f"{label} [{unit}]")
    ax.grid(True, alpha=0.3)


def _time_histories(res: Any, names: list[str], title: str, max_runs: int = 12) -> Any:
    plt = pyplot()
    first = next(iter(res.runs.values()))
    names = [n for n in names if n in first]
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(7, 1.8 * len(names) + 0.8))
    axes = np.atleast_1d(axes)
    for label, ch in list(res.runs.items())[:max_runs]:
        for ax, n in zip(axes, names, strict=True):
            if n in ch:
                _panel(ax, ch["t"], ch, n, lw=1.0, label=label)
    axes[-1].set_xlabel("time [s]")
    if len(res.runs) > 1:
        axes[0].legend(fontsize=6, ncol=3)
    fig.suptitle(title)
    return fig


def _step(res: Any) -> list[tuple[str, Any]]:
    fig = _time_histories(
        res, ["delta_sw", "yaw_rate", "a_y", "beta", "roll"],
        f"ISO 7401 step steer, {res.vehicle}, v = {res.options['v'] * 3.6:.0f} km/h",
    )  # fmt: skip
    rows = {r["channel"]: r for r in res.table}
    for ax, n in zip(
        fig.axes[1:], [n for n in ("yaw_rate", "a_y", "beta", "roll") if n in rows], strict=False
    ):
        r = rows[n]
        scale = _LABEL[n][2]
        ax.axvline(r["t_ref"], color="k", lw=0.5, ls=":")
        ax.axvline(r["t_ref"] + r["response_time"], color="C3", lw=0.7, ls="--")
        ax.axhline(r["steady"] * scale, color="k", lw=0.5, ls=":")
    return [("step_steer.png", fig)]


def _frequency(res: Any) -> list[tuple[str, Any]]:
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, sharex=True, figsize=(9, 6))
    f = np.array([r["frequency"] for r in res.table])
    for j, (n, unit) in enumerate((("yaw_rate", "1/s"), ("a_y", "m/(s$^2$ rad)"))):
        g = np.array([r[f"{n}_gain"] for r in res.table])
        ph = np.array([r[f"{n}_phase"] for r in res.table]) * _DEG
        axes[0, j].plot(f, g, "o-", ms=3)
        axes[0, j].set_ylabel(f"{_LABEL[n][0]} / steering-wheel angle [{unit}]")
        axes[1, j].plot(f, ph, "o-", ms=3)
        axes[1, j].set_ylabel("phase [deg]")
        axes[1, j].set_xlabel("frequency [Hz]")
        for ax in axes[:, j]:
            ax.grid(True, alpha=0.3)
    fig.suptitle(
        f"ISO 7401 {res.options['kind']} steer, {res.vehicle}, "
        f"v = {res.options['v'] * 3.6:.0f} km/h"
    )
    return [("frequency_response.png", fig)]


def _sine_with_dwell(res: Any) -> list[tuple[str, Any]]:
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for label, ch in res.runs.items():
        if label.startswith("ccw"):
            _panel(axes[0], ch["t"], ch, "delta_sw", lw=0.8)
            _panel(axes[1], ch["t"], ch, "yaw_rate", lw=0.8)
    axes[1].set_xlabel("time [s]")
    fig.suptitle(f"Sine with dwell (counter-clockwise first), {res.vehicle}")
    fig2, ax2 = plt.subplots(1, 2, figsize=(10, 4))
    for d, mk in (("ccw", "o"), ("cw", "s")):
        rows = [r for r in res.table if r["direction"] == d]
        a = [r["amplitude_per_A"] for r in rows]
        ax2[0].plot(
            a, [r["yaw_rate_ratio_1_0"] * 100 for r in rows], mk + "-", ms=3, label=f"{d}: 1.0 s"
        )
        ax2[0].plot(
            a, [r["yaw_rate_ratio_1_75"] * 100 for r in rows], mk + "--", ms=3, label=f"{d}: 1.75 s"
        )
        ax2[1].plot(a, [r["lateral_displacement"] for r in rows], mk + "-", ms=3, label=d)
    ax2[0].axhline(35, color="C3", lw=0.8)
    ax2[0].axhline(20, color="C3", lw=0.8, ls="--")
    ax2[0].set_ylabel("yaw rate / first peak [%]")
    ax2[1].axhline(res.options["min_displacement"], color="C3", lw=0.8)
    ax2[1].axvline(5.0, color="k", lw=0.5, ls=":")
    ax2[1].set_ylabel("lateral displacement at BOS + 1.07 s [m]")
    for ax in ax2:
        ax.set_xlabel("steering amplitude / A [-]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig2.suptitle(
        f"Sine with dwell: A = {res.metrics['A_deg']:.1f} deg, {'PASS' if res.passed else 'FAIL'}"
    )
    return [("sine_with_dwell_runs.png", fig), ("sine_with_dwell_ratios.png", fig2)]


def _cornering(res: Any) -> list[tuple[str, Any]]:
    plt = pyplot()
    ch = next(iter(res.runs.values()))
    ay = np.abs(ch["a_y"])
    names = [n for n in ("delta_sw", "beta", "roll") if n in ch]
    loads = ["F_z"] if "F_z" in ch else [n for n in ("F_z1", "F_z2") if n in ch]
    n_p = len(names) + (1 if loads else 0)
    fig, axes = plt.subplots(n_p, 1, sharex=True, figsize=(7, 2.2 * n_p + 0.8))
    axes = np.atleast_1d(axes)
    for ax, n in zip(axes, names, strict=False):
        label, unit, scale = _LABEL[n]
        ax.plot(ay, np.asarray(ch[n]) * scale, lw=1.0)
        ax.set_ylabel(f"{label} [{unit}]")
        ax.grid(True, alpha=0.3)
    if loads:
        ax = axes[-1]
        for n in loads:
            fz = np.asarray(ch[n])
            if fz.ndim == 2:
                for j, c in enumerate(("fl", "fr", "rl", "rr")):
                    ax.plot(ay, fz[:, j] / 1e3, lw=1.0, label=c)
            else:
                ax.plot(ay, fz / 1e3, lw=1.0, label=n)
        ax.set_ylabel("wheel loads [kN]")
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("lateral acceleration [m/s$^2$]")
    fig.suptitle(
        f"ISO 4138 steady-state cornering ({res.options.get('method', '')}), {res.vehicle}"
    )
    return [("steady_state_cornering.png", fig)]


def _lane_change(res: Any) -> list[tuple[str, Any]]:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(11, 4))
    cones = np.asarray(res.extra["cones"])
    for lane in res.extra["lanes"]:
        for yb in (lane["y_right"], lane["y_left"]):
            ax.plot([lane["x_start"], lane["x_end"]], [yb, yb], color="0.6", lw=0.8)
    ax.plot(cones[:, 0], cones[:, 1], "^", color="C1", ms=4, label="cones")
    for label, ch in list(res.runs.items())[:16]:
        ax.plot(ch["x"], ch["y"], lw=0.8, label=label)
    ax.set_xlim(cones[:, 0].min() - 15, cones[:, 0].max() + 15)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, ncol=4)
    fig.suptitle(f"{res.extra['course']}, {res.vehicle}")
    return [("lane_change.png", fig)]


def _activity(res: Any) -> list[tuple[str, Any]]:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for row in res.table:
        edges = np.asarray(row["edges"]) * _DEG
        ax.step(
            0.5 * (edges[1:] + edges[:-1]), row["share_percent"], where="mid", label=row["label"]
        )
    ax.set_xlabel("steering-wheel angle [deg]")
    ax.set_ylabel("share [%]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle(f"Steering activity (Fig. 6.5), {res.vehicle}")
    return [("steering_activity.png", fig)]


def figures_for(res: Any) -> list[tuple[str, Any]]:
    """Figures of a manoeuvre result, by manoeuvre."""
    name = res.name
    if name == "iso7401_step":
        return _step(res)
    if name in ("iso7401_random", "iso7401_sine"):
        return _frequency(res)
    if name == "sine_with_dwell":
        return _sine_with_dwell(res)
    if name.startswith("iso4138"):
        return _cornering(res)
    if name.startswith("iso3888"):
        return _lane_change(res)
    if name == "straight_ahead":
        hist = _time_histories(
            res, ["delta_sw", "y", "a_y", "yaw_rate"], f"Straight ahead, {res.vehicle}"
        )
        return [*_activity(res), ("time_histories.png", hist)]
    return [
        (
            "time_histories.png",
            _time_histories(
                res,
                ["delta_sw", "v", "a_x", "a_y", "yaw_rate", "beta", "e_lat"],
                f"{name}, {res.vehicle}",
            ),
        )
    ]
