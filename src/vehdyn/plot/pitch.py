"""Plots of the planar pitch model: braking time histories and pitch over deceleration."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

__all__ = ["plot_braking", "plot_pitch_vs_deceleration"]


def plot_braking(
    runs: Mapping[str, Any], *, R: float, title: str = "", prefix: str = "vehicle."
) -> Any:
    """Time histories of braking runs (``{label: SimResult}``): speed and wheel circumferential
    speeds, brake slips, pitch angle [deg], wheel loads.  ``R`` [m] converts the wheel speeds;
    ``prefix`` is the pitch model's block name in the result (``"vehicle."`` in
    ``pitch_plane_abs``, ``""`` for a run of ``pitch_plane`` itself).  A run stopped by an event
    (standstill) is drawn up to the event time only."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    (ax_v, ax_s), (ax_b, ax_f) = axes
    for k, (label, res) in enumerate(runs.items()):
        c = f"C{k}"
        sl, t = _until_event(res)

        def ch(name: str, sl: slice = sl, res: Any = res) -> Any:
            return np.asarray(res[prefix + name])[sl]

        v = ch("xd_A")
        w1 = R * ch("phid_R1")
        w2 = R * ch("phid_R2")
        ax_v.plot(t, v * 3.6, color=c, label=f"{label}: vehicle")
        ax_v.plot(t, w1 * 3.6, color=c, ls="--", lw=0.8, label=f"{label}: front wheel")
        ax_v.plot(t, w2 * 3.6, color=c, ls=":", lw=0.8, label=f"{label}: rear wheel")
        vs = np.maximum(v, 0.5)
        ax_s.plot(t, (w1 - v) / vs, color=c, ls="--", lw=0.8, label=f"{label}: front")
        ax_s.plot(t, (w2 - v) / vs, color=c, ls=":", lw=0.8, label=f"{label}: rear")
        ax_b.plot(t, np.rad2deg(ch("beta_A")), color=c, label=label)
        ax_f.plot(t, ch("F_z1") / 1e3, color=c, ls="--", label=f"{label}: front")
        ax_f.plot(t, ch("F_z2") / 1e3, color=c, ls=":", label=f"{label}: rear")
    ax_v.set_ylabel("speed [km/h]")
    ax_s.set_ylabel("brake slip (R Omega - v)/v [-]")
    ax_s.set_ylim(-1.05, 0.05)
    ax_b.set_ylabel("pitch angle beta_A [deg] (nose down +)")
    ax_f.set_ylabel("wheel load (axle) [kN]")
    for ax in (ax_b, ax_f):
        ax.set_xlabel("time [s]")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    if title:
        fig.suptitle(title)
    return fig


def _until_event(res: Any) -> tuple[slice, np.ndarray]:
    """Samples up to a terminal event and their times, the last one at the event time (the
    sample after the event holds the state there, :mod:`vehdyn.core.events`)."""
    t = np.asarray(res.t, dtype=float)
    n_valid = getattr(res, "n_valid", None)
    if n_valid is None or int(n_valid) >= len(t):
        return slice(None), t
    n = int(n_valid)
    t = t[: n + 1].copy()
    t_ev = getattr(res, "t_event", None)
    if t_ev is not None and np.size(t_ev) and np.isfinite(np.ravel(t_ev)).any():
        t[n] = float(np.nanmin(np.ravel(t_ev)))  # the first event to fire
    return slice(0, n + 1), t


def plot_pitch_vs_deceleration(
    decel: Sequence[float], pitch: Mapping[str, Sequence[float]], *, title: str = ""
) -> Any:
    """Steady pitch angle [deg] over the deceleration [m/s^2], one line per kinematics variant."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for label, values in pitch.items():
        ax.plot(decel, np.rad2deg(np.asarray(values)), marker="o", ms=3, label=label)
    ax.set_xlabel("deceleration -a_x [m/s^2]")
    ax.set_ylabel("steady pitch angle [deg] (nose down +)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    return fig
