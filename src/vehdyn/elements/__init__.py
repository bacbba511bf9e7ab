"""Force-element library: force laws separate from their line of action.

Every element is a validated ``@parameters`` set with ``force(u, v, s)`` (and ``state_rate`` for
elements with internal dynamics); ``u > 0`` is compression, ``F > 0`` pushes the ends apart
(``docs/elements.md``).
"""

from vehdyn.elements.air_spring import AirSpring
from vehdyn.elements.base import ForceElement
from vehdyn.elements.dampers import (
    DigressiveDamper,
    DryFriction,
    LinearDamper,
    MountedDamper,
    digressive_force,
)
from vehdyn.elements.friction import (
    FrictionContact,
    StickSlipFriction,
    friction_energy,
    friction_force,
    friction_rate,
)
from vehdyn.elements.hydromount import HydroMount, clearance_force, notes_hydromount
from vehdyn.elements.springs import (
    BumpStop,
    LinearSpring,
    ProgressiveSpring,
    TabulatedSpring,
    progressive_force,
)

__all__ = [
    "AirSpring",
    "BumpStop",
    "DigressiveDamper",
    "DryFriction",
    "ForceElement",
    "FrictionContact",
    "HydroMount",
    "LinearDamper",
    "LinearSpring",
    "MountedDamper",
    "ProgressiveSpring",
    "StickSlipFriction",
    "TabulatedSpring",
    "clearance_force",
    "digressive_force",
    "friction_energy",
    "friction_force",
    "friction_rate",
    "notes_hydromount",
    "progressive_force",
]
