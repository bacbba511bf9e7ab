"""``vehdyn vehicle check|plot PRESET_OR_FILE``: validate and draw a full-vehicle data set.

Examples::

    vehdyn vehicle check lfdm_sedan
    vehdyn vehicle check my_car.yaml
    vehdyn vehicle plot lfdm_sedan --out sedan.png

``check`` loads the file (every field validated: positive masses, positive-definite inertia
tensor, CG between the axles, track wider than the tire and than the twin-tire spacing), solves the static equilibrium on a
level road and prints the wheel loads; errors are one line naming the field.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from vehdyn.core.errors import ConfigError

NAME = "vehicle"
HELP = "check or plot a full-vehicle data set (preset name or YAML file)"


def configure(p: argparse.ArgumentParser) -> None:
    p.add_argument("action", choices=("check", "plot", "list"), help="what to do")
    p.add_argument("vehicle", nargs="?", help="preset name (see 'list') or a VehicleData YAML")
    p.add_argument("--out", type=Path, help="PNG file for 'plot'")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out file")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from vehdyn.models import vehicle as veh

    if args.action == "list":
        for n in veh.vehicle_presets():
            print(n)
        return 0
    if not args.vehicle:
        raise ConfigError(f"vehicle {args.action}: expected a preset name or a YAML file")
    data = veh.load_vehicle(args.vehicle)
    if args.action == "check":
        p = veh.vehicle_params(data)
        model = veh.vehicle_model_for(data)
        eq = veh.static_equilibrium(model, p)
        import jax

        y = jax.jit(model.output_fn)(0.0, eq["x0"], eq["inputs"], p)
        Fz = np.asarray(y["F_z"])
        c = data.chassis
        m_tot = float(c.m) + 2 * float(data.front.m_u) + 2 * float(data.rear.m_u)
        print(f"{args.vehicle}: ok")
        print(
            f"  mass {m_tot:.1f} kg (sprung {float(c.m):.1f} kg), wheelbase {float(c.a1 + c.a2):.3f} m"
        )
        kinds = [
            getattr(ax.kin, "mechanism", "strut") + (" (twin tires)" if ax.tires == 2 else "")
            for ax in (data.front, data.rear)
        ]
        print(
            f"  front {kinds[0]}, rear {kinds[1]}; {type(data.front.spring).__name__}s; driven "
            f"axle {veh.driven_axle(data)} (xi_drive {float(data.xi_drive):.3g})"
        )
        print(
            "  static wheel loads [N]: "
            + ", ".join(f"{k} {v:.1f}" for k, v in zip(veh.CORNERS, Fz, strict=True))
        )
        print(f"  equilibrium residual {eq['residual']:.2g} m/s^2")
        return 0
    if args.out is None:
        raise ConfigError("vehicle plot: expected --out FILE.png")
    if args.out.exists() and not args.overwrite:
        raise ConfigError(f"{args.out}: exists; use --overwrite")
    from vehdyn.plot.style import save
    from vehdyn.plot.vehicle import plot_vehicle

    save(plot_vehicle(data, title=str(args.vehicle)), args.out)
    print(f"written: {args.out}")
    return 0
