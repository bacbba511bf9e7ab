"""The study of section 5.5.2: a mid-size car with two occupants at 80 km/h on a country road.

The notes' Ford Mondeo (VeDynA) becomes vehdyn's full vehicle (:mod:`vehdyn.models.vehicle`)
with the seats of driver and front passenger (:data:`vehdyn.models.seat.SEAT_BLOCK`) and the
powertrain on its mounts (:func:`vehdyn.models.engine_mounts.engine_block`) attached to the
chassis.  The variants of tables 5.7 and 5.8 switch one sub-system off each, in one compiled
model (one ``vmap`` batch):

* ``standard``: everything on;
* ``- seat model``: the seats pass no force (``on = 0``), the occupants ride rigidly on the
  chassis (merged into its mass and inertia);
* ``- engine mounts``: the powertrain rigid in the chassis (merged);
* ``- friction`` / ``- comfort bushings``: the damper seal friction (``F_c = 0``) and the
  longitudinal wheel-carrier compliance (``on = 0``) of the comfort corner
  (:mod:`vehdyn.models.vehicle.comfort`, ``vehicle_block(..., comfort=True)``); the elastic
  damper top mounts stay on in every variant (the notes' "elastically suspended dampers" are
  part of their standard car).

The drive-torque reaction: the powertrain on its mounts takes the reaction of the front-wheel
drive torques (``chassis_reaction = 0``, the vehicle's output ``M_react`` feeds
``engine.M_react``); with the powertrain merged rigidly the chassis takes it
(``chassis_reaction = 1``, ``M_react = 0``).

Choices (documented, reproducible):

* vehicle: the ``lfdm_sedan`` preset (1671 kg sprung, 2.776 m wheelbase) with a comfort
  suspension instead of the peer's 500 kN/m springs: 32 kN/m per corner (body bounce about
  1.4 Hz), digressive dampers (Eq. (5.31)) ``p1 = 2500, p2 = 2, p3 = 5000, p4 = 2.5``; of its
  sprung mass 180 kg are the powertrain, which the standard car carries on its mounts;
* road: two coherent random tracks (Eq. (6.1), isotropic coherence) of ISO 8608 class C
  (``Gd(n0) = 256e-6 m^3``, waviness ``w = 2``), 0.011 ... 10 cycles/m, seed 2003, 5 cm
  spacing, faded in over the first 20 m so that the car starts in equilibrium on a level road;
* 80 km/h straight ahead (steering wheel fixed; drive torque on the front wheels equal to the
  rolling resistance), 20 s, RK4 at 1 ms; evaluated after 2 s (start transient), seat-rail
  accelerations of the driver's seat in chassis axes (table 5.7), wheel loads (table 5.8).
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Any

import numpy as np

__all__ = [
    "ATTACH",
    "VARIANTS",
    "StudySetup",
    "country_road",
    "study_composition",
    "study_vehicle",
]

ATTACH = ("engine_1", "engine_2", "engine_3", "seat_driver", "seat_passenger")
VARIANTS = ("standard", "- friction", "- seat model", "- engine mounts", "- comfort bushings")


@dataclasses.dataclass(frozen=True)
class StudySetup:
    """The study's choices (module docstring); every field has a unit in its comment."""

    speed: float = 80.0 / 3.6  # m/s
    t_end: float = 20.0  # s
    dt: float = 1e-3  # s
    save_every: int = 4  # samples at 250 Hz (ISO 2631-1: >= 250 Hz)
    t_settle: float = 2.0  # s dropped before evaluation
    road_class: str = "C"
    waviness: float = 2.0  # -
    seed: int = 2003
    spacing: float = 0.05  # m
    fade_in: float = 20.0  # m
    x_start: float = 5.0  # m, CG at t = 0
    # attachment points, chassis axes relative to the sprung CG [m]
    engine_cg: tuple[float, float, float] = (1.15, 0.0, -0.32)
    seat_driver: tuple[float, float, float] = (-0.15, 0.37, -0.55)
    seat_passenger: tuple[float, float, float] = (-0.15, -0.37, -0.55)


def study_vehicle() -> Any:
    """``lfdm_sedan`` with the comfort suspension of the module docstring."""
    from vehdyn.elements import DigressiveDamper
    from vehdyn.models.vehicle import load_vehicle

    d = load_vehicle("lfdm_sedan")
    damper = DigressiveDamper(p1=2500.0, p2=2.0, p3=5000.0, p4=2.5)

    def axle(a: Any) -> Any:
        return a.replace(spring=a.spring.replace(F_R=3200.0, x_R=0.1), damper=damper)

    return d.replace(front=axle(d.front), rear=axle(d.rear))


def country_road(setup: StudySetup, track_width: float) -> Any:
    """Two coherent random tracks (class, waviness, seed of ``setup``), faded in."""
    from vehdyn.road.psd import RoughnessPSD
    from vehdyn.road.random import random_parallel_tracks

    length = setup.x_start + setup.speed * setup.t_end + 60.0
    length = setup.spacing * 2 ** int(np.ceil(np.log2(length / setup.spacing)))  # FFT size
    band = (2 * np.pi * max(0.011, 1.0 / length * 1.01), 2 * np.pi * 10.0)
    road = random_parallel_tracks(
        RoughnessPSD.from_iso(setup.road_class, setup.waviness),
        length=length,
        spacing=setup.spacing,
        track_width=track_width,
        seed=setup.seed,
        band=band,
    )
    s = setup.spacing * np.arange(np.size(road.z_left))
    ramp = np.clip((s - setup.x_start) / setup.fade_in, 0.0, 1.0)
    ramp = ramp * ramp * (3.0 - 2.0 * ramp)  # smooth (C1) fade-in
    return road.replace(
        z_left=np.asarray(road.z_left) * ramp, z_right=np.asarray(road.z_right) * ramp
    )


@functools.cache
def study_composition() -> Any:
    """Vehicle + driver seat + passenger seat + powertrain on three mounts (cached)."""
    from vehdyn.core.block import compose
    from vehdyn.models.engine_mounts import engine_block
    from vehdyn.models.seat import SEAT_BLOCK
    from vehdyn.models.vehicle import vehicle_block

    eng = ("engine_1", "engine_2", "engine_3")
    conns: list[tuple[str, str]] = []
    for seat in ("seat_driver", "seat_passenger"):
        conns += [
            (f"vehicle.attach_acc[{seat}]", f"{seat}.a_rail"),
            ("vehicle.roll", f"{seat}.roll"),
            ("vehicle.pitch", f"{seat}.pitch"),
            ("vehicle.psi", f"{seat}.psi"),
            (f"{seat}.F_rail", f"vehicle.F_attach[{seat}]"),
        ]
    for m in eng:
        conns += [
            (f"vehicle.attach_acc[{m}]", f"engine.a_mount[{m}]"),
            (f"engine.F_mount[{m}]", f"vehicle.F_attach[{m}]"),
        ]
    conns += [("vehicle.roll", "engine.roll"), ("vehicle.pitch", "engine.pitch")]
    conns += [("vehicle.psi", "engine.psi"), ("vehicle.M_react", "engine.M_react")]
    return compose(
        "ride_comfort_car",
        blocks={
            "vehicle": vehicle_block(ATTACH, comfort=True),
            "seat_driver": SEAT_BLOCK,
            "seat_passenger": SEAT_BLOCK,
            "engine": engine_block(eng),
        },
        connections=conns,
        description="full vehicle with two seated occupants and the powertrain on mounts (5.5)",
    )


def _attached(setup: StudySetup, g: float) -> dict[str, Any]:
    """Seat and engine parameter sets, the attachment points and the rigid-body data."""
    from vehdyn.models.engine_mounts import midsize_engine
    from vehdyn.models.seat import car_seat

    eng = midsize_engine(g=g)
    c_E_old = np.asarray(eng.c_E)
    c_E = np.asarray(setup.engine_cg)
    eng = eng.replace(c_E=c_E, r_mount=np.asarray(eng.r_mount) - c_E_old + c_E)
    seat = car_seat(g=g)
    pts = np.vstack([np.asarray(eng.r_mount), setup.seat_driver, setup.seat_passenger])
    return {"engine": eng, "seat": seat, "points": pts}


def _merge(chassis: Any, masses: Any, positions: Any, inertias: Any) -> tuple[Any, np.ndarray]:
    """Chassis with point bodies merged rigidly; returns it and the CG shift (chassis axes)."""
    from vehdyn.models.attachment import merge_rigid_masses

    m, th, shift = merge_rigid_masses(
        float(chassis.m), np.asarray(chassis.Theta), np.asarray(masses), np.asarray(positions),
        np.asarray(inertias),
    )  # fmt: skip
    sh = np.asarray(shift)
    th = np.asarray(th)
    new = chassis.replace(
        m=float(m), Theta=0.5 * (th + th.T), a1=float(chassis.a1) - sh[0],
        a2=float(chassis.a2) + sh[0], y_cg=float(chassis.y_cg) + sh[1],
        h_cg=float(chassis.h_cg) + sh[2],
    )  # fmt: skip
    return new, sh


def _corner_loads(data: Any, weights: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Static corner loads (4,) [N] of vertical forces ``weights`` (k,) at ``points`` (k, 3)."""
    c = data.chassis
    L = float(c.a1) + float(c.a2)
    ht = np.array([float(data.front.kin.half_track)] * 2 + [float(data.rear.kin.half_track)] * 2)
    side = np.array([1.0, -1.0, 1.0, -1.0])
    out = np.zeros(4)
    for W, (x, y, _) in zip(weights, points, strict=True):
        axle = np.array([(float(c.a2) + x) / L] * 2 + [(float(c.a1) - x) / L] * 2)
        lat = (ht + side * (y - float(c.y_cg))) / (2 * ht)
        out += W * axle * lat
    return out


@functools.cache
def _rhs_jit(model: Any) -> Any:
    import jax

    return jax.jit(model.rhs)


def variant(name: str, setup: StudySetup | None = None) -> dict[str, Any]:
    """Parameters and initial state of one variant of :data:`VARIANTS` (module docstring)."""
    from vehdyn.core.errors import ParameterError
    from vehdyn.models.engine_mounts import engine_outputs, engine_static_state
    from vehdyn.models.seat import seat_static_state
    from vehdyn.models.vehicle import static_equilibrium, vehicle_model, vehicle_params
    from vehdyn.models.vehicle.comfort import comfort_params, midsize_comfort

    if name not in VARIANTS:
        raise ParameterError(f"variant = {name!r}: expected one of {', '.join(VARIANTS)}")
    setup = setup or StudySetup()
    data = study_vehicle()
    g = float(data.g)
    att = _attached(setup, g)
    eng, seat = att["engine"], att["seat"]
    pts0 = att["points"]  # relative to the original (lfdm) sprung CG
    m_E, c_E = float(eng.m), np.asarray(eng.c_E)
    m_S = float(seat.mass)
    # the standard car: the powertrain leaves the rigid chassis for its mounts
    chassis, sh = _merge(data.chassis, [-m_E], [c_E], [-np.asarray(eng.inertia)])
    seat_on, eng_on = 1.0, 1.0
    rigid_m, rigid_r = [], []
    if name == "- seat model":
        seat_on = 0.0
        rigid_m += [m_S, m_S]
        rigid_r += [np.asarray(setup.seat_driver) - sh, np.asarray(setup.seat_passenger) - sh]
    if name == "- engine mounts":
        eng_on = 0.0
        rigid_m += [m_E]
        rigid_r += [c_E - sh]
    inert = [np.zeros((3, 3))] * len(rigid_m)
    if name == "- engine mounts":
        inert[-1] = np.asarray(eng.inertia)
    if rigid_m:
        chassis, sh2 = _merge(chassis, rigid_m, rigid_r, inert)
        sh = sh + sh2
    pts = pts0 - sh
    eng = eng.replace(c_E=c_E - sh, r_mount=np.asarray(eng.r_mount) - sh, on=eng_on)
    seat = seat.replace(on=seat_on)
    data_v = data.replace(chassis=chassis)
    # spring preloads for the loads that arrive through F_attach (not in the chassis mass)
    s_eng = engine_static_state(eng)
    F_eng = np.asarray(engine_outputs(s_eng, np.zeros((3, 3)), 0.0, eng)["F_mount"]) * eng_on
    F_seat = np.array([[0.0, 0.0, -m_S * g]] * 2) * seat_on
    F_att = np.vstack([F_eng, F_seat])
    loads = _corner_loads(data_v, -F_att[:, 2], pts)

    def axle_F0(a: Any, F0: float) -> Any:
        return a.replace(spring=a.spring.replace(F_0=F0))

    data_v = data_v.replace(
        front=axle_F0(data_v.front, 0.5 * (loads[0] + loads[1])),
        rear=axle_F0(data_v.rear, 0.5 * (loads[2] + loads[3])),
    )
    track = 2.0 * float(data_v.front.kin.half_track)
    road = country_road(setup, track)
    corner = midsize_comfort(
        friction=name != "- friction",
        bushings=name != "- comfort bushings",
        chassis_reaction=1.0 - eng_on,
    )
    vp = comfort_params(vehicle_params(data_v, road=road, attach_points=pts), corner)
    model = vehicle_model(ATTACH, comfort=True)
    inputs = {"F_attach": F_att}
    eq = static_equilibrium(model, vp, v=setup.speed, x=setup.x_start, inputs=inputs)
    # drive torque on the front wheels equal to the rolling resistance (one correction step)
    lay = model.states
    a_x = float(lay.unpack(_rhs_jit(model)(0.0, eq["x0"], eq["inputs"], vp)).v_b[0])
    m_tot = float(chassis.m) + 2 * float(data_v.front.m_u) + 2 * float(data_v.rear.m_u)
    m_tot += (2 * m_S * seat_on) + m_E * eng_on
    r = float(data_v.front.tire.r0)
    M_front = -a_x * m_tot * r / 2.0
    M_drive = np.array([M_front, M_front, 0.0, 0.0])
    inputs["M_drive"] = M_drive
    eq = static_equilibrium(model, vp, v=setup.speed, x=setup.x_start, inputs=inputs)
    comp = study_composition()
    from vehdyn.models.engine_mounts import engine_block
    from vehdyn.models.seat import SEAT_BLOCK

    s_seat = SEAT_BLOCK.states.pack(seat_static_state(seat)._asdict())
    x0 = comp.join_states(
        {
            "vehicle": eq["x0"],
            "seat_driver": s_seat,
            "seat_passenger": s_seat,
            "engine": engine_block(("engine_1", "engine_2", "engine_3")).states.pack(
                s_eng._asdict()
            ),
        }
    )
    params = comp.params_type(vehicle=vp, seat_driver=seat, seat_passenger=seat, engine=eng)
    return {"params": params, "x0": x0, "M_drive": M_drive, "road": road, "setup": setup}


@dataclasses.dataclass(frozen=True)
class StudyResult:
    """Traces and tables of the study (one entry per variant, in ``names`` order).

    ``t`` (n,) [s] after ``t_settle``; ``a_rail`` (v, n, 3) driver seat-rail acceleration,
    chassis axes [m/s^2]; ``a_seat`` (v, n, 3) driver seat-surface acceleration; ``F_z`` (v, n,
    4) [N]; ``F_z_static`` (v, 4) [N]; ``road`` = (s, z_left, z_right) [m] along the driven
    stretch.
    """

    names: tuple[str, ...]
    t: np.ndarray
    a_rail: np.ndarray
    a_seat: np.ndarray
    F_z: np.ndarray
    F_z_static: np.ndarray
    road: tuple[np.ndarray, np.ndarray, np.ndarray]
    setup: StudySetup

    def table_5_7(self) -> dict[str, dict[str, float]]:
        """Peak seat-rail accelerations ``{row: {variant: value}}`` [m/s^2] (table 5.7)."""
        out: dict[str, dict[str, float]] = {}
        for j, ax in enumerate("xyz"):
            lo = self.a_rail[:, :, j].min(axis=1)
            hi = self.a_rail[:, :, j].max(axis=1)
            out[f"{ax}_min"] = dict(zip(self.names, map(float, lo), strict=True))
            out[f"{ax}_max"] = dict(zip(self.names, map(float, hi), strict=True))
        return out

    def table_5_8(self) -> dict[str, dict[str, float]]:
        """Wheel-load variations ``F_z^max - F_z^min`` [kN] per wheel (table 5.8)."""
        d = (self.F_z.max(axis=1) - self.F_z.min(axis=1)) / 1e3
        rows = ("front left", "front right", "rear left", "rear right")
        return {
            r: dict(zip(self.names, map(float, d[:, i]), strict=True)) for i, r in enumerate(rows)
        }

    def iso2631(self) -> dict[str, dict[str, float]]:
        """ISO 2631-1 seat-surface (driver) a_w per axis and the vibration total value a_v."""
        from vehdyn.analysis.comfort import evaluate_axes

        fs = 1.0 / (self.t[1] - self.t[0])
        out: dict[str, dict[str, float]] = {}
        for k, name in enumerate(self.names):
            sig = {ax: self.a_seat[k, :, j] for j, ax in enumerate("xyz")}
            rows, a_v = evaluate_axes(sig, fs, location="seat_comfort", t_settle=0.0)
            out[name] = {f"a_w{r.axis}": r.rms for r in rows} | {"a_v": a_v}
        return out


def run_study(setup: StudySetup | None = None, names: tuple[str, ...] = VARIANTS) -> StudyResult:
    """Run the variants ``names`` as one batch and collect the traces (module docstring)."""
    import vehdyn
    from vehdyn.core.params import stack_params

    setup = setup or StudySetup()
    comp = study_composition()
    vs = [variant(n, setup) for n in names]
    params = stack_params([v["params"] for v in vs])
    x0 = np.stack([np.asarray(v["x0"]) for v in vs])
    inputs = {
        "vehicle.delta_sw": 0.0,
        "vehicle.M_drive": vs[0]["M_drive"],
        "vehicle.M_brake": np.zeros(4),
        "vehicle.wind": np.zeros(2),
    }
    res = vehdyn.simulate_batch(
        comp, params, x0, inputs, t_end=setup.t_end, dt=setup.dt, save_every=setup.save_every,
        batch_params=True, batch_x0=True,
    )  # fmt: skip
    t = np.asarray(res.t)
    keep = t >= setup.t_settle
    a_rail = np.asarray(res["seat_driver.a_rail_c"])[:, keep]
    a_seat = np.asarray(res["seat_driver.a_surface"])[:, keep]
    F_z = np.asarray(res["vehicle.F_z"])[:, keep]
    F_static = np.asarray(res["vehicle.F_z"])[:, 0]
    x_cg = np.asarray(res["vehicle.x"])[0, keep]
    road = vs[0]["road"]
    s = np.arange(x_cg[0] - 5.0, x_cg[-1] + 5.0, setup.spacing)
    import jax.numpy as jnp

    zl = np.asarray(road.height(jnp.asarray(s), jnp.asarray(float(road.y_left))))
    zr = np.asarray(road.height(jnp.asarray(s), jnp.asarray(float(road.y_right))))
    return StudyResult(
        names=tuple(names), t=t[keep], a_rail=a_rail, a_seat=a_seat, F_z=F_z,
        F_z_static=F_static, road=(s, zl, zr), setup=setup,
    )  # fmt: skip
