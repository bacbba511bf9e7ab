"""Hardpoint sets and loop-closure equations of the common suspensions (notes, 1.2 and 1.4.3).

Every hardpoint set describes one corner (independent suspensions: the **left** one, y > 0,
use :func:`mirror` for the right one) or one whole axle (solid axle) in the design position, in
the vehicle-fixed frame F [m].  Link lengths are taken from the design position, so the design
pose closes by construction.  Each corner has six pose coordinates (:mod:`.solver`) and five
joint constraints plus the driving constraint "wheel-centre height = design height + travel";
the solid axle has four links and two drivers.

==================  ============================================================================
type                joints (constraints)
==================  ============================================================================
double wishbone     lower and upper A-arms: ball joint at fixed distance from both inner pivots
                    (2 + 2), tie rod (1); kingpin through both ball joints (Fig. 1.12)
McPherson           lower A-arm (2), strut: top mount on the carrier-fixed strut axis (2), tie
                    rod (1); kingpin through lower ball joint and top mount (Fig. 1.13)
multi-link          five ball-jointed links (5), the fifth one a tie rod / toe link; virtual
                    kingpin = screw axis of the steering motion (section 1.4.3.2)
arm                 carrier rigid on an arm turning about a body-fixed axis through two pivots
                    (point 3 + line 2): semi-trailing arm, trailing arm (axis along y), swing
                    axle / single wishbone (axis along x) (Fig. 1.3)
twist beam          documented approximation: the arm turns about the axis through its bushing
                    and the beam's shear centre (opposite travel, "roll") or through both
                    bushings (parallel travel); beam elasticity is not modelled
solid axle          rigid axle body guided by four ball-jointed links (e.g. two lower trailing
                    links and an upper A-frame, or three links and a Panhard rod) (Fig. 1.2)
solid axle, Watt    three links and a Watt linkage: centre link on the axle, its angle from the
                    first rod in closed form (:func:`watt_angle`), the second rod (1)
==================  ============================================================================
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax.numpy as jnp
import numpy as np
from jax import Array

from vehdyn.core.frames import rotation_from_vector
from vehdyn.core.params import ParamsBase, check_choice, param, parameters
from vehdyn.kinematics.geometry import screw_axis, unit
from vehdyn.kinematics.solver import Mechanism, carrier_point, carrier_points

__all__ = [
    "ARM",
    "ARM_KINDS",
    "DOUBLE_WISHBONE",
    "MCPHERSON",
    "MULTI_LINK",
    "SOLID_AXLE",
    "SUSPENSION_TYPES",
    "TWIST_BEAM",
    "WATT_AXLE",
    "ArmHardpoints",
    "DoubleWishboneHardpoints",
    "McPhersonHardpoints",
    "MultiLinkHardpoints",
    "SolidAxleHardpoints",
    "TwistBeamHardpoints",
    "WattAxleHardpoints",
    "design_axis",
    "mechanism_for",
    "mirror",
    "watt_angle",
    "watt_points",
]

_EY = jnp.array([0.0, 1.0, 0.0])
_MIRROR = jnp.array([1.0, -1.0, 1.0])


def _pt(doc: str) -> Any:
    return param("m", doc)


def _angle(doc: str) -> Any:
    return param("rad", doc, gt=-0.35, lt=0.35)


def _check_points(hp: Any, *, min_link: float = 1e-3) -> None:
    """Shape checks for all point fields: (3,) or (n, 3)."""
    for f in dataclasses.fields(hp):
        if f.metadata.get("unit") != "m" or f.metadata.get("static"):
            continue
        v = np.asarray(getattr(hp, f.name))
        if v.ndim == 0:
            continue
        if v.shape[-1] != 3 or v.ndim > 2:
            hp._fail(f.name, f"a point [x, y, z] (shape (3,)), got shape {v.shape}", v)


def _check_link(hp: Any, a: str, b: str, *, min_len: float = 1e-3) -> None:
    pa, pb = np.asarray(getattr(hp, a)), np.asarray(getattr(hp, b))
    if np.linalg.norm(pa - pb) < min_len:
        hp._fail(b, f"a point at least {min_len * 1e3:g} mm away from {a}", pb[1])


def _check_left(hp: Any) -> None:
    if np.asarray(hp.wheel_center)[1] == 0.0:
        hp._fail("wheel_center", "a wheel centre off the vehicle centre plane (y != 0)", 0.0)


def design_axis(toe0: Array, camber0: Array, side: Array) -> Array:
    """Design wheel rotation axis e_yR from static toe and camber, inverse of (1.2), (1.4)."""
    c = jnp.cos(camber0)
    return jnp.array([side * jnp.sin(toe0) * c, jnp.cos(toe0) * c, -side * jnp.sin(camber0)])


def mirror(hp: Any) -> Any:
    """Mirror a hardpoint set at the vehicle centre plane (y -> -y), e.g. left -> right corner.

    Angles (static toe, camber) keep their values: they are defined side-symmetrically.
    """
    changes = {}
    for f in dataclasses.fields(hp):
        if f.metadata.get("unit") != "m" or f.metadata.get("static"):
            continue
        v = np.asarray(getattr(hp, f.name), dtype=float)
        if v.ndim >= 1 and v.shape[-1] == 3:
            w = v.copy()
            w[..., 1] *= -1.0
            changes[f.name] = w
    return hp.replace(**changes)


def _dist(a: Array, b: Array, a0: Array, b0: Array) -> Array:
    return jnp.linalg.norm(a - b) - jnp.linalg.norm(a0 - b0)


def _driver(q: Array, travel: Array) -> Array:
    return q[2] - travel[0]


def _arm_point(front: Array, rear: Array, joint: Array, joint0: Array, x0: Array) -> Array:
    """Point fixed to an A-arm that turns about the axis front-rear (its ball joint ``joint``)."""
    u = unit(rear - front)

    def frame(j: Array) -> tuple[Array, Array]:
        w = j - front
        w = unit(w - jnp.dot(w, u) * u)
        return w, jnp.cross(u, w)

    w0, n0 = frame(joint0)
    w1, n1 = frame(joint)
    d = x0 - front
    return front + jnp.dot(d, u) * u + jnp.dot(d, w0) * w1 + jnp.dot(d, n0) * n1


# --------------------------------------------------------------------------- double wishbone


@parameters
class DoubleWishboneHardpoints(ParamsBase):
    """Double-wishbone corner (Fig. 1.12), left side, design position [m]."""

    lower_front: Array = _pt("lower A-arm front inner pivot (body)")
    lower_rear: Array = _pt("lower A-arm rear inner pivot (body)")
    lower_outer: Array = _pt("lower ball joint (carrier), kingpin point A")
    upper_front: Array = _pt("upper A-arm front inner pivot (body)")
    upper_rear: Array = _pt("upper A-arm rear inner pivot (body)")
    upper_outer: Array = _pt("upper ball joint (carrier), kingpin point B")
    tie_inner: Array = _pt("inner tie-rod joint at the rack (body, moves with the rack along y)")
    tie_outer: Array = _pt("outer tie-rod joint (carrier steering arm)")
    wheel_center: Array = _pt("wheel centre")
    spring_body: Array = _pt("spring upper seat (body)")
    spring_arm: Array = _pt("spring lower seat (on the lower A-arm)")
    damper_body: Array = _pt("damper upper mount (body)")
    damper_arm: Array = _pt("damper lower mount (on the lower A-arm)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)

    def _validate(self) -> None:
        _check_points(self)
        _check_left(self)
        for a, b in (
            ("lower_front", "lower_rear"),
            ("lower_front", "lower_outer"),
            ("upper_front", "upper_rear"),
            ("upper_front", "upper_outer"),
            ("lower_outer", "upper_outer"),
            ("tie_inner", "tie_outer"),
            ("spring_body", "spring_arm"),
            ("damper_body", "damper_arm"),
        ):
            _check_link(self, a, b)


def _dw_residual(q: Array, hp: DoubleWishboneHardpoints, travel: Array, rack: Array) -> Array:
    lo, up, tie = carrier_points(q, hp.wheel_center, hp.lower_outer, hp.upper_outer, hp.tie_outer)
    t_in = hp.tie_inner + rack * _EY
    return jnp.stack(
        [
            _dist(lo, hp.lower_front, hp.lower_outer, hp.lower_front),
            _dist(lo, hp.lower_rear, hp.lower_outer, hp.lower_rear),
            _dist(up, hp.upper_front, hp.upper_outer, hp.upper_front),
            _dist(up, hp.upper_rear, hp.upper_outer, hp.upper_rear),
            _dist(tie, t_in, hp.tie_outer, hp.tie_inner),
            _driver(q, travel),
        ]
    )


def _dw_element(body: str, arm: str) -> Any:
    def ends(q: Array, hp: DoubleWishboneHardpoints) -> tuple[Array, Array]:
        lo = carrier_point(q, hp.wheel_center, hp.lower_outer)
        low = _arm_point(hp.lower_front, hp.lower_rear, lo, hp.lower_outer, getattr(hp, arm))
        return getattr(hp, body), low

    return ends


def _dw_kingpin(q: Array, hp: DoubleWishboneHardpoints, v: Array, w: Array) -> Any:
    lo = carrier_point(q, hp.wheel_center, hp.lower_outer)
    up = carrier_point(q, hp.wheel_center, hp.upper_outer)
    return lo, unit(up - lo)


DOUBLE_WISHBONE = Mechanism(
    name="double_wishbone",
    constraint_names=(
        "lower_arm_front",
        "lower_arm_rear",
        "upper_arm_front",
        "upper_arm_rear",
        "tie_rod",
        "wheel_travel",
    ),
    n_travel=1,
    residual=_dw_residual,
    reference=lambda hp: hp.wheel_center,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_dw_element("spring_body", "spring_arm"),
    damper=_dw_element("damper_body", "damper_arm"),
    kingpin=_dw_kingpin,
    steered=True,
)


# --------------------------------------------------------------------------------- McPherson


@parameters
class McPhersonHardpoints(ParamsBase):
    """McPherson corner (Fig. 1.13), left side, design position [m]."""

    lower_front: Array = _pt("lower A-arm front inner pivot (body)")
    lower_rear: Array = _pt("lower A-arm rear inner pivot (body)")
    lower_outer: Array = _pt("lower ball joint (carrier), kingpin point A")
    strut_top: Array = _pt("strut top mount (body), kingpin point B")
    strut_lower: Array = _pt(
        "damper lower mount on the strut tube (carrier); strut axis to strut_top"
    )
    tie_inner: Array = _pt("inner tie-rod joint at the rack (body, moves with the rack along y)")
    tie_outer: Array = _pt("outer tie-rod joint (carrier steering arm)")
    wheel_center: Array = _pt("wheel centre")
    spring_body: Array = _pt("spring upper seat (body)")
    spring_carrier: Array = _pt("spring lower seat (on the strut tube, carrier)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)

    def _validate(self) -> None:
        _check_points(self)
        _check_left(self)
        for a, b in (
            ("lower_front", "lower_rear"),
            ("lower_front", "lower_outer"),
            ("strut_lower", "strut_top"),
            ("lower_outer", "strut_top"),
            ("tie_inner", "tie_outer"),
            ("spring_body", "spring_carrier"),
        ):
            _check_link(self, a, b)


def _strut_normals(hp: McPhersonHardpoints) -> tuple[Array, Array]:
    a0 = unit(hp.strut_top - hp.strut_lower)
    n1 = unit(jnp.cross(a0, jnp.array([1.0, 0.0, 0.0])))
    return n1, jnp.cross(a0, n1)


def _mcp_residual(q: Array, hp: McPhersonHardpoints, travel: Array, rack: Array) -> Array:
    lo, s_lo, tie = carrier_points(q, hp.wheel_center, hp.lower_outer, hp.strut_lower, hp.tie_outer)
    rot = rotation_from_vector(q[3:])
    n1, n2 = _strut_normals(hp)
    gap = hp.strut_top - s_lo
    t_in = hp.tie_inner + rack * _EY
    return jnp.stack(
        [
            _dist(lo, hp.lower_front, hp.lower_outer, hp.lower_front),
            _dist(lo, hp.lower_rear, hp.lower_outer, hp.lower_rear),
            jnp.dot(rot @ n1, gap),
            jnp.dot(rot @ n2, gap),
            _dist(tie, t_in, hp.tie_outer, hp.tie_inner),
            _driver(q, travel),
        ]
    )


def _mcp_damper(q: Array, hp: McPhersonHardpoints) -> tuple[Array, Array]:
    return hp.strut_top, carrier_point(q, hp.wheel_center, hp.strut_lower)


def _mcp_spring(q: Array, hp: McPhersonHardpoints) -> tuple[Array, Array]:
    return hp.spring_body, carrier_point(q, hp.wheel_center, hp.spring_carrier)


def _mcp_kingpin(q: Array, hp: McPhersonHardpoints, v: Array, w: Array) -> Any:
    lo = carrier_point(q, hp.wheel_center, hp.lower_outer)
    return lo, unit(hp.strut_top - lo)


MCPHERSON = Mechanism(
    name="mcpherson",
    constraint_names=(
        "lower_arm_front",
        "lower_arm_rear",
        "strut_axis_1",
        "strut_axis_2",
        "tie_rod",
        "wheel_travel",
    ),
    n_travel=1,
    residual=_mcp_residual,
    reference=lambda hp: hp.wheel_center,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_mcp_spring,
    damper=_mcp_damper,
    kingpin=_mcp_kingpin,
    steered=True,
)


# -------------------------------------------------------------------------------- multi-link

_ML_LINKS = ("upper_front", "upper_rear", "lower_front", "lower_rear", "toe")


@parameters
class MultiLinkHardpoints(ParamsBase):
    """Five-link corner (Fig. 1.13), left side, design position [m].

    Each link ``<name>_inner`` (body) -- ``<name>_outer`` (carrier) is a rigid rod with ball
    joints; the ``toe`` link's inner joint moves with the rack along y (a steering rack at the
    front, fixed at the rear).
    """

    upper_front_inner: Array = _pt("upper front link, body joint")
    upper_front_outer: Array = _pt("upper front link, carrier joint")
    upper_rear_inner: Array = _pt("upper rear link, body joint")
    upper_rear_outer: Array = _pt("upper rear link, carrier joint")
    lower_front_inner: Array = _pt("lower front link, body joint")
    lower_front_outer: Array = _pt("lower front link, carrier joint")
    lower_rear_inner: Array = _pt("lower rear link, body joint")
    lower_rear_outer: Array = _pt("lower rear link, carrier joint")
    toe_inner: Array = _pt("toe link / tie rod, body (rack) joint")
    toe_outer: Array = _pt("toe link / tie rod, carrier joint")
    wheel_center: Array = _pt("wheel centre")
    spring_body: Array = _pt("spring upper seat (body)")
    spring_carrier: Array = _pt("spring lower seat (carrier)")
    damper_body: Array = _pt("damper upper mount (body)")
    damper_carrier: Array = _pt("damper lower mount (carrier)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)

    def _validate(self) -> None:
        _check_points(self)
        _check_left(self)
        for n in _ML_LINKS:
            _check_link(self, f"{n}_inner", f"{n}_outer")
        _check_link(self, "spring_body", "spring_carrier")
        _check_link(self, "damper_body", "damper_carrier")


def _ml_residual(q: Array, hp: MultiLinkHardpoints, travel: Array, rack: Array) -> Array:
    outers0 = [getattr(hp, f"{n}_outer") for n in _ML_LINKS]
    outers = carrier_points(q, hp.wheel_center, *outers0)
    rows = []
    for n, outer0, outer in zip(_ML_LINKS, outers0, outers, strict=True):
        inner0 = getattr(hp, f"{n}_inner")
        inner = inner0 + rack * _EY if n == "toe" else inner0
        rows.append(_dist(outer, inner, outer0, inner0))
    rows.append(_driver(q, travel))
    return jnp.stack(rows)


def _carrier_element(body: str, carrier: str) -> Any:
    def ends(q: Array, hp: Any) -> tuple[Array, Array]:
        return getattr(hp, body), carrier_point(q, hp.wheel_center, getattr(hp, carrier))

    return ends


def _screw_kingpin(q: Array, hp: Any, v: Array, w: Array) -> Any:
    ref = hp.wheel_center + q[:3]
    return screw_axis(v, w, ref)


MULTI_LINK = Mechanism(
    name="multi_link",
    constraint_names=(*(f"{n}_link" for n in _ML_LINKS), "wheel_travel"),
    n_travel=1,
    residual=_ml_residual,
    reference=lambda hp: hp.wheel_center,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_carrier_element("spring_body", "spring_carrier"),
    damper=_carrier_element("damper_body", "damper_carrier"),
    kingpin=_screw_kingpin,
    steered=True,
)


# ------------------------------------------------------------------------------ arm axles

ARM_KINDS = ("semi_trailing_arm", "trailing_arm", "swing_axle", "single_wishbone")


@parameters
class ArmHardpoints(ParamsBase):
    """Wheel carrier rigid on an arm that turns about a body-fixed axis, left side [m].

    ``kind`` names the layout: ``semi_trailing_arm`` (axis inclined in plan view),
    ``trailing_arm`` (axis along y), ``swing_axle`` / ``single_wishbone`` (axis along x, e.g.
    through the differential for a swing axle) -- the kinematics are the same (Fig. 1.3).
    """

    pivot_a: Array = _pt("first arm pivot on the rotation axis (body)")
    pivot_b: Array = _pt("second arm pivot on the rotation axis (body)")
    wheel_center: Array = _pt("wheel centre")
    spring_body: Array = _pt("spring upper seat (body)")
    spring_arm: Array = _pt("spring lower seat (arm)")
    damper_body: Array = _pt("damper upper mount (body)")
    damper_arm: Array = _pt("damper lower mount (arm)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)
    kind: str = param(
        "", "semi_trailing_arm | trailing_arm | swing_axle | single_wishbone", static=True
    )

    def _validate(self) -> None:
        if self.kind not in ARM_KINDS:
            raise_kind(self, ARM_KINDS)
        _check_points(self)
        _check_left(self)
        _check_link(self, "pivot_a", "pivot_b")
        _check_link(self, "spring_body", "spring_arm")
        _check_link(self, "damper_body", "damper_arm")


def raise_kind(hp: Any, allowed: tuple[str, ...]) -> None:
    """One-line error for a static ``kind``/``mode`` string outside ``allowed``."""
    field = "kind" if hasattr(hp, "kind") else "mode"
    check_choice(f"{type(hp).__name__}.{field}", getattr(hp, field), allowed)


def _normals(e: Array) -> tuple[Array, Array]:
    """Two unit vectors normal to the unit vector ``e`` (helper axis: the least aligned one)."""
    helper = jnp.eye(3)[jnp.argmin(jnp.abs(e))]
    n1 = unit(jnp.cross(e, helper))
    return n1, jnp.cross(e, n1)


def _axis_residual(q: Array, c0: Array, pa: Array, pb: Array, travel: Array) -> Array:
    e = unit(pb - pa)
    n1, n2 = _normals(e)
    qa, qb = carrier_points(q, c0, pa, pb)
    da, db = qa - pa, qb - pb
    return jnp.stack([da[0], da[1], da[2], jnp.dot(n1, db), jnp.dot(n2, db), _driver(q, travel)])


def _arm_residual(q: Array, hp: ArmHardpoints, travel: Array, rack: Array) -> Array:
    return _axis_residual(q, hp.wheel_center, hp.pivot_a, hp.pivot_b, travel)


_AXIS_NAMES = ("pivot_a_x", "pivot_a_y", "pivot_a_z", "axis_1", "axis_2", "wheel_travel")


ARM = Mechanism(
    name="arm",
    constraint_names=_AXIS_NAMES,
    n_travel=1,
    residual=_arm_residual,
    reference=lambda hp: hp.wheel_center,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_carrier_element("spring_body", "spring_arm"),
    damper=_carrier_element("damper_body", "damper_arm"),
)
"""One mechanism for all arm kinds (they differ in the hardpoints only; one compilation)."""


# ------------------------------------------------------------------------------- twist beam

TWIST_MODES = ("roll", "parallel")


@parameters
class TwistBeamHardpoints(ParamsBase):
    """Twist-beam axle, left half, as a documented rigid-body approximation [m].

    The trailing arms are rigid and the cross beam twists about its shear centre.  For parallel
    travel (``mode = "parallel"``) both arms turn about the line through the two body bushings;
    for opposite travel (``mode = "roll"``) each arm turns about the line through its bushing and
    the shear centre of the beam in the vehicle centre plane.  Single-wheel travel lies between
    the two; beam bending, bushing compliance and the beam's roll stiffness are not modelled.
    """

    bushing: Array = _pt("body bushing of the left trailing arm")
    shear_center: Array = _pt("shear centre of the cross beam in the vehicle centre plane (y = 0)")
    wheel_center: Array = _pt("wheel centre")
    spring_body: Array = _pt("spring upper seat (body)")
    spring_arm: Array = _pt("spring lower seat (arm)")
    damper_body: Array = _pt("damper upper mount (body)")
    damper_arm: Array = _pt("damper lower mount (arm)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)
    mode: str = param("", "roll (opposite wheel travel) | parallel", static=True)

    def _validate(self) -> None:
        if self.mode not in TWIST_MODES:
            raise_kind(self, TWIST_MODES)
        _check_points(self)
        _check_left(self)
        if abs(float(np.asarray(self.shear_center)[1])) > 1e-9:
            self._fail(
                "shear_center", "y = 0 (vehicle centre plane)", np.asarray(self.shear_center)[1]
            )
        _check_link(self, "bushing", "shear_center")


def _tb_axis(hp: TwistBeamHardpoints) -> tuple[Array, Array]:
    if hp.mode == "parallel":
        other = hp.bushing * jnp.array([1.0, -1.0, 1.0])
        return hp.bushing, other
    return hp.bushing, hp.shear_center


def _tb_residual(q: Array, hp: TwistBeamHardpoints, travel: Array, rack: Array) -> Array:
    pa, pb = _tb_axis(hp)
    return _axis_residual(q, hp.wheel_center, pa, pb, travel)


TWIST_BEAM = Mechanism(
    name="twist_beam",
    constraint_names=_AXIS_NAMES,
    n_travel=1,
    residual=_tb_residual,
    reference=lambda hp: hp.wheel_center,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_carrier_element("spring_body", "spring_arm"),
    damper=_carrier_element("damper_body", "damper_arm"),
)


# -------------------------------------------------------------------------------- solid axle


@parameters
class SolidAxleHardpoints(ParamsBase):
    """Solid axle guided by four ball-jointed links, design position [m] (Fig. 1.2).

    ``link_body[i]`` -- ``link_axle[i]`` are the four links (e.g. two lower trailing links and
    two upper links converging to an A-frame, or three trailing links and a Panhard rod); the
    wheel centre, spring and damper points are given for the left side (the right side is their
    mirror image).  Inputs: the travels of the left and right wheel centres.
    """

    link_body: Array = _pt("body joints of the four links, shape (4, 3)")
    link_axle: Array = _pt("axle joints of the four links, shape (4, 3)")
    wheel_center: Array = _pt("left wheel centre")
    spring_body: Array = _pt("left spring upper seat (body)")
    spring_axle: Array = _pt("left spring lower seat (axle)")
    damper_body: Array = _pt("left damper upper mount (body)")
    damper_axle: Array = _pt("left damper lower mount (axle)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)
    link_names: str = param("", "comma-separated names of the four links", static=True)

    def _validate(self) -> None:
        _check_points(self)
        _check_left(self)
        for name in ("link_body", "link_axle"):
            shape = np.shape(getattr(self, name))
            if shape != (4, 3):
                self._fail(name, f"shape (4, 3) (four links), got {shape}", 0.0)
        if len([n for n in self.link_names.split(",") if n.strip()]) != 4:
            raise_names(self)
        lens = np.linalg.norm(np.asarray(self.link_body) - np.asarray(self.link_axle), axis=1)
        if np.any(lens < 1e-3):
            self._fail("link_axle", "links at least 1 mm long", float(lens.min()))


def raise_names(hp: SolidAxleHardpoints) -> None:
    from vehdyn.core.errors import ParameterError

    raise ParameterError(
        f"SolidAxleHardpoints.link_names = {hp.link_names!r}: expected four comma-separated names"
    )


def _axle_ref(hp: SolidAxleHardpoints | WattAxleHardpoints) -> Array:
    return hp.wheel_center * jnp.array([1.0, 0.0, 1.0])


def _solid_residual(q: Array, hp: SolidAxleHardpoints, travel: Array, rack: Array) -> Array:
    c0 = _axle_ref(hp)
    pts = carrier_points(
        q, c0, *[hp.link_axle[i] for i in range(4)], hp.wheel_center, hp.wheel_center * _MIRROR
    )
    rows = [_dist(pts[i], hp.link_body[i], hp.link_axle[i], hp.link_body[i]) for i in range(4)]
    wl, wr = pts[4], pts[5]
    rows.append(wl[2] - hp.wheel_center[2] - travel[0])
    rows.append(wr[2] - hp.wheel_center[2] - travel[-1])
    return jnp.stack(rows)


def _solid_element(body: str, axle: str) -> Any:
    def ends(q: Array, hp: SolidAxleHardpoints) -> tuple[Array, Array]:
        return getattr(hp, body), carrier_point(q, _axle_ref(hp), getattr(hp, axle))

    return ends


SOLID_AXLE = Mechanism(
    name="solid_axle",
    constraint_names=("link_1", "link_2", "link_3", "link_4", "travel_left", "travel_right"),
    n_travel=2,
    residual=_solid_residual,
    reference=_axle_ref,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_solid_element("spring_body", "spring_axle"),
    damper=_solid_element("damper_body", "damper_axle"),
)


@parameters
class WattAxleHardpoints(ParamsBase):
    """Solid axle guided by three links and a Watt linkage, design position [m] (Fig. 1.2).

    ``link_body[i]`` -- ``link_axle[i]`` are three ball-jointed links (e.g. two lower trailing
    links and a central upper link).  Lateral guidance: the Watt centre link turns on the axle
    about the axis through ``watt_pivot`` along ``watt_axis`` (usually x); its ends
    ``watt_end[i]`` are joined by two rods to the body at ``watt_body[i]``.  Wheel centre,
    spring and damper points of the left side.  ``link_names``: the three links, then the
    Watt linkage.
    """

    link_body: Array = _pt("body joints of the three links, shape (3, 3)")
    link_axle: Array = _pt("axle joints of the three links, shape (3, 3)")
    watt_pivot: Array = _pt("centre-link pivot on the axle")
    watt_axis: Array = param("-", "centre-link pivot direction on the axle (e.g. [1, 0, 0])")
    watt_end: Array = _pt("centre-link ends (rod joints), shape (2, 3)")
    watt_body: Array = _pt("body joints of the two Watt rods, shape (2, 3)")
    wheel_center: Array = _pt("left wheel centre")
    spring_body: Array = _pt("left spring upper seat (body)")
    spring_axle: Array = _pt("left spring lower seat (axle)")
    damper_body: Array = _pt("left damper upper mount (body)")
    damper_axle: Array = _pt("left damper lower mount (axle)")
    toe0: float = _angle("static toe angle, positive toe-in (1.2)")
    camber0: float = _angle("static camber angle, positive top outwards (1.4)")
    r_static: float = param("m", "static loaded tire radius", gt=0)
    link_names: str = param(
        "", "comma-separated names of the three links and the Watt linkage", static=True
    )

    def _validate(self) -> None:
        _check_points(self)
        _check_left(self)
        for name, shape in (
            ("link_body", (3, 3)),
            ("link_axle", (3, 3)),
            ("watt_end", (2, 3)),
            ("watt_body", (2, 3)),
            ("watt_axis", (3,)),
        ):
            got = np.shape(getattr(self, name))
            if got != shape:
                self._fail(name, f"shape {shape}, got {got}", 0.0)
        if np.linalg.norm(np.asarray(self.watt_axis, dtype=float)) < 1e-9:
            self._fail("watt_axis", "a non-zero direction", 0.0)
        if len([n for n in self.link_names.split(",") if n.strip()]) != 4:
            from vehdyn.core.errors import ParameterError

            raise ParameterError(
                f"WattAxleHardpoints.link_names = {self.link_names!r}: expected four "
                "comma-separated names (three links, the Watt linkage)"
            )
        lens = np.linalg.norm(np.asarray(self.link_body) - np.asarray(self.link_axle), axis=1)
        rods = np.linalg.norm(np.asarray(self.watt_body) - np.asarray(self.watt_end), axis=1)
        if np.any(lens < 1e-3):
            self._fail("link_axle", "links at least 1 mm long", float(lens.min()))
        if np.any(rods < 1e-3):
            self._fail("watt_body", "Watt rods at least 1 mm long", float(rods.min()))


def watt_angle(q: Array, hp: WattAxleHardpoints) -> Array:
    """Centre-link angle ψ [rad] of a Watt linkage for the axle pose ``q`` (closes rod 1).

    The first rod's length fixes ψ in closed form: with the centre-link end
    ``E1 = W + R(θ)(d_par + cos ψ d_perp + sin ψ a × d_perp)`` (``d = E1_0 − W_0`` split along and
    normal to the pivot axis a), ``|E1 − B1|² = L1²`` reads ``A cos ψ + B sin ψ = C`` with
    ``A = 2 P·U``, ``B = 2 P·V``, ``C = L1² − |P|² − |U|²`` (``P = W + R d_par − B1``,
    ``U = R d_perp``, ``V = R a × d_perp``), so ``ψ = atan2(B, A) + s acos(C / √(A² + B²))``; the
    branch s = ∓1 is the one with ψ = 0 in the design position.  Smooth away from the rod's
    dead centre (rod 1 along the motion of its centre-link end is a singular design).
    """
    a0 = unit(jnp.asarray(hp.watt_axis, dtype=float))
    w0 = hp.watt_pivot
    c0 = _axle_ref(hp)
    rot = rotation_from_vector(q[3:])
    w = carrier_point(q, c0, w0)
    d = hp.watt_end[0] - w0
    d_par = jnp.dot(d, a0) * a0
    d_perp = d - d_par
    l1 = jnp.linalg.norm(hp.watt_end[0] - hp.watt_body[0])

    def coeffs(rr: Array, ww: Array) -> tuple[Array, Array, Array]:
        p = ww + rr @ d_par - hp.watt_body[0]
        u = rr @ d_perp
        v = rr @ jnp.cross(a0, d_perp)
        return 2 * jnp.dot(p, u), 2 * jnp.dot(p, v), l1**2 - jnp.dot(p, p) - jnp.dot(u, u)

    a_0, b_0, _ = coeffs(jnp.eye(3), w0)
    s = -jnp.sign(jnp.arctan2(b_0, a_0))
    a, b, c = coeffs(rot, w)
    return jnp.arctan2(b, a) + s * jnp.arccos(jnp.clip(c / jnp.hypot(a, b), -1.0, 1.0))


def watt_points(q: Array, hp: WattAxleHardpoints) -> tuple[Array, Array, Array]:
    """Centre-link pivot and both ends [m] of the Watt linkage for the axle pose ``q``."""
    a0 = unit(jnp.asarray(hp.watt_axis, dtype=float))
    psi = watt_angle(q, hp)
    rot = rotation_from_vector(q[3:])
    turn = rotation_from_vector(psi * a0)
    w = carrier_point(q, _axle_ref(hp), hp.watt_pivot)
    e1 = w + rot @ turn @ (hp.watt_end[0] - hp.watt_pivot)
    e2 = w + rot @ turn @ (hp.watt_end[1] - hp.watt_pivot)
    return w, e1, e2


def _watt_residual(q: Array, hp: WattAxleHardpoints, travel: Array, rack: Array) -> Array:
    c0 = _axle_ref(hp)
    pts = carrier_points(
        q, c0, *[hp.link_axle[i] for i in range(3)], hp.wheel_center, hp.wheel_center * _MIRROR
    )
    rows = [_dist(pts[i], hp.link_body[i], hp.link_axle[i], hp.link_body[i]) for i in range(3)]
    _, _, e2 = watt_points(q, hp)
    rows.append(_dist(e2, hp.watt_body[1], hp.watt_end[1], hp.watt_body[1]))
    rows.append(pts[3][2] - hp.wheel_center[2] - travel[0])
    rows.append(pts[4][2] - hp.wheel_center[2] - travel[-1])
    return jnp.stack(rows)


WATT_AXLE = Mechanism(
    name="solid_axle_watt",
    constraint_names=("link_1", "link_2", "link_3", "watt", "travel_left", "travel_right"),
    n_travel=2,
    residual=_watt_residual,
    reference=_axle_ref,
    wheel_centre=lambda hp: hp.wheel_center,
    spring=_solid_element("spring_body", "spring_axle"),
    damper=_solid_element("damper_body", "damper_axle"),
)


SUSPENSION_TYPES: dict[str, type] = {
    "DoubleWishboneHardpoints": DoubleWishboneHardpoints,
    "McPhersonHardpoints": McPhersonHardpoints,
    "MultiLinkHardpoints": MultiLinkHardpoints,
    "ArmHardpoints": ArmHardpoints,
    "TwistBeamHardpoints": TwistBeamHardpoints,
    "SolidAxleHardpoints": SolidAxleHardpoints,
    "WattAxleHardpoints": WattAxleHardpoints,
}
"""Hardpoint classes by name (the ``type`` key of hardpoint files)."""


def mechanism_for(hp: Any) -> Mechanism:
    """The :class:`Mechanism` that belongs to a hardpoint set."""
    if isinstance(hp, DoubleWishboneHardpoints):
        return DOUBLE_WISHBONE
    if isinstance(hp, McPhersonHardpoints):
        return MCPHERSON
    if isinstance(hp, MultiLinkHardpoints):
        return MULTI_LINK
    if isinstance(hp, ArmHardpoints):
        return ARM
    if isinstance(hp, TwistBeamHardpoints):
        return TWIST_BEAM
    if isinstance(hp, SolidAxleHardpoints):
        return SOLID_AXLE
    if isinstance(hp, WattAxleHardpoints):
        return WATT_AXLE
    from vehdyn.core.errors import ParameterError

    raise ParameterError(f"mechanism_for: {type(hp).__name__} is not a hardpoint set")
