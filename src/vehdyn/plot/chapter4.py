"""Figures of the notes' chapter 4 (lateral dynamics).

Each function computes its curves with :mod:`vehdyn.analysis` / :mod:`vehdyn.models` and returns
a matplotlib figure.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vehdyn.analysis import ackermann as ak
from vehdyn.analysis import cornering as co
from vehdyn.analysis import overturning as ov
from vehdyn.analysis import single_track as st
from vehdyn.core.params import vary
from vehdyn.core.units import G_NOTES
from vehdyn.plot.style import pyplot

__all__ = [
    "fig_ackermann",
    "fig_camber",
    "fig_clothoid_entry",
    "fig_cornering_resistance",
    "fig_eigenvalues",
    "fig_overturning",
    "fig_roll_sketch",
    "fig_space_requirement",
    "fig_steady_drive_force",
    "fig_steady_state",
    "fig_step_steer",
    "fig_trailer_manoeuvres",
    "fig_understeer",
    "fig_wheel_loads",
]


def fig_ackermann(a: float, b: float, l_arm: float, lams: Sequence[float]) -> Any:
    """Ackermann angle (4.4) and the steering error of trapezoid linkages (Sect. 4.1.2)."""
    plt = pyplot()
    d2 = np.deg2rad(np.linspace(0.0, 40.0, 161))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.5, 4.0))
    ax1.plot(np.rad2deg(d2), np.rad2deg(d2), "k:", lw=0.8, label="parallel, δ1 = δ2")
    ax1.plot(
        np.rad2deg(d2),
        np.rad2deg(np.asarray(ak.ackermann_outer_angle(d2, a, b))),
        "k",
        label="Ackermann (4.4)",
    )
    for lam in lams:
        d1 = np.asarray(ak.trapezoid_outer_angle(d2, b, l_arm, lam))
        lab = f"trapezoid, λ = {np.rad2deg(lam):.1f}°"
        ax1.plot(np.rad2deg(d2), np.rad2deg(d1), label=lab)
        ax2.plot(np.rad2deg(d2), np.rad2deg(np.asarray(ak.steering_error(d2, d1, a, b))), label=lab)
    ax1.set(
        xlabel="inner wheel δ2 [deg]",
        ylabel="outer wheel δ1 [deg]",
        title=f"a = {a:g} m, b = {b:g} m",
    )
    ax2.set(
        xlabel="inner wheel δ2 [deg]",
        ylabel="steering error Δδ1 = δ1^a − δ1^A [deg]",
        title=f"steering arm {l_arm:g} m",
    )
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def fig_space_requirement(outlines: dict[str, ak.VehicleOutline]) -> Any:
    """Fig. 4.3: space requirement ΔR over the minimum radius R_min (4.6)."""
    plt = pyplot()
    R = np.linspace(2.0, 20.0, 181)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.5, 4.0))
    for name, o in outlines.items():
        dR = np.asarray(ak.space_requirement(R, o))
        lab = f"{name} (a = {float(o.a):g}, b = {float(o.b):g}, f = {float(o.f):g} m)"
        ax1.plot(R, dR, label=lab)
        ax2.plot(R, dR / float(o.b), label=name)
    for ax in (ax1, ax2):
        ax.axvline(5.0, color="0.5", ls=":", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("R_min [m]")
    ax1.set(ylabel="ΔR [m]", title="Space requirement (4.6)")
    ax2.set(ylabel="ΔR / b [-]", title="relative to the width")
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=8)
    return fig


def fig_clothoid_entry(res: Any, ref: dict[str, Any]) -> Any:
    """Fig. 4.5: entering a curve -- vehicle and trailer course; the clothoid (4.28) overlaid."""
    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    ax1.plot(res["x_1"], res["y_1"], "C0", label="front axle")
    ax1.plot(res["x_F"], res["y_F"], "C1", label="rear axle (simulated)")
    ax1.plot(ref["x_F"], ref["y_F"], "k--", lw=1, label="clothoid, Fresnel (4.28)")
    ax1.plot(res["x_3"], res["y_3"], "C2", label="trailer axle")
    n = len(res.t)
    for k in range(0, n, max(n // 8, 1)):
        ax1.plot(
            [res["x_1"][k], res["x_F"][k], res["x_K"][k], res["x_3"][k]],
            [res["y_1"][k], res["y_F"][k], res["y_K"][k], res["y_3"][k]],
            "k-",
            lw=0.6,
            alpha=0.6,
        )
    ax1.set(xlabel="x0 [m]", ylabel="y0 [m]", title="Entering a curve (vehicle with trailer)")
    ax1.set_aspect("equal")
    ax1.legend(fontsize=8)
    ax1.grid(True, alpha=0.3)
    ax2.plot(res.t, np.rad2deg(np.asarray(res["delta"])), label="δ = arctan(a k) (4.24)")
    ax2.plot(res.t, np.rad2deg(ref["delta_small"]), "--", label="δ ≈ a k (4.29)")
    ax2.plot(res.t, np.rad2deg(np.asarray(res["kappa"])), label="bend angle κ")
    ax2.set(xlabel="t [s]", ylabel="[deg]", title="steering and bend angle")
    ax2.legend(fontsize=8)
    ax2.grid(True, alpha=0.3)
    return fig


def fig_trailer_manoeuvres(turn: Any, fwd: Any, back: Any, off: dict[str, Any]) -> Any:
    """Off-tracking in a 90° turn and jack-knifing when reversing (vehicle + trailer)."""
    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.4))
    ax1.plot(turn["x_1"], turn["y_1"], label="front axle")
    ax1.plot(turn["x_F"], turn["y_F"], label="rear axle")
    ax1.plot(turn["x_3"], turn["y_3"], label="trailer axle")
    ax1.set(
        xlabel="x0 [m]",
        ylabel="y0 [m]",
        title=f"Off-tracking: steady {off['off_tracking']:.2f} m at R_2 = {off['R_2']:.1f} m",
    )
    ax1.set_aspect("equal")
    ax1.legend(fontsize=8)
    ax1.grid(True, alpha=0.3)
    ax2.plot(fwd.t, np.rad2deg(np.asarray(fwd["kappa"])), label="forward, v = +3 m/s")
    ax2.plot(back.t, np.rad2deg(np.asarray(back["kappa"])), label="reversing, v = −3 m/s")
    ax2.axhline(90, color="0.5", ls=":", lw=0.8)
    ax2.set(
        xlabel="t [s]",
        ylabel="bend angle κ [deg]",
        title="Jack-knifing: straight, δ = 0, κ(0) = 3°",
    )
    ax2.legend(fontsize=8)
    ax2.grid(True, alpha=0.3)
    return fig


def fig_overturning(m: float, c_R: float, s: float, h1: float, h2: float) -> Any:
    """Fig. 4.7: overturning limit and roll angle at the limit over the roll stiffness c_W*."""
    plt = pyplot()
    cw = np.linspace(1.05, 20.0, 400)
    r = ov.overturning_limit(m, c_R, s, h1, h2, cw)
    rigid = ov.overturning_limit(m, c_R, s, h1, h2, np.inf)
    fig, ax1 = plt.subplots(figsize=(6.4, 4.2))
    ax1.plot(cw, np.asarray(r["ay_g"]), "C0", label="a_y^K / g (4.51)")
    ax1.axhline(float(rigid["ay_g"]), color="C0", ls=":", label="rigid suspension c_W* → ∞")
    ax1.set(
        xlabel="c_W* = c_W/(m g h2) [-]",
        ylabel="a_y^K / g [-]",
        ylim=(0, 0.6),
        title=f"Truck: m = {m:g} kg, c_R = {c_R:g} N/m per side, s = {s:g} m",
    )
    ax2 = ax1.twinx()
    ax2.plot(cw, np.rad2deg(np.asarray(r["alpha"])), "C3", label="roll angle α1 + α2 at the limit")
    ax2.set(ylabel="roll angle [deg]", ylim=(0, 40))
    h1_, l1 = ax1.get_legend_handles_labels()
    h2_, l2 = ax2.get_legend_handles_labels()
    ax1.legend(h1_ + h2_, l1 + l2, fontsize=8, loc="center right")
    ax1.grid(True, alpha=0.3)
    return fig


def fig_camber(params: dict[str, Any], ay_max: float = 8.0) -> Any:
    """Fig. 4.9: body roll and wheel camber over a_y, without and with camber compensation."""
    from vehdyn.models import roll_plane as rp

    plt = pyplot()
    ay = np.linspace(0.0, ay_max, 41)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for i, (name, p) in enumerate(params.items()):
        sol = [rp.solve(p, a) for a in ay]
        roll = np.rad2deg([float(s_["alpha_A"]) for s_ in sol])
        g1 = np.rad2deg([float(s_["gamma_1"]) for s_ in sol])
        g2 = np.rad2deg([float(s_["gamma_2"]) for s_ in sol])
        h = float(rp.roll_centre_height(p))
        ax1.plot(ay / G_NOTES, roll, f"C{i}", label=f"{name} (roll centre {h:.2f} m)")
        ax2.plot(ay / G_NOTES, g1, f"C{i}-", label=f"{name}: inner wheel")
        ax2.plot(ay / G_NOTES, g2, f"C{i}--", label=f"{name}: outer wheel")
    ax1.set(xlabel="a_y / g [-]", ylabel="body roll α_A [deg]", title="Roll (K y = b, (4.58))")
    ax2.set(
        xlabel="a_y / g [-]", ylabel="wheel inclination γ [deg]", title="Camber against the road"
    )
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return fig


def fig_wheel_loads(ay: np.ndarray, kw: dict[str, Any], cases: dict[str, dict[str, Any]]) -> Any:
    """Sect. 4.2.4 / Fig. 4.11: wheel loads over a_y for different roll-stiffness splits."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 4.0), sharey=True)
    for ax, (name, extra) in zip(np.atleast_1d(axes), cases.items(), strict=True):
        w = co.wheel_loads(ay, **kw, **extra)
        for key, style in (
            ("F_z1R", "C0-"),
            ("F_z1L", "C0--"),
            ("F_z2R", "C1-"),
            ("F_z2L", "C1--"),
        ):
            ax.plot(ay / G_NOTES, np.asarray(w[key]) / 1e3, style, label=key)
        ax.set(xlabel="a_y / g [-]", title=name)
        ax.grid(True, alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("wheel load [kN]")
    np.atleast_1d(axes)[0].legend(fontsize=8)
    return fig


def fig_cornering_resistance(
    delta: float, a1: float, a2: float, m: float, v: float, R: float
) -> Any:
    """Sect. 4.2.5: drive force (4.69) over the side-slip angle for RWD, AWD and FWD."""
    plt = pyplot()
    beta_A = float(ak.ackermann_sideslip(delta, a1, a2))
    beta = np.linspace(-2 * abs(beta_A), 1.5 * abs(beta_A), 200)
    fig, ax = plt.subplots(figsize=(6.2, 4.2))
    for k, name in ((0.0, "RWD, k = 0"), (0.5, "AWD, k = 0.5"), (1.0, "FWD, k = 1")):
        F = np.asarray(co.drive_force(beta, delta, a1, a2, k, m, v, R))
        ax.plot(np.rad2deg(beta), F / (m * v**2 / R), label=name)
    ax.axvline(np.rad2deg(beta_A), color="k", ls=":", label="Ackermann β (4.70)")
    ax.axhline(0, color="k", lw=0.5)
    ax.set(
        xlabel="side-slip angle β [deg]",
        ylabel="F_D / (m v²/R) [-]",
        title=f"Cornering resistance, δ = {np.rad2deg(delta):.2f}°",
    )
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    return fig


def fig_eigenvalues(p: Any, v_max: float = 50.0) -> Any:
    """Sect. 4.3.5: eigenvalues over speed, forward and backward, with the approximations."""
    plt = pyplot()
    v = np.concatenate([np.linspace(-v_max, -0.5, 200), np.linspace(0.5, v_max, 200)])
    lam = np.asarray(st.eigenvalues(vary(p, v=v)))
    hi = np.asarray(st.eigenvalues_high_speed(vary(p, v=v)))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for i in range(2):
        ax1.plot(v, lam[:, i].real, "C0.", ms=2, label="Re λ" if i == 0 else None)
        ax1.plot(v, lam[:, i].imag, "C1.", ms=2, label="Im λ" if i == 0 else None)
        ax1.plot(v, hi[:, i].real, "C0:", lw=0.8, label="Re λ, v → ∞ (4.105)" if i == 0 else None)
        ax1.plot(v, hi[:, i].imag, "C1:", lw=0.8, label="Im λ, v → ∞ (4.105)" if i == 0 else None)
    vch = float(st.characteristic_speed(p))
    ax1.axvline(-vch, color="C3", ls="--", lw=0.8, label=f"−v_ch = {-vch:.1f} m/s")
    ax1.set(xlabel="v [m/s]", ylabel="λ [1/s]", ylim=(-30, 15), title="Eigenvalues over speed")
    ax1.axhline(0, color="k", lw=0.5)
    ax1.legend(fontsize=7)
    ax1.grid(True, alpha=0.3)
    fwd = v > 0
    ax2.plot(lam[fwd, 0].real, lam[fwd, 0].imag, "C0", label="forward")
    ax2.plot(lam[fwd, 1].real, lam[fwd, 1].imag, "C0")
    ax2.plot(lam[~fwd, 0].real, lam[~fwd, 0].imag, "C3", label="backward")
    ax2.plot(lam[~fwd, 1].real, lam[~fwd, 1].imag, "C3")
    ax2.set(
        xlabel="Re λ [1/s]",
        ylabel="Im λ [1/s]",
        xlim=(-60, 15),
        title="Root locus, |v| = 0.5 … 50 m/s",
    )
    ax2.axvline(0, color="k", lw=0.5)
    ax2.legend(fontsize=8)
    ax2.grid(True, alpha=0.3)
    return fig


def fig_steady_state(p: Any, delta0: float, v_max: float = 40.0) -> Any:
    """Fig. 4.14: steady side-slip angle and driven radius over the speed at constant δ0."""
    plt = pyplot()
    v = np.linspace(0.2, v_max, 300)
    pv = vary(p, v=v)
    beta, omega = (np.asarray(x) for x in st.steady_state(pv, delta0))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    ax1.plot(v, np.rad2deg(beta))
    v0 = float(st.speed_beta_zero(p))
    ax1.axvline(v0, color="0.5", ls=":", label=f"β = 0 at {v0:.1f} m/s (4.118)")
    ax1.axhline(0, color="k", lw=0.5)
    ax1.set(xlabel="v [m/s]", ylabel="β [deg]", title=f"δ0 = {np.rad2deg(delta0):.4f}°")
    ax1.legend(fontsize=8)
    ax2.plot(v, v / omega)
    vch = float(st.characteristic_speed(p))
    ax2.axvline(vch, color="0.5", ls=":", label=f"v_ch = {vch:.1f} m/s (4.120)")
    ax2.set(xlabel="v [m/s]", ylabel="R [m]", title="driven radius R = v/ω_st (4.121)")
    ax2.legend(fontsize=8)
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    return fig


def fig_step_steer(
    results: dict[float, Any], closed: dict[float, tuple[Any, Any]], delta0: float
) -> Any:
    """Step-steer response of the linear model: simulation (lines) and closed form (dots)."""
    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for i, (v, res) in enumerate(results.items()):
        b, w = closed[v]
        ax1.plot(res.t, np.rad2deg(np.asarray(res["beta"])), f"C{i}", label=f"v = {v:g} m/s")
        ax1.plot(res.t[::10], np.rad2deg(np.asarray(b))[::10], f"C{i}o", ms=3)
        ax2.plot(res.t, np.asarray(res["omega"]), f"C{i}")
        ax2.plot(res.t[::10], np.asarray(w)[::10], f"C{i}o", ms=3)
    ax1.set(
        xlabel="t [s]",
        ylabel="β [deg]",
        title=f"Step steer δ0 = {np.rad2deg(delta0):g}° (dots: closed form)",
    )
    ax2.set(xlabel="t [s]", ylabel="ω [rad/s]", title="yaw rate")
    ax1.legend(fontsize=8)
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    return fig


def fig_understeer(variants: dict[str, Any], v_max: float = 60.0) -> Any:
    """Yaw-rate gain (4.119) over speed for understeering, neutral and oversteering variants."""
    plt = pyplot()
    v = np.linspace(0.5, v_max, 300)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for name, p in variants.items():
        g = np.asarray(st.yaw_rate_gain(vary(p, v=v)))
        g = np.where(g > 0, g, np.nan)  # beyond the critical speed of the oversteerer: unstable
        eg = float(st.understeer_gradient(p))
        ax1.plot(v, g, label=f"{name}: EG = {np.rad2deg(eg) * G_NOTES:.2f} deg/g")
        ay = np.linspace(0.0, 0.5, 50) * G_NOTES
        L = float(p.a1 + p.a2)
        ax2.plot(ay / G_NOTES, np.rad2deg(L / 100.0 + eg * ay), label=name)
    ax1.set(xlabel="v [m/s]", ylabel="ω_st/δ0 [1/s]", ylim=(0, 15), title="Yaw-rate gain")
    ax2.set(xlabel="a_y / g [-]", ylabel="δ0 [deg]", title="Steering angle on R = 100 m")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def fig_steady_drive_force(p: Any, delta0: float, v_max: float = 35.0) -> Any:
    """Cornering resistance over speed: drive force (4.69) with the single-track steady state."""
    plt = pyplot()
    v = np.linspace(0.5, v_max, 150)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    for k, name in ((0.0, "RWD"), (0.5, "AWD k = 0.5"), (1.0, "FWD")):
        out = co.steady_drive_force(vary(p, v=v), delta0, k)
        ax1.plot(v, np.asarray(out["F_D"]), label=name)
        ax2.plot(v, np.asarray(out["F_D_rel"]), label=name)
    ax1.set(
        xlabel="v [m/s]",
        ylabel="F_D [N]",
        title=f"Drive force to hold the turn, δ0 = {np.rad2deg(delta0):.4f}°",
    )
    ax2.set(
        xlabel="v [m/s]",
        ylabel="F_D / (m v²/R) [-]",
        title="relative (layouts differ by 1 - cos δ0 only)",
    )
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def _box(ax: Any, cy: float, cz: float, w: float, h: float, angle: float, **kw: Any) -> None:
    """Rectangle of width w (y) and height h (z) about (cy, cz), rotated by ``angle`` about x."""
    c, s = np.cos(angle), np.sin(angle)
    pts = np.array(
        [[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2], [-w / 2, -h / 2]]
    )
    # rotation about x (forward, out of the page when y points left): y' = y c - z s, z' = y s + z c
    ys = cy + pts[:, 0] * c - pts[:, 1] * s
    zs = cz + pts[:, 0] * s + pts[:, 1] * c
    ax.plot(-ys, zs, **kw)  # seen from behind: left (+y) drawn on the left, i.e. x_plot = -y


def fig_roll_sketch(params: dict[str, Any], a_y: float, scale: float = 4.0) -> Any:
    """Fig. 4.9 as a sketch: the axle seen from behind at ``a_y`` [m/s²], deformations x ``scale``."""
    from vehdyn.models import roll_plane as rp

    plt = pyplot()
    fig, axes = plt.subplots(1, len(params), figsize=(5.2 * len(params), 2.9))
    for ax, (name, p) in zip(np.atleast_1d(axes), params.items(), strict=True):
        s = {k: float(v) * scale for k, v in rp.solve(p, a_y).items()}
        b, r0, h0 = float(p.b), float(p.r0), float(p.h0)
        ax.plot([-1.3 * b, 1.3 * b], [0, 0], "k", lw=1)
        _box(ax, s["y_A"], h0 + s["z_A"], 0.9 * b, 0.5, s["alpha_A"], color="C0", lw=1.5)
        for side, z_i, g_i, y_i in (
            (1.0, s["z_1"], s["gamma_1"], float(p.dy_dz) * s["z_1"]),
            (-1.0, s["z_2"], s["gamma_2"], -float(p.dy_dz) * s["z_2"]),
        ):
            yc = side * b / 2 + s["y_A"] + (h0 - r0) * s["alpha_A"] + y_i
            zc = r0 + s["z_A"] + side * b / 2 * s["alpha_A"] + z_i
            _box(ax, yc, zc, 0.2, 2 * r0, g_i, color="k", lw=1.2)
        h_rc = float(rp.roll_centre_height(p))
        ax.plot([0.0], [h_rc], "C3o", ms=5, label=f"roll centre {h_rc:.2f} m")
        ax.annotate(
            "",
            xy=(0.5, h0 + 0.45),
            xytext=(0.0, h0 + 0.45),
            arrowprops={"arrowstyle": "->", "color": "C3"},
        )
        ax.text(0.55, h0 + 0.42, "m a_y outwards", fontsize=7, color="C3")
        ax.set(
            title=f"{name}: roll {s['alpha_A'] / scale * 180 / np.pi:.1f}°, outer camber "
            f"{s['gamma_2'] / scale * 180 / np.pi:.1f}°",
            xlabel="lateral [m] (seen from behind)",
            ylabel="height [m]",
        )
        ax.set_aspect("equal")
        ax.set_ylim(-0.15, 1.15)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle(f"a_y = {a_y / G_NOTES:.2f} g, displacements x {scale:g} (left turn)", fontsize=9)
    return fig
