"""Hardpoint files and the axle analysis report shared by ``vehdyn kinematics``, the chapter-1
reproduction and the kinematics demo (edge layer: reads YAML, writes tables and figures)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from vehdyn.core.errors import ConfigError
from vehdyn.core.textfile import printable
from vehdyn.io.config import load_params, load_yaml
from vehdyn.kinematics import (
    AntiPitchParams,
    BusSteeringParams,
    RackPinionParams,
    bus_steering,
    mechanism_for,
    mirror,
    rack_and_pinion,
    save_table,
    sweep_travel,
    table_from_sweep,
)
from vehdyn.kinematics.data import hardpoint_path
from vehdyn.kinematics.suspensions import SUSPENSION_TYPES

__all__ = [
    "AXLE_TABLE_FORMAT",
    "analyse_axle",
    "analyse_bus_steering",
    "axle_table_preset",
    "list_axle_presets",
    "load_axle_table",
    "load_hardpoints",
    "resolve_path",
    "save_axle_table",
    "yaml_type",
]


def resolve_path(name: str) -> Path:
    """A hardpoint file path, or the built-in data set of that name."""
    p = Path(name)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    return hardpoint_path(name)


def yaml_type(name: str) -> str | None:
    """The ``type`` key of a built-in or user parameter file (``None`` if absent)."""
    raw = load_yaml(resolve_path(name))
    return raw.get("type") if isinstance(raw, dict) else None


def load_hardpoints(name: str) -> Any:
    """Hardpoint set from a built-in name or a YAML file (type from the file's ``type`` key)."""
    path = resolve_path(name)
    raw = load_yaml(path)
    typ = raw.get("type") if isinstance(raw, dict) else None
    if not isinstance(typ, str) or typ not in SUSPENSION_TYPES:
        raise ConfigError(
            f"{printable(path)}: type = {printable(repr(typ), 60)}, expected one of "
            f"{', '.join(SUSPENSION_TYPES)}"
        )
    return load_params(SUSPENSION_TYPES[typ], path)


def _write_steering_csv(file: Path, st: Any, *, input_name: str, input_unit: str) -> None:
    """Steering characteristic table: steering-wheel angle, linkage input (rack travel or
    steering-box output angle ``st.rack``), wheel angles, Ackermann angle and deviation (4.4),
    overall ratio."""
    rows = np.column_stack(
        [
            st.delta_L,
            st.rack,
            st.delta_left,
            st.delta_right,
            st.ackermann_outer,
            st.ackermann_deviation,
            st.ratio,
        ]
    )
    header = (
        f"delta_L,{input_name},delta_left,delta_right,ackermann_outer,ackermann_deviation,ratio"
        f"  # rad, {input_unit}, rad, rad, rad, rad, -"
    )
    np.savetxt(file, rows, delimiter=",", header=header, comments="", fmt="%.17g")


def analyse_axle(
    hp: Any,
    name: str,
    *,
    path: Callable[[str], Path],
    save_figure: Callable[[Any, str], Any],
    travel: float = 0.08,
    points: int = 101,
    steering: RackPinionParams | None = None,
    rack_points: int = 41,
    anti: AntiPitchParams | None = None,
) -> dict[str, float]:
    """Sweep one corner (and its steering), write tables and figures; return key numbers.

    Files: ``<name>_travel.csv/.json`` (format ``vehdyn-kinematics/1``), ``<name>_travel.png``,
    ``<name>_wireframe.png``, and with ``steering`` ``<name>_steering.csv`` and
    ``<name>_steering.png``.  ``path(filename)`` and ``save_figure(fig, stem)`` place them.
    With ``anti`` the travel table has the channels ``anti_brake`` and ``anti_drive`` [%].
    """
    from vehdyn.plot.kinematics import plot_steering, plot_travel, plot_wireframe

    if points < 3 or points % 2 == 0:
        raise ConfigError(f"--points = {points}: expected an odd number >= 3")
    if steering is not None and (rack_points < 3 or rack_points % 2 == 0):
        raise ConfigError(
            f"--rack-points = {rack_points}: expected an odd number >= 3 (the centre point "
            "gives the steering ratio)"
        )
    if not 0.0 < travel < 0.5:
        raise ConfigError(f"--travel = {travel}: expected 0 < travel < 0.5 m")
    grid = np.linspace(-travel, travel, points)
    left = sweep_travel(hp, grid, anti=anti)
    table = table_from_sweep(left)
    save_table(table, path(f"{name}_travel.csv").with_suffix(""), source=name)
    path(f"{name}_travel.json")
    mech = mechanism_for(hp)
    sweeps = {f"{name} (left)": left}
    if mech.n_travel == 1:
        sweeps[f"{name} (right, mirrored)"] = sweep_travel(mirror(hp), grid)
    save_figure(plot_travel(sweeps, title=f"{name}: {mech.name}"), f"{name}_travel")
    poses = {f"s = {1e3 * grid[k]:+.0f} mm": left.pose[k] for k in (0, points // 2, points - 1)}
    save_figure(plot_wireframe(hp, poses, title=f"{name}: {mech.name}"), f"{name}_wireframe")
    i0 = points // 2
    out = {
        "toe": float(left["toe"][i0]),
        "camber": float(left["camber"][i0]),
        "toe_gain": float(left.slopes["toe"][i0]),
        "camber_gain": float(left.slopes["camber"][i0]),
        "roll_center_z": float(left["roll_center_z"][i0]),
        "track_gain": float(2.0 * np.sign(left["wc_y"][i0]) * left.slopes["cp_y"][i0]),
        "tan_pitch_P": float(left["tan_pitch_P"][i0]),
        "max_residual": float(np.abs(left.residual).max()),
    }
    if anti is not None:
        out["anti_brake"] = float(left["anti_brake"][i0])
        out["anti_drive"] = float(left["anti_drive"][i0])
    if "spring_ratio" in left.values:
        out["spring_ratio"] = float(left["spring_ratio"][i0])
    if "caster" in left.values:
        for k in ("caster", "kingpin", "lever_d", "n_K", "r_S"):
            out[k] = float(left[k][i0])
    if steering is not None:
        if not mech.steered:
            raise ConfigError(f"{name}: {mech.name} has no steering input (--steering)")
        st = rack_and_pinion(hp, steering, n=rack_points)
        _write_steering_csv(path(f"{name}_steering.csv"), st, input_name="rack", input_unit="m")
        save_figure(plot_steering({name: st}, title=f"{name}: rack and pinion"), f"{name}_steering")
        out["steering_ratio"] = float(st.ratio[rack_points // 2])
        out["max_wheel_angle"] = float(np.max(np.abs(st.delta_inner)))
        out["ackermann_deviation_at_lock"] = float(st.ackermann_deviation[-1])
        out["track"] = st.track
    return out


def analyse_bus_steering(
    p: BusSteeringParams,
    name: str,
    *,
    path: Callable[[str], Path],
    save_figure: Callable[[Any, str], Any],
    points: int = 41,
) -> dict[str, float]:
    """Bus steering linkage (Fig. 1.7) from lock to lock: ``<name>_steering.csv`` (δ_L, δ_H,
    δ_left, δ_right, δ1^A, Δδ1, ratio; rad, -) and ``<name>_steering.png``; key numbers."""
    from vehdyn.plot.kinematics import plot_steering

    if points < 3 or points % 2 == 0:
        raise ConfigError(f"--rack-points = {points}: expected an odd number >= 3")
    st = bus_steering(p, n=points)
    _write_steering_csv(path(f"{name}_steering.csv"), st, input_name="delta_H", input_unit="rad")
    save_figure(
        plot_steering({name: st}, title=f"{name}: bus steering (Fig. 1.7)"), f"{name}_steering"
    )
    return {
        "steering_ratio": float(st.ratio[points // 2]),
        "inner_angle_left_lock": float(st.delta_inner[-1]),
        "inner_angle_right_lock": float(-st.delta_inner[0]),
        "ackermann_deviation_left_lock": float(st.ackermann_deviation[-1]),
        "ackermann_deviation_right_lock": float(-st.ackermann_deviation[0]),
    }


# ------------------------------------------------------------------------------ axle tables

AXLE_TABLE_FORMAT = "vehdyn-axle-table/1"
"""Format of :func:`save_axle_table` files (``.npz``: the table's arrays plus a JSON header)."""


def save_axle_table(table: Any, path: str | Path, *, source: str = "") -> Path:
    """Write an :class:`~vehdyn.kinematics.axle_table.AxleTable` to ``path`` (``.npz``).

    The file holds the arrays (``data`` (n_s, n_b, n_corners, 9, 4), design position and
    rotation, kingpin) and a JSON header (format, grid, static flags, channel names, source).
    Written to a temporary file and renamed, so a reader never sees a half-written table.
    """
    import json
    import os
    import tempfile

    from vehdyn.kinematics.axle_table import AXLE_CHANNELS

    path = Path(path).with_suffix(".npz")
    meta = {
        "format": AXLE_TABLE_FORMAT,
        "mechanism": table.mechanism,
        "coupled": bool(table.coupled),
        "steered": bool(table.steered),
        "has_arb": bool(table.has_arb),
        "grid": {k: float(getattr(table, k)) for k in ("s0", "ds", "u0", "du")},
        "r_static": float(table.r_static),
        "channels": list(AXLE_CHANNELS),
        "blocks": ["f", "d/da", "d/db", "d2/dadb"],
        "source": source,
    }
    arrays = {
        k: np.asarray(getattr(table, k), dtype=float)
        for k in ("data", "design_r", "design_rot", "kingpin_point", "kingpin_axis")
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz.tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, meta=np.array(json.dumps(meta)), **arrays)  # type: ignore[arg-type]
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def load_axle_table(path: str | Path) -> Any:
    """Read a table written by :func:`save_axle_table` (validated on construction)."""
    import json

    from vehdyn.kinematics.axle_table import AXLE_CHANNELS, AxleTable

    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: file not found")
    try:
        with np.load(path, allow_pickle=False) as f:
            meta = json.loads(str(f["meta"]))
            arrays = {k: f[k] for k in f.files if k != "meta"}
    except (OSError, ValueError, KeyError) as exc:
        raise ConfigError(f"{path}: not a vehdyn axle table ({exc})") from None
    if meta.get("format") != AXLE_TABLE_FORMAT or meta.get("channels") != list(AXLE_CHANNELS):
        raise ConfigError(
            f"{path}: format = {meta.get('format')!r}, expected {AXLE_TABLE_FORMAT!r} with "
            f"channels {', '.join(AXLE_CHANNELS)}"
        )
    return AxleTable(
        **meta["grid"],
        **arrays,
        r_static=meta["r_static"],
        mechanism=meta["mechanism"],
        coupled=meta["coupled"],
        steered=meta["steered"],
        has_arb=meta["has_arb"],
    )


def _axle_presets() -> dict[str, Any]:
    from vehdyn.kinematics.data import AXLE_PRESETS

    raw = load_yaml(hardpoint_path(AXLE_PRESETS))
    return dict(raw["presets"])


def list_axle_presets() -> list[str]:
    """Names of the built-in axle-table presets (``vehdyn/data/kinematics/axle_tables.yaml``)."""
    return sorted(_axle_presets())


def axle_table_preset(
    name: str,
    *,
    cache_dir: str | Path | None = None,
    travel: tuple[float, float] = (-0.08, 0.08),
    n_s: int = 33,
    n_u: int = 15,
) -> Any:
    """The :class:`~vehdyn.kinematics.axle_table.AxleTable` of a built-in axle preset.

    Built from the preset's hardpoint file (the rack range is the steering box's
    ``rack_stroke``; the anti-roll bar from the preset).  With ``cache_dir`` the table is
    stored there as ``<name>-<hash>.npz``, the hash covering the input files, the options and
    the table format, so an edited hardpoint file or other options build a new table.
    """
    import hashlib

    from vehdyn.kinematics.axle_table import AntiRollBarGeometry, build_axle_table

    presets = _axle_presets()
    if name not in presets:
        raise ConfigError(f"axle preset {name!r} not found; presets: {', '.join(sorted(presets))}")
    spec = presets[name]
    files = [hardpoint_path(spec["hardpoints"])]
    if spec.get("steering"):
        files.append(hardpoint_path(spec["steering"]))
    key = hashlib.sha256()
    for f in files:
        key.update(f.read_bytes())
    key.update(repr((spec, tuple(travel), int(n_s), int(n_u), AXLE_TABLE_FORMAT)).encode())
    cached = None if cache_dir is None else Path(cache_dir) / f"{name}-{key.hexdigest()[:16]}.npz"
    if cached is not None and cached.is_file():
        return load_axle_table(cached)
    hp = load_hardpoints(str(files[0]))
    rack = None
    if spec.get("steering"):
        p = load_params(RackPinionParams, files[1])
        rack = (-float(p.rack_stroke), float(p.rack_stroke))
    arb = spec.get("anti_roll_bar")
    table = build_axle_table(
        hp,
        travel=travel,
        n_s=n_s,
        rack=rack,
        n_u=n_u,
        arb=None
        if arb is None
        else AntiRollBarGeometry(**{k: np.asarray(v) for k, v in arb.items()}),
    )
    if cached is not None:
        save_axle_table(table, cached, source=f"axle preset {name} ({spec['hardpoints']})")
    return table


# --------------------------------------------------- axle tables referenced by vehicle presets

TABLES_DIR = "tables"
"""Folder (under ``vehdyn/data/kinematics``) of the pre-built tables of the vehicle presets."""

_REFERENCE_KEYS = ("axle_table", "travel", "n_s", "n_u")
_TABLE_MEMO: dict[tuple[Any, ...], Any] = {}


def _source_digest() -> bytes:
    """Digest of the kinematics code a table depends on (an edit there builds new tables)."""
    import hashlib

    import vehdyn.kinematics.axle_table as at
    import vehdyn.kinematics.solver as so
    import vehdyn.kinematics.suspensions as su

    h = hashlib.sha256()
    for mod in (at, so, su):
        h.update(Path(str(mod.__file__)).read_bytes())
    return h.digest()


def axle_table_key(name: str, *, travel: tuple[float, float], n_s: int, n_u: int) -> str:
    """File stem ``<name>-<hash>`` of a preset table: the hash covers the preset entry, its
    hardpoint and steering files, the grid options, the table format and the kinematics code."""
    import hashlib

    presets = _axle_presets()
    if name not in presets:
        raise ConfigError(f"axle preset {name!r} not found; presets: {', '.join(sorted(presets))}")
    spec = presets[name]
    key = hashlib.sha256()
    key.update(hardpoint_path(spec["hardpoints"]).read_bytes())
    if spec.get("steering"):
        key.update(hardpoint_path(spec["steering"]).read_bytes())
    key.update(
        repr(
            (spec, tuple(float(t) for t in travel), int(n_s), int(n_u), AXLE_TABLE_FORMAT)
        ).encode()
    )
    key.update(_source_digest())
    return f"{name}-{key.hexdigest()[:16]}"


def axle_table_reference(ref: Any, *, where: str = "") -> Any:
    """The table a vehicle file names: ``{axle_table: NAME, travel: [lo, hi], n_s: N, n_u: N}``.

    ``travel`` (default ``[-0.08, 0.08]`` m, the grid of :func:`axle_table_preset`), ``n_s``
    (33) and ``n_u`` (15) are the grid options.  Looked up, in this order, in this process's
    memo, among the tables shipped with vehdyn (``vehdyn/data/kinematics/tables``, written by
    ``python -m vehdyn.io.kinematics``) and in the user cache (``<vehdyn cache>/axle_tables``,
    unless ``VEHDYN_NO_CACHE``); otherwise built from the hardpoints (seconds to a minute) and
    stored in the user cache.  The key (:func:`axle_table_key`) covers every input, so an edited
    hardpoint file or kinematics code never reads a stale table.
    """
    at = f"{where}." if where else ""
    unknown = [k for k in ref if k not in _REFERENCE_KEYS]
    if unknown:
        raise ConfigError(
            f"unknown key {at}{unknown[0]!r}; allowed keys: {', '.join(_REFERENCE_KEYS)}"
        )
    name = ref["axle_table"]
    if not isinstance(name, str):
        raise ConfigError(f"{at}axle_table = {printable(repr(name), 60)}: expected a preset name")
    travel = ref.get("travel", [-0.08, 0.08])
    ok = (
        isinstance(travel, list | tuple)
        and len(travel) == 2
        and all(isinstance(t, int | float) and not isinstance(t, bool) for t in travel)
        and travel[0] < 0.0 < travel[1]
    )
    if not ok:
        raise ConfigError(
            f"{at}travel = {printable(repr(travel), 60)}: expected [rebound < 0, jounce > 0] [m]"
        )
    sizes = {}
    for k, dflt in (("n_s", 33), ("n_u", 15)):
        n = ref.get(k, dflt)
        if not isinstance(n, int) or isinstance(n, bool) or n < 3:
            raise ConfigError(f"{at}{k} = {printable(repr(n), 60)}: expected an integer >= 3")
        sizes[k] = n
    span = (float(travel[0]), float(travel[1]))
    memo = (name, span, sizes["n_s"], sizes["n_u"])
    if memo in _TABLE_MEMO:
        return _TABLE_MEMO[memo]
    try:
        stem = axle_table_key(name, travel=span, n_s=sizes["n_s"], n_u=sizes["n_u"])
    except ConfigError as exc:
        raise ConfigError(f"{at}axle_table: {exc}") from None
    shipped = tables_dir() / f"{stem}.npz"
    if shipped.is_file():
        table = load_axle_table(shipped)
    else:
        table = axle_table_preset(
            name, cache_dir=_user_table_cache(), travel=span, n_s=sizes["n_s"], n_u=sizes["n_u"]
        )
    _TABLE_MEMO[memo] = table
    return table


def tables_dir() -> Path:
    """Folder of the tables shipped with vehdyn (``vehdyn/data/kinematics/tables``)."""
    from vehdyn.kinematics.data import AXLE_PRESETS

    return hardpoint_path(AXLE_PRESETS).parent / TABLES_DIR


def _user_table_cache() -> Path | None:
    import os

    from vehdyn.cache import ENV_OFF, cache_dir

    if os.environ.get(ENV_OFF, "").strip() not in ("", "0"):
        return None
    return cache_dir().parent / "axle_tables"


def write_shipped_tables(refs: list[dict[str, Any]]) -> list[Path]:
    """Build the tables ``refs`` name into :func:`tables_dir` (maintainers, after a change of
    hardpoints or kinematics code); files of the same presets with another key are removed."""
    out = []
    folder = tables_dir()
    for ref in refs:
        lo, hi = (float(t) for t in ref.get("travel", (-0.08, 0.08)))
        n_s, n_u = int(ref.get("n_s", 33)), int(ref.get("n_u", 15))
        opts = {"travel": (lo, hi), "n_s": n_s, "n_u": n_u}
        stem = axle_table_key(ref["axle_table"], travel=(lo, hi), n_s=n_s, n_u=n_u)
        path = folder / f"{stem}.npz"
        if not path.is_file():
            table = axle_table_preset(ref["axle_table"], travel=(lo, hi), n_s=n_s, n_u=n_u)
            save_axle_table(table, path, source=f"axle preset {ref['axle_table']}, {opts}")
            path.chmod(0o644)  # package data: readable by everyone (mkstemp makes it 0600)
        out.append(path)
    keep = {q.name for q in out}
    names = {str(r["axle_table"]) for r in refs}
    for old in folder.glob("*.npz"):
        if old.name not in keep and old.name.rsplit("-", 1)[0] in names:
            old.unlink()
    return out


def vehicle_table_refs() -> list[dict[str, Any]]:
    """Every ``{axle_table: ...}`` reference of the built-in vehicle presets."""
    from vehdyn.io.catalog import list_presets, presets_root

    refs: list[dict[str, Any]] = []
    for name in list_presets().get("vehicle", []):
        raw = load_yaml(presets_root() / "vehicle" / f"{name}.yaml")
        for axle in ("front", "rear"):
            kin = raw["params"].get(axle, {}).get("kin")  # a derived preset may not set it
            if isinstance(kin, dict) and "axle_table" in kin and kin not in refs:
                refs.append(dict(kin))
    return refs


if __name__ == "__main__":  # python -m vehdyn.io.kinematics: refresh the shipped tables
    for q in write_shipped_tables(vehicle_table_refs()):
        print(q)  # noqa: T201 - a maintainer's script
