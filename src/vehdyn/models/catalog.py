"""Static list of the built-in models (also compositions defined in the package): names and summaries without importing JAX.

``vehdyn list`` must answer at once, so it reads this table instead of importing every model
(which imports JAX, ~3 s).  ``tests/models/test_catalog.py`` checks that the table equals what
:func:`vehdyn.models.registry.all_models` discovers; a new model adds its row here.
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["CATALOG", "ModelInfo"]


class ModelInfo(NamedTuple):
    """One catalog row: the module that defines the model, its state count, its summary."""

    module: str
    n_states: int
    description: str


CATALOG: dict[str, ModelInfo] = {
    "body_oscillator": ModelInfo(
        "vehdyn.models.quarter_car", 2, "body-only vertical oscillator, Eq. (5.1)"
    ),
    "planar_single_track": ModelInfo(
        "vehdyn.models.planar_single_track",
        6,
        "planar nonlinear single-track model with x, y, psi and variable speed (6 states)",
    ),
    "pitch_plane": ModelInfo(
        "vehdyn.models.pitch_plane",
        18,
        "planar 7-DOF pitch model of section 3.4 (5 bodies, partial velocities, TMeasy)",
    ),
    "pitch_plane_abs": ModelInfo(
        "vehdyn.control.abs",
        25,
        "planar pitch model with brake hydraulics and the ABS of section 3.3.5",
    ),
    "quarter_car": ModelInfo(
        "vehdyn.models.quarter_car",
        4,
        "nonlinear quarter car, Eqs. (5.27)-(5.32): progressive spring, digressive damper, "
        "tire lift-off",
    ),
    "single_track_lag": ModelInfo(
        "vehdyn.models.single_track_lag",
        4,
        "nonlinear single-track model with first-order tire lag (4 states)",
    ),
    "single_track_linear": ModelInfo(
        "vehdyn.models.single_track",
        2,
        "linear single-track model of the notes, Sect. 4.3 (states β, ω)",
    ),
    "tire_rig": ModelInfo(
        "vehdyn.models.tire_rig",
        2,
        "TMeasy tire on a flat-track test rig (dynamic tire, 2 states)",
    ),
    "vehicle": ModelInfo(
        "vehdyn.models.vehicle",
        37,
        "full 3-D vehicle (section 5.5): 6-DOF chassis, four corners, dynamic TMeasy",
    ),
    "vehicle_chassis": ModelInfo(
        "vehdyn.control.chassis",
        80,
        "full 3-D vehicle with engine, clutch/converter, automatic gearbox, differentials, "
        "brake system, ABS, TCS, ESC",
    ),
    "vehicle_trailer_kinematic": ModelInfo(
        "vehdyn.models.trailer",
        4,
        "kinematic vehicle with single-axle trailer, notes Sect. 4.1.4 (4 states)",
    ),
    "wheel_oscillator": ModelInfo(
        "vehdyn.models.quarter_car", 2, "wheel-only vertical oscillator, Eq. (5.2)"
    ),
}
