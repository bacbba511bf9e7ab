"""Chapter 5 of the notes, section 5.5: ride-comfort sub-systems and their evaluation.

Rows and figures: the ISO 2631-1 weightings against the standard's tabulated values, the
seated-occupant model (Boileau & Rakheja 1998) and the car seat, the rigid-body modes of the
powertrain on its mounts.  The study of section 5.5.2 (tables 5.7 and 5.8, Fig. 5.12) runs on the full vehicle
(:mod:`vehdyn.models.vehicle`).
"""

from __future__ import annotations

import logging
from typing import Any

import numpy as np

CHAPTER = 5
TITLE = "ride comfort (section 5.5): ISO 2631-1, seat and occupant, engine mounts, the 5.5.2 study"

NOT_REPRODUCED = (
    (
        "Tables 5.7, 5.8 and Fig. 5.12: the notes' Ford Mondeo in VeDynA (data not printed); "
        "vehdyn's full vehicle gives its own values (reference column)"
    ),
    "Fig. 5.11: sketch",
)
"""Printed figures and numbers of section 5.5 that vehdyn does not reproduce."""

log = logging.getLogger(__name__)


def reproduce(rep: Any) -> None:
    _weightings(rep)
    _seat(rep)
    _engine(rep)
    _study(rep)


# Tables 5.7 (m/s^2) and 5.8 (kN) as printed: columns standard, - friction, - seat model,
# - engine mounts, - comfort bushings
NOTES_5_7 = {
    "x_min": (-0.7192, -0.7133, -0.7403, -0.5086, -0.7328),
    "x_max": (0.6543, 0.6100, 0.6695, 0.5092, 0.6886),
    "y_min": (-1.4199, -1.2873, -1.4344, -0.7331, -1.5660),
    "y_max": (1.3991, 1.2529, 1.3247, 0.8721, 1.2564),
    "z_min": (-4.1864, -3.9986, -4.1788, -3.6950, -4.2593),
    "z_max": (3.0623, 2.7769, 3.1176, 2.8114, 3.1449),
}
NOTES_5_8 = {
    "front left": (2.3830, 2.4507, 2.4124, 2.3891, 2.2394),
    "front right": (2.4208, 2.3856, 2.4436, 2.3891, 2.4148),
    "rear left": (2.1450, 2.2616, 2.1600, 2.1113, 2.1018),
    "rear right": (2.3355, 2.2726, 2.3730, 2.2997, 2.1608),
}
NOTES_COLUMNS = ("standard", "- friction", "- seat model", "- engine mounts", "- comfort bushings")


def _relative(rep: Any, table: str, key: str, vals: dict[str, float], notes: Any, src: str) -> None:
    """Rows ``variant / standard`` of one table row: the notes' qualitative statements (which
    sub-system raises or lowers which peak) compared on ratios, not on the Mondeo's levels."""
    for name, v in vals.items():
        if name == "standard":
            continue
        ref = notes[NOTES_COLUMNS.index(name)] / notes[0]
        rep.add(
            f"table {table} {key}, {name} / standard",
            computed=v / vals["standard"],
            reference=ref,
            unit="-",
            kind="computed",
            source=src,
        )


def _study(rep: Any) -> None:
    """Section 5.5.2 on the full vehicle: tables 5.7, 5.8 and Fig. 5.12."""
    try:
        import vehdyn.models.vehicle  # noqa: F401
    except ImportError:
        log.warning("section 5.5.2 study skipped: vehdyn.models.vehicle is not available")
        return
    from vehdyn.analysis.ride_study import run_study
    from vehdyn.plot.comfort import fig_5_12

    res = run_study()
    src = "section 5.5.2 study (vehdyn.analysis.ride_study; notes: Ford Mondeo, VeDynA)"
    t57, t58 = res.table_5_7(), res.table_5_8()
    rows = []
    for key, vals in t57.items():
        for name, v in vals.items():
            ref = NOTES_5_7[key][NOTES_COLUMNS.index(name)]
            rep.add(
                f"table 5.7 {key}, {name}",
                computed=v,
                reference=ref,
                unit="m/s^2",
                kind="computed",
                source=src,
            )
        _relative(rep, "5.7", key, vals, NOTES_5_7[key], src)
        rows.append([key, *(vals[n] for n in res.names)])
    rep.save_table(
        "table_5_7",
        ["acceleration", *res.names],
        rows,
        title="Table 5.7: peak seat-rail accelerations [m/s^2]",
    )
    rows = []
    for key, vals in t58.items():
        for name, v in vals.items():
            ref = NOTES_5_8[key][NOTES_COLUMNS.index(name)]
            rep.add(
                f"table 5.8 dF_z {key}, {name}",
                computed=v,
                reference=ref,
                unit="kN",
                kind="computed",
                source=src,
            )
        _relative(rep, "5.8 dF_z", key, vals, NOTES_5_8[key], src)
        rows.append([key, *(vals[n] for n in res.names)])
    rep.save_table(
        "table_5_8",
        ["dF_z [kN]", *res.names],
        rows,
        title="Table 5.8: wheel-load variations F_z^max - F_z^min [kN]",
    )
    for name, vals in res.iso2631().items():
        rep.add(
            f"ISO 2631-1 driver seat a_v, {name}",
            computed=vals["a_v"],
            unit="m/s^2",
            kind="computed",
            source=src,
        )
    k = 0
    acc = {ax: res.a_rail[k, :, j] for j, ax in enumerate("xyz")}
    rep.save_figure(fig_5_12(res.t, res.road, acc, res.F_z[k]), "fig_5_12_ride")


def _weightings(rep: Any) -> None:
    from vehdyn.analysis.comfort import WEIGHTINGS, weighting_magnitude
    from vehdyn.analysis.comfort_tables import ISO2631_TABLES
    from vehdyn.plot.comfort import weightings_figure

    f = np.logspace(-2, np.log10(250.0), 400)
    curves = {n: weighting_magnitude(n, f) for n in WEIGHTINGS}
    tables = {n: (np.asarray(ft), np.asarray(wt)) for n, (ft, wt) in ISO2631_TABLES.items()}
    for n, (ft, wt) in tables.items():
        err = 20 * np.log10(weighting_magnitude(n, ft) / wt)
        rep.add(
            f"ISO 2631-1 {n}: largest deviation from the tabulated factors",
            computed=float(np.max(np.abs(err))),
            unit="dB",
            kind="computed",
            source="ISO 2631-1:1997 Tables 3/4 vs Annex A filters (limit 0.1 dB)",
        )
    rep.save_figure(weightings_figure(f, curves, tables), "iso2631_weightings")


def _seat(rep: Any) -> None:
    from vehdyn.models import seat
    from vehdyn.plot.comfort import apparent_mass_figure

    f = np.linspace(0.25, 20.0, 400)

    def am(p: Any, axis: int) -> np.ndarray:
        A, B, (C, D) = seat.linearised(p)
        out = [
            -(
                C[axis] @ np.linalg.solve(2j * np.pi * fi * np.eye(len(A)) - A, B[:, axis])
                + D[axis, axis]
            )
            for fi in f
        ]
        return np.abs(np.array(out))

    p = seat.car_seat()
    rigid = p.replace(k_c=1e9, k_c3=0.0, m_s=1e-4, c_c=0.0)
    br = am(rigid, 2)
    i = int(np.argmax(br))
    src = "Boileau & Rakheja (1998) 4-DOF model on a rigid seat (linearised)"
    rep.add(
        "BR98 occupant: apparent-mass peak frequency",
        computed=f[i],
        unit="Hz",
        kind="computed",
        source=src,
    )
    rep.add(
        "BR98 occupant: peak / static apparent mass",
        computed=br[i] / br[0],
        unit="-",
        kind="computed",
        source=src,
    )
    curves = [("BR98 occupant, rigid seat (z)", br)]
    for axis, name in ((2, "z"), (0, "x"), (1, "y")):
        m = am(p, axis)
        k = int(np.argmax(m))
        rep.add(
            f"car seat + occupant: apparent-mass peak, {name}",
            computed=f[k],
            unit="Hz",
            kind="computed",
            source="vehdyn.models.seat.car_seat (engineering estimates)",
        )
        curves.append((f"car seat + occupant ({name})", m))
    rep.save_figure(apparent_mass_figure(f, curves), "seat_apparent_mass")


def _engine(rep: Any) -> None:
    import scipy.linalg as sl

    from vehdyn.models import engine_mounts

    p = engine_mounts.midsize_engine()
    sv = np.asarray(p.r_mount) - np.asarray(p.c_E)
    K = np.zeros((6, 6))
    for si, ki in zip(sv, np.asarray(p.rubber.c), strict=True):
        Sx = np.array([[0, -si[2], si[1]], [si[2], 0, -si[0]], [-si[1], si[0], 0]])
        J = np.hstack([np.eye(3), -Sx])
        K += J.T @ np.diag(ki) @ J
    M = sl.block_diag(float(p.m) * np.eye(3), np.asarray(p.inertia))
    fr = np.sqrt(sl.eigh(K, M, eigvals_only=True)) / (2 * np.pi)
    rows = []
    for j, fj in enumerate(fr):
        rep.add(
            f"powertrain on rubber mounts: rigid-body mode {j + 1}",
            computed=float(fj),
            unit="Hz",
            kind="computed",
            source="vehdyn.models.engine_mounts.midsize_engine (undamped)",
        )
        rows.append([j + 1, float(fj)])
    rep.save_table(
        "engine_mount_modes", ["mode", "f [Hz]"], rows, title="powertrain rigid-body modes"
    )
