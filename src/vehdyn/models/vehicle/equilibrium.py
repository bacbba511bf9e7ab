"""Static equilibrium and initial states: solved by Newton's method, not simulated away.

:func:`static_equilibrium` finds chassis height, roll and pitch, the wheel travels, the tire
tread deflections and the wheel spins (or, at standstill, the brake twists) for which the
accelerations vanish, on any road (level, inclined) and at a given speed straight ahead.  At
speed the longitudinal acceleration (drag, rolling resistance) is left free: the state is the
quasi-static one of the current speed.  At standstill the problem is statically indeterminate
(four tires and four brakes share the holding force); the minimum-norm Gauss-Newton step picks
the solution nearest to the unloaded tread, and the residual of every acceleration is driven to
round-off.
"""

from __future__ import annotations

import functools
import logging
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn import tire
from vehdyn.core.errors import SimulationError
from vehdyn.core.prepare import prepare_params
from vehdyn.models.vehicle.corner import static_tire_loads
from vehdyn.models.vehicle.params import VehicleParams, per_corner

__all__ = ["static_equilibrium"]

_log = logging.getLogger(__name__)


def static_equilibrium(
    model: Any,
    p: VehicleParams,
    *,
    v: float = 0.0,
    x: float = 0.0,
    y: float = 0.0,
    psi: float = 0.0,
    inputs: dict[str, Any] | None = None,
    tol: float = 1e-11,
    max_iter: int = 40,
) -> dict[str, Any]:
    """Equilibrium state (a mapping of the model's structured states) and its residual.

    Parameters
    ----------
    model
        A vehicle model from :func:`vehdyn.models.vehicle.vehicle_model`.
    p
        Its parameters (vehicle and road).
    v
        Speed straight ahead [m/s] (0: standstill, hold with ``M_brake`` in ``inputs``).
    x, y, psi
        Position of the CG on the road [m] and heading [rad].
    inputs
        Structured inputs (``M_brake`` (4,), ``M_drive`` (4,), ...); missing ones are zero.
    """
    states, ilay = model.states, model.inputs
    d = p.vehicle
    inp = {sg.name: jnp.zeros(sg.shape) for sg in ilay.signals}
    for k_, val in (inputs or {}).items():
        if k_ not in inp:
            raise SimulationError(
                f"static_equilibrium: unknown input {k_!r}; known: {', '.join(inp)}"
            )
        inp[k_] = jnp.broadcast_to(jnp.asarray(val, float), inp[k_].shape)
    u = ilay.pack(inp)
    tp = per_corner(d.front.tire, d.rear.tire)
    r_w = np.asarray(tp.r0 - tire.static_deflection(static_tire_loads(d), tp))
    z_road = float(p.road.height(jnp.asarray(x), jnp.asarray(y)))
    spin0 = v / (np.asarray(tp.r0) - (np.asarray(tp.r0) - r_w) / 3.0)
    base = {
        "r_cg": np.array([x, y, z_road + float(d.chassis.h_cg)]),
        "euler": np.array([0.0, 0.0, psi]),
        "v_b": np.array([v, 0.0, 0.0]),
        "w_b": np.zeros(3),
        "susp_travel": np.zeros(4),
        "susp_rate": np.zeros(4),
        "wheel_spin": spin0,
        "tire_defl": np.zeros((4, 2)),
        "brake_twist": np.zeros(4),
        "rack": np.zeros(()),
    }
    twins = "twin_defl" in states.names  # presets engineer: inner twin tires (rear)
    if twins:
        base["twin_defl"] = np.zeros((2, 2))
    moving = v > 0.0
    # unknowns: z, roll, pitch, travels (7); then, moving: tread deflections (8) and spins (4);
    # parked: brake twists (4) and a common longitudinal tread deflection plus one lateral per
    # axle (3) -- the parked vehicle is statically indeterminate, this is the natural choice
    n_y = 19 if moving else 14
    if twins and moving:
        n_y += 4  # the inner twins' tread deflections (parked: they share the outer ones')
    # comfort engineer: the comfort states (.comfort) rest at zero except the bushing travels,
    # which carry the tire's longitudinal force (4 more unknowns, the last ones)
    comfort = "strut" in states.names
    if comfort:
        base.update(bushing_x=np.zeros(4), bushing_v=np.zeros(4), strut=np.zeros((4, 2)))
        n_y += 4

    base_j = {k_: jnp.asarray(val, dtype=jnp.float64) for k_, val in base.items()}
    pp = _prepare(model, p)  # derived parameters once, not in each of the ~400 residuals

    def res_fn(yv: Any) -> Any:
        return _residual(jnp.asarray(yv), base_j, u, pp, model, moving)

    def assemble_state(yv: Any) -> Any:
        return _assemble(jnp.asarray(yv), base_j, model, moving)

    def jac_fn(yv: np.ndarray, r0: np.ndarray) -> np.ndarray:
        # forward differences on the compiled residual (one compilation instead of jacfwd
        # through the whole model); Newton then converges to round-off all the same
        J = np.empty((r0.size, yv.size))
        for j in range(yv.size):
            h = 1e-7 * max(1.0, abs(yv[j]))
            e = yv.copy()
            e[j] += h
            J[:, j] = (np.asarray(res_fn(e)) - r0) / h
        return J

    # start on the local road plane: chassis parallel to it, CG h_cg above it along the normal
    gx, gy = (float(np.asarray(a)) for a in p.road.gradient(jnp.asarray(x), jnp.asarray(y)))
    cp, sp_ = np.cos(psi), np.sin(psi)
    slope_fwd, slope_left = gx * cp + gy * sp_, -gx * sp_ + gy * cp
    yv = np.zeros(n_y)
    yv[2] = -np.arctan(slope_fwd)  # ISO pitch: nose down positive
    yv[1] = np.arctan(slope_left * np.cos(yv[2]))  # roll: right side down positive
    # CG on the vertical through (x, y): h_cg / cos(slope) above the road
    yv[0] = float(d.chassis.h_cg) * (np.sqrt(1.0 + gx * gx + gy * gy) - 1.0)
    r = np.asarray(res_fn(yv))
    for _ in range(max_iter):
        step = np.linalg.lstsq(jac_fn(yv, r), -r, rcond=None)[0]
        yv = yv + step
        r = np.asarray(res_fn(yv))
        _log.debug(
            "static_equilibrium: |r| = %.3g, |step| = %.3g", np.max(np.abs(r)), np.max(np.abs(step))
        )
        if np.max(np.abs(r)) < tol and np.max(np.abs(step)) < 1e-10:
            break
    err = float(np.max(np.abs(r)))
    if not np.isfinite(err) or err > 1e3 * tol:
        raise SimulationError(
            f"static_equilibrium: Newton did not converge (max residual {err:.3g}); "
            "check the vehicle data, the road and the holding brake torque"
        )
    xv = assemble_state(jnp.asarray(yv))
    return {"x0": xv, "state": states.unpack(xv), "residual": err, "inputs": u}


def _assemble(yv: Any, base: dict[str, Any], model: Any, moving: bool) -> Any:
    st = dict(base)
    st["r_cg"] = st["r_cg"].at[2].add(yv[0])
    st["euler"] = st["euler"].at[0].set(yv[1]).at[1].set(yv[2])
    st["susp_travel"] = yv[3:7]
    if moving:
        st["tire_defl"] = yv[7:15].reshape(4, 2)
        st["wheel_spin"] = st["wheel_spin"] + yv[15:19]
        if "twin_defl" in st:
            st["twin_defl"] = yv[19:23].reshape(2, 2)
    else:
        st["brake_twist"] = yv[7:11]
        ye = jnp.stack([yv[12], yv[12], yv[13], yv[13]])
        st["tire_defl"] = jnp.stack([jnp.full(4, yv[11]), ye], axis=-1)
        if "twin_defl" in st:
            st["twin_defl"] = st["tire_defl"][2:]
    if "bushing_x" in st:  # comfort engineer: the last four unknowns
        st["bushing_x"] = yv[-4:]
    return model.states.pack(st)


_prepare = jax.jit(prepare_params, static_argnums=0)


@functools.partial(jax.jit, static_argnames=("model", "moving"))
def _residual(yv: Any, base: dict[str, Any], u: Any, p: Any, model: Any, moving: bool) -> Any:
    """Accelerations that vanish in the equilibrium (compiled once per model and road type)."""
    xv = _assemble(yv, base, model, moving)
    dx = model.states.unpack(model.rhs(0.0, xv, u, p))
    parts = [dx.v_b[2:3], dx.w_b[0:2], dx.susp_rate]
    if moving:
        parts += [dx.tire_defl.reshape(-1), dx.wheel_spin]
        if "twin_defl" in model.states.names:
            parts.append(dx.twin_defl.reshape(-1))
    else:
        parts += [dx.wheel_spin, dx.v_b[0:2], dx.w_b[2:3]]
    if "bushing_v" in model.states.names:  # comfort engineer
        parts.append(dx.bushing_v)
    return jnp.concatenate(parts)
