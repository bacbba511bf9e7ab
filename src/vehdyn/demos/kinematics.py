"""Demo: McPherson front corner of the compact car -- characteristics, steering, table lookup."""

from __future__ import annotations

from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.io.config import load_params
from vehdyn.io.kinematics import analyse_axle, load_hardpoints
from vehdyn.kinematics import RackPinionParams, load_table, lookup_channel
from vehdyn.kinematics.data import hardpoint_path
from vehdyn.plot.style import save

TITLE = "suspension kinematics: McPherson front axle of the compact car"
ORDER = 40


def run(out_dir: Path) -> list[str]:
    name = "compact_front_mcpherson"
    hp = load_hardpoints(name)
    steering = load_params(RackPinionParams, hardpoint_path("compact_rack_and_pinion"))
    out = analyse_axle(
        hp,
        name,
        path=lambda f: out_dir / f,
        save_figure=lambda fig, stem: save(fig, out_dir / f"{stem}.png"),
        points=61,
        steering=steering,
        rack_points=41,
    )
    table = load_table(out_dir / f"{name}_travel")
    camber_at = jax.jit(lambda s: lookup_channel(table, "camber", s))
    c30 = float(camber_at(jnp.asarray(0.03)))
    deg = 180.0 / np.pi
    return [
        (
            f"camber gain {out['camber_gain'] * deg / 1e3:.4f} deg/mm, roll centre "
            f"{1e3 * out['roll_center_z']:.1f} mm, kingpin inclination "
            f"{out['kingpin'] * deg:.2f} deg, caster {out['caster'] * deg:.2f} deg"
        ),
        (
            f"steering ratio {out['steering_ratio']:.2f}, max wheel angle "
            f"{out['max_wheel_angle'] * deg:.1f} deg, Ackermann deviation at lock "
            f"{out['ackermann_deviation_at_lock'] * deg:.2f} deg"
        ),
        f"table lookup: camber at +30 mm travel = {c30 * deg:.3f} deg",
        f"files: {name}_travel.csv/.json/.png, {name}_wireframe.png, {name}_steering.csv/.png",
    ]
