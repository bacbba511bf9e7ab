"""Linear single-track model of Sect. 4.3 (the notes' "simple handling model").

Two states, the side-slip angle ``β`` at the centre of gravity and the yaw rate ``ω``; one
input, the front steering angle ``δ``; constant speed ``v`` (a parameter, ``v < 0`` is driving
backwards).  Linear tires ``F_y = c_S s_y`` (4.71), (4.75) with the lateral slips

* ``s_yA1 = -β - a1/|v| ω + v/|v| δ`` (4.85),
* ``s_yA2 = -β + a2/|v| ω`` (4.86),

and the equations of motion (4.92), (4.93),

* ``m (v ω + |v| dβ/dt) = F_y1 + F_y2``,
* ``Θ dω/dt = a1 F_y1 - a2 F_y2``,

i.e. the state equation (4.94)-(4.96).  The sign handling with ``v/|v|`` follows (4.84): ``β`` is
the smaller angle between velocity and longitudinal axis, also when driving backwards.

The model is singular at ``v = 0`` (parameter check).  Its matrices, eigenvalues and steady state
are in :mod:`vehdyn.analysis.single_track`.  For a nonlinear reference with tire lag see
:mod:`vehdyn.models.single_track_lag`.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from vehdyn.core.model import Model
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import SignalLayout

__all__ = ["INPUTS", "MODEL", "OUTPUTS", "STATES", "LinearSingleTrackParams", "lateral_slips"]


@parameters
class LinearSingleTrackParams(ParamsBase):
    """Parameters of the linear single-track model (Fig. 4.13)."""

    m: float = param("kg", "vehicle mass", gt=0)
    Theta: float = param("kg m^2", "yaw moment of inertia about the centre of gravity", gt=0)
    a1: float = param("m", "centre of gravity - front axle", gt=0)
    a2: float = param("m", "centre of gravity - rear axle", gt=0)
    c_S1: float = param("N/rad", "cornering stiffness of the front axle", gt=0)
    c_S2: float = param("N/rad", "cornering stiffness of the rear axle", gt=0)
    v: float = param("m/s", "constant speed at the centre of gravity (< 0: backwards)")

    def _validate(self) -> None:
        if np.any(np.asarray(self.v) == 0.0):
            self._fail("v", "!= 0 (the model is singular at standstill, Eqs. (4.85), (4.94))")


STATES = SignalLayout.of(
    "LinearSingleTrackState",
    ("beta", "rad", "side-slip angle at the centre of gravity"),
    ("omega", "rad/s", "yaw rate"),
)
INPUTS = SignalLayout.of("LinearSingleTrackInput", ("delta", "rad", "front steering angle"))
OUTPUTS = SignalLayout.of(
    "LinearSingleTrackOutput",
    ("a_y", "m/s^2", "lateral acceleration, v ω + |v| dβ/dt (4.89)"),
    ("s_yA1", "-", "lateral slip of the front axle (4.85)"),
    ("s_yA2", "-", "lateral slip of the rear axle (4.86)"),
    ("F_y1", "N", "front axle side force"),
    ("F_y2", "N", "rear axle side force"),
)


def lateral_slips(beta: Any, omega: Any, delta: Any, p: LinearSingleTrackParams) -> tuple[Any, Any]:
    """Linearised lateral slips ``(s_yA1, s_yA2)`` [-], Eqs. (4.85), (4.86)."""
    av = jnp.abs(p.v)
    sgn = p.v / av
    s1 = -beta - p.a1 / av * omega + sgn * delta
    s2 = -beta + p.a2 / av * omega
    return s1, s2


def _forces(x: Any, u: Any, p: LinearSingleTrackParams) -> tuple[Any, Any, Any, Any]:
    s = STATES.unpack(x)
    s1, s2 = lateral_slips(s.beta, s.omega, INPUTS.unpack(u).delta, p)
    return s1, s2, p.c_S1 * s1, p.c_S2 * s2


def rhs(t: Any, x: Any, u: Any, p: LinearSingleTrackParams) -> Any:
    """State derivative, Eqs. (4.92)-(4.95)."""
    s = STATES.unpack(x)
    _, _, F1, F2 = _forces(x, u, p)
    av = jnp.abs(p.v)
    return STATES.pack(
        beta=(F1 + F2) / (p.m * av) - p.v / av * s.omega,
        omega=(p.a1 * F1 - p.a2 * F2) / p.Theta,
    )


def outputs(t: Any, x: Any, u: Any, p: LinearSingleTrackParams) -> dict[str, Any]:
    s1, s2, F1, F2 = _forces(x, u, p)
    return {"a_y": (F1 + F2) / p.m, "s_yA1": s1, "s_yA2": s2, "F_y1": F1, "F_y2": F2}


MODEL = Model(
    name="single_track_linear",
    states=STATES,
    inputs=INPUTS,
    output_layout=OUTPUTS,
    params_type=LinearSingleTrackParams,
    rhs=rhs,
    output_fn=outputs,
    description="linear single-track model of the notes, Sect. 4.3 (states β, ω)",
)
