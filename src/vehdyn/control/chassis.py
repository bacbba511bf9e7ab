"""The full 3-D vehicle with its powertrain, brake system and chassis controllers (issue 14).

:func:`chassis_model` composes (:func:`vehdyn.core.block.compose`, by signal name, the
connections of :func:`vehdyn.control.blocks.chassis_connections`)

* ``vehicle``: :func:`vehdyn.models.vehicle.vehicle_block` (section 5.5);
* ``driveline``: engine, launch clutch *or* torque converter, gearbox with its automatic shift
  schedule, differentials (:data:`vehdyn.powertrain.blocks.DRIVELINE`);
* ``brakes``: pedal, booster, master cylinder, proportioning valve, callipers, parking brake
  (:data:`vehdyn.powertrain.blocks.BRAKES`);
* ``abs``: per-wheel ABS with select-low on the rear axle as an option
  (:data:`vehdyn.control.blocks.WHEEL_ABS`);
* ``tcs``: traction control (:data:`vehdyn.control.blocks.TCS`);
* ``esc``: stability control (:data:`vehdyn.control.blocks.ESC`).

External inputs (the driver's; missing ones are zero): ``delta_sw`` [rad] (to the vehicle and
the ESC), ``throttle`` [-], ``F_pedal`` [N], ``park`` [-], ``clutch`` [-] (pedal, 1 = open;
unused with a converter), ``gear_cmd`` [-] (0 = automatic), ``xi_cmd`` [-] (controlled AWD
split), ``wind`` (2,) [m/s].  Every block's outputs are outputs of the composition
(``vehicle.v_x``, ``driveline.n_e``, ``abs.M_brake`` ...).

ABS, TCS and ESC are switched off by their parameters (``enabled``; static, so each setting
compiles once) rather than by leaving the block out, so one structure serves every test;
:func:`chassis_model` builds the variants without them all the same.

:func:`chassis_params` assembles the parameters from one preset per sub-system (group
``driveline``, ``brakes``, ``wheel_abs``, ``tcs``, ``esc``; the car's name by default) and
:func:`chassis_initial_state` the state rolling straight ahead at a speed (vehicle in its
static equilibrium, driveline in the gear the schedule holds, controllers at rest).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vehdyn.control import blocks as cb
from vehdyn.control.esc import EscParams, esc_initial_state
from vehdyn.control.tcs import TcsParams, tcs_initial_state
from vehdyn.control.wheel_abs import WheelAbsParams, wheel_abs_initial_state
from vehdyn.core.block import Composite, compose
from vehdyn.core.errors import ConfigError
from vehdyn.models import vehicle as veh
from vehdyn.powertrain import blocks as pb
from vehdyn.powertrain import driveline as dl
from vehdyn.powertrain import gearbox as gb
from vehdyn.powertrain.brakes import BrakeSystemParams

__all__ = [
    "CHASSIS_INPUTS",
    "MODELS",
    "SUBSYSTEMS",
    "chassis_initial_state",
    "chassis_inputs",
    "chassis_model",
    "chassis_params",
    "rolling_radius",
]

SUBSYSTEMS = {
    "driveline": ("driveline", dl.DrivelineParams),
    "brakes": ("brakes", BrakeSystemParams),
    "abs": ("wheel_abs", WheelAbsParams),
    "tcs": ("tcs", TcsParams),
    "esc": ("esc", EscParams),
}
"""Block name -> (preset group, parameter class)."""

CHASSIS_INPUTS = ("delta_sw", "throttle", "F_pedal", "park", "clutch", "gear_cmd", "xi_cmd", "wind")


def chassis_model(*, abs_: bool = True, tcs: bool = True, esc: bool = True) -> Composite:
    """The composition of the module docstring (cached: the same structure is one object).

    ``abs_``, ``tcs``, ``esc``: include the block (without ABS the hydraulics' demand goes to
    the vehicle directly).  Name: ``vehicle_chassis`` with all three, else with the absent ones
    appended (``vehicle_chassis_no_esc``)."""
    blocks: dict[str, Any] = {
        "vehicle": veh.vehicle_block(()),
        "driveline": pb.DRIVELINE,
        "brakes": pb.BRAKES,
    }
    if abs_:
        blocks["abs"] = cb.WHEEL_ABS
    if tcs:
        blocks["tcs"] = cb.TCS
    if esc:
        blocks["esc"] = cb.ESC
    conns = cb.chassis_connections(
        abs_="abs" if abs_ else None,
        tcs="tcs" if tcs else None,
        esc="esc" if esc else None,
        steer=True,
    )
    inputs = {
        "delta_sw": ["vehicle.delta_sw"] + (["esc.delta_sw"] if esc else []),
        "throttle": ["driveline.throttle"],
        "F_pedal": ["brakes.F_pedal"],
        "park": ["brakes.park"],
        "clutch": ["driveline.clutch"],
        "gear_cmd": ["driveline.gear_cmd"],
        "xi_cmd": ["driveline.xi_cmd"],
        "wind": ["vehicle.wind"],
    }
    missing = [n for n, on in (("abs", abs_), ("tcs", tcs), ("esc", esc)) if not on]
    name = "vehicle_chassis" + "".join(f"_no_{n}" for n in missing)
    return compose(
        name,
        blocks=blocks,
        connections=conns,
        inputs=inputs,
        description="full 3-D vehicle with engine, clutch/converter, automatic gearbox, "
        "differentials, brake system" + ", ABS" * abs_ + ", TCS" * tcs + ", ESC" * esc,
    )


MODELS = [chassis_model()]


def rolling_radius(data: veh.VehicleData) -> float:
    """Static rolling radius [m] of the front tire (``r0`` less the static deflection), the
    radius the controllers' presets and :func:`chassis_initial_state` use."""
    from vehdyn.models.vehicle.corner import static_wheel_loads

    tp = data.front.tire
    Fz = float(np.asarray(static_wheel_loads(data))[0])
    return float(tp.r0) - Fz / float(tp.cz_N)


def chassis_params(
    vehicle: str | veh.VehicleData = "lfdm_sedan",
    *,
    road: Any = None,
    model: Composite | None = None,
    **subsystems: Any,
) -> Any:
    """Parameters of :func:`chassis_model` (``model``, default the full one).

    ``vehicle`` a vehicle preset name or data; ``road`` a road surface (default flat, mu = 1);
    each sub-system (``driveline``, ``brakes``, ``abs``, ``tcs``, ``esc``) a preset name of its
    group, a parameter instance, or missing: the preset named like the vehicle preset."""
    model = chassis_model() if model is None else model
    from vehdyn.io.config import load_preset  # edge layer, imported lazily

    car = vehicle if isinstance(vehicle, str) else None
    data = veh.load_vehicle(vehicle) if isinstance(vehicle, str) else vehicle
    unknown = [k for k in subsystems if k not in SUBSYSTEMS]
    if unknown:
        raise ConfigError(
            f"chassis_params: unknown sub-system {unknown[0]!r}; expected {', '.join(SUBSYSTEMS)}"
        )
    parts: dict[str, Any] = {"vehicle": veh.vehicle_params(data, road=road)}
    for b, (group, cls) in SUBSYSTEMS.items():
        if b not in model.blocks:
            continue
        spec = subsystems.get(b, car)
        if spec is None:
            raise ConfigError(f"chassis_params: {b}: give a preset name or parameters")
        parts[b] = load_preset(cls, group, spec) if isinstance(spec, str) else spec
        if not isinstance(parts[b], cls):
            raise ConfigError(
                f"chassis_params: {b}: expected {cls.__name__}, got {type(parts[b]).__name__}"
            )
    return model.params_type(**parts)


def _schedule_gear(p_dl: dl.DrivelineParams, omega_c: float, throttle: float) -> int:
    """The gear the automatic schedule holds at the carrier speed ``omega_c`` [rad/s]: the
    highest gear whose input speed lies above its downshift line."""
    g = p_dl.gearbox
    r = np.asarray(g.ratios, float) * float(g.final_drive)
    n = r.size
    for k in range(n, 1, -1):
        _, dn = gb.shift_speeds(k - 2, throttle, g)
        if r[k - 1] * omega_c > float(dn) * 1.05:
            return k
    return 1


def chassis_initial_state(
    model: Composite,
    p: Any,
    *,
    v: float = 0.0,
    gear: int | None = None,
    x: float = 0.0,
    y: float = 0.0,
    psi: float = 0.0,
) -> np.ndarray:
    """State vector rolling straight ahead at ``v`` [m/s]: the vehicle's static equilibrium
    (:func:`vehdyn.models.vehicle.static_equilibrium`, brakes released), the driveline in
    ``gear`` (default: the one the schedule holds at zero throttle) with the engine at the
    input speed (at least idle) and the coupling unloaded, the controllers at rest with their
    reference speed ``v``."""
    eq = veh.static_equilibrium(veh.vehicle_model(()), p.vehicle, v=v, x=x, y=y, psi=psi)
    st = eq["state"]
    omega = np.asarray(st.wheel_spin, float)
    p_dl = p.driveline
    w = np.asarray(dl.wheel_weights(float(p_dl.xi)), float)
    omega_c = float(np.sum(w * omega))
    n = _schedule_gear(p_dl, omega_c, 0.0) if gear is None else int(gear)
    if not 1 <= n <= p_dl.gearbox.n_gears:
        raise ConfigError(f"chassis_initial_state: gear = {n}: expected 1..{p_dl.gearbox.n_gears}")
    w_in = float(gb.ratio(float(n), p_dl.gearbox)) * omega_c
    omega_e = max(w_in, float(p_dl.engine.omega_idle))
    parts: dict[str, Any] = {
        "vehicle": eq["x0"],
        "driveline": dl.driveline_initial_state(
            p_dl, omega_e=omega_e, gear=float(n), omega_c=omega_c
        ),
        "brakes": {"p_mc": 0.0},
    }
    if "abs" in model.blocks:
        parts["abs"] = wheel_abs_initial_state(p.abs, v)
    if "tcs" in model.blocks:
        parts["tcs"] = tcs_initial_state()
    if "esc" in model.blocks:
        parts["esc"] = esc_initial_state()
    return model.join_states(parts)


def chassis_inputs(model: Composite, t: Any, **signals: Any) -> Any:
    """One :class:`~vehdyn.core.inputs.TableInput` for the composition's inputs, sampled at
    ``t`` [s]: each keyword a driver input of :data:`CHASSIS_INPUTS` (values of shape
    ``(n_t,)``, or a constant); missing inputs are zero (:func:`vehdyn.models.vehicle.input_table`)."""
    unknown = [k for k in signals if k not in model.inputs.names]
    if unknown:
        raise ConfigError(
            f"chassis_inputs: unknown input {unknown[0]!r}; known: {', '.join(model.inputs.names)}"
        )
    return veh.input_table(model, t, **signals)
