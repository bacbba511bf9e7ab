"""Plots of TMeasy tire characteristics (notes, Figs. 2.10, 2.12-2.14, 4.15).

All curves are steady-state values of :func:`vehdyn.tire.combined_forces` for a freely rolling
tire at the speed ``v`` (default 20 m/s): ``s_y = tan(alpha)``, ``Omega = v / r_D``, the
deflection from the load (inverse of Eq. (2.36)).  Each function returns a matplotlib figure.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.plot.style import pyplot
from vehdyn.tire import (
    TMeasyParams,
    camber_slip,
    combined_forces,
    contact_length,
    rolling_radius,
    self_aligning_torque,
    static_deflection,
)

__all__ = [
    "lateral_state",
    "plot_camber",
    "plot_combined",
    "plot_lateral",
    "plot_load_influence",
    "plot_longitudinal",
    "plot_rig_transient",
    "plot_tire_overview",
]


def _default_loads(p: TMeasyParams) -> list[float]:
    fzn = float(np.asarray(p.Fz_N))
    return [0.5 * fzn, fzn, 1.5 * fzn, 2.0 * fzn]


def lateral_state(
    p: TMeasyParams,
    alpha: Any,
    F_z: Any,
    *,
    s_x: Any = 0.0,
    gamma: Any = 0.0,
    v: float = 20.0,
    mu: float = 1.0,
) -> dict[str, np.ndarray]:
    """Steady forces and torque of a rolling tire at slip angle(s) ``alpha`` [rad] and load(s).

    Returns ``F_x``, ``F_y`` [N] and ``M_z = M_S`` [N m] (broadcast shape).
    """
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (alpha, F_z, s_x, gamma)))
    shape = arrays[0].shape
    flat = [jnp.asarray(a.ravel()) for a in arrays]
    out = _lateral_jit(p, *flat, float(v), float(mu))
    return {k: np.asarray(val).reshape(shape) for k, val in out.items()}


@jax.jit
def _lateral_jit(
    p: TMeasyParams, alpha: Any, F_z: Any, s_x: Any, gamma: Any, v: Any, mu: Any
) -> Any:
    dz = static_deflection(F_z, p)
    dr = dz / jnp.cos(gamma)
    r_D = rolling_radius(dr, p)
    L = contact_length(dr, p.r0)
    omega = v * jnp.cos(alpha) / r_D
    s_g = camber_slip(omega, gamma, r_D, L, p)
    f = combined_forces(s_x, jnp.tan(alpha), F_z, p, mu, s_g)
    return {"F_x": f.F_x, "F_y": f.F_y, "M_z": self_aligning_torque(f, L)}


def plot_longitudinal(
    p: TMeasyParams, loads: Sequence[float] | None = None, *, title: str = ""
) -> Any:
    """``F_x(s_x)`` at several wheel loads (Fig. 2.12)."""
    plt = pyplot()
    loads = list(loads) if loads is not None else _default_loads(p)
    sx = np.linspace(-1.0, 1.0, 401)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for fz in loads:
        r = lateral_state(p, 0.0, fz, s_x=sx)
        ax.plot(sx, r["F_x"] / 1e3, label=f"$F_z$ = {fz / 1e3:.1f} kN")
    ax.set_xlabel("longitudinal slip $s_x$ [-]")
    ax.set_ylabel("$F_x$ [kN]")
    ax.set_title(title or "longitudinal force (cf. Fig. 2.12)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def plot_lateral(p: TMeasyParams, loads: Sequence[float] | None = None, *, title: str = "") -> Any:
    """``F_y(alpha)`` and ``M_z(alpha)`` at several wheel loads (Fig. 2.13)."""
    plt = pyplot()
    loads = list(loads) if loads is not None else _default_loads(p)
    a_deg = np.linspace(-20.0, 20.0, 401)
    a = np.deg2rad(a_deg)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True)
    for fz in loads:
        r = lateral_state(p, a, fz)
        lab = f"$F_z$ = {fz / 1e3:.1f} kN"
        ax1.plot(a_deg, r["F_y"] / 1e3, label=lab)
        ax2.plot(a_deg, r["M_z"], label=lab)
    ax1.set_ylabel("$F_y$ [kN]")
    ax2.set_ylabel("$M_z = -n F_y$ [N m]")
    ax2.set_xlabel(r"slip angle $\alpha$ [deg]")
    ax1.set_title(title or "lateral force and self-aligning torque (cf. Fig. 2.13)")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    ax1.legend(fontsize=8)
    return fig


def plot_combined(p: TMeasyParams, F_z: float | None = None, *, title: str = "") -> Any:
    """Two-dimensional characteristics (Fig. 2.14): ``F_y`` over ``F_x`` for
    ``|s_x| = 1, 2, 4, 6, 10, 15 %`` and ``|alpha| = 1, 2, 4, 6, 10, 14 deg``."""
    plt = pyplot()
    fz = float(np.asarray(p.Fz_N)) if F_z is None else F_z
    sx_levels = np.array([0.01, 0.02, 0.04, 0.06, 0.10, 0.15])
    a_levels = np.deg2rad([1.0, 2.0, 4.0, 6.0, 10.0, 14.0])
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    sx_sweep = np.linspace(-1.0, 1.0, 401)
    a_sweep = np.deg2rad(np.linspace(-30.0, 30.0, 401))
    for a in a_levels:  # lines of constant slip angle, s_x varying
        for sgn in (1.0, -1.0):
            r = lateral_state(p, sgn * a, fz, s_x=sx_sweep)
            ax.plot(r["F_x"] / 1e3, r["F_y"] / 1e3, color="tab:blue", lw=0.9)
    for sx in sx_levels:  # lines of constant longitudinal slip, alpha varying
        for sgn in (1.0, -1.0):
            r = lateral_state(p, a_sweep, fz, s_x=sgn * sx)
            ax.plot(r["F_x"] / 1e3, r["F_y"] / 1e3, color="tab:red", lw=0.9)
    ax.plot([], [], color="tab:blue", label=r"$|\alpha|$ = 1, 2, 4, 6, 10, 14 deg")
    ax.plot([], [], color="tab:red", label=r"$|s_x|$ = 1, 2, 4, 6, 10, 15 %")
    ax.set_aspect("equal")
    ax.set_xlabel("$F_x$ [kN]")
    ax.set_ylabel("$F_y$ [kN]")
    ax.set_title(title or f"combined characteristics at $F_z$ = {fz / 1e3:.1f} kN (cf. Fig. 2.14)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    return fig


def plot_load_influence(
    p: TMeasyParams, alphas_deg: Sequence[float] = (1.0, 2.0, 4.0, 6.0, 10.0), *, title: str = ""
) -> Any:
    """Lateral force over wheel load at several slip angles (Fig. 4.15): digressive in ``F_z``."""
    plt = pyplot()
    fzn = float(np.asarray(p.Fz_N))
    fz = np.linspace(0.0, 2.5 * fzn, 401)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for a in alphas_deg:
        r = lateral_state(p, np.deg2rad(a), fz)
        ax.plot(fz / 1e3, r["F_y"] / 1e3, label=rf"$\alpha$ = {a:g} deg")
    ax.set_xlabel("$F_z$ [kN]")
    ax.set_ylabel("$F_y$ [kN]")
    ax.set_title(title or "lateral force over wheel load (cf. Fig. 4.15)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def plot_camber(
    p: TMeasyParams,
    F_z: float | None = None,
    gammas_deg: Sequence[float] = (0.0, 2.0, 4.0, 6.0, 8.0),
    *,
    title: str = "",
) -> Any:
    """``F_y(alpha)`` of a cambered tire (Fig. 2.10), camber force with the global inclination."""
    plt = pyplot()
    fz = float(np.asarray(p.Fz_N)) if F_z is None else F_z
    a_deg = np.linspace(-15.0, 15.0, 401)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for g in gammas_deg:
        r = lateral_state(p, np.deg2rad(a_deg), fz, gamma=np.deg2rad(g))
        ax.plot(a_deg, r["F_y"] / 1e3, label=rf"$\gamma$ = {g:g} deg")
    ax.set_xlabel(r"slip angle $\alpha$ [deg]")
    ax.set_ylabel("$F_y$ [kN]")
    ax.set_title(title or f"camber influence at $F_z$ = {fz / 1e3:.1f} kN (cf. Fig. 2.10)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def plot_rig_transient(result: Any, *, title: str = "") -> Any:
    """Force build-up of a tire-rig run (:func:`vehdyn.models.tire_rig.sweep`)."""
    plt = pyplot()
    t = np.asarray(result.t)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6.4, 5.2), sharex=True)
    ax1.plot(t, np.rad2deg(np.asarray(result["alpha"])), color="k")
    ax1.set_ylabel(r"$\alpha$ [deg]")
    ax2.plot(t, np.asarray(result["F_y"]) / 1e3, label="dynamic tire")
    ax2.plot(t, np.asarray(result["F_y_ss"]) / 1e3, "--", label="steady state")
    ax2.set_ylabel("$F_y$ [kN]")
    ax2.set_xlabel("t [s]")
    ax1.set_title(title or "tire test rig: step in slip angle")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    ax2.legend(fontsize=8)
    return fig


def plot_tire_overview(p: TMeasyParams, *, name: str = "") -> Any:
    """One page: ``F_x(s_x)``, ``F_y(alpha)``, ``M_z(alpha)`` and the combined diagram."""
    plt = pyplot()
    fzn = float(np.asarray(p.Fz_N))
    fig, axs = plt.subplots(2, 2, figsize=(10, 8))
    sx = np.linspace(-1.0, 1.0, 401)
    a_deg = np.linspace(-20.0, 20.0, 401)
    for fz in _default_loads(p):
        lab = f"{fz / 1e3:.1f} kN"
        axs[0, 0].plot(sx, lateral_state(p, 0.0, fz, s_x=sx)["F_x"] / 1e3, label=lab)
        r = lateral_state(p, np.deg2rad(a_deg), fz)
        axs[0, 1].plot(a_deg, r["F_y"] / 1e3, label=lab)
        axs[1, 0].plot(a_deg, r["M_z"], label=lab)
    for a in np.deg2rad([1.0, 2.0, 4.0, 6.0, 10.0, 14.0]):
        for sgn in (1.0, -1.0):
            r = lateral_state(p, sgn * a, fzn, s_x=np.linspace(-1.0, 1.0, 401))
            axs[1, 1].plot(r["F_x"] / 1e3, r["F_y"] / 1e3, color="tab:blue", lw=0.8)
    axs[0, 0].set(xlabel="$s_x$ [-]", ylabel="$F_x$ [kN]")
    axs[0, 1].set(xlabel=r"$\alpha$ [deg]", ylabel="$F_y$ [kN]")
    axs[1, 0].set(xlabel=r"$\alpha$ [deg]", ylabel="$M_z$ [N m]")
    axs[1, 1].set(xlabel="$F_x$ [kN]", ylabel="$F_y$ [kN]", aspect="equal")
    for ax in axs.flat:
        ax.grid(True, alpha=0.3)
    axs[0, 0].legend(fontsize=8, title="$F_z$")
    fig.suptitle(name or "TMeasy tire")
    return fig
