"""The full 3-D vehicle (:mod:`vehdyn.models.vehicle`) as a test vehicle of the manoeuvres.

The manoeuvres drive a plant through ``delta_sw`` [rad] and the total force demands
``F_drive``, ``F_brake`` [N] (what a steering robot and the driver's pedals set).  The 3-D vehicle
takes per-wheel torques, so the plant is a composition (:func:`vehdyn.core.block.compose`) of

* ``pedals`` (:data:`PEDAL_MAP`): ``F_drive`` -> ``M_drive`` (4,) on the driven axle, split
  equally left/right as an open differential does (equal torques; the speed difference of the
  wheels is free), and ``F_brake`` -> ``M_brake`` (4,) with a fixed (installed) front/rear
  distribution; each force demand times the loaded wheel radius of its corner (the lever of the
  tire force about the wheel centre).  It passes ``delta_sw`` through, so the steering-wheel
  angle is a channel of every run;
* ``vehicle``: the vehicle block (connections ``pedals.M_drive -> vehicle.M_drive``,
  ``pedals.M_brake -> vehicle.M_brake``, ``pedals.delta_sw -> vehicle.delta_sw``; ``wind`` stays
  an external input, zero unless a manoeuvre sets it).

:func:`full_vehicle` builds the :class:`~vehdyn.manoeuvres.vehicle.TestVehicle` from vehicle
data: the standard channels (incl. ``roll``, ``F_z`` (4,) and ``F_z_fl`` ... ``F_z_rr``, ``delta``
= mean front road-wheel angle), the static-equilibrium start at the test speed
(:func:`vehdyn.models.vehicle.static_equilibrium`, by Newton, cached per speed), and the driver's
internal model from the linear single-track model built from the same data
(:func:`vehdyn.analysis.vehicle_single_track.single_track_of`).
"""

from __future__ import annotations

import functools
from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.block import Block, Composite, compose
from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import CORNERS, Signal, SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.manoeuvres.vehicle import TestVehicle

__all__ = ["PEDAL_MAP", "PedalMapParams", "full_vehicle", "pedal_map_params", "plant"]

DRIVES = ("front", "rear", "all")


def _c4(name: str, unit: str, doc: str) -> Signal:
    return Signal(name, unit, doc, shape=(4,), labels=(CORNERS,))


@parameters
class PedalMapParams(ParamsBase):
    """Force demands -> wheel torques (module docstring); per-corner arrays ``fl, fr, rl, rr``."""

    r_wheel: Any = param(
        "m", "lever of the tire force about the wheel centre (loaded radius)", gt=0
    )
    drive_share: Any = param("-", "share of F_drive per wheel (sums to 1)", ge=0, le=1)
    brake_share: Any = param("-", "share of F_brake per wheel (sums to 1)", ge=0, le=1)

    def _validate(self) -> None:
        for f in ("r_wheel", "drive_share", "brake_share"):
            if np.shape(getattr(self, f)) != (4,):
                self._fail(f, "4 values (fl, fr, rl, rr)", np.zeros(np.shape(getattr(self, f))))
        for f in ("drive_share", "brake_share"):
            s = float(np.sum(getattr(self, f)))
            if abs(s - 1.0) > 1e-9:
                self._fail(f, f"shares summing to 1 (sum {s:.6g})", s)


def _pedal_outputs(t: Any, x: Any, u: Any, p: PedalMapParams) -> dict[str, Any]:
    return {
        "delta_sw": u.delta_sw,
        "M_drive": u.F_drive * p.drive_share * p.r_wheel,
        "M_brake": jnp.maximum(u.F_brake, 0.0) * p.brake_share * p.r_wheel,
        "F_drive": u.F_drive,
        "F_brake": u.F_brake,
    }


PEDAL_MAP = Block(
    name="pedal_map",
    states=SignalLayout.of("PedalMapStates"),
    inputs=SignalLayout.of(
        "PedalMapInput",
        ("delta_sw", "rad", "steering-wheel angle (+ = left turn)"),
        ("F_drive", "N", "total drive force demand"),
        ("F_brake", "N", "total brake force demand (>= 0)"),
    ),
    outputs=SignalLayout.of(
        "PedalMapOutput",
        ("delta_sw", "rad", "steering-wheel angle (passed through)"),
        _c4("M_drive", "N m", "drive torque per wheel"),
        _c4("M_brake", "N m", "brake torque demand per wheel"),
        ("F_drive", "N", "total drive force demand (passed through)"),
        ("F_brake", "N", "total brake force demand (passed through)"),
    ),
    params_type=PedalMapParams,
    rhs=lambda t, x, u, p: {},
    output_fn=_pedal_outputs,
    feedthrough=None,
    description="force demands -> wheel torques: open differential on the driven axle, "
    "fixed brake distribution",
)
"""Pedal/robot block: ``delta_sw, F_drive, F_brake`` -> ``delta_sw, M_drive (4,), M_brake (4,)``."""


def pedal_map_params(
    data: Any, *, drive: str | None = None, brake_front: float = 0.7
) -> PedalMapParams:
    """Shares for a ``drive`` (``"front"``, ``"rear"``, ``"all"``: open differentials, equal
    torque per driven wheel; ``None``: the data's ``xi_drive``, the front share of the drive
    torque) and a front brake share ``brake_front`` (0 ... 1, half per wheel); the lever is the
    loaded tire radius at the static wheel load (Eq. (2.36) inverted)."""
    from vehdyn import tire
    from vehdyn.models.vehicle.corner import static_wheel_loads
    from vehdyn.models.vehicle.params import per_corner

    if drive is not None and drive not in DRIVES:
        raise ParameterError(f"pedal map: drive = {drive!r}: expected one of {', '.join(DRIVES)}")
    if not (isinstance(brake_front, int | float) and 0.0 <= brake_front <= 1.0):
        raise ParameterError(f"pedal map: brake_front = {brake_front!r} [-]: expected 0 ... 1")
    tp = per_corner(data.front.tire, data.rear.tire)
    r = np.asarray(tp.r0 - tire.static_deflection(static_wheel_loads(data), tp))
    if drive is None:
        xi = float(data.xi_drive)
        d = [xi / 2, xi / 2, (1 - xi) / 2, (1 - xi) / 2]
    else:
        d = {"front": [0.5, 0.5, 0, 0], "rear": [0, 0, 0.5, 0.5], "all": [0.25] * 4}[drive]
    b = [brake_front / 2, brake_front / 2, (1 - brake_front) / 2, (1 - brake_front) / 2]
    return PedalMapParams(r_wheel=r, drive_share=np.asarray(d, float), brake_share=np.asarray(b))


@functools.cache
def plant(attach: tuple[str, ...] = (), twin_rear: bool = False) -> Composite:
    """The composition ``pedals`` + ``vehicle`` (cached: one compiled simulator per use)."""
    from vehdyn.models.vehicle import vehicle_block

    name = "vehicle_pedals" + ("_" + "_".join(attach) if attach else "")
    name += "_twin" if twin_rear else ""
    return compose(
        name,
        blocks={"pedals": PEDAL_MAP, "vehicle": vehicle_block(attach, twin_rear)},
        connections=[
            ("pedals.delta_sw", "vehicle.delta_sw"),
            ("pedals.M_drive", "vehicle.M_drive"),
            ("pedals.M_brake", "vehicle.M_brake"),
        ],
        inputs={
            "delta_sw": ["pedals.delta_sw"],
            "F_drive": ["pedals.F_drive"],
            "F_brake": ["pedals.F_brake"],
        },
        description="full 3-D vehicle driven by force demands (open differential, fixed brake "
        "distribution)",
    )


_CHANNELS = {
    "delta_sw": "pedals.delta_sw",
    "F_drive": "pedals.F_drive",
    "F_brake": "pedals.F_brake",
    **{
        n: f"vehicle.{n}"
        for n in (
            "x", "y", "z", "psi", "roll", "pitch", "v", "v_x", "v_y", "a_x", "a_y", "yaw_rate",
            "beta", "F_z", "omega", "steer", "travel", "mu", "F_x", "F_y", "slip_x", "slip_y",
        )
    },
}  # fmt: skip


def _derived(ch: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """``delta`` (mean front road-wheel angle), ``F_z_fl`` ... and the axle loads."""
    out: dict[str, np.ndarray] = {}
    if "steer" in ch:
        out["delta"] = 0.5 * (ch["steer"][..., 0] + ch["steer"][..., 1])
    if "F_z" in ch:
        fz = ch["F_z"]
        for k, c in enumerate(CORNERS):
            out[f"F_z_{c}"] = fz[..., k]
        out["F_z1"] = fz[..., 0] + fz[..., 1]
        out["F_z2"] = fz[..., 2] + fz[..., 3]
    return out


def steering_ratio(data: Any) -> float:
    """Overall steering ratio ``delta_sw / delta`` at the design position: the rack travel per
    steering-wheel angle times the mean road-wheel angle of the front corners per rack travel
    (central difference on the corner kinematics, struts or axle tables alike)."""
    from vehdyn.models.vehicle.corner import geometry

    du = 1e-4
    ang = []
    for u in (du, -du):
        rot = np.asarray(geometry(data, jnp.zeros(4), jnp.asarray(u)).rot)
        ang.append(np.mean(np.arctan2(rot[:2, 1, 0], rot[:2, 0, 0])))
    gain = (ang[0] - ang[1]) / (2 * du)  # rad per m of rack
    return float(1.0 / (float(data.steering.r_pinion) * gain))


def full_vehicle(
    name: str,
    data: Any,
    *,
    description: str,
    drive: str | None = None,
    brake_front: float = 0.7,
    road: Any = None,
    front: float | None = None,
    rear: float | None = None,
    width: float | None = None,
    dt: float = 5e-3,
) -> TestVehicle:
    """A :class:`TestVehicle` of the 3-D vehicle with the data ``data`` (a
    :class:`~vehdyn.models.vehicle.VehicleData`).

    ``drive``, ``brake_front``: see :func:`pedal_map_params` (``drive = None``: the data's
    ``xi_drive``).  ``front``, ``rear``, ``width``:
    body dimensions for the cone courses (default: overhangs of 0.9 m / 1.0 m beyond the axles,
    the track plus the tire width plus 0.15 m).  ``dt`` [s]: the integration step (RK4; 5 ms:
    the ISO 7401 step metrics of ``midsize_rwd`` at 100 km/h agree with a 2 ms run to 3e-5,
    those of ``lfdm_sedan`` with a 1 ms run to 1e-9, measured).
    """
    from vehdyn.analysis.single_track import understeer_gradient
    from vehdyn.analysis.vehicle_single_track import single_track_of
    from vehdyn.models.vehicle import static_equilibrium, vehicle_model_for, vehicle_params
    from vehdyn.models.vehicle.corner import half_track

    twin = int(data.rear.tires) == 2
    model = plant((), twin)
    vp = vehicle_params(data, road=road)
    pp = pedal_map_params(data, drive=drive, brake_front=brake_front)
    params = model.params_type(pedals=pp, vehicle=vp)
    c = data.chassis
    st = single_track_of(data, v=20.0)
    m_tot = float(st.m)
    t_max = 2.0 * max(float(half_track(data.front.kin)), float(half_track(data.rear.kin)))
    b_tire = max(float(data.front.tire.b), float(data.rear.tire.b))
    veh_model = vehicle_model_for(data)

    @functools.lru_cache(maxsize=64)
    def _eq(v: float) -> np.ndarray:
        return np.asarray(static_equilibrium(veh_model, vp, v=v)["x0"])

    def x0(v: float, x: float = 0.0, y: float = 0.0) -> dict[str, Any]:
        xv = _eq(round(float(v), 9)).copy()
        sl = veh_model.states.slice("r_cg")
        xv[sl.start] += x
        xv[sl.start + 1] += y
        return {"vehicle." + k: val for k, val in veh_model.states.unpack(xv)._asdict().items()}

    f_r = float(data.front.tire.f_r)
    aero = data.aero
    c_d = 0.5 * float(aero.rho) * float(aero.A) * float(aero.c_d)
    mu_grip = float(data.front.tire.FMy_N) / float(data.front.tire.Fz_N)
    L = float(st.a1) + float(st.a2)
    xi = float(np.sum(np.asarray(pp.drive_share)[:2]))  # front share of the drive
    driven = {1.0: float(st.a2) / L, 0.0: float(st.a1) / L}.get(xi, 1.0)  # driven axle load
    return TestVehicle(
        name=name,
        description=description,
        model=model,
        params=params,
        wheelbase=float(c.a1 + c.a2),
        width=t_max + b_tire + 0.15 if width is None else float(width),
        front=float(c.a1) + 0.9 if front is None else float(front),
        rear=float(c.a2) + 1.0 if rear is None else float(rear),
        steering_ratio=steering_ratio(data),
        mass=m_tot,
        f_R=f_r,
        c_d=c_d,
        understeer_gradient=float(understeer_gradient(st)),
        F_drive_max=0.9 * mu_grip * driven * m_tot * G_NOTES,
        F_brake_max=mu_grip * m_tot * G_NOTES,
        dt=dt,
        initial_state=x0,
        channel_map=_CHANNELS,
        derived=_derived,
        road_setter=_set_road,
    )


def _set_road(params: Any, road: Any) -> Any:
    return params.replace(vehicle=params.vehicle.replace(road=road))
