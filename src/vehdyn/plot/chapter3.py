"""Figures of the notes' sections 3.1-3.3: acceleration and braking limits, brake distribution.

Each function computes its curves with :mod:`vehdyn.analysis.longitudinal` and returns a
matplotlib figure (saved by the caller, e.g. :meth:`vehdyn.textbook.Reproduction.save_figure`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vehdyn.analysis import longitudinal as lo
from vehdyn.plot.style import pyplot

__all__ = [
    "fig_brake_distributions",
    "fig_optimal_distribution",
    "fig_single_axle_braking",
    "fig_single_axle_drive",
]


def _share_grid(L: float, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    share = np.linspace(0.02, 0.98, 193)
    a2 = share * L
    return share, L - a2, a2


def fig_single_axle_drive(mu: float = 1.0, h: float = 0.55, L: float = 2.5) -> Any:
    """Fig. 3.4: maximum acceleration of RWD and FWD vehicles over ``a2/(a1+a2)``."""
    plt = pyplot()
    share, a1, a2 = _share_grid(L, h)
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    ax.plot(
        share, np.asarray(lo.max_acceleration_rwd(mu, a1, a2, h)), label="rear-wheel drive (3.20)"
    )
    ax.plot(
        share, np.asarray(lo.max_acceleration_fwd(mu, a1, a2, h)), label="front-wheel drive (3.21)"
    )
    ax.plot(share, a2 / h, "k:", label="tilting limit a2/h (3.13)")
    ax.axvspan(0.4, 0.5, color="C0", alpha=0.12)
    ax.axvspan(0.55, 0.60, color="C1", alpha=0.12)
    ax.set(
        xlabel="a2/(a1+a2) [-]",
        ylabel="dv/dt / g [-]",
        ylim=(0.0, 1.2 * mu),
        title=f"Single axle drive: µ = {mu:g}, h = {h:g} m, a1 + a2 = {L:g} m",
    )
    ax.legend(loc="upper center")
    ax.grid(True, alpha=0.3)
    return fig


def fig_single_axle_braking(mu: float = 1.0, h: float = 0.55, L: float = 2.5) -> Any:
    """Fig. 3.5: maximum deceleration braking the front or the rear axle only."""
    plt = pyplot()
    share, a1, a2 = _share_grid(L, h)
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    ax.plot(
        share,
        np.asarray(lo.max_deceleration_front_braking(mu, a1, a2, h)),
        label="front axle braked (3.23)",
    )
    ax.plot(
        share,
        np.asarray(lo.max_deceleration_rear_braking(mu, a1, a2, h)),
        label="rear axle braked (3.24)",
    )
    ax.plot(share, -a1 / h, "k:", label="tilting limit -a1/h (3.13)")
    ax.axvspan(0.4, 0.6, color="0.5", alpha=0.12)
    ax.set(
        xlabel="a2/(a1+a2) [-]",
        ylabel="dv/dt / g [-]",
        ylim=(-1.2 * mu, 0.0),
        title=f"Single axle braking: µ = {mu:g}, h = {h:g} m, a1 + a2 = {L:g} m",
    )
    ax.legend(loc="lower center")
    ax.grid(True, alpha=0.3)
    return fig


def fig_optimal_distribution(a1: float, a2: float, h: float) -> Any:
    """Fig. 3.6: optimal drive and brake forces (3.30), (3.31) between the tilting limits."""
    plt = pyplot()
    z = np.linspace(-a1 / h, a2 / h, 401)
    f1, f2 = (np.asarray(f) for f in lo.optimal_force_distribution(z, a1, a2, h))
    fig, ax = plt.subplots(figsize=(5.6, 5.0))
    ax.plot(f1, f2, "C0", lw=2, label="optimal distribution")
    for c in (-1.0, -0.5, 0.5, 1.0):  # lines of constant dv/dt/g (3.25)
        x = np.linspace(-2, 2, 3)
        ax.plot(x, c - x, color="0.7", lw=0.8)
        ax.annotate(f"{c:+.1f} g", (c / 2, c / 2), color="0.4", fontsize=8)
    k0 = float(lo.optimal_initial_gradient(a1, a2))
    x = np.linspace(-0.6, 0.6, 3)
    ax.plot(x, k0 * x, "k--", lw=0.8, label=f"initial gradient a1/a2 = {k0:.2f} (3.34)")
    ax.set(
        xlabel="F_x1 / (m g) [-]",
        ylabel="F_x2 / (m g) [-]",
        xlim=(-1.6, 0.8),
        ylim=(-0.8, 1.6),
        title=f"Optimal distribution (a1 = {a1:g}, a2 = {a2:g}, h = {h:g} m)",
    )
    ax.set_aspect("equal")
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(True, alpha=0.3)
    return fig


def fig_brake_distributions(
    a1: float,
    a2: float,
    h: float,
    dists: dict[str, lo.BrakeDistribution],
    mus: Sequence[float] = (0.3, 0.5, 0.8, 1.0),
) -> Any:
    """Fig. 3.7: installed brake distributions below the optimal curve, with their lock points."""
    plt = pyplot()
    L = a1 + a2
    z = np.linspace(0.0, min(a1 / h, 1.3), 300)
    f1, f2 = (-np.asarray(f) for f in lo.optimal_force_distribution(-z, a1, a2, h))
    fig, ax = plt.subplots(figsize=(5.8, 5.0))
    ax.plot(f1, f2, "k", lw=2, label="optimal")
    B1 = np.linspace(0.0, 1.2, 300)
    for i, (name, d) in enumerate(dists.items()):
        ax.plot(B1, np.asarray(lo.brake_forces(d, B1)), f"C{i}", label=name)
        for mu in mus:
            zl, _ = lo.lock_deceleration(d, mu, a1, a2, h)
            zl = float(zl)
            b1 = np.interp(zl, B1 + np.asarray(lo.brake_forces(d, B1)), B1)
            ax.plot(b1, zl - b1, f"C{i}o", ms=4)
    for mu in mus:  # lock lines: front B1 = mu (a2/L + h/L z), rear B2 = mu (a1/L - h/L z)
        zz = np.linspace(0.0, 1.3, 50)
        lock1 = mu * (a2 / L + h / L * zz)
        ax.plot(lock1, zz - lock1, color="0.6", lw=0.7, ls="--")
        b2 = mu * (a1 / L - h / L * zz)
        ax.plot(zz - b2, b2, color="0.6", lw=0.7, ls=":")
        ax.annotate(
            f"µ={mu:g}", (mu * (a2 / L + h / L * mu), mu * (a1 / L - h / L * mu)), fontsize=7
        )
    ax.set(
        xlabel="front brake force -F_x1/(m g) [-]",
        ylabel="rear brake force -F_x2/(m g) [-]",
        xlim=(0, 1.1),
        ylim=(0, 0.6),
        title="Brake force distributions (dots: first axle locks)",
    )
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, alpha=0.3)
    return fig
