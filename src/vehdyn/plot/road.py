"""Road plots: profiles, PSD estimate against a target (log-log, as Fig. 6.4), 2-D surfaces."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vehdyn.plot.style import pyplot

__all__ = ["plot_profile", "plot_psd", "plot_surface"]


def plot_profile(
    s: Any,
    z: Any | Sequence[Any],
    *,
    labels: Sequence[str] | None = None,
    windows: Sequence[float] | None = None,
    title: str = "",
) -> Any:
    """Profile(s) ``z(s)`` [m] in mm; ``windows`` [m] adds zoomed panels (the scalings of Fig. 6.4)."""
    plt = pyplot()
    s = np.asarray(s)
    zs = [np.asarray(z)] if np.ndim(z) == 1 else [np.asarray(v) for v in z]
    spans = [float(s[-1] - s[0]), *(windows or [])]
    fig, axes = plt.subplots(len(spans), 1, figsize=(8, 2.2 * len(spans)), squeeze=False)
    for ax, span in zip(axes[:, 0], spans, strict=True):
        sel = s <= s[0] + span
        for k, zz in enumerate(zs):
            ax.plot(s[sel], 1e3 * zz[sel], lw=0.8, label=labels[k] if labels else None)
        ax.set_xlabel("s [m]")
        ax.set_ylabel("z [mm]")
        ax.grid(True, alpha=0.3)
    if labels:
        axes[0, 0].legend(loc="upper right")
    if title:
        axes[0, 0].set_title(title)
    return fig


def plot_psd(
    omega: Any,
    s_est: Any | Sequence[Any],
    *,
    target: Any = None,
    labels: Sequence[str] | None = None,
    band: tuple[float, float] | None = None,
    title: str = "",
) -> Any:
    """PSD estimate(s) ``S_zz(Ω)`` [m³] over ``Ω`` [rad/m] on log-log axes with a target PSD."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    omega = np.asarray(omega)
    ests = [np.asarray(s_est)] if np.ndim(s_est) == 1 else [np.asarray(v) for v in s_est]
    for k, est in enumerate(ests):
        ax.loglog(omega, est, lw=0.8, label=labels[k] if labels else "estimate (Welch)")
    if target is not None:
        ax.loglog(omega, target(omega), "k--", lw=1.2, label="target, Eq. (6.9)")
    if band is not None:
        for b in band:
            ax.axvline(b, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("Ω [rad/m]")
    ax.set_ylabel("S_zz [m³]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(title)
    return fig


def plot_surface(x: Any, y: Any, z: Any, *, title: str = "") -> Any:
    """Height map ``z (nx, ny)`` [m] as a colour image (mm), x along the horizontal axis."""
    plt = pyplot()
    x, y, z = np.asarray(x), np.asarray(y), np.asarray(z)
    aspect = (y[-1] - y[0]) / max(x[-1] - x[0], 1e-9)
    fig, ax = plt.subplots(figsize=(8, max(2.0, min(8.0, 8.0 * aspect)) + 1.0))
    im = ax.imshow(
        1e3 * z.T,
        origin="lower",
        extent=(x[0], x[-1], y[0], y[-1]),
        aspect="auto",
        cmap="terrain",
    )
    fig.colorbar(im, ax=ax, label="z [mm]")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title)
    return fig
