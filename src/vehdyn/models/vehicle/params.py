"""Parameter sets of the full 3-D vehicle (:mod:`vehdyn.models.vehicle`).

The vehicle data (:class:`VehicleData`, one YAML preset) is split into the chassis, one
:class:`AxleParams` per axle (kinematics, force elements, unsprung body, tire, brake), the
steering and the aerodynamics.  :class:`VehicleParams` adds the road the vehicle drives on (any
:class:`vehdyn.road.base.RoadSurface`).  Corner order everywhere: ``CORNERS = (fl, fr, rl, rr)``.

Axes: ISO 8855, chassis frame at the sprung-mass centre of gravity ``C`` (x forward, y left,
z up); SI units, angles in rad.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn import tire
from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.elements import AirSpring, BumpStop, DigressiveDamper, ProgressiveSpring
from vehdyn.kinematics.axle_table import AxleTable

__all__ = [
    "CORNERS",
    "AeroParams",
    "AxleParams",
    "BrakeParams",
    "ChassisParams",
    "SteeringParams",
    "StrutKinematics",
    "VehicleData",
    "VehicleParams",
]

CORNERS = ("fl", "fr", "rl", "rr")


@parameters
class ChassisParams(ParamsBase):
    """Sprung mass (chassis) of the vehicle: rigid body with the full inertia tensor.

    ``Theta`` is taken about the sprung-mass centre of gravity in chassis axes; products of
    inertia enter with the tensor sign convention (``Theta_xz = -integral x z dm``), i.e. the
    matrix is used as it stands in ``H = Theta omega``.
    """

    m: float = param("kg", "sprung (chassis) mass", gt=0)
    # products of inertia are signed: the plausible range is symmetric (the tensor's positive
    # definiteness is checked in _validate)
    Theta: Any = param(
        "kg m^2", "inertia tensor of the sprung mass about its CG, chassis axes",
        plausible=(-1e6, 1e6),
    )  # fmt: skip
    a1: float = param("m", "CG - front axle, longitudinal", gt=0)
    a2: float = param("m", "CG - rear axle, longitudinal", gt=0)
    y_cg: float = param("m", "lateral CG offset from the vehicle centre line (left +)")
    h_cg: float = param("m", "CG height above ground in the static design position", gt=0)

    def _validate(self) -> None:
        th = np.asarray(self.Theta, dtype=float)
        if th.shape != (3, 3):
            self._fail("Theta", "a 3 x 3 inertia tensor", np.zeros(th.shape))
        if np.max(np.abs(th - th.T)) > 1e-9 * max(float(np.max(np.abs(th))), 1.0):
            self._fail("Theta", "a symmetric tensor", th[0, 1])
        ev = np.linalg.eigvalsh(th)
        if ev[0] <= 0.0:
            self._fail("Theta", f"positive definite (smallest principal moment {ev[0]:.6g})", ev[0])
        # triangle inequality of principal moments (a physical mass distribution)
        if ev[2] > ev[0] + ev[1] + 1e-9 * ev[2]:
            self._fail("Theta", "principal moments satisfying the triangle inequality", ev[2])


@parameters
class StrutKinematics(ParamsBase):
    """Corner kinematics of a straight strut (the ``VerticalStrut`` corner), left side given.

    The wheel centre moves along the strut axis ``(0, k_y, 1)`` (left corner; mirrored on the
    right) with the travel ``s`` (+ = jounce); the wheel carrier keeps its design orientation
    (``toe``, ``camber``) and a steered carrier turns about a vertical kingpin through the wheel
    centre by the road-wheel angle ``delta = steer_gain * u`` (``u`` rack travel, + = left turn
    on both sides; no Ackermann geometry).  ``k_y`` places the roll centre at the height
    ``h_RC = k_y * track/2`` above the ground (a contact point that moves outward on jounce
    turns about a pole on the centre line), ``k_y = 0`` is the vertical strut.  Spring and damper
    lengths shorten by ``i_spring * s`` and ``i_damper * s`` (lever ratios); the anti-roll-bar
    lever turns by ``s / l_arb``.
    """

    half_track: float = param("m", "half track width (wheel-centre y of the left corner)", gt=0)
    k_y: float = param("-", "lateral wheel-centre motion per jounce (outward +, left corner)")
    toe: float = param("rad", "design toe-in angle (left corner; + = toe-in)")
    camber: float = param("rad", "design camber (left corner; + = top of the wheel outward)")
    i_spring: float = param("-", "spring compression per wheel travel (lever ratio)", gt=0)
    i_damper: float = param("-", "damper compression per wheel travel (lever ratio)", gt=0)
    l_arb: float = param("m", "anti-roll-bar lever length (lever angle = s / l_arb)", gt=0)
    steer_gain: float = param("rad/m", "road-wheel angle per rack travel (0: unsteered)")
    s_min: float = param("m", "lowest valid travel (rebound end of the kinematics)", lt=0)
    s_max: float = param("m", "highest valid travel (jounce end of the kinematics)", gt=0)


@parameters
class BrakeParams(ParamsBase):
    """Brake of one wheel: an elastic stick-slip law with a friction limit (module ``corner``).

    While the brake holds, the wheel twists a torsional spring ``c`` (damped by ``d``) against
    the calliper; the torque is limited to the demand ``M_brake`` and, beyond it, the anchor of
    the spring slides with the relaxation time ``tau``.  At standstill it therefore holds the
    wheel without creep (unlike a ``tanh`` regularisation).
    """

    c: float = param("N m/rad", "torsional stiffness of the sticking brake", gt=0)
    d: float = param("N m s/rad", "torsional damping of the sticking brake", ge=0)
    tau: float = param("s", "relaxation time of the anchor while slipping", gt=0)


@parameters
class AxleParams(ParamsBase):
    """One axle: kinematics, force elements, unsprung bodies, tire and brake (left = right)."""

    kin: StrutKinematics | AxleTable = param(
        "",
        "corner kinematics (left corner; right mirrored): a StrutKinematics or an "
        "vehdyn.kinematics.axle_table.AxleTable (in a file: {axle_table: PRESET, travel: "
        "[lo, hi], n_s: N, n_u: N}, the presets of data/kinematics/axle_tables.yaml)",
    )
    spring: ProgressiveSpring | AirSpring = param(
        "",
        "suspension spring per corner: a ProgressiveSpring (F_0 is the preload *beyond* the "
        "static one) or a level-controlled AirSpring (in a file: type: AirSpring)",
    )
    damper: DigressiveDamper = param(
        "", "suspension damper per corner (compression p1,p2; rebound p3,p4)"
    )
    bump_stop: BumpStop = param("", "jounce stop, deflection = spring compression")
    rebound_stop: BumpStop = param("", "rebound stop, deflection = -spring compression")
    c_arb: float = param("N m/rad", "anti-roll-bar torsional stiffness (0: none)", ge=0)
    m_u: float = param("kg", "unsprung mass per corner (carrier + wheel)", gt=0)
    Theta_u: Any = param(
        "kg m^2", "unsprung inertia (diagonal, carrier axes), spin part excluded", ge=0
    )
    Theta_w: float = param("kg m^2", "wheel spin inertia about its axle", gt=0)
    tire: tire.TMeasyParams = param("", "TMeasy tire of this axle (one of a twin pair)")
    tires: int = param(
        "", "tires per wheel: 1, or 2 for twin tires (an inner and an outer tire)", static=True
    )
    twin_spacing: float = param(
        "m",
        "twin tires: lateral distance of the inner and outer tire centre planes (the hub "
        "centre plane lies midway); 0 with one tire per wheel",
        ge=0,
    )
    brake: BrakeParams = param("", "brake stick-slip law")

    def _validate(self) -> None:
        if np.shape(self.Theta_u) != (3,):
            self._fail("Theta_u", "the three principal moments (Ixx, Iyy, Izz)", 0.0)
        if self.tires not in (1, 2):
            raise ParameterError(
                f"AxleParams.tires = {self.tires!r}: expected 1 (single) or 2 (twin tires)"
            )
        if self.tires == 1:
            self._require("twin_spacing", self.twin_spacing == 0.0, "0 with one tire per wheel")
        else:
            self._require(
                "twin_spacing",
                self.twin_spacing >= self.tire.b,
                lambda i: f">= the tire width {float(self.tire.b):.4g} m (twin tires side by side)",
            )


@parameters
class SteeringParams(ParamsBase):
    """Steering: steering wheel -> (ratio) -> rack, with a first-order actuator lag.

    The rack follows ``u_cmd = r_pinion * delta_sw`` with the time constant ``tau`` (stands for
    the compliance of column and power assistance; it also gives the rack velocity the
    rheonomic terms of the steered corners need).  Column torsional stiffness, rack mass and
    friction are left out.
    """

    r_pinion: float = param("m/rad", "rack travel per steering-wheel angle", gt=0)
    tau: float = param("s", "time constant of the rack following the steering wheel", gt=0)


@parameters
class AeroParams(ParamsBase):
    """Aerodynamic forces from the relative wind (drag, lift front/rear, side force, yaw moment).

    ``F = 1/2 rho A v_rel^2 c`` with the coefficients below; side force and yaw moment are linear
    in the aerodynamic side-slip angle ``beta_w`` (``c_y beta_w``, ``c_n beta_w``).  Drag and side
    force act at the CG, the lifts at the axles.
    """

    rho: float = param("kg/m^3", "air density", gt=0)
    A: float = param("m^2", "frontal area", ge=0)
    c_d: float = param("-", "drag coefficient", ge=0)
    c_lf: float = param("-", "lift coefficient, front axle (+ = lift)")
    c_lr: float = param("-", "lift coefficient, rear axle (+ = lift)")
    c_y: float = param("1/rad", "side-force coefficient per aerodynamic slip angle")
    c_n: float = param("1/rad", "yaw-moment coefficient per slip angle (ref. length: wheelbase)")


@parameters
class VehicleData(ParamsBase):
    """Everything that describes the vehicle (a YAML preset, ``data/presets/vehicle``)."""

    chassis: ChassisParams = param("", "sprung mass")
    front: AxleParams = param("", "front axle")
    rear: AxleParams = param("", "rear axle")
    steering: SteeringParams = param("", "steering system")
    aero: AeroParams = param("", "aerodynamics")
    xi_drive: float = param(
        "-",
        "front-axle share of the drive torque (1 FWD, 0 RWD, between: fixed 4WD split); the "
        "vehicle itself takes per-wheel M_drive: read by the powertrain and the manoeuvres "
        "(vehdyn.models.vehicle.drive_torques)",
        ge=0,
        le=1,
    )
    g: float = param("m/s^2", "gravity", gt=0)

    def _validate(self) -> None:
        for name in ("front", "rear"):
            ax = getattr(self, name)
            half = (
                float(ax.kin.half_track)
                if isinstance(ax.kin, StrutKinematics)
                else abs(float(np.asarray(ax.kin.design_r)[1]))
            )
            # the inner tire of a pair stands at half - spacing/2 from the centre line
            need = 0.5 * float(ax.tire.b) + 0.5 * float(ax.twin_spacing) * (ax.tires == 2)
            if half < need:
                what = (
                    f"half the twin-tire spacing + half the tire width = {need:.4g} m (the "
                    "inner tires would cross the centre line)"
                    if ax.tires == 2
                    else f"half the tire width {need:.4g} m"
                )
                field = "kin.half_track" if isinstance(ax.kin, StrutKinematics) else "kin"
                raise ParameterError(
                    f"VehicleData.{name}.{field} = {half:.6g} [m] (half track): expected >= {what}"
                )
        if self.front.tires != 1:
            raise ParameterError(
                f"VehicleData.front.tires = {self.front.tires}: twin tires are supported on the "
                "rear axle only"
            )
        if type(self.front.spring) is not type(self.rear.spring):
            raise ParameterError(
                f"VehicleData.rear.spring: a {type(self.rear.spring).__name__}, the front axle "
                f"has a {type(self.front.spring).__name__}: expected the same kind on both axles"
            )


@parameters
class VehicleParams(ParamsBase):
    """The vehicle block's parameters: the vehicle and the road it drives on."""

    vehicle: VehicleData = param("", "vehicle data")
    road: Any = param("", "road surface (a vehdyn.road RoadSurface parameter set)")
    attach_points: tuple = param(
        "m",
        "attachment points of sub-systems, ((x, y, z), ...) in chassis axes relative to the CG "
        "(static: one entry per label of vehicle_block(attach=...))",
        static=True,
    )

    def _validate(self) -> None:
        pts = self.attach_points
        if not isinstance(pts, tuple) or any(len(tuple(q)) != 3 for q in pts):
            raise ParameterError(
                f"VehicleParams.attach_points = {pts!r} [m]: expected a tuple of (x, y, z) points"
            )


def per_corner(front: Any, rear: Any) -> Any:
    """Stack a front and a rear value (pytrees of the same structure) to the four corners."""
    import jax

    return jax.tree_util.tree_map(
        lambda a, b: jnp.stack([jnp.asarray(a), jnp.asarray(a), jnp.asarray(b), jnp.asarray(b)]),
        front,
        rear,
    )
