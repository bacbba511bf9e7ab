"""The vehicle as a block (:class:`vehdyn.core.block.Block`) and as a model of its own.

Named, structured signals (per-corner arrays of shape ``(4,)`` with the labels ``CORNERS``)
as agreed in ``VEHICLE_IO`` (inputs ``delta_sw``, ``M_drive``, ``M_brake``, ``F_attach``,
``wind``; outputs ``x`` ... ``corner_xy``).  :func:`vehicle_block` is a cached factory over the
attachment-point labels (``F_attach``/``attach_*`` have the static shape ``(n_att, 3)``);
``VEHICLE_BLOCK = vehicle_block(())`` and ``MODEL``/``VEHICLE`` (the block alone as a model).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.block import Block
from vehdyn.core.errors import SimulationError
from vehdyn.core.inputs import TableInput
from vehdyn.core.model import Model
from vehdyn.core.signals import Signal, SignalLayout
from vehdyn.models.vehicle.comfort import COMFORT_OUTPUTS, COMFORT_STATES, ComfortVehicleParams
from vehdyn.models.vehicle.dynamics import evaluate, prepare
from vehdyn.models.vehicle.params import CORNERS, VehicleParams

__all__ = [
    "STATES",
    "TWIN_STATES",
    "input_layout",
    "input_table",
    "output_layout",
    "vehicle_block",
    "vehicle_block_for",
    "vehicle_inputs",
    "vehicle_model",
    "vehicle_model_for",
]

XYZ = ("x", "y", "z")


def _c4(name: str, unit: str, doc: str) -> Signal:
    return Signal(name, unit, doc, shape=(4,), labels=(CORNERS,))


STATES = SignalLayout.of(
    "VehicleState",
    Signal("r_cg", "m", "CG position, earth axes", (3,), (XYZ,)),
    Signal("euler", "rad", "Cardan angles roll, pitch, yaw (ISO 8855)", (3,), (("roll", "pitch", "yaw"),)),
    Signal("v_b", "m/s", "CG velocity, chassis axes", (3,), (XYZ,)),
    Signal("w_b", "rad/s", "angular velocity, chassis axes", (3,), (XYZ,)),
    _c4("susp_travel", "m", "wheel travel (+ = jounce)"),
    _c4("susp_rate", "m/s", "wheel travel rate"),
    _c4("wheel_spin", "rad/s", "absolute wheel spin about the axle"),
    Signal("tire_defl", "m", "tire tread deflection x_e, y_e (dynamic TMeasy)", (4, 2), (CORNERS, ("x", "y"))),
    _c4("brake_twist", "rad", "elastic twist of the sticking brake"),
    Signal("rack", "m", "rack travel (+ = left turn)"),
)  # fmt: skip

TWIN_STATES = SignalLayout.of(
    "VehicleTwinState",
    *STATES.signals,
    Signal("twin_defl", "m", "inner twin tires' tread deflection x_e, y_e (rear corners)",
           (2, 2), (("rl", "rr"), ("x", "y"))),
)  # fmt: skip
"""States of a vehicle with twin rear tires (presets engineer; :mod:`.twin`)."""


@functools.cache
def input_layout(attach: tuple[str, ...]) -> SignalLayout:
    """Inputs of the vehicle block with the attachment points ``attach`` (rows of ``F_attach``)."""
    sigs = [
        Signal("delta_sw", "rad", "steering-wheel angle (+ = left turn)"),
        _c4("M_drive", "N m", "drive torque per wheel (+ drives forward)"),
        _c4("M_brake", "N m", "brake torque demand per wheel (>= 0)"),
        Signal("wind", "m/s", "wind velocity, earth x and y", (2,), (("x", "y"),)),
    ]
    if attach:
        sigs.append(
            Signal("F_attach", "N", "forces at the attachment points, chassis axes",
                   (len(attach), 3), (attach, XYZ))
        )  # fmt: skip
    return SignalLayout.of("VehicleInput", *sigs)


@functools.cache
def output_layout(
    attach: tuple[str, ...], twin_rear: bool = False, comfort: bool = False
) -> SignalLayout:
    """Outputs of the vehicle block; ``attach_pos/vel/acc`` have one row per attachment point.

    With ``twin_rear`` the per-corner tire outputs of the rear corners are sums over the twin
    pair, and ``F_z_twin`` (2, 2) gives the outer and inner tires' loads.
    """
    sigs = [
        Signal("x", "m", "CG x, earth"), Signal("y", "m", "CG y, earth"),
        Signal("z", "m", "CG z, earth"),
        Signal("psi", "rad", "yaw angle"), Signal("roll", "rad", "roll angle"),
        Signal("pitch", "rad", "pitch angle (ISO: nose down +)"),
        Signal("v_x", "m/s", "CG longitudinal velocity, vehicle axes"),
        Signal("v_y", "m/s", "CG lateral velocity, vehicle axes"),
        Signal("v", "m/s", "horizontal speed"), Signal("beta", "rad", "side-slip angle at the CG"),
        Signal("yaw_rate", "rad/s", "yaw rate (chassis z)"),
        Signal("a_x", "m/s^2", "CG acceleration x, vehicle axes"),
        Signal("a_y", "m/s^2", "CG acceleration y, vehicle axes"),
        Signal("a_z", "m/s^2", "CG acceleration z, vehicle axes"),
        _c4("omega", "rad/s", "wheel spin rate"),
        _c4("F_z", "N", "wheel load"),
        _c4("F_x", "N", "longitudinal tire force (contact frame)"),
        _c4("F_y", "N", "lateral tire force (contact frame)"),
        _c4("slip_x", "-", "longitudinal slip"),
        _c4("slip_y", "-", "lateral slip"),
        _c4("travel", "m", "wheel travel"),
        _c4("steer", "rad", "road-wheel steer angle (design toe removed)"),
        _c4("camber", "rad", "camber against the road (+ = top outward)"),
        _c4("v_wheel", "m/s", "wheel-centre longitudinal speed"),
        _c4("mu", "-", "road friction at the contact, relative to the tire's reference"),
        _c4("F_spring", "N", "spring force (+ = compression)"),
        _c4("F_damper", "N", "damper force (+ = compression)"),
        _c4("T_brake", "N m", "brake torque acting"),
        _c4("M_aligning", "N m", "tire torque about the contact normal (aligning + bore)"),
        Signal("corner_xy", "m", "earth x, y of the body corners", (4, 2),
               (("front_left", "front_right", "rear_left", "rear_right"), ("x", "y"))),
    ]  # fmt: skip
    if attach:
        n = len(attach)
        sigs += [
            Signal("attach_pos", "m", "attachment point position, earth", (n, 3), (attach, XYZ)),
            Signal("attach_vel", "m/s", "attachment point velocity, earth", (n, 3), (attach, XYZ)),
            Signal("attach_acc", "m/s^2", "attachment point acceleration, earth", (n, 3), (attach, XYZ)),
        ]  # fmt: skip
    if twin_rear:
        sigs.append(
            Signal("F_z_twin", "N", "wheel loads of the outer and inner rear twin tires", (2, 2),
                   (("rl", "rr"), ("outer", "inner")))
        )  # fmt: skip
    if comfort:  # comfort engineer: the comfort sub-systems' outputs (.comfort)
        sigs += list(COMFORT_OUTPUTS)
    return SignalLayout.of("VehicleOutput", *sigs)


@functools.cache
def state_layout(twin_rear: bool = False, comfort: bool = False) -> SignalLayout:
    """States of the vehicle: :data:`STATES`, with the inner twins' tread deflections
    (``twin_rear``) and the 16 comfort states of :mod:`.comfort` (``comfort``)."""
    base = TWIN_STATES if twin_rear else STATES
    if not comfort:
        return base
    name = "VehicleTwinComfortState" if twin_rear else "VehicleComfortState"
    return SignalLayout.of(name, *base.signals, *COMFORT_STATES)


FEEDTHROUGH_INPUTS = ("delta_sw", "M_drive", "M_brake", "wind", "F_attach")


@functools.cache
def vehicle_block(
    attach: tuple[str, ...] = (), twin_rear: bool = False, comfort: bool = False
) -> Block:
    """The vehicle block with the attachment points ``attach`` (labels; cached per tuple).

    ``twin_rear``: the state layout with the inner twin tires of the rear axle (``twin_defl``)
    for vehicles with ``rear.tires = 2`` (:func:`vehicle_model_for` picks it from the data).
    ``comfort``: the corners carry the comfort sub-systems of :mod:`.comfort` (comfort
    bushings, damper seal friction and top mounts; 16 more states, parameters
    :class:`~vehdyn.models.vehicle.comfort.ComfortVehicleParams`, outputs ``F_bushing`` and
    ``M_react``).

    Feed-through: the accelerations ``a_x``, ``a_y``, ``a_z``, ``attach_acc`` depend on every
    input in the same instant; the tire and corner outputs (``F_z``, ``F_x``, ``F_y``, slips,
    ``v_wheel``, ``F_damper``, ``M_aligning``) on ``delta_sw`` (the rack velocity of the steering
    lag), ``T_brake`` on ``delta_sw`` and ``M_brake``; every other output (chassis motion,
    ``omega``, ``travel``, ``steer``, ...) is a function of the states only.
    """
    attach = tuple(attach)
    n = len(attach)
    ilay, olay = input_layout(attach), output_layout(attach, bool(twin_rear), bool(comfort))
    all_in = tuple(i for i in FEEDTHROUGH_INPUTS if i in ilay.names)

    def run(t: Any, x: Any, u: Any, p: VehicleParams) -> dict[str, Any]:
        if n == 0:
            u = types.SimpleNamespace(**u._asdict(), F_attach=jnp.zeros((0, 3)))
        if len(p.attach_points) != n:
            raise SimulationError(
                f"vehicle block with {n} attachment points {attach}: params have "
                f"{len(p.attach_points)} attach_points"
            )
        pts = jnp.asarray(p.attach_points, dtype=jnp.float64).reshape((n, 3))
        return evaluate(t, x, u, p, pts)

    def rhs(t: Any, x: Any, u: Any, p: VehicleParams) -> dict[str, Any]:
        return run(t, x, u, p)["dx"]

    def outputs(t: Any, x: Any, u: Any, p: VehicleParams) -> dict[str, Any]:
        out = run(t, x, u, p)["out"]
        return {k: out[k] for k in olay.names}

    ft = dict.fromkeys(("a_x", "a_y", "a_z"), all_in)
    # the rack velocity (u_cmd - u)/tau turns the carriers: steer-rate terms reach the contact
    # velocities, hence the tire and corner outputs, in the same instant
    steer_rate = (
        "F_z", "F_x", "F_y", "slip_x", "slip_y", "v_wheel", "F_damper", "M_aligning",
    )  # fmt: skip
    ft.update(dict.fromkeys(steer_rate, ("delta_sw",)))
    ft["T_brake"] = ("delta_sw", "M_brake")
    if n:
        ft["attach_acc"] = all_in
    if twin_rear:
        ft["F_z_twin"] = ("delta_sw",)
    if comfort:
        ft["F_bushing"] = ("delta_sw",)
        ft["M_react"] = ("M_drive",)
    name = "vehicle" if n == 0 else "vehicle_" + "_".join(attach)
    return Block(
        name=name + ("_twin" if twin_rear else "") + ("_comfort" if comfort else ""),
        states=state_layout(bool(twin_rear), bool(comfort)),
        inputs=ilay,
        outputs=olay,
        params_type=ComfortVehicleParams if comfort else VehicleParams,
        rhs=rhs,
        output_fn=outputs,
        feedthrough=ft,
        description="full 3-D vehicle (section 5.5): 6-DOF chassis, four corners, dynamic TMeasy",
        prepare=prepare,
    )


@functools.cache
def vehicle_model(
    attach: tuple[str, ...] = (), twin_rear: bool = False, comfort: bool = False
) -> Model:
    """The vehicle block alone as a model (its own signal names; cached per ``attach``)."""
    blk = vehicle_block(tuple(attach), bool(twin_rear), bool(comfort))
    model = dataclasses.replace(blk.as_model(blk.name), result_check=_check_kinematics_range)
    object.__setattr__(model, "block", blk)
    return model


def _check_kinematics_range(p: VehicleParams, res: Any) -> None:
    """Post-run check of a strict single run: every wheel travel within its kinematics."""
    from vehdyn.models.vehicle.checks import check_travel_range

    check_travel_range(p.vehicle, res.t, res["travel"])


def vehicle_model_for(data: Any, attach: tuple[str, ...] = ()) -> Model:
    """The vehicle model whose state layout fits ``data`` (a ``VehicleData`` or
    ``VehicleParams``): twin-tire states for ``rear.tires = 2``."""
    d = getattr(data, "vehicle", data)
    return vehicle_model(tuple(attach), int(d.rear.tires) == 2)


def vehicle_block_for(data: Any, attach: tuple[str, ...] = ()) -> Block:
    """The vehicle block whose state layout fits ``data`` (see :func:`vehicle_model_for`)."""
    d = getattr(data, "vehicle", data)
    return vehicle_block(tuple(attach), int(d.rear.tires) == 2)


def _layout_of(model: Any) -> SignalLayout:
    return model.inputs


def vehicle_inputs(model: Model, **signals: Any) -> dict[str, Any]:
    """Input mapping ``{signal: spec}`` for :func:`vehdyn.simulate`; missing inputs are zero.

    Each keyword is a structured input given as a constant (a number broadcast to the signal's
    shape, or an array of that shape), a table ``(t, values)`` with ``values`` of shape
    ``(n_t, *shape)`` (a per-corner table given as ``(n_t,)`` is broadcast to every corner) or
    any :class:`~vehdyn.core.inputs.InputSource`.
    """
    lay = _layout_of(model)
    unknown = [k for k in signals if k not in lay.names]
    if unknown:
        raise SimulationError(f"vehicle inputs: unknown {unknown}; known: {', '.join(lay.names)}")
    out: dict[str, Any] = {}
    for s in lay.signals:
        val = signals.get(s.name, 0.0)
        if isinstance(val, tuple) and len(val) == 2 and s.shape:
            tt = np.asarray(val[0], float)
            vv = np.asarray(val[1], float)
            if vv.shape == tt.shape:
                vv = vv.reshape(tt.size, *([1] * len(s.shape)))
            val = (tt, np.broadcast_to(vv, (tt.size, *s.shape)).reshape(tt.size, -1))
        out[s.name] = val
    return out


def input_table(model: Model, t: Any, **signals: Any) -> TableInput:
    """One :class:`~vehdyn.core.inputs.TableInput` for all inputs, sampled at the times ``t``.

    Each keyword is a structured input with values of shape ``(n_t, *shape)`` (one row per
    sample time) or a constant (broadcast); missing inputs are zero.  All tables of the same
    ``n_t`` share one pytree structure, so a compiled simulator is reused for any of them.
    """
    lay = _layout_of(model)
    tt = np.asarray(t, float)
    unknown = [k for k in signals if k not in lay.names]
    if unknown:
        raise SimulationError(f"vehicle inputs: unknown {unknown}; known: {', '.join(lay.names)}")
    cols = []
    for s in lay.signals:
        val = np.asarray(signals.get(s.name, 0.0), float)
        if val.ndim == len(s.shape) + 1 and val.shape[0] == tt.size:
            arr = np.broadcast_to(val, (tt.size, *s.shape))
        else:
            arr = np.broadcast_to(val, s.shape)[None].repeat(tt.size, axis=0)
        cols.append(arr.reshape(tt.size, max(math.prod(s.shape), 1)))
    return TableInput(t=tt, values=np.concatenate(cols, axis=1))
