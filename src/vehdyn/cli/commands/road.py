"""``vehdyn road``: generate random roads, inspect road files against a PSD, plot them."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any

from vehdyn.cli.options import integer, number
from vehdyn.core.errors import ConfigError
from vehdyn.core.textfile import printable

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

#: Most samples of a generated road without ``--max-points`` (a 2 km x 10 m surface at 2 cm is
#: 5e7 nodes, 400 MB): refused up front with the estimate.
MAX_POINTS = 50_000_000

NAME = "road"
HELP = "generate random roads (ISO 8608 class or S0, w), inspect and plot road files"


def _add_psd_args(p: argparse.ArgumentParser, *, required: bool) -> None:
    g = p.add_argument_group("road PSD, Eq. (6.9) (give --class or --S0)")
    g.add_argument("--class", dest="iso_class", help="ISO 8608 class A ... H (w = 2)")
    g.add_argument(
        "--S0",
        type=number(0.0, 1e-2, lo_open=True, unit="m^3"),
        help="reference PSD S0 at Ω0 = 1 rad/m [m^3], in (0, 0.01] (ISO class H: 4.2e-3)",
    )
    g.add_argument(
        "--w",
        type=number(0.5, 5.0),
        default=2.0,
        help="waviness w in [0.5, 5] (default: %(default)s)",
    )
    p.set_defaults(_psd_required=required)


def configure(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="road_command", metavar="ACTION", required=True)
    gen = sub.add_parser("generate", help="generate a random road into a file")
    _add_psd_args(gen, required=True)
    gen.add_argument(
        "--kind",
        choices=("track", "tracks", "surface"),
        default="track",
        help="one track, two parallel tracks or an isotropic 2-D surface (default: %(default)s)",
    )
    gen.add_argument(
        "--seed",
        type=integer(0, 2**32 - 1),
        default=0,
        help="random seed in [0, 2^32 - 1] (default: %(default)s)",
    )
    gen.add_argument(
        "--length",
        type=number(0.0, 1e6, lo_open=True, unit="m"),
        default=1000.0,
        help="length [m] in (0, 1e6] (default: %(default)s)",
    )
    gen.add_argument(
        "--spacing",
        type=number(1e-4, 100.0, unit="m"),
        default=0.05,
        help="sample spacing [m] in [1e-4, 100] (default: %(default)s)",
    )
    gen.add_argument(
        "--track-width",
        type=number(0.0, 10.0, lo_open=True, unit="m"),
        default=1.5,
        help="distance of two tracks [m] in (0, 10] (default: %(default)s)",
    )
    gen.add_argument(
        "--width",
        type=number(0.0, 1000.0, lo_open=True, unit="m"),
        default=4.0,
        help="surface width [m] in (0, 1000] (default: %(default)s)",
    )
    gen.add_argument(
        "--max-points",
        type=integer(1, 10**12),
        default=MAX_POINTS,
        help="largest number of road samples accepted (default: %(default)s)",
    )
    gen.add_argument(
        "--method",
        choices=("fft", "harmonics"),
        default="fft",
        help="profile generator (one track)",
    )
    gen.add_argument(
        "--band",
        type=number(0.0, 1e4, lo_open=True, unit="rad/m"),
        nargs=2,
        metavar=("LO", "HI"),
        help="band [rad/m] (default: ISO 0.01-10 cycles/m within the grid)",
    )
    gen.add_argument(
        "--out",
        type=Path,
        required=True,
        help="output file: .csv (tracks), .npz/.csv/.crg (surface)",
    )
    gen.add_argument("--overwrite", action="store_true", help="replace an existing file")
    ins = sub.add_parser("inspect", help="rms, PSD fit and ISO class of a road file")
    ins.add_argument(
        "file", type=Path, help="road file: profile .csv, height map .npz/.npy/.csv, .crg"
    )
    _add_psd_args(ins, required=False)
    ins.add_argument(
        "--missing",
        choices=("error", "nearest"),
        default="error",
        help="missing values in a .crg file: refuse, or fill from the nearest long section",
    )
    ins.add_argument(
        "--segment",
        type=number(0.0, 1e6, lo_open=True, unit="m"),
        help="Welch segment length [m], > 0 and at most the road length (default: 1/8 of it)",
    )
    pl = sub.add_parser("plot", help="plot profile, PSD and surface of a road file")
    pl.add_argument("file", type=Path)
    _add_psd_args(pl, required=False)
    pl.add_argument(
        "--missing",
        choices=("error", "nearest"),
        default="error",
        help="missing values in a .crg file: refuse, or fill from the nearest long section",
    )
    pl.add_argument(
        "--segment",
        type=number(0.0, 1e6, lo_open=True, unit="m"),
        help="Welch segment length [m], > 0 and at most the road length (default: 1/8 of it)",
    )
    pl.add_argument("--out", type=Path, required=True, help="output folder for the PNG files")
    pl.add_argument(
        "--overwrite", action="store_true", help="write into an existing non-empty folder"
    )


def _psd(args: argparse.Namespace) -> Any:
    from vehdyn.road.psd import RoughnessPSD

    if args.iso_class is not None and args.S0 is not None:
        raise ConfigError("road: give either --class or --S0, not both")
    if args.iso_class is not None:
        return RoughnessPSD.from_iso(args.iso_class, args.w)
    if args.S0 is not None:
        return RoughnessPSD(S0=args.S0, w=args.w)
    if args._psd_required:
        raise ConfigError("road generate: expected --class A...H or --S0 (with --w)")
    return None


def _generate(args: argparse.Namespace) -> int:
    from vehdyn.io.paths import atomic_output_file, check_writable_file

    psd = _psd(args)
    final: Path = args.out
    check_writable_file(final, overwrite=args.overwrite)
    band = tuple(args.band) if args.band else None
    if band is not None and not band[0] < band[1]:
        raise ConfigError(f"--band {band[0]:g} {band[1]:g}: expected LO < HI")
    n_long = int(args.length / args.spacing) + 1
    n_lat = int(args.width / args.spacing) + 1 if args.kind == "surface" else 2
    if n_long < 8:
        raise ConfigError(
            f"--length {args.length:g} / --spacing {args.spacing:g}: {n_long} samples, "
            "expected at least 8"
        )
    n_total = n_long * n_lat
    if n_total > args.max_points:
        raise ConfigError(
            f"--length {args.length:g} m at --spacing {args.spacing:g} m: about {n_total:.3g} "
            f"samples ({8 * n_total / 2**20:.0f} MiB), above --max-points {args.max_points:.3g}"
        )
    with atomic_output_file(final, overwrite=args.overwrite) as out:
        what = _write_road(args, psd, band, out)
    print(
        f"{what}: S0 = {float(psd.S0):.4g} m^3, w = {float(psd.w):g}, Gd(n0) = {psd.gd0:.4g} m^3 (ISO class {psd.iso_class}), seed {args.seed}"
    )
    print(f"written to {final}")
    return 0


def _write_road(args: argparse.Namespace, psd: Any, band: Any, out: Path) -> str:
    import numpy as np

    from vehdyn.road import random_parallel_tracks, random_profile, random_surface, save_height_map
    from vehdyn.road.crg import write_crg
    from vehdyn.road.grid import save_profile

    meta = {"S0": float(psd.S0), "w": float(psd.w), "seed": args.seed}
    suffix = out.suffix.lower()
    if args.kind == "surface" and suffix not in (".crg", ".npz", ".csv"):
        raise ConfigError(f"--out {printable(args.out)}: expected a .crg, .npz or .csv file")
    road: Any
    if args.kind == "surface":
        road = random_surface(
            psd,
            length=args.length,
            width=args.width,
            spacing=args.spacing,
            seed=args.seed,
            band=band,
        )
        if suffix == ".crg":
            write_crg(
                out,
                0.0,
                float(road.dx),
                road.y,
                np.asarray(road.z),
                x_start=float(road.x0),
                comment=f"vehdyn random surface {meta}",
            )
        else:
            save_height_map(out, road)
        shape = np.shape(road.z)
        what = f"isotropic surface {shape[0]} x {shape[1]} nodes"
    else:
        if suffix != ".csv":
            raise ConfigError(
                f"road generate --kind {args.kind}: expected a .csv output file, got "
                f"{printable(args.out)}"
            )
        if args.kind == "track":
            road = random_profile(
                psd,
                length=args.length,
                spacing=args.spacing,
                seed=args.seed,
                band=band,
                method=args.method,
            )
            what = f"track of {np.size(road.heights)} samples"
        else:
            road = random_parallel_tracks(
                psd,
                length=args.length,
                spacing=args.spacing,
                track_width=args.track_width,
                seed=args.seed,
                band=band,
            )
            what = f"two tracks of {np.size(road.z_left)} samples, {args.track_width:g} m apart"
        save_profile(out, road, **meta)
    return what


def _load(path: Path, missing: str = "error") -> dict[str, Any]:
    """Lines along the road (rows), their spacing, and the grid if the file is 2-D."""
    import numpy as np

    from vehdyn.core.textfile import read_text
    from vehdyn.road import read_crg
    from vehdyn.road.grid import TwoTrackRoad, load_height_map, load_profile

    if not path.is_file():
        raise ConfigError(f"road file {printable(path)}: file not found")
    suffix = path.suffix.lower()
    if suffix == ".crg":
        d = read_crg(path, missing=missing)
        elev = d.elevation()
        return {
            "s": d.u,
            "ds": float(d.u[1] - d.u[0]),
            "lines": elev.T,
            "labels": None,
            "grid": (d.u, d.v, elev),
            "kind": f"OpenCRG road, {elev.shape[0]} x {elev.shape[1]}",
        }
    if suffix == ".csv":
        first = next(
            (ln for ln in read_text(path).splitlines() if ln.strip() and not ln.startswith("#")),
            "",
        )
        if first.split(",")[0].strip() == "s":
            road = load_profile(path)
            if isinstance(road, TwoTrackRoad):
                s = np.asarray(road.x0) + np.asarray(road.dx) * np.arange(np.size(road.z_left))
                return {
                    "s": s,
                    "ds": float(road.dx),
                    "lines": np.stack([np.asarray(road.z_left), np.asarray(road.z_right)]),
                    "labels": ["left", "right"],
                    "grid": None,
                    "kind": "two tracks",
                }
            return {
                "s": road.s,
                "ds": float(road.ds),
                "lines": np.asarray(road.heights)[None, :],
                "labels": None,
                "grid": None,
                "kind": "track",
            }
    hm = load_height_map(path)
    z = np.asarray(hm.z)
    return {
        "s": hm.x,
        "ds": float(hm.dx),
        "lines": z.T,
        "labels": None,
        "grid": (hm.x, hm.y, z),
        "kind": f"height map {z.shape[0]} x {z.shape[1]}",
    }


def _psd_of(data: dict[str, Any], segment: float | None) -> tuple[np.ndarray, np.ndarray]:
    import numpy as np

    from vehdyn.road.psd import estimate_psd

    span = float(data["s"][-1] - data["s"][0])
    if segment is not None and not 4.0 * data["ds"] <= segment <= span:
        raise ConfigError(
            f"--segment = {segment:g} m: expected between 4 samples ({4.0 * data['ds']:g} m) "
            f"and the road length ({span:g} m)"
        )
    ests = [estimate_psd(line, data["ds"], segment_length=segment) for line in data["lines"]]
    return ests[0][0], np.mean([e[1] for e in ests], axis=0)


def _inspect(args: argparse.Namespace) -> int:
    import numpy as np

    from vehdyn.road.psd import fit_psd, fit_psd_line, iso_class_of, octave_bands

    data = _load(args.file, args.missing)
    lines = data["lines"]
    om, s = _psd_of(data, args.segment)
    lo = max(om[0] * 4, 2 * np.pi * 0.05)
    hi = min(om[-1] / 2, 2 * np.pi * 5.0)
    if not lo < hi:
        raise ConfigError(f"road inspect {args.file}: road too short to estimate its PSD")
    rms = float(np.sqrt(np.mean((lines - lines.mean(axis=-1, keepdims=True)) ** 2)))
    print(
        f"{args.file}: {data['kind']}, spacing {data['ds']:g} m, length {data['s'][-1] - data['s'][0]:g} m"
    )
    print(f"  rms {1e3 * rms:.3f} mm, mean {1e3 * float(lines.mean()):.3f} mm")
    sel = (om >= lo) & (om <= hi) & (s > 0)
    if np.count_nonzero(sel) < 3:  # a flat (constant) profile: valid, nothing to fit
        print(f"  no roughness over {lo:.3g} ... {hi:.3g} rad/m (PSD zero): no PSD fit, no class")
        return 0
    S0_fit, w_fit = fit_psd_line(om, s, (lo, hi))
    note = (
        "" if w_fit > 0 else " (PSD rising with the frequency: periodic? not a road of Eq. (6.9))"
    )
    print(f"  fit over {lo:.3g} ... {hi:.3g} rad/m: S0 = {S0_fit:.4g} m^3, w = {w_fit:.3f}{note}")
    fit2 = fit_psd(om, s, (lo, hi), w=2.0)
    print(
        f"  with w = 2: S0 = {float(fit2.S0):.4g} m^3, Gd(n0) = {fit2.gd0:.4g} m^3 -> ISO 8608 class {iso_class_of(fit2.gd0)}"
    )
    target = _psd(args)
    if target is not None:
        print(f"  against target S0 = {float(target.S0):.4g} m^3, w = {float(target.w):g}:")
        print("    octave [rad/m]      estimate/target")
        for a, b in octave_bands(lo, hi * 2):
            sel = (om >= a) & (om < b)
            if np.any(sel):
                print(f"    {a:8.3f} - {b:8.3f}   {s[sel].mean() / target(om[sel]).mean():.3f}")
    return 0


def _plot(args: argparse.Namespace) -> int:
    from vehdyn.io.paths import atomic_output_dir, check_output_path

    check_output_path(args.out, kind="folder")
    data = _load(args.file, args.missing)
    target = _psd(args)
    with atomic_output_dir(args.out, overwrite=args.overwrite) as out:
        files = _plots(args, data, target, out)
    print("plots written: " + ", ".join(str(args.out / f.name) for f in files))
    return 0


def _plots(args: argparse.Namespace, data: dict[str, Any], target: Any, out: Path) -> list[Path]:
    from vehdyn.plot.road import plot_profile, plot_psd, plot_surface
    from vehdyn.plot.style import save

    files = []
    lines = data["lines"] if data["grid"] is None else data["lines"][[len(data["lines"]) // 2]]
    span = data["s"][-1] - data["s"][0]
    fig = plot_profile(
        data["s"],
        list(lines),
        labels=data["labels"],
        windows=[span / 10, span / 100],
        title=str(args.file.name),
    )
    files.append(save(fig, out / "profile.png"))
    om, s = _psd_of(data, args.segment)
    files.append(
        save(plot_psd(om, s, target=target, title=f"PSD of {args.file.name}"), out / "psd.png")
    )
    if data["grid"] is not None:
        x, y, z = data["grid"]
        files.append(save(plot_surface(x, y, z, title=str(args.file.name)), out / "surface.png"))
    return [Path(f) for f in files]


def run(args: argparse.Namespace) -> int:
    return {"generate": _generate, "inspect": _inspect, "plot": _plot}[args.road_command](args)
