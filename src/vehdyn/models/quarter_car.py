"""Quarter-car models of the notes, chapter 5.

* :data:`BODY_MODEL` -- body-only oscillator, Eq. (5.1):
  ``M z_B'' + d_S z_B' + c_S z_B = d_S z_R' + c_S z_R``;
* :data:`WHEEL_MODEL` -- wheel-only oscillator, Eq. (5.2):
  ``m z_W'' + d_S z_W' + (c_S + c_T) z_W = c_T z_R``;
* :data:`MODEL` -- nonlinear quarter car, Eqs. (5.27)-(5.32): body mass ``M`` and wheel mass
  ``m`` (coordinates ``z_B``, ``z_W`` from the static equilibrium), tire spring ``c_T`` that
  lifts off (``F_z >= 0``, Eq. (5.28)), progressive spring (5.32) and digressive damper (5.31)
  between wheel and body.

Every model takes the road as two inputs, the height ``z_R`` [m] and its time derivative
``zd_R`` [m/s] (Eq. (5.4)); :class:`TrackInput` supplies both from a :class:`~vehdyn.road.base.Track`
driven at constant speed ``v_F`` (Eq. (5.33)).

Sign convention (``docs/elements.md``): spring travel ``x = z_W - z_B`` (5.29) and rate
``v = z_W' - z_B'`` (5.30) are positive in compression; the suspension force ``F`` pushes body
(up) and wheel (down) apart.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp

from vehdyn.core.inputs import InputSource
from vehdyn.core.model import Model
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.elements.dampers import digressive_force
from vehdyn.elements.springs import progressive_force

__all__ = [
    "BODY_MODEL",
    "MODEL",
    "MODELS",
    "WHEEL_MODEL",
    "BodyOscillatorParams",
    "QuarterCarParams",
    "TrackInput",
    "WheelOscillatorParams",
    "bus",
]

ROAD = SignalLayout.of(
    "RoadInput",
    ("z_R", "m", "road height under the wheel"),
    ("zd_R", "m/s", "time derivative of the road height, Eq. (5.4)"),
)


@dataclasses.dataclass(frozen=True)
class TrackInput(InputSource):
    """Road input ``(z_R, zd_R)`` of a track driven at constant speed ``v_F`` from ``s_0``.

    ``z_R(t) = z(s_0 + v_F t)``, ``zd_R = dz/ds v_F`` (Eqs. (5.4), (5.33)).  A pytree: the track
    and the speed may be traced (batched, differentiated).
    """

    track: Any
    v_F: Any
    s_0: Any = 0.0

    def __call__(self, t: Any) -> Any:
        s = self.s_0 + self.v_F * t
        if hasattr(self.track, "z_and_slope"):  # one lookup for both (ObstacleTrack)
            z, dz = self.track.z_and_slope(s)
        else:
            z, dz = self.track.z(s), self.track.dz_ds(s)
        return jnp.stack([z, dz * self.v_F])


jax.tree_util.register_dataclass(TrackInput, data_fields=["track", "v_F", "s_0"], meta_fields=[])


# ---------------------------------------------------------------------------------------------
# simple oscillators (5.1), (5.2)


@parameters
class BodyOscillatorParams:
    """Body-only oscillator of Eq. (5.1) (wheel mass neglected, ``m << M``)."""

    M: float = param("kg", "body mass", gt=0)
    c_S: float = param("N/m", "suspension spring rate", gt=0)
    d_S: float = param("N s/m", "suspension damping", ge=0)


@parameters
class WheelOscillatorParams:
    """Wheel-only oscillator of Eq. (5.2) (body at rest)."""

    m: float = param("kg", "wheel mass", gt=0)
    c_S: float = param("N/m", "suspension spring rate", gt=0)
    d_S: float = param("N s/m", "suspension damping", ge=0)
    c_T: float = param("N/m", "vertical tire stiffness", gt=0)


BODY_STATES = SignalLayout.of(
    "BodyState",
    ("z_B", "m", "body displacement from equilibrium"),
    ("v_B", "m/s", "body velocity"),
)
BODY_OUT = SignalLayout.of("BodyOutput", ("a_B", "m/s^2", "body acceleration"))
WHEEL_STATES = SignalLayout.of(
    "WheelState",
    ("z_W", "m", "wheel displacement from equilibrium"),
    ("v_W", "m/s", "wheel velocity"),
)
WHEEL_OUT = SignalLayout.of("WheelOutput", ("F_zD", "N", "dynamic wheel load c_T (z_R - z_W)"))


def _body_acc(x: Any, u: Any, p: BodyOscillatorParams) -> Any:
    s, r = BODY_STATES.unpack(x), ROAD.unpack(u)
    return (p.d_S * (r.zd_R - s.v_B) + p.c_S * (r.z_R - s.z_B)) / p.M


def body_rhs(t: Any, x: Any, u: Any, p: BodyOscillatorParams) -> Any:
    """Eq. (5.1)."""
    s = BODY_STATES.unpack(x)
    return BODY_STATES.pack(z_B=s.v_B, v_B=_body_acc(x, u, p))


def body_outputs(t: Any, x: Any, u: Any, p: BodyOscillatorParams) -> dict[str, Any]:
    return {"a_B": _body_acc(x, u, p)}


def wheel_rhs(t: Any, x: Any, u: Any, p: WheelOscillatorParams) -> Any:
    """Eq. (5.2)."""
    s, r = WHEEL_STATES.unpack(x), ROAD.unpack(u)
    acc = (-p.d_S * s.v_W - (p.c_S + p.c_T) * s.z_W + p.c_T * r.z_R) / p.m
    return WHEEL_STATES.pack(z_W=s.v_W, v_W=acc)


def wheel_outputs(t: Any, x: Any, u: Any, p: WheelOscillatorParams) -> dict[str, Any]:
    s, r = WHEEL_STATES.unpack(x), ROAD.unpack(u)
    return {"F_zD": p.c_T * (r.z_R - s.z_W)}


BODY_MODEL = Model(
    "body_oscillator",
    BODY_STATES,
    ROAD,
    BODY_OUT,
    BodyOscillatorParams,
    body_rhs,
    body_outputs,
    description="body-only vertical oscillator, Eq. (5.1)",
)
WHEEL_MODEL = Model(
    "wheel_oscillator",
    WHEEL_STATES,
    ROAD,
    WHEEL_OUT,
    WheelOscillatorParams,
    wheel_rhs,
    wheel_outputs,
    description="wheel-only vertical oscillator, Eq. (5.2)",
)


# ---------------------------------------------------------------------------------------------
# nonlinear quarter car (5.27)-(5.32)


@parameters
class QuarterCarParams(ParamsBase):
    """Nonlinear quarter car of Eqs. (5.27)-(5.32) (vehicle data as in table 5.2).

    ``p1 .. p4`` define the digressive damper (5.31) (compression ``p1, p2``, rebound
    ``p3, p4``), ``p5`` the progression of the spring (5.32) through the operating point
    ``(x_R, F_R)``; the spring preload is ``M g``.
    """

    M: float = param("kg", "body mass", gt=0)
    m: float = param("kg", "wheel (axle) mass", gt=0)
    c_T: float = param("N/m", "vertical tire stiffness", gt=0)
    F_R: float = param("N", "spring force above preload at the operating point", gt=0)
    x_R: float = param("m", "spring travel of the operating point", gt=0)
    p1: float = param("N s/m", "damper: compression damping", ge=0)
    p2: float = param("s/m", "damper: compression digression", ge=0)
    p3: float = param("N s/m", "damper: rebound damping", ge=0)
    p4: float = param("s/m", "damper: rebound digression", ge=0)
    p5: float = param("-", "spring progression (0: linear)", ge=0, lt=1)
    g: float = param("m/s^2", "gravity (9.81 in the notes)", gt=0)

    def spring_force(self, x: Any) -> Any:
        """Spring force ``F_F(x)`` of Eq. (5.32) including the preload ``M g`` [N]."""
        return self.M * self.g + progressive_force(x, self.F_R, self.x_R, self.p5)

    def damper_force(self, v: Any) -> Any:
        """Damper force ``F_D(v)`` of Eq. (5.31) [N]."""
        return digressive_force(v, self.p1, self.p2, self.p3, self.p4)

    @property
    def static_wheel_load(self) -> Any:
        """``F_z^S = (M + m) g`` [N]."""
        return (self.M + self.m) * self.g


STATES = SignalLayout.of(
    "QuarterCarState",
    ("z_B", "m", "body displacement from equilibrium"),
    ("v_B", "m/s", "body velocity"),
    ("z_W", "m", "wheel displacement from equilibrium"),
    ("v_W", "m/s", "wheel velocity"),
)
OUTPUTS = SignalLayout.of(
    "QuarterCarOutput",
    ("a_B", "m/s^2", "body acceleration"),
    ("x_S", "m", "spring travel z_W - z_B (compression > 0), Eq. (5.29)"),
    ("v_S", "m/s", "spring velocity, Eq. (5.30)"),
    ("F_S", "N", "spring force incl. preload, Eq. (5.32)"),
    ("F_D", "N", "damper force, Eq. (5.31)"),
    ("F_z", "N", "wheel load (>= 0), Eq. (5.28)"),
    ("F_zD", "N", "dynamic wheel load F_z - (M + m) g"),
)


def _forces(x: Any, u: Any, p: QuarterCarParams) -> dict[str, Any]:
    """Suspension and tire forces; ``*_dyn`` are the parts beyond the static loads.

    The equations are evaluated in the dynamic parts (spring force minus preload ``M g``, wheel
    load minus ``(M + m) g``) so that the static equilibrium ``x = 0`` is exact in floating point
    (no drift on a flat road).
    """
    s, r = STATES.unpack(x), ROAD.unpack(u)
    travel = s.z_W - s.z_B
    rate = s.v_W - s.v_B
    F_S_dyn = progressive_force(travel, p.F_R, p.x_R, p.p5)
    F_D = p.damper_force(rate)
    F_zS = p.static_wheel_load
    F_z = jnp.maximum(F_zS + p.c_T * (r.z_R - s.z_W), 0.0)  # lift-off: F_z >= 0, Eq. (5.28)
    return {
        "x_S": travel,
        "v_S": rate,
        "F_S": p.M * p.g + F_S_dyn,
        "F_D": F_D,
        "F_z": F_z,
        "F_dyn": F_S_dyn + F_D,
        "F_zD": F_z - F_zS,
    }


def rhs(t: Any, x: Any, u: Any, p: QuarterCarParams) -> Any:
    """Eq. (5.27): ``M z_B'' = F - M g``, ``m z_W'' = F_z - F - m g``.

    With ``F = M g + F_dyn`` and ``F_z = (M + m) g + F_zD``: ``M z_B'' = F_dyn``,
    ``m z_W'' = F_zD - F_dyn``.
    """
    s = STATES.unpack(x)
    f = _forces(x, u, p)
    return STATES.pack(
        z_B=s.v_B,
        v_B=f["F_dyn"] / p.M,
        z_W=s.v_W,
        v_W=(f["F_zD"] - f["F_dyn"]) / p.m,
    )


def outputs(t: Any, x: Any, u: Any, p: QuarterCarParams) -> dict[str, Any]:
    f = _forces(x, u, p)
    f["a_B"] = f.pop("F_dyn") / p.M
    return f


MODEL = Model(
    "quarter_car",
    STATES,
    ROAD,
    OUTPUTS,
    QuarterCarParams,
    rhs,
    outputs,
    description="nonlinear quarter car, Eqs. (5.27)-(5.32): progressive spring, digressive "
    "damper, tire lift-off",
)
MODELS = [BODY_MODEL, WHEEL_MODEL]

BUS_DATA = {
    "loaded": {"M": 11_000.0, "m": 800.0, "F_R": 40_000.0, "x_R": 0.100, "c_T": 3_200_000.0},
    "unloaded": {"M": 6_000.0, "m": 800.0, "F_R": 22_500.0, "x_R": 0.100, "c_T": 3_200_000.0},
}
"""Table 5.2: rear axle of a bus, fully loaded and unloaded."""


def bus(load: str, *, d: float = 30_000.0) -> QuarterCarParams:
    """Bus rear axle of table 5.2 (``load`` = ``"loaded"`` or ``"unloaded"``) with a linear
    damper ``d`` [N s/m] and a linear spring (``p5 = 0``); ``g = 9.81``."""
    from vehdyn.core.errors import ParameterError

    if load not in BUS_DATA:
        raise ParameterError(f"bus.load = {load!r}: expected 'loaded' or 'unloaded'")
    return QuarterCarParams(**BUS_DATA[load], p1=d, p2=0.0, p3=d, p4=0.0, p5=0.0, g=G_NOTES)
