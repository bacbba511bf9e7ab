"""Driver models: lateral path following with preview, lane keeping, longitudinal speed control.

The physics is written as pure functions over named signals (``rhs(t, x, u, p)``,
``outputs(t, x, u, p)`` with the layouts below); :mod:`vehdyn.control.driver_blocks` wraps them
as blocks that connect by name to a vehicle (``vehicle.x/y/psi/v_x/beta -> driver``,
``driver.delta_sw -> vehicle.delta_sw``).

Lateral driver (path follower)
------------------------------
The driver sees a :class:`~vehdyn.road.paths.Path` (not the cones).  Its states are

* ``s_path`` -- its own arc-length estimate of where it is on the path; it moves with the
  projected speed ``v cos(chi - psi_P) / (1 - kappa e)`` and is pulled onto the exact projection
  (a few Newton steps from ``s_path``, :meth:`Path.project`) with the rate ``k_s`` -- so the
  projection stays local, inside the step loop, without a table search;
* ``e_int`` -- the integral of the lateral offset of the centre of gravity (optional integral
  action ``k_i``: zero steady-state error on a circle even with an imperfect internal model);
* ``z_delay`` -- the state of a first-order Pade approximation of the driver's dead time
  ``tau_delay``: ``(1 - s tau/2) / (1 + s tau/2)``;
* ``delta_nm`` -- the steering-wheel angle behind the neuromuscular lag ``tau_nm`` (first order),
  with the angle limited to ``delta_sw_max`` and the rate to ``rate_max`` (no wind-up: the lag's
  target is limited, so the state never leaves the limits).

Preview law (multi-point pure pursuit with an internal vehicle model): for each preview time
``T_k`` the target point lies ``l_k = l_0 + T_k v`` ahead along the path; in the frame of the
velocity (heading ``chi = psi + beta``) it has the coordinates ``(x_k, y_k)`` and the arc through
it has the curvature ``kappa_k = 2 y_k / (x_k^2 + y_k^2)`` (exact ``1/R`` on a circle).  The
commanded curvature ``kappa_c = sum w_k kappa_k / sum w_k - k_i e_int`` becomes a steering-wheel
angle with the driver's knowledge of the vehicle, Eq. (4.122): ``delta = (L + EG v^2) kappa_c``,
``delta_sw = i_s delta`` (wheelbase ``L``, understeer gradient ``EG``, steering ratio ``i_s``).
A dead band ``e_dead`` on the target offsets ``y_k`` models a driver who ignores small lateral
errors (the lane-keeping variant on uneven roads, section 6.1.3.2, :func:`lane_keeping_params`).
One preview point is the classic single-point preview driver.

Anticipation (Donges' two-level driver: an anticipatory open-loop part from the path's curvature
ahead and a compensatory closed-loop part from the deviations): the pursuit curvature ``kappa_k``
splits into what the path itself asks for -- the pursuit curvature ``kappa_k^P`` of a car exactly
on the path (at the projection, heading along it), a weighted mean of the path's curvature over
the first metres of the look-ahead -- and the feedback on the deviation, ``kappa_k - kappa_k^P``
(zero on the path).  With ``ff_weight = w`` the commanded curvature is
``kappa_c = w kappa_P(s + v T_ff) + (1 - w) mean(kappa_k^P) + mean(kappa_k - kappa_k^P) - k_i
e_int``: the path curvature ``T_ff`` ahead replaces (``w = 1``) the pursuit's own average, which
lies only a fraction of the look-ahead ahead and so lags a course whose curvature reverses
quickly (the minimum-curvature ISO 3888 lines reverse theirs within a few metres).  ``T_ff =
ff_time + ff_time_v v`` covers the lag from the driver's command to the car's path curvature,
which grows with the speed (the build-up of the side slip, of time constant about ``m v / (c_S1 +
c_S2)`` in the single-track model).  ``w = 0`` is the plain multi-point pursuit.

Longitudinal driver (speed controller)
--------------------------------------
PI control of the speed error to a target profile ``v_T(t)`` (:class:`SpeedProfile`) with
feed-forward from the road load and the profile's slope:
``F_c = m a_T + f_R m g + c_d v^2 + K_p (v_T - v) + K_i int (v_T - v) dt``; the pedal force
``F`` follows ``F_c`` with the lag ``tau_pedal`` (state ``F_x``) and is split into
``F_drive = max(F, 0)`` (limited to ``F_drive_max``) and ``F_brake = max(-F, 0)`` (limited to
``F_brake_max``).  The integrator uses back-calculation anti-wind-up.  After ``t_release`` the
driver releases the pedals (``F_c = 0``: coasting, ISO 3888-2 and ISO 9816 throttle-off).
"""

from __future__ import annotations

import math
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import ParameterError
from vehdyn.core.params import ParamsBase, param, parameters
from vehdyn.core.signals import SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.road.paths import Path, straight

__all__ = [
    "LATERAL_INPUTS",
    "LATERAL_OUTPUTS",
    "LATERAL_STATES",
    "LONGITUDINAL_INPUTS",
    "LONGITUDINAL_OUTPUTS",
    "LONGITUDINAL_STATES",
    "NEVER",
    "LateralDriverParams",
    "LongitudinalDriverParams",
    "SpeedProfile",
    "constant_speed",
    "lane_keeping_params",
    "lateral_initial_state",
    "lateral_outputs",
    "lateral_rhs",
    "longitudinal_initial_state",
    "longitudinal_outputs",
    "longitudinal_rhs",
    "path_deviation",
    "speed_ramp",
]


# --------------------------------------------------------------------------- lateral


@parameters
class LateralDriverParams(ParamsBase):
    """Path-following driver with preview (module docstring)."""

    path: Path = param("", "the path to follow")
    preview_times: Any = param("s", "preview times T_k (one entry: single-point preview)", ge=0)
    preview_weights: Any = param("-", "weights w_k of the preview points", ge=0)
    l_0: float = param("m", "minimum look-ahead distance l_0", gt=0)
    wheelbase: float = param("m", "driver's internal model: wheelbase L", gt=0)
    understeer_gradient: float = param(
        "rad/(m/s^2)", "driver's internal model: understeer gradient EG (road wheel)"
    )
    steering_ratio: float = param("-", "driver's internal model: steering ratio i_s", gt=0)
    k_i: float = param("1/(m^2 s)", "integral gain on the lateral offset", ge=0)
    ff_weight: float = param(
        "-", "weight of the curvature anticipation (0: pure pursuit, 1: path curvature ahead)",
        ge=0, le=1,
    )  # fmt: skip
    ff_time: float = param("s", "preview time T_ff of the curvature anticipation at v = 0", ge=0)
    ff_time_v: float = param(
        "s^2/m",
        "rise of the anticipation time with the speed, T_ff = ff_time + ff_time_v v",
        ge=0,
        plausible=(0.0, 0.1),  # 0.1 s^2/m: T_ff = 3 s at 30 m/s, beyond any driver's preview
    )
    e_dead: float = param("m", "dead band on the preview offsets (0: none)", ge=0)
    tau_delay: float = param("s", "driver dead time (first-order Pade)", gt=0)
    tau_nm: float = param("s", "neuromuscular lag", gt=0)
    delta_sw_max: float = param(
        "rad", "steering-wheel angle limit", gt=0, plausible=(0.0, 4.0 * math.pi)
    )
    rate_max: float = param("rad/s", "steering-wheel rate limit", gt=0)
    k_s: float = param("1/s", "rate pulling s_path onto the exact projection", gt=0)

    def _validate(self) -> None:
        t, w = np.asarray(self.preview_times), np.asarray(self.preview_weights)
        if t.ndim != 1 or t.size < 1 or t.shape != w.shape:
            self._fail("preview_weights", f"one weight per preview time (shape {t.shape})", w.size)
        if not np.sum(w) > 0:
            self._fail("preview_weights", "a positive sum", float(np.sum(w)))


LATERAL_STATES = SignalLayout.of(
    "LateralDriverState",
    ("s_path", "m", "driver's arc-length position on the path"),
    ("e_int", "m s", "integral of the lateral offset"),
    ("z_delay", "rad", "state of the dead-time Pade approximation"),
    ("delta_nm", "rad", "steering-wheel angle after the neuromuscular lag"),
)
LATERAL_INPUTS = SignalLayout.of(
    "LateralDriverInput",
    ("x", "m", "vehicle centre of gravity, earth x"),
    ("y", "m", "vehicle centre of gravity, earth y"),
    ("psi", "rad", "vehicle yaw angle"),
    ("v_x", "m/s", "vehicle longitudinal speed"),
    ("beta", "rad", "vehicle side-slip angle"),
)
LATERAL_OUTPUTS = SignalLayout.of(
    "LateralDriverOutput",
    ("delta_sw", "rad", "steering-wheel angle to the vehicle (the state delta_nm)"),
)
"""The driver's outputs depend on its states only (no feed-through), so closing the loop over a
vehicle with feed-through outputs (``a_y``) never forms an algebraic loop; its path deviation is
computed from the results with :func:`path_deviation`."""


def _lateral_law(u: Any, s_path: Any, e_int: Any, p: LateralDriverParams) -> dict[str, Any]:
    proj = p.path.project(u.x, u.y, s_path)
    v = jnp.maximum(u.v_x, 1.0)
    chi = u.psi + u.beta
    c, sn = jnp.cos(chi), jnp.sin(chi)
    look = p.l_0 + jnp.asarray(p.preview_times) * v
    q = p.path.at(proj.s + look)
    w = jnp.asarray(p.preview_weights)

    def pursuit(x0: Any, y0: Any, c: Any, sn: Any) -> Any:
        dx, dy = q.x - x0, q.y - y0
        xl = dx * c + dy * sn
        yl = -dx * sn + dy * c
        yl = yl - jnp.clip(yl, -p.e_dead, p.e_dead)
        return jnp.sum(w * 2.0 * yl / (xl**2 + yl**2)) / jnp.sum(w)

    kappa_pursuit = pursuit(u.x, u.y, c, sn)
    # the same from the projection, heading along the path: what the path itself asks for
    cp, sp = jnp.cos(proj.psi), jnp.sin(proj.psi)
    kappa_path = pursuit(u.x + proj.e * sp, u.y - proj.e * cp, cp, sp)
    kappa_ff = p.path.at(proj.s + (p.ff_time + p.ff_time_v * v) * v).kappa
    kappa = kappa_pursuit + p.ff_weight * (kappa_ff - kappa_path) - p.k_i * e_int
    delta_sw = p.steering_ratio * (p.wheelbase + p.understeer_gradient * v**2) * kappa
    heading_err = chi - proj.psi
    ds = u.v_x * jnp.cos(heading_err) / jnp.maximum(1.0 - proj.kappa * proj.e, 0.2)
    return {"proj": proj, "kappa": kappa, "target": delta_sw, "ds": ds}


def lateral_rhs(t: Any, x: Any, u: Any, p: LateralDriverParams) -> dict[str, Any]:
    """Derivatives of the lateral driver's states (module docstring)."""
    law = _lateral_law(u, x.s_path, x.e_int, p)
    target = law["target"]
    delayed = 2.0 * x.z_delay - target
    goal = jnp.clip(delayed, -p.delta_sw_max, p.delta_sw_max)
    rate = jnp.clip((goal - x.delta_nm) / p.tau_nm, -p.rate_max, p.rate_max)
    return {
        "s_path": law["ds"] + p.k_s * (law["proj"].s - x.s_path),
        "e_int": law["proj"].e,
        "z_delay": 2.0 / p.tau_delay * (target - x.z_delay),
        "delta_nm": rate,
    }


def lateral_outputs(t: Any, x: Any, u: Any, p: LateralDriverParams) -> dict[str, Any]:
    """Steering command (the neuromuscular state; no feed-through)."""
    return {"delta_sw": x.delta_nm}


def path_deviation(path: Path, x: Any, y: Any, s_guess: Any) -> Any:
    """Lateral offsets [m] (+ = left) of points ``(x, y)`` from ``path``, projected from the
    guesses ``s_guess`` [m] (e.g. the driver's ``s_path`` states): a pure, vectorised function
    for the results."""
    proj = _project(path, jnp.asarray(x), jnp.asarray(y), jnp.asarray(s_guess))
    return np.asarray(proj.e)


@jax.jit
def _project(path: Path, x: Any, y: Any, s: Any) -> Any:
    """Compiled projection (eager evaluation would dispatch every small op separately)."""
    return path.project(x, y, s)


def lateral_initial_state(
    p: LateralDriverParams, *, x: float, y: float, delta_sw: float = 0.0
) -> dict[str, float]:
    """Initial driver state for a vehicle at ``(x, y)``: ``s_path`` at the nearest node (brute
    force over the nodes, outside the step loop), the delay at equilibrium with ``delta_sw``."""
    px, py = np.asarray(p.path.x), np.asarray(p.path.y)
    k = int(np.argmin((px - x) ** 2 + (py - y) ** 2))
    s0 = float(k * np.asarray(p.path.ds))
    proj = _project(p.path, jnp.asarray(x), jnp.asarray(y), jnp.asarray(s0))
    return {"s_path": float(proj.s), "e_int": 0.0, "z_delay": delta_sw, "delta_nm": delta_sw}


def lane_keeping_params(
    *,
    length: float,
    wheelbase: float,
    understeer_gradient: float,
    steering_ratio: float,
    preview_time: float = 1.0,
    e_dead: float = 0.05,
    tau_delay: float = 0.2,
    tau_nm: float = 0.1,
) -> LateralDriverParams:
    """Lane-keeping driver for straight driving on an uneven road (section 6.1.3.2).

    A straight lane centre line of ``length`` [m] along x, one preview point ``preview_time``
    [s] ahead, a dead band ``e_dead`` [m] on the perceived offset (a driver does not correct a
    few centimetres), no integral action; limits of a normal driver (540 deg, 800 deg/s).
    """
    return LateralDriverParams(
        path=straight(length, ds=1.0, x0=-10.0),
        preview_times=np.array([preview_time]),
        preview_weights=np.array([1.0]),
        l_0=2.0,
        wheelbase=wheelbase,
        understeer_gradient=understeer_gradient,
        steering_ratio=steering_ratio,
        k_i=0.0,
        ff_weight=0.0,
        ff_time=0.0,
        ff_time_v=0.0,
        e_dead=e_dead,
        tau_delay=tau_delay,
        tau_nm=tau_nm,
        delta_sw_max=math.radians(540.0),
        rate_max=math.radians(800.0),
        k_s=5.0,
    )


# --------------------------------------------------------------------------- longitudinal

NEVER = 1e5
"""A ``t_release`` after any run [s] (the plausible limit of a time parameter)."""


@parameters
class SpeedProfile(ParamsBase):
    """Target speed ``v_T(t)`` sampled at a uniform time step (held outside the table).

    Uniform sampling: evaluation is an index and a linear interpolation (no table search in the
    step loop).  Build it with :func:`constant_speed`, :func:`speed_ramp` or from samples.
    """

    t0: float = param("s", "time of the first sample")
    dt: float = param("s", "sample step", gt=0)
    v: Any = param("m/s", "target speeds, shape (n,), n >= 2", ge=0)

    def _validate(self) -> None:
        if np.ndim(self.v) != 1 or np.shape(self.v)[0] < 2:
            self._fail("v", "a 1-D array of >= 2 speeds", np.size(self.v))

    def at(self, t: Any) -> tuple[Any, Any]:
        """Target speed [m/s] and its slope [m/s^2] at ``t``."""
        v = jnp.asarray(self.v)
        n = v.shape[0]
        tau = (t - self.t0) / self.dt
        k = jnp.clip(jnp.floor(tau), 0, n - 2).astype(jnp.int32)
        w = jnp.clip(tau - k, 0.0, 1.0)
        slope = (v[k + 1] - v[k]) / self.dt
        inside = (tau >= 0.0) & (tau <= n - 1)
        return v[k] + w * (v[k + 1] - v[k]), jnp.where(inside, slope, 0.0)


def constant_speed(v: float) -> SpeedProfile:
    """Constant target speed ``v`` [m/s]."""
    return SpeedProfile(t0=0.0, dt=1.0, v=np.array([v, v], dtype=float))


def speed_ramp(*, v_start: float, v_end: float, t_start: float, t_end: float) -> SpeedProfile:
    """Target speed held at ``v_start`` until ``t_start``, linear to ``v_end`` at ``t_end``."""
    if not t_end > t_start:
        raise ParameterError(f"speed_ramp: t_end = {t_end:g} [s]: expected > t_start = {t_start:g}")
    return SpeedProfile(t0=t_start, dt=t_end - t_start, v=np.array([v_start, v_end], dtype=float))


@parameters
class LongitudinalDriverParams(ParamsBase):
    """PI speed controller with road-load feed-forward (module docstring)."""

    profile: SpeedProfile = param("", "target speed over time")
    m: float = param("kg", "driver's model: vehicle mass", gt=0)
    f_R: float = param("-", "driver's model: rolling resistance coefficient", ge=0)
    c_d: float = param("N s^2/m^2", "driver's model: air drag constant", ge=0)
    K_p: float = param("N s/m", "proportional gain", ge=0)
    K_i: float = param("N/m", "integral gain", ge=0)
    tau_pedal: float = param("s", "pedal (actuator) lag", gt=0)
    F_drive_max: float = param("N", "largest drive force", gt=0)
    F_brake_max: float = param("N", "largest brake force", gt=0)
    t_release: float = param(
        "s", "time the driver releases the pedals (NEVER = 1e5 s: keeps driving)"
    )


LONGITUDINAL_STATES = SignalLayout.of(
    "LongitudinalDriverState",
    ("v_err_int", "m", "integral of the speed error"),
    ("F_x", "N", "pedal force demand (+ drive, - brake)"),
)
LONGITUDINAL_INPUTS = SignalLayout.of(
    "LongitudinalDriverInput", ("v_x", "m/s", "vehicle longitudinal speed")
)
LONGITUDINAL_OUTPUTS = SignalLayout.of(
    "LongitudinalDriverOutput",
    ("F_drive", "N", "drive force demand at the wheels (>= 0)"),
    ("F_brake", "N", "brake force demand at the wheels (>= 0)"),
    ("v_target", "m/s", "target speed"),
)


def _longitudinal_command(
    t: Any, x: Any, u: Any, p: LongitudinalDriverParams
) -> tuple[Any, Any, Any, Any]:
    v_t, a_t = p.profile.at(t)
    err = v_t - u.v_x
    F_ff = p.m * a_t + p.f_R * p.m * G_NOTES + p.c_d * u.v_x * jnp.abs(u.v_x)
    F_c = F_ff + p.K_p * err + p.K_i * x.v_err_int
    F_sat = jnp.clip(F_c, -p.F_brake_max, p.F_drive_max)
    F_sat = jnp.where(t >= p.t_release, 0.0, F_sat)
    return err, F_c, F_sat, v_t


def longitudinal_rhs(t: Any, x: Any, u: Any, p: LongitudinalDriverParams) -> dict[str, Any]:
    """Derivatives: integrator with back-calculation anti-wind-up, pedal lag."""
    err, F_c, F_sat, _ = _longitudinal_command(t, x, u, p)
    k_aw = 1.0 / jnp.maximum(p.K_p, 1.0)  # back-calculation: unsaturated excess fed back
    released = t >= p.t_release
    return {
        "v_err_int": jnp.where(released, 0.0, err - k_aw * (F_c - F_sat)),
        "F_x": (F_sat - x.F_x) / p.tau_pedal,
    }


def longitudinal_outputs(t: Any, x: Any, u: Any, p: LongitudinalDriverParams) -> dict[str, Any]:
    """Drive / brake force split of the pedal state and the target speed (no feed-through)."""
    v_t, _ = p.profile.at(t)
    return {
        "F_drive": jnp.clip(x.F_x, 0.0, p.F_drive_max),
        "F_brake": jnp.clip(-x.F_x, 0.0, p.F_brake_max),
        "v_target": v_t,
    }


def longitudinal_initial_state(p: LongitudinalDriverParams, *, v: float) -> dict[str, float]:
    """Steady state at speed ``v`` [m/s]: pedal force = road load, integrator empty."""
    F = p.f_R * p.m * G_NOTES + p.c_d * v * abs(v)
    return {"v_err_int": 0.0, "F_x": float(F)}
