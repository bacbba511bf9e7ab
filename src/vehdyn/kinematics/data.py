"""The built-in hardpoint files ``vehdyn/data/kinematics/<name>.yaml`` (paths only).

The files use the parameter-file format of :mod:`vehdyn.io.config` (``type`` = hardpoint class
name, ``provenance``, ``params``); read them with ``vehdyn.io.config.load_params`` (the edge
layer), e.g. ``load_params(SUSPENSION_TYPES[type], hardpoint_path(name))``.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from vehdyn.core.errors import ConfigError

__all__ = [
    "AXLE_PRESETS",
    "BUILTIN_AXLES",
    "BUS_STEERING",
    "LEVER_ARMS",
    "STEERING",
    "TRAPEZOIDS",
    "hardpoint_path",
    "list_hardpoints",
]

BUILTIN_AXLES = {
    "midsize": ("midsize_front_double_wishbone", "midsize_rear_multi_link"),
    "midsize_mcpherson": ("midsize_front_mcpherson", "midsize_rear_multi_link"),
    "compact": ("compact_front_mcpherson", "compact_rear_twist_beam"),
    "sedan": (None, "sedan_rear_semi_trailing_arm"),
    "coach": (None, "coach_rear_solid_axle"),
    "coach_watt": (None, "coach_rear_watt_axle"),
    "coach61": ("coach_front_double_wishbone", "coach61_rear_solid_axle"),
    "truck": ("truck_front_leaf_spring", None),
}
"""Vehicle -> (front, rear) hardpoint file names (``None``: not provided)."""

STEERING = {
    "midsize_front_double_wishbone": "midsize_rack_and_pinion",
    "compact_front_mcpherson": "compact_rack_and_pinion",
    "midsize_front_mcpherson": "midsize_rack_and_pinion",
    "coach_front_double_wishbone": "coach_rack_and_pinion",
}
"""Steered hardpoint set -> its steering-box file (``RackPinionParams``)."""

TRAPEZOIDS = ("coach_front_trapezoid",)
"""Steering trapezoids (``TrapezoidParams``) of solid front axles."""

LEVER_ARMS = ("truck_lever_arm_steering",)
"""Lever-arm steering systems (``LeverArmParams``)."""

BUS_STEERING = ("coach_bus_steering",)
"""Bus steering linkages of Fig. 1.7 (``BusSteeringParams``)."""

AXLE_PRESETS = "axle_tables"
"""The file of axle-table presets (hardpoints, steering box, anti-roll bar per axle)."""

HARDPOINT_TYPES = (
    "DoubleWishboneHardpoints",
    "McPhersonHardpoints",
    "MultiLinkHardpoints",
    "ArmHardpoints",
    "TwistBeamHardpoints",
    "SolidAxleHardpoints",
    "WattAxleHardpoints",
)


def _root() -> Path:
    return Path(str(resources.files("vehdyn") / "data" / "kinematics"))


def list_hardpoints() -> list[str]:
    """Names of the built-in hardpoint files (suspension geometry, not steering boxes)."""
    steer = set(STEERING.values()) | set(TRAPEZOIDS) | set(LEVER_ARMS) | set(BUS_STEERING)
    steer.add(AXLE_PRESETS)
    return sorted(p.stem for p in _root().glob("*.yaml") if p.stem not in steer)


def hardpoint_path(name: str) -> Path:
    """Path of the built-in kinematics file ``name`` (without ``.yaml``)."""
    p = _root() / f"{name}.yaml"
    if not p.is_file():
        raise ConfigError(
            f"hardpoint set {name!r} not found; built-in sets: {', '.join(list_hardpoints())}"
        )
    return p
