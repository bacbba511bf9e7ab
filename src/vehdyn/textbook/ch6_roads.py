"""Chapter 6.1.3.1 of the notes: random road profiles (Fig. 6.4, Eqs. (6.3), (6.8), (6.9))."""

from __future__ import annotations

import numpy as np

from vehdyn.road.psd import (
    ISO_CLASSES,
    RoughnessPSD,
    band_mean_square,
    estimate_psd,
    fit_psd,
    iso_class_gd0,
    iso_class_of,
    s0_to_gd0,
)
from vehdyn.road.random import default_band, random_profile
from vehdyn.textbook.registry import Reproduction

CHAPTER = 6
TITLE = "Driving straight ahead: random road profiles (6.1.3.1)"

NOT_REPRODUCED = ("Fig. 6.4: a random draw of the same PSD, not the notes' country-road profile",)
"""Printed figures and numbers of chapter 6 that vehdyn does not reproduce."""


def reproduce(rep: Reproduction) -> None:
    from vehdyn.plot.road import plot_profile, plot_psd

    rep.add(
        "reference frequency Ω0",
        computed=1.0,
        unit="rad/m",
        kind="input",
        source="Eq. (6.9)",
        reference=1.0,
    )
    # the notes' range of S0 in ISO 8608 terms (w = 2)
    for s0 in (1e-6, 100e-6):
        gd0 = float(s0_to_gd0(s0, 2.0))
        rep.add(
            f"S0 = {s0:g} m^3 (w = 2) as ISO Gd(n0)",
            computed=gd0,
            unit="m^3",
            kind="derived",
            source="6.1.3.1 range; S(Ω) = Gd(n)/2π",
        )
        rep.add(
            f"ISO class of S0 = {s0:g} m^3",
            computed=iso_class_of(gd0),
            unit="-",
            kind="derived",
            source="ISO 8608 class limits",
        )
    rows = []
    for c in ISO_CLASSES:
        p = RoughnessPSD.from_iso(c)
        rows.append([c, iso_class_gd0(c) * 1e6, float(p.S0) * 1e6])
    rep.save_table(
        "tab6_iso8608_classes",
        ["class", "Gd(n0) [1e-6 m^3]", "S0 [1e-6 m^3]"],
        rows,
        title="ISO 8608 classes in the notes' form S(Ω) = S0 (Ω/Ω0)^-w, w = 2",
    )
    p_c = RoughnessPSD.from_iso("C")
    rep.add(
        "ISO class C: Gd(n0)",
        computed=p_c.gd0,
        unit="m^3",
        kind="input",
        source="ISO 8608",
        reference=256e-6,
    )
    rep.add(
        "ISO class C: S0 (w = 2)",
        computed=float(p_c.S0),
        unit="m^3",
        kind="derived",
        source="S0 = Gd(n0)(2π n0)^w/2π",
        reference=16.1e-6,
    )
    # a country road in the notes' range (S0 = 10e-6 m^3, w = 2), 1 km at 0.05 m
    psd = RoughnessPSD(S0=10e-6, w=2.0)
    length, ds = 1000.0, 0.05
    band = default_band(length, ds)
    track = random_profile(psd, length=length, spacing=ds, seed=64)
    z = np.asarray(track.heights)
    rep.add(
        "mean square, Eq. (6.8), band 0.063-62.8 rad/m",
        computed=float(np.mean(z**2)),
        unit="m^2",
        kind="identity",
        source="generated profile, seed 64",
        reference=band_mean_square(psd, *band),
    )
    rep.add(
        "mean value, Eq. (6.3)",
        computed=float(np.mean(z)),
        unit="m",
        kind="identity",
        source="generated profile",
        reference=0.0,
    )
    om, s_est = estimate_psd(z, ds, segment_length=200.0)
    fit = fit_psd(om, s_est, (4 * band[0], band[1] / 2))
    rep.add(
        "fitted S0 of the generated profile",
        computed=float(fit.S0),
        unit="m^3",
        kind="computed",
        source="Welch + log-log fit",
        reference=10e-6,
    )
    rep.add(
        "fitted waviness w",
        computed=float(fit.w),
        unit="-",
        kind="computed",
        source="Welch + log-log fit",
        reference=2.0,
    )
    fig = plot_profile(
        track.s,
        z,
        windows=[100.0, 10.0],
        title="Fig. 6.4: random road profile S0 = 10e-6 m^3, w = 2 in three scalings",
    )
    rep.save_figure(fig, "fig6_4_track_irregularities")
    fig = plot_psd(om, s_est, target=psd, band=band, title="PSD of the profile against Eq. (6.9)")
    rep.save_figure(fig, "fig6_4_psd")
