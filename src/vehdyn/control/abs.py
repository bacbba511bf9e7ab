"""Anti-lock braking (notes, section 3.3.5) and braking with the planar pitch model.

The reusable ABS law (pure JAX, vectorised over any number of wheels)
---------------------------------------------------------------------
* Rolling condition, Eq. (3.35): ``r_D dOmega/dt = xdd`` (:func:`rolling_wheel_acceleration`);
  with ``|xdd| <= mu g`` (Eq. (3.17)) the wheel deceleration of a wheel that does not lock is
  bounded by Eq. (3.36), ``|dOmega/dt| <= |xdd| / r_D`` (:func:`wheel_deceleration_limit`).
* Deceleration estimate (choice): the notes say that ``mu`` is unknown, so ``|xdd|`` is
  observed.  The ECU knows the brake torque it sets and measures the wheel acceleration; the spin
  equation of each wheel then gives its road force, their sum over the vehicle mass the vehicle
  deceleration (:func:`torque_balance_deceleration`, filtered with ``tau_a`` into ``a_est``).  A
  peak hold ``a_mu`` of it (:func:`friction_estimate_rate`) estimates ``mu g``: it rises with any
  larger deceleration and falls only while a wheel is released (the road force is then at its
  limit), so gentle braking does not lower it.
* Reference speed (:func:`reference_speed_rate`): follows the fastest wheel, but falls at most
  with ``a_est`` (plus an optional margin, :func:`reference_deceleration_bound`), so on ice it
  falls at about 1 m/s^2 even when all wheels run into slip together -- the case the notes name
  ("all wheels lock simultaneously ... on icy roads").  Slips against it: :func:`reference_slip`.
* Three-way valve (:func:`valve_mode`): primary trigger ``-a``, Eq. (3.36) with the observed
  deceleration instead of ``mu g``: a wheel decelerating faster than the reference by ``a_dec``
  is held, and released once its slip also exceeds the hold threshold; secondary trigger the
  slip, with thresholds scaled to the friction estimate (:func:`slip_thresholds`, the peak slip
  of the tire falls with ``mu``): beyond ``s_dec`` released until the wheel re-accelerates by
  ``+a`` (``a_acc``), beyond ``s_hold`` held; a wheel re-accelerating faster than ``+a`` is held;
  otherwise increase.  Below the limit speed ``v_min`` no control occurs (the reference speed is
  too imprecise there) and the pressure follows the driver.
* Brake torque (pressure) (:func:`brake_torque_rate`): the first build-up rises with
  ``rate_inc``; after the first release (cycle flag, :func:`cycle_rate`) the build-up runs in
  pulses, modelled by their mean rate ``rate_pulse a_mu / a_max``; the decrease ``rate_dec`` is
  slower than the increase ``rate_inc``, as the notes require "to prevent vibrations"; never
  above the driver's demand and never below zero.

The wheel angular accelerations are those of the model (an ideal differentiation of the measured
wheel speeds), the ECU knows the vehicle mass, wheel inertias and radius exactly, and sensor
noise, brake-factor errors and valve dead times are left out; with those, the reference slope
would need a margin (``a_margin``) and the estimates more filtering.  ``valve_mode`` returns
``-1 / 0 / +1`` (decrease / hold / increase) so that it can be logged.

Braking with the pitch model
----------------------------
:data:`ECU` is the control unit as a block (:mod:`vehdyn.core.block`): states the axle brake
torques ``M_Bc`` (front, rear), the reference speed ``v_ref``, the estimates ``a_est`` and
``a_mu`` and the cycle flags ``c``; inputs the driver's total demand ``M_demand``, the wheel-speed
sensors ``v_w`` and wheel accelerations ``a_w``.  :data:`MODEL` (``pitch_plane_abs``) composes it
with the pitch model :mod:`vehdyn.models.pitch_plane` by signal name; its input ``M_B`` is the
driver's total brake torque demand, split with the fixed distribution ``nu`` (front share), and
the drive torques ``vehicle.M_A1``, ``vehicle.M_A2`` stay inputs.  With ``AbsParams.enabled = False`` the same brake
hydraulics act without control (wheels may lock).  :func:`braking_test` runs a straight stop
and returns the figures of merit.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

import vehdyn
from vehdyn import tire
from vehdyn.analysis.pitch import rolling_state
from vehdyn.core.block import Block, compose
from vehdyn.core.events import StopWhen
from vehdyn.core.params import ParamsBase, at, param, parameters
from vehdyn.core.signals import Signal, SignalLayout
from vehdyn.core.units import G_NOTES
from vehdyn.models import pitch_plane as pp

__all__ = [
    "ECU",
    "MODEL",
    "AbsBrakingParams",
    "AbsEcuParams",
    "AbsParams",
    "brake_torque_rate",
    "braking_params",
    "braking_test",
    "cycle_rate",
    "deceleration_estimate_rate",
    "ecu_params",
    "friction_estimate_rate",
    "initial_state",
    "reference_deceleration_bound",
    "reference_slip",
    "reference_speed_rate",
    "rolling_wheel_acceleration",
    "slip_thresholds",
    "torque_balance_deceleration",
    "valve_mode",
    "wheel_deceleration_limit",
]


@parameters
class AbsParams(ParamsBase):
    """Parameters of the ABS law and of the brake hydraulics (section 3.3.5)."""

    enabled: bool = param(
        "", "ABS active (False: the brake torque follows the driver)", static=True
    )
    nu: float = param("-", "front share of the brake torque (fixed distribution)", ge=0, le=1)
    a_dec: float = param(
        "m/s^2",
        "wheel deceleration -r_D dOmega/dt beyond the reference's that ends a build-up (-a)",
        gt=0,
    )
    a_acc: float = param(
        "m/s^2", "wheel re-acceleration r_D dOmega/dt that holds the pressure (+a)", gt=0
    )
    s_hold: float = param("-", "slip beyond which the pressure is held, at a_max", gt=0, lt=1)
    s_dec: float = param(
        "-", "slip beyond which a decelerating wheel is released, at a_max", gt=0, lt=1
    )
    s_min: float = param(
        "-", "smallest slip threshold (adapted thresholds never fall below)", gt=0, lt=1
    )
    rate_inc: float = param("N m/s", "brake torque increase rate, first build-up (per axle)", gt=0)
    rate_pulse: float = param(
        "N m/s", "mean build-up rate of the pulsed increase after a control cycle, at a_max", gt=0
    )
    rate_dec: float = param("N m/s", "brake torque decrease rate (per axle)", gt=0)
    tau_b: float = param("s", "time constant of the brake torque following the demand", gt=0)
    v_min: float = param("m/s", "limit speed below which no control occurs", gt=0)
    a_max: float = param("m/s^2", "largest plausible vehicle deceleration (dry road)", gt=0)
    a_min: float = param(
        "m/s^2", "floor of the estimates, added to the reference slope (lag allowance)", gt=0
    )
    a_margin: float = param("-", "relative margin of the reference slope over the estimate", ge=0)
    tau_ref: float = param("s", "time constant of the reference speed following the wheels", gt=0)
    tau_a: float = param("s", "time constant of the deceleration estimate in hold phases", gt=0)
    tau_c: float = param("s", "time constant of the control-cycle flag", gt=0)
    tau_mu: float = param(
        "s", "time constant of the friction estimate's decay (it rises with tau_a)", gt=0
    )

    def _validate(self) -> None:
        # element-wise (batch-safe)
        s_hold, a_max, rate_inc = (np.asarray(v) for v in (self.s_hold, self.a_max, self.rate_inc))
        self._require(
            "s_dec", np.asarray(self.s_dec) > s_hold, lambda i: f"> s_hold = {at(s_hold, i):g}"
        )
        self._require(
            "s_min", np.asarray(self.s_min) <= s_hold, lambda i: f"<= s_hold = {at(s_hold, i):g}"
        )
        self._require(
            "a_min", np.asarray(self.a_min) < a_max, lambda i: f"< a_max = {at(a_max, i):g}"
        )
        self._require(
            "rate_dec",
            np.asarray(self.rate_dec) < rate_inc,
            lambda i: (
                f"< rate_inc = {at(rate_inc, i):g} (the decrement slower than the "
                "increment, section 3.3.5)"
            ),
        )


# --------------------------------------------------------------------------- the ABS law
def rolling_wheel_acceleration(xdd: Any, r_D: Any) -> Any:
    """Angular acceleration ``dOmega/dt = xdd / r_D`` [rad/s^2] of a rolling wheel, Eq. (3.35)."""
    return xdd / r_D


def wheel_deceleration_limit(mu: Any, r_D: Any, g: float = G_NOTES) -> Any:
    """Largest angular deceleration ``|dOmega/dt| = mu g / r_D`` [rad/s^2] of a wheel that does
    not lock on a road of friction ``mu``, Eq. (3.36) with ``|xdd| = mu g`` (Eq. (3.17))."""
    return mu * g / r_D


def reference_deceleration_bound(a_est: Any, p: AbsParams) -> Any:
    """Largest deceleration [m/s^2] of the reference speed: the estimate ``a_est`` with the
    relative margin ``a_margin`` plus the floor ``a_min``, at most ``a_max``:
    ``min(a_est (1 + a_margin) + a_min, a_max)``."""
    return jnp.minimum(a_est * (1.0 + p.a_margin) + p.a_min, p.a_max)


def reference_speed_rate(v_ref: Any, v_wheels: Any, a_est: Any, p: AbsParams) -> Any:
    """``dv_ref/dt`` [m/s^2]: follow the fastest wheel speed ``max r_D Omega_i`` with the time
    constant ``tau_ref``, but fall at most with :func:`reference_deceleration_bound` (wheels in
    slip are slower than the vehicle; the vehicle cannot decelerate much faster than observed in
    the last stable phases, so on ice the reference falls slowly even when all wheels run into
    slip together -- the case the notes name)."""
    v_max = jnp.max(jnp.atleast_1d(v_wheels))
    return jnp.maximum((v_max - v_ref) / p.tau_ref, -reference_deceleration_bound(a_est, p))


def reference_slip(v_wheel: Any, v_ref: Any) -> Any:
    """Brake slip against the reference speed, ``(r_D Omega - v_ref) / v_ref`` [-] (negative when
    braking, as Eq. (2.51)); the reference speed is held above 0.1 m/s in the division."""
    return (v_wheel - v_ref) / jnp.maximum(v_ref, 0.1)


def slip_thresholds(a_est: Any, p: AbsParams) -> tuple[Any, Any]:
    """Hold and decrease slip thresholds [-] adapted to the deceleration estimate: ``s_hold`` and
    ``s_dec`` hold at ``a_est = a_max`` (dry road) and scale with ``a_est / a_max`` (the slip of
    the force peak falls with the friction, TMeasy ``s_M ~ mu``), never below ``s_min`` and
    ``s_min s_dec / s_hold``."""
    scale = jnp.clip(a_est / p.a_max, 0.0, 1.0)
    s_h = jnp.maximum(p.s_hold * scale, p.s_min)
    return s_h, s_h * (p.s_dec / p.s_hold)


def valve_mode(slip: Any, a_wheel: Any, v_ref: Any, dv_ref: Any, a_est: Any, p: AbsParams) -> Any:
    """Valve position per wheel: -1 decrease, 0 hold, +1 increase.

    ``slip`` from :func:`reference_slip`, ``a_wheel = r_D dOmega/dt`` [m/s^2] the measured wheel
    (circumferential) acceleration, ``v_ref`` [m/s] and ``dv_ref`` [m/s^2] the reference speed and
    its slope, ``a_est`` [m/s^2] the deceleration estimate.

    * Primary trigger, the wheel deceleration threshold ``-a``: Eq. (3.36) with the unknown
      ``mu g`` replaced by the observed vehicle deceleration, a wheel decelerating faster than the
      reference by more than ``a_dec`` (``a_wheel - dv_ref < -a_dec``) is about to lock: *hold*,
      and *decrease* once its slip also exceeds the hold threshold.
    * Secondary trigger, the slip (:func:`slip_thresholds`): beyond the decrease threshold a wheel
      that still decelerates faster than the reference is released (a slowly sinking wheel, e.g.
      on ice), beyond the hold threshold the pressure is held.
    * ``+a``: a wheel re-accelerating faster than the reference by ``a_acc`` is recovering: hold.
    * Otherwise *increase*.  Below ``v_min`` or with the ABS disabled the valve stays open (+1).
    """
    s_h, s_d = slip_thresholds(a_est, p)
    rel = a_wheel - dv_ref
    unstable = rel < -p.a_dec
    dec = (unstable & (slip < -s_h)) | ((slip < -s_d) & (rel < p.a_acc))
    hold = unstable | (slip < -s_h) | (rel > p.a_acc)
    mode = jnp.where(dec, -1.0, jnp.where(hold, 0.0, 1.0))
    active = (v_ref > p.v_min) & p.enabled
    return jnp.where(active, mode, 1.0)


def torque_balance_deceleration(M_B: Any, a_wheel: Any, Theta: Any, r_D: Any, m: Any) -> Any:
    """Vehicle deceleration [m/s^2] seen by the brakes: the spin equation of every turning wheel,
    ``Theta dOmega/dt = -M_B - r_D F_x``, gives the braking force ``-F_x = (M_B + Theta
    a_wheel / r_D) / r_D`` from the brake torque the ECU sets and the measured wheel
    acceleration ``a_wheel = r_D dOmega/dt``; summed over the wheels and divided by the vehicle
    mass ``m`` [kg] (``Theta`` [kg m^2] the spin inertia of each wheel (axle))."""
    force = (M_B + Theta * a_wheel / r_D) / r_D
    return jnp.sum(force) / m


def deceleration_estimate_rate(a_est: Any, a_obs: Any, p: AbsParams) -> Any:
    """``da_est/dt`` [m/s^3]: the estimate follows the observed deceleration ``a_obs``
    (:func:`torque_balance_deceleration`, clipped to ``[a_min, a_max]``) with ``tau_a``."""
    return (jnp.clip(a_obs, p.a_min, p.a_max) - a_est) / p.tau_a


def friction_estimate_rate(a_mu: Any, a_obs: Any, mode: Any, p: AbsParams) -> Any:
    """``da_mu/dt`` [m/s^3] of the friction estimate ``a_mu`` ~ ``mu g`` (the deceleration the
    road allows).  A larger observed deceleration ``a_obs`` proves more friction: ``a_mu`` rises
    to it with ``tau_a``.  A smaller one says nothing while the wheels are stable (the driver
    may brake gently); only while a wheel is released (``mode = -1``: it has passed the force
    peak, the road force is at its limit) does ``a_mu`` fall to ``a_obs``, with ``tau_mu``."""
    a = jnp.clip(a_obs, p.a_min, p.a_max)
    released = jnp.any(jnp.atleast_1d(mode) < -0.5)
    return jnp.where(
        a > a_mu, (a - a_mu) / p.tau_a, jnp.where(released, (a - a_mu) / p.tau_mu, 0.0)
    )


def brake_torque_rate(
    mode: Any, M_B: Any, demand: Any, cycle: Any, a_est: Any, p: AbsParams
) -> Any:
    """``dM_B/dt`` [N m/s] of the brake torque for a valve ``mode`` (-1, 0, +1).

    The torque follows the driver's ``demand`` with the time constant ``tau_b``, rising at most
    with ``rate_inc`` in the first build-up and, once the wheel has been through a control cycle
    (``cycle`` -> 1), with the mean rate of the pulsed build-up ``rate_pulse a_est / a_max``
    (hold/increase pulses, their mean rate scaled to the road); *hold* stops any rise,
    *decrease* lowers it with ``rate_dec`` -- slower than the increase, as the notes require "to
    prevent vibrations"; it never exceeds the demand (released quickly) and never drops below zero.
    """
    up = (1.0 - cycle) * p.rate_inc + cycle * p.rate_pulse * jnp.clip(a_est / p.a_max, 0.0, 1.0)
    follow = (demand - M_B) / p.tau_b
    inc = jnp.minimum(follow, up)
    hold = jnp.minimum(follow, 0.0)
    dec = jnp.minimum(follow, -p.rate_dec)
    rate = jnp.where(mode > 0.5, inc, jnp.where(mode < -0.5, dec, hold))
    return jnp.maximum(rate, -M_B / p.tau_b)  # soft floor at zero torque


def cycle_rate(cycle: Any, mode: Any, p: AbsParams) -> Any:
    """``dc/dt`` [1/s] of the control-cycle flag (0 before the first release, 1 after): rises with
    the time constant ``tau_c`` while the valve decreases."""
    return jnp.where(mode < -0.5, (1.0 - cycle) / p.tau_c, 0.0)


# --------------------------------------------------------------------------- closed loop
@parameters
class AbsEcuParams(ParamsBase):
    """The ABS control unit: the law and the vehicle data it is calibrated with.

    The torque-balance deceleration estimate (:func:`torque_balance_deceleration`) needs the
    vehicle mass, the wheel spin inertias and the dynamic tire radius; the ECU holds them as its
    own calibration (:func:`ecu_params` copies them from a pitch-plane vehicle).
    """

    law: AbsParams = param("", "ABS law and brake hydraulics")
    m: float = param("kg", "vehicle mass known to the ECU", gt=0)
    Theta_R: Any = param("kg m^2", "spin inertia of the front and rear wheels (axle), (2,)", gt=0)
    r_D: float = param("m", "dynamic tire radius known to the ECU", gt=0)

    def _validate(self) -> None:
        if np.shape(self.Theta_R)[-1:] != (2,):
            self._fail("Theta_R", "an array of 2 values (front, rear)")


AXLES = ("front", "rear")


def _axles(name: str, unit: str, doc: str) -> Signal:
    return Signal(name, unit, doc, (2,), (AXLES,))


ECU_STATES = SignalLayout.of(
    "AbsEcuState",
    _axles("M_Bc", "N m", "brake torque (axle) set by the hydraulics"),
    ("v_ref", "m/s", "ABS reference speed"),
    ("a_est", "m/s^2", "ABS estimate of the vehicle deceleration"),
    ("a_mu", "m/s^2", "ABS friction estimate (largest recent deceleration)"),
    _axles("c", "-", "control-cycle flag (0 before the first release, 1 after)"),
)
ECU_INPUTS = SignalLayout.of(
    "AbsEcuInput",
    ("M_demand", "N m", "driver's total brake torque demand"),
    _axles("v_w", "m/s", "wheel-speed sensors (circumferential speed)"),
    _axles("a_w", "m/s^2", "wheel circumferential accelerations"),
)
ECU_OUTPUTS = SignalLayout.of(
    "AbsEcuOutput",
    _axles("M_B", "N m", "brake torque (axle) applied"),
    _axles("mode", "-", "valve: -1 decrease, 0 hold, 1 increase"),
    _axles("s_ref", "-", "slip against the reference speed"),
    ("a_bound", "m/s^2", "largest deceleration of the reference speed"),
)


def _ecu(x: Any, u: Any, p: AbsEcuParams) -> dict[str, Any]:
    """Valve modes and all state rates of the ECU (the law above, per axle)."""
    ab = p.law
    slip = reference_slip(u.v_w, x.v_ref)
    dv_ref = reference_speed_rate(x.v_ref, u.v_w, x.a_est, ab)
    mode = valve_mode(slip, u.a_w, x.v_ref, dv_ref, x.a_mu, ab)
    a_obs = torque_balance_deceleration(x.M_Bc, u.a_w, p.Theta_R, p.r_D, p.m)
    D = jnp.stack([ab.nu * u.M_demand, (1.0 - ab.nu) * u.M_demand])
    return {
        "M_Bc": brake_torque_rate(mode, x.M_Bc, D, x.c, x.a_mu, ab),
        "v_ref": dv_ref,
        "a_est": deceleration_estimate_rate(x.a_est, a_obs, ab),
        "a_mu": friction_estimate_rate(x.a_mu, a_obs, mode, ab),
        "c": cycle_rate(x.c, mode, ab),
        "mode": mode,
        "slip": slip,
    }


def _ecu_rhs(t: Any, x: Any, u: Any, p: AbsEcuParams) -> dict[str, Any]:
    r = _ecu(x, u, p)
    return {n: r[n] for n in ECU_STATES.names}


def _ecu_outputs(t: Any, x: Any, u: Any, p: AbsEcuParams) -> dict[str, Any]:
    r = _ecu(x, u, p)
    return {
        "M_B": x.M_Bc,
        "mode": r["mode"],
        "s_ref": r["slip"],
        "a_bound": reference_deceleration_bound(x.a_est, p.law),
    }


#: The ABS control unit as a block: brake torques are its states (no feed-through to them).
ECU = Block(
    name="abs_ecu",
    states=ECU_STATES,
    inputs=ECU_INPUTS,
    outputs=ECU_OUTPUTS,
    params_type=AbsEcuParams,
    rhs=_ecu_rhs,
    output_fn=_ecu_outputs,
    feedthrough={"mode": ("v_w", "a_w"), "s_ref": ("v_w",)},
    description="ABS control unit of section 3.3.5 (per axle) with brake hydraulics",
)

#: Closed-loop ABS braking: the planar pitch model and the ECU, connected by signal name.
MODEL = compose(
    "pitch_plane_abs",
    blocks={"vehicle": Block.from_model(pp.MODEL), "abs": ECU},
    connections=[
        ("abs.M_B[front]", "vehicle.M_B1"),
        ("abs.M_B[rear]", "vehicle.M_B2"),
        ("vehicle.v_w1", "abs.v_w[front]"),
        ("vehicle.v_w2", "abs.v_w[rear]"),
        ("vehicle.a_w1", "abs.a_w[front]"),
        ("vehicle.a_w2", "abs.a_w[rear]"),
    ],
    inputs={"M_B": ["abs.M_demand"]},
    description="planar pitch model with brake hydraulics and the ABS of section 3.3.5",
)

#: Parameters of :data:`MODEL`: ``AbsBrakingParams(vehicle=PitchPlaneParams, abs=AbsEcuParams)``.
AbsBrakingParams = MODEL.params_type


def ecu_params(vehicle: pp.PitchPlaneParams, law: AbsParams) -> AbsEcuParams:
    """ECU calibrated with the vehicle's mass, wheel inertias and radius."""
    m = vehicle.m_A + vehicle.m_RK1 + vehicle.m_R1 + vehicle.m_RK2 + vehicle.m_R2
    return AbsEcuParams(
        law=law,
        m=m,
        Theta_R=np.stack([np.asarray(vehicle.Theta_R1), np.asarray(vehicle.Theta_R2)], axis=-1),
        r_D=vehicle.R,
    )


def braking_params(vehicle: pp.PitchPlaneParams, law: AbsParams) -> Any:
    """Parameters of :data:`MODEL` for ``vehicle`` with the ABS ``law`` (ECU calibrated to it)."""
    return AbsBrakingParams(vehicle=vehicle, abs=ecu_params(vehicle, law))


def initial_state(p: Any, v0: float, eq: dict[str, float] | None = None) -> Any:
    """Rolling at ``v0`` [m/s] from the static position, brakes released, ``v_ref = v0``, the
    deceleration estimate at its floor ``a_min``, the friction estimate at its dry-road value
    ``a_max``, no control cycle yet."""
    law = p.abs.law
    return MODEL.join_states(
        {
            "vehicle": np.asarray(rolling_state(p.vehicle, v0, eq)),
            "abs": {
                "M_Bc": np.zeros(2),
                "v_ref": v0,
                "a_est": float(law.a_min),
                "a_mu": float(law.a_max),
                "c": np.zeros(2),
            },
        }
    )


def braking_test(
    p: Any,
    *,
    v0: float,
    M_B: float,
    t_end: float | None = None,
    dt: float = 2e-4,
    save_every: int = 25,
    v_stop: float = 0.05,
    eq: dict[str, float] | None = None,
) -> tuple[Any, dict[str, float]]:
    """Straight stop from ``v0`` [m/s] with the brake demand ``M_B`` [N m] applied at t = 0.

    ``t_end`` defaults to whole seconds enough for a mean deceleration of ``0.35 mu g``; the
    step ``dt`` = 0.2 ms keeps RK4 stable down to standstill (tire slip stiffness ~ 1/(v+v_N)).

    The run ends at standstill: a :class:`~vehdyn.core.events.StopWhen` event on the speed
    falling below ``v_stop`` (located within the step; the result's samples after it hold the
    state there, ``res.n_valid`` counts those before).

    Returns the result and the figures of merit: stopping time and distance (at the event), mean deceleration ``v0^2 / (2 x_stop)``, the bound ``v0^2 / (2 mu g)``,
    the mean brake slips ``kappa_i = (R phid_Ri - v) / v`` (in [-1, 0]) while the vehicle is
    faster than ``v_min`` and the brake slip of the tire's force peak at the nominal load
    (``kappa_peak = -s_M / (1 + s_M)``, the TMeasy slip ``s_M`` of Eq. (2.51) converted), the
    share of that time a wheel was locked (wheel speed below 5 % of the vehicle speed), and the
    largest pitch angle.
    """
    tp = p.vehicle.tire1
    mu = float(p.vehicle.mu)  # relative road friction (docs/conventions.md)
    mu_peak, g = float(tire.peak_friction(tp, mu)), float(p.vehicle.g)  # the notes' mu
    if t_end is None:  # long enough for a mean deceleration of 0.35 mu g, whole seconds
        t_end = float(np.ceil(v0 / (0.35 * mu_peak * g)) + 1.0)
    x0 = initial_state(p, v0, eq)
    u = {"M_B": M_B, "vehicle.M_A1": 0.0, "vehicle.M_A2": 0.0}
    # the run ends at standstill (the event located within the step), not at t_end: a stopped
    # car with the brake's regularised friction would creep on (issue 17)
    stop = StopWhen("vehicle.xd_A", below=v_stop)
    res = vehdyn.simulate(
        MODEL, p, x0, u, t_end=t_end, dt=dt, save_every=save_every, stop_when=stop
    )
    n_ok = int(res.n_valid) if res.n_valid is not None else len(res.t)  # samples up to the stop
    t = np.asarray(res.t)[:n_ok]
    v = np.asarray(res["vehicle.xd_A"])[:n_ok]
    x = np.asarray(res["vehicle.x_A"])
    stopped = bool(np.isfinite(np.asarray(res.t_event)[0]))
    # at the event: the samples after it hold the state there (vehdyn.core.events)
    x_stop = float((x[n_ok] if n_ok < len(x) else x[-1]) - x[0])
    t_stop = float(np.asarray(res.t_event)[0]) if stopped else float(t[-1])
    fast = v > float(p.abs.law.v_min)
    R = float(p.vehicle.R)
    vs = np.maximum(v, 1e-3)
    kappa = [
        (R * np.asarray(res[f"vehicle.{name}"])[:n_ok] - v) / vs for name in ("phid_R1", "phid_R2")
    ]
    locked = (kappa[0] < -0.95) | (kappa[1] < -0.95)  # wheel speed below 5 % of the vehicle's
    s_M = float(tp.sMx_N) * mu  # peak slip at F_z^N (TMeasy scales s_M with the friction)
    metrics = {
        "stopped": stopped,
        "t_stop": t_stop,
        "x_stop": x_stop,
        "x_bound": v0**2 / (2.0 * mu_peak * g),
        "a_mean": v0**2 / (2.0 * x_stop) if x_stop > 0 else float("nan"),
        "kappa1_mean": float(np.mean(kappa[0][fast])) if fast.any() else float("nan"),
        "kappa2_mean": float(np.mean(kappa[1][fast])) if fast.any() else float("nan"),
        "kappa_peak": -s_M / (1.0 + s_M),
        "locked_share": float(np.mean(locked[fast])) if fast.any() else float("nan"),
        "beta_max": float(np.max(np.asarray(res["vehicle.beta_A"]))),
    }
    return res, metrics
