"""The vehicle under test: a plant model and the data a test engineer (and the driver) knows.

A :class:`TestVehicle` bundles a plant :class:`~vehdyn.Model` whose inputs are the steering-wheel
angle ``delta_sw`` [rad] and the total drive / brake force demands ``F_drive``, ``F_brake`` [N]
(what a steering robot and the driver's pedals set), its parameters, the vehicle data the
procedures need (body dimensions for cone hits, wheelbase, steering ratio, mass and road load for
the driver's feed-forward, a linear understeer-gradient estimate for the driver's internal
model), and the mapping from the plant's channel names to the standard channel names of the
manoeuvre results:

``delta_sw`` [rad], ``delta`` (road-wheel, front) [rad], ``x``, ``y`` [m], ``psi`` [rad],
``v`` , ``v_x``, ``v_y`` [m/s], ``a_x``, ``a_y`` [m/s^2], ``yaw_rate`` [rad/s], ``beta`` [rad],
``roll`` [rad] (where the plant has it) and the wheel loads ``F_z`` [N].

:func:`get_vehicle` returns the built-in vehicles by name.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from vehdyn.core.errors import ConfigError
from vehdyn.core.model import Model
from vehdyn.core.units import G_NOTES

__all__ = ["STANDARD_UNITS", "TestVehicle", "get_vehicle", "list_vehicles"]

STANDARD_UNITS = {
    "t": "s",
    "delta_sw": "rad",
    "delta": "rad",
    "x": "m",
    "y": "m",
    "psi": "rad",
    "v": "m/s",
    "v_x": "m/s",
    "v_y": "m/s",
    "a_x": "m/s^2",
    "a_y": "m/s^2",
    "yaw_rate": "rad/s",
    "beta": "rad",
    "roll": "rad",
    "pitch": "rad",
    "z": "m",
    "F_z": "N",
    "F_z1": "N",
    "F_z2": "N",
    "F_z_fl": "N",
    "F_z_fr": "N",
    "F_z_rl": "N",
    "F_z_rr": "N",
    "delta_sw_rate": "rad/s",
    "e_lat": "m",
    "F_drive": "N",
    "F_brake": "N",
}


@dataclasses.dataclass(frozen=True, eq=False)
class TestVehicle:
    """A plant and its test data (module docstring).  Distances in m, forces in N."""

    name: str
    description: str
    model: Model
    params: Any
    wheelbase: float
    width: float
    front: float  # centre of gravity -> front end of the body
    rear: float  # centre of gravity -> rear end of the body
    steering_ratio: float
    mass: float
    f_R: float
    c_d: float
    understeer_gradient: float  # rad/(m/s^2), road wheel, linear estimate
    F_drive_max: float
    F_brake_max: float
    dt: float  # integration step the plant needs [s]
    initial_state: Callable[..., Any]  # (v [m/s], x, y [m]) -> state mapping, heading along x
    channel_map: Mapping[str, str]  # standard name -> plant channel name
    feedthrough: Mapping[str, tuple[str, ...]] | None = None  # of the plant's outputs
    derived: Callable[[dict[str, np.ndarray]], dict[str, np.ndarray]] | None = None
    """Channels computed from the mapped ones (e.g. ``delta`` from the wheels' steer angles)."""
    road_setter: Callable[[Any, Any], Any] | None = None
    """``(params, road) -> params`` on another road surface (plants with a road contact)."""

    __test__ = False  # not a pytest class

    @property
    def block(self) -> Any:
        """The plant as a :class:`~vehdyn.core.block.Block` (for compositions with drivers)."""
        from vehdyn.core.block import Block, Composite

        if isinstance(self.model, Composite):
            return self.model.as_block()
        ft = None if self.feedthrough is None else tuple(sorted(self.feedthrough.items()))
        return Block.from_model(self.model, feedthrough=ft)  # type: ignore[arg-type]  # hashable form

    def on_road(self, road: Any) -> Any:
        """The plant's parameters on the road surface ``road`` (a :mod:`vehdyn.road` surface:
        µ-split, random tracks, ...); only plants with a road contact have one."""
        if self.road_setter is None:
            raise ConfigError(
                f"vehicle {self.name}: the plant has no road contact (per-wheel friction, road "
                "height); use a full 3-D vehicle such as lfdm_sedan_3d"
            )
        return self.road_setter(self.params, road)

    def road_load(self, v: float) -> float:
        """Rolling resistance and air drag at speed ``v`` [m/s], N."""
        return self.f_R * self.mass * G_NOTES + self.c_d * v * abs(v)

    def delta_sw_for(self, a_y: float, v: float) -> float:
        """Linear estimate of the steering-wheel angle for ``a_y`` [m/s^2] at ``v`` [m/s]:
        ``i_s (L / v^2 + EG) a_y`` (Eq. (4.122) with ``R = v^2 / a_y``)."""
        return self.steering_ratio * (self.wheelbase / v**2 + self.understeer_gradient) * a_y

    def channels(self, res: Any, *, prefix: str = "") -> dict[str, np.ndarray]:
        """Standard channels of a result of the plant (or of a composition holding it under
        ``prefix``, e.g. ``"car."``)."""
        out: dict[str, np.ndarray] = {"t": np.asarray(res.t)}
        names = set(res.channel_names) | set(res.signal_names)
        for std, own in self.channel_map.items():
            key = own if own in names else prefix + own
            if key in names:
                out[std] = np.asarray(res[key])
        if self.derived is not None:
            out.update(self.derived(out))
        return out

    def inputs(self, *, batch: int | None = None, **sources: Any) -> dict[str, Any]:
        """Input mapping of the plant: the given sources (``delta_sw``, ``F_drive``,
        ``F_brake``, ...), zeros for every other input of the plant (e.g. the wind); with
        ``batch = n`` the zeros carry a leading batch axis of ``n`` (``batch_inputs=True``)."""
        from vehdyn.core.inputs import ConstantInput

        out: dict[str, Any] = {}
        lay = self.model.inputs
        lead = () if batch is None else (int(batch),)
        for s in lay.signals:
            out[s.name] = sources.get(s.name, ConstantInput(np.zeros(lead + tuple(s.shape))))
        unknown = sorted(set(sources) - set(lay.names))
        if unknown:
            raise ConfigError(
                f"vehicle {self.name}: unknown input(s) {', '.join(unknown)}; inputs: "
                f"{', '.join(lay.names)}"
            )
        return out


def _planar_midsize() -> TestVehicle:
    from vehdyn.analysis.single_track import understeer_gradient
    from vehdyn.io.config import load_preset
    from vehdyn.models import planar_single_track as pst

    p = load_preset(pst.PlanarSingleTrackParams, "planar_single_track", "midsize_car")
    EG = float(understeer_gradient(pst.linear_equivalent(p, 20.0)))

    def x0(v: float, x: float = 0.0, y: float = 0.0) -> dict[str, float]:
        return {"x_E": x, "y_E": y, "yaw": 0.0, "u_x": v, "u_y": 0.0, "r": 0.0}

    names = (
        "delta_sw", "delta", "x", "y", "psi", "v", "v_x", "v_y", "a_x", "a_y", "yaw_rate",
        "beta", "F_z1", "F_z2", "F_drive", "F_brake",
    )  # fmt: skip
    return TestVehicle(
        name="midsize_planar",
        description="mid-size car, planar nonlinear single-track model (preset midsize_car)",
        model=pst.MODEL,
        params=p,
        wheelbase=float(p.a1 + p.a2),
        width=float(p.width),
        front=float(p.a1) + 0.95,  # front overhang 0.95 m (body length 4.65 m)
        rear=float(p.a2) + 1.0,  # rear overhang 1.0 m
        steering_ratio=float(p.i_s),
        mass=float(p.m),
        f_R=float(p.f_R),
        c_d=float(p.c_d),
        understeer_gradient=EG,
        F_drive_max=0.5 * float(p.m) * G_NOTES,  # ~0.5 g traction (rear-wheel drive)
        F_brake_max=float(p.mu * p.m) * G_NOTES,
        dt=0.005,
        initial_state=x0,
        channel_map={n: n for n in names},
        feedthrough=pst.FEEDTHROUGH,
    )


def _preset_3d(
    name: str,
    preset: str,
    description: str,
    *,
    c_arb_front: float | None = None,
    drive: str | None = None,
) -> TestVehicle:
    """A vehicle preset (``vehdyn.models.vehicle``) as a test vehicle; ``c_arb_front`` [N m/rad]
    replaces the front anti-roll bar (``0``: none); ``drive`` the driven axle (``None``: the
    preset's ``xi_drive``)."""
    from vehdyn.manoeuvres.full_vehicle import full_vehicle
    from vehdyn.models.vehicle import load_vehicle

    data = load_vehicle(preset)
    if c_arb_front is not None:
        data = data.replace(front=data.front.replace(c_arb=c_arb_front))
        description += f", front anti-roll bar {c_arb_front:g} N m/rad"
    return full_vehicle(name, data, description=description, drive=drive, brake_front=0.7)


LFDM_ARB_FRONT = 250000.0
"""Front anti-roll bar [N m/rad, per lever angle] of ``lfdm_sedan_3d_arb`` (the preset has none):
with the 1 m levers it adds ``c_arb t^2`` = 637 kN m/rad of roll stiffness at the front axle, as
much as the front springs give (``c t^2 / 2`` with 500 kN/m corner springs)."""

_LFDM = "LFDM sedan, full 3-D vehicle (preset lfdm_sedan; the peer's 4WD as RWD here)"
_MID = "mid-size car, full 3-D vehicle (preset {}), {}-wheel drive"

_BUILTIN: dict[str, Callable[[], TestVehicle]] = {
    "midsize_planar": _planar_midsize,
    "lfdm_sedan_3d": lambda: _preset_3d("lfdm_sedan_3d", "lfdm_sedan", _LFDM, drive="rear"),
    "lfdm_sedan_3d_arb": lambda: _preset_3d(
        "lfdm_sedan_3d_arb", "lfdm_sedan", _LFDM, c_arb_front=LFDM_ARB_FRONT, drive="rear"
    ),
    "midsize_rwd_3d": lambda: _preset_3d(
        "midsize_rwd_3d", "midsize_rwd", _MID.format("midsize_rwd", "rear")
    ),
    "midsize_rwd_3d_no_arb": lambda: _preset_3d(
        "midsize_rwd_3d_no_arb", "midsize_rwd", _MID.format("midsize_rwd", "rear"), c_arb_front=0.0
    ),
    "midsize_fwd_3d": lambda: _preset_3d(
        "midsize_fwd_3d", "midsize_fwd", _MID.format("midsize_fwd", "front")
    ),
}
_CACHE: dict[str, TestVehicle] = {}


def list_vehicles() -> list[str]:
    """Names of the built-in test vehicles."""
    return sorted(_BUILTIN)


def get_vehicle(name: str) -> TestVehicle:
    """Built-in test vehicle by name (built once, then cached)."""
    if name not in _BUILTIN:
        raise ConfigError(
            f"vehicle {name!r} not found; built-in vehicles: {', '.join(list_vehicles())}"
        )
    if name not in _CACHE:
        _CACHE[name] = _BUILTIN[name]()
    return _CACHE[name]
