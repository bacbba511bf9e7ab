"""Demo: random roads -- an ISO class C profile, two coherent tracks and an isotropic surface."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vehdyn.plot.road import plot_profile, plot_psd, plot_surface
from vehdyn.plot.style import save
from vehdyn.road import (
    RoughnessPSD,
    estimate_psd,
    fit_psd,
    iso_class_of,
    random_parallel_tracks,
    random_surface,
    save_height_map,
    save_profile,
)

TITLE = "random roads: ISO 8608 class C tracks and an isotropic surface"
ORDER = 40


def run(out_dir: Path) -> list[str]:
    psd = RoughnessPSD.from_iso("C")
    tracks = random_parallel_tracks(psd, length=500.0, spacing=0.05, track_width=1.5, seed=1)
    zl, zr = np.asarray(tracks.z_left), np.asarray(tracks.z_right)
    s = np.asarray(tracks.x0) + 0.05 * np.arange(zl.size)
    save_profile(out_dir / "tracks_class_c.csv", tracks, S0=float(psd.S0), w=2.0, seed=1)
    om, sl = estimate_psd(zl, 0.05, segment_length=100.0)
    _, sr = estimate_psd(zr, 0.05, segment_length=100.0)
    fit = fit_psd(om, sl, (0.5, 30.0), w=2.0)
    save(
        plot_profile(s, [zl, zr], labels=["left", "right"], windows=[50.0, 5.0], title=TITLE),
        out_dir / "tracks_profile.png",
    )
    save(
        plot_psd(om, [sl, sr], target=psd, labels=["left", "right"], title="ISO 8608 class C"),
        out_dir / "tracks_psd.png",
    )
    surf = random_surface(psd, length=60.0, width=6.0, spacing=0.05, seed=2)
    save_height_map(out_dir / "surface_class_c.npz", surf)
    save(
        plot_surface(surf.x, surf.y, np.asarray(surf.z), title="isotropic surface, class C"),
        out_dir / "surface.png",
    )
    corr = np.corrcoef(zl, zr)[0, 1]
    return [
        (
            f"two tracks 1.5 m apart, 500 m: rms left {1e3 * zl.std():.1f} mm, "
            f"right {1e3 * zr.std():.1f} mm, correlation {corr:.2f}"
        ),
        f"fitted Gd(n0) = {fit.gd0 * 1e6:.0f}e-6 m^3 -> ISO class {iso_class_of(fit.gd0)} (target C, 256e-6)",
        f"files: tracks_class_c.csv, surface_class_c.npz, tracks_profile.png, tracks_psd.png, surface.png in {out_dir}",
    ]
