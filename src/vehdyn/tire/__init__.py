"""TMeasy tire model (notes, chapter 2), pure JAX over a validated parameter pytree.

Stable API (names will not change; new functions are only added)::

    from vehdyn.io.config import load_preset
    from vehdyn import tire

    p = load_preset(tire.TMeasyParams, "tire", "passenger_car_205_55R16")   # or "truck_315_80R22_5"
    F_z = tire.wheel_load(dz, dz_dot, p)                    # Eqs. (2.34)-(2.39), F_z >= 0
    r_D = tire.rolling_radius(dr, p)                        # Eq. (2.6): r0 - dr/3
    s_x, s_y = tire.slips(v_x, v_y, omega, r_D, p)          # Eqs. (2.51), (2.53) + v_N
    f = tire.combined_forces(s_x, s_y, F_z, p, mu=1.0, s_y_gamma=0.0)
    f.F_x, f.F_y                                            # [N]; f.G_x, f.G_y global slopes

    tire.characteristic(s, dF0, sM, FM, sS, FS)             # 1-D curve, Fig. 2.7
    tire.characteristics_at(F_z, p, mu)                     # load/friction-dependent curve values
    tire.peak_friction(p, mu), tire.relative_friction(mu_peak, p)  # relative <-> peak friction
    tire.static_deflection(F_z, p), tire.contact_length(dr, p.r0)
    tire.camber_slip(omega, gamma, r_D, L, p)               # Eqs. (2.62), (2.66)
    tire.self_aligning_torque(f, L), tire.bore_torque(omega_n, omega, r_D, f, p)
    tire.rolling_resistance_torque(F_z, r_S, omega, r_D, p), tire.tilting_torque(F_z, F_y, p)
    tire.engineer_guess(205, 55, 16, 91, 2.5)               # Rill 2015 patterns (a guess)

    # contact geometry, tire dynamics, everything at once (added after the core)
    c = tire.contact_geometry(road, r_M, e_yR, e_xB, e_zB, p)   # Eqs. (2.11)-(2.23)
    v = tire.contact_velocity(c, v_M, omega_star)               # Eqs. (2.24)-(2.33)
    d = tire.dynamic_forces(x_e, y_e, s_x, s_y, omega, r_D, F_z, p, mu, s_y_gamma)
    w = tire.wheel_forces(road, r_M, v_M, e_yR, e_xB, e_zB, omega_star, omega, p,
                          deflection=(x_e, y_e))               # .force, .torque (ground frame)

Units are SI; slips are dimensionless; angles in radians.  Every function broadcasts over its
array arguments, can be jitted, vmapped and differentiated, and returns finite values and
gradients at zero slip, zero speed and zero load.  See ``docs/tire.md``.
"""

from vehdyn.tire.characteristic import characteristic, global_slope
from vehdyn.tire.contact import (
    Contact,
    ContactVelocity,
    contact_geometry,
    contact_velocity,
    nominal_contact_length,
)
from vehdyn.tire.dynamics import DynamicForces, dynamic_forces
from vehdyn.tire.forces import (
    CombinedForces,
    bore_torque,
    camber_slip,
    combined_forces,
    combined_from_characteristics,
    contact_length,
    low_speed_blend,
    normalised_trail,
    rolling_radius,
    rolling_radius_exact,
    rolling_resistance_torque,
    self_aligning_torque,
    sine_step,
    slips,
    static_deflection,
    tilting_torque,
    transport_velocity,
    wheel_load,
)
from vehdyn.tire.guess import engineer_guess, load_index_capacity
from vehdyn.tire.params import (
    SHAPE_LIMIT,
    Characteristics,
    TMeasyParams,
    characteristics_at,
    load_interp_force,
    load_interp_slip,
    peak_friction,
    radial_coefficients,
    relative_friction,
)
from vehdyn.tire.wheel import WheelForces, wheel_forces

__all__ = [
    "SHAPE_LIMIT",
    "Characteristics",
    "CombinedForces",
    "Contact",
    "ContactVelocity",
    "DynamicForces",
    "TMeasyParams",
    "WheelForces",
    "bore_torque",
    "camber_slip",
    "characteristic",
    "characteristics_at",
    "combined_forces",
    "combined_from_characteristics",
    "contact_geometry",
    "contact_length",
    "contact_velocity",
    "dynamic_forces",
    "engineer_guess",
    "global_slope",
    "load_index_capacity",
    "load_interp_force",
    "load_interp_slip",
    "low_speed_blend",
    "nominal_contact_length",
    "normalised_trail",
    "peak_friction",
    "radial_coefficients",
    "relative_friction",
    "rolling_radius",
    "rolling_radius_exact",
    "rolling_resistance_torque",
    "self_aligning_torque",
    "sine_step",
    "slips",
    "static_deflection",
    "tilting_torque",
    "transport_velocity",
    "wheel_forces",
    "wheel_load",
]
