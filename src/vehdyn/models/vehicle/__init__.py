"""The full 3-D vehicle of section 5.5 (VeDynA class): chassis, four corners, steering, TMeasy.

Modules: :mod:`.params` (data), :mod:`.chassis` (orientation), :mod:`.corner` (kinematics,
statics, brake law), :mod:`.aero`, :mod:`.dynamics` (equations of motion), :mod:`.model`
(named signals, the Model), :mod:`.equilibrium` (static equilibrium), :mod:`.presets`,
:mod:`.twin` (twin tires), :mod:`.springs` (steel and air springs), :mod:`.drive` (driven axles).
See ``docs/vehicle.md``.
"""

from vehdyn.models.vehicle.drive import drive_torques, driven_axle
from vehdyn.models.vehicle.equilibrium import static_equilibrium
from vehdyn.models.vehicle.model import (
    STATES,
    TWIN_STATES,
    input_table,
    vehicle_block,
    vehicle_block_for,
    vehicle_inputs,
    vehicle_model,
    vehicle_model_for,
)
from vehdyn.models.vehicle.params import (
    CORNERS,
    AeroParams,
    AxleParams,
    BrakeParams,
    ChassisParams,
    SteeringParams,
    StrutKinematics,
    VehicleData,
    VehicleParams,
)
from vehdyn.models.vehicle.presets import load_vehicle, vehicle_params, vehicle_presets

VEHICLE_BLOCK = vehicle_block(())
MODEL = vehicle_model(())
VEHICLE = MODEL

__all__ = [
    "CORNERS",
    "MODEL",
    "STATES",
    "TWIN_STATES",
    "VEHICLE",
    "VEHICLE_BLOCK",
    "AeroParams",
    "AxleParams",
    "BrakeParams",
    "ChassisParams",
    "SteeringParams",
    "StrutKinematics",
    "VehicleData",
    "VehicleParams",
    "drive_torques",
    "driven_axle",
    "input_table",
    "load_vehicle",
    "static_equilibrium",
    "vehicle_block",
    "vehicle_block_for",
    "vehicle_inputs",
    "vehicle_model",
    "vehicle_model_for",
    "vehicle_params",
    "vehicle_presets",
]
