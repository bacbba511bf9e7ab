# Axle-table presets for the full vehicle (vehdyn.io.kinematics.axle_table_preset): which
# hardpoint set, steering box (rack range of the table) and anti-roll bar each axle uses.
# Anti-roll-bar layouts are the vehdyn developers' own choice (representative proportions:
# bar axis behind the wheel centre, 0.2 m lever along x, near-vertical 0.2 m drop link to the
# strut tube / wheel carrier); not the data of a particular vehicle.  Frame: vehicle axes of
# the hardpoint set (x forward, y left, z up), left side, design position, metres.
format: vehdyn-axle-presets/1
presets:
  midsize_front:
    hardpoints: midsize_front_mcpherson
    steering: midsize_rack_and_pinion
    anti_roll_bar:
      bar_pivot: [-0.21, 0.40, 0.137]
      lever_end: [-0.0105, 0.655, 0.137]
      link_point: [-0.0105, 0.6731, 0.3366]
  midsize_front_double_wishbone:
    hardpoints: midsize_front_double_wishbone
    steering: midsize_rack_and_pinion
  midsize_rear:
    hardpoints: midsize_rear_multi_link
    anti_roll_bar:
      bar_pivot: [-0.25, 0.45, 0.10]
      lever_end: [-0.05, 0.66, 0.10]
      link_point: [-0.05, 0.68, 0.30]
  sedan_rear:
    hardpoints: sedan_rear_semi_trailing_arm
  sedan_rear_trailing_arm:
    hardpoints: sedan_rear_trailing_arm
  sedan_rear_single_wishbone:
    hardpoints: sedan_rear_single_wishbone
  compact_front:
    hardpoints: compact_front_mcpherson
    steering: compact_rack_and_pinion
  compact_rear:
    hardpoints: compact_rear_twist_beam
  coach_rear:
    hardpoints: coach_rear_solid_axle
  coach_rear_watt:
    hardpoints: coach_rear_watt_axle
  coach61_front:
    hardpoints: coach_front_double_wishbone
    steering: coach_rack_and_pinion
    anti_roll_bar:
      bar_pivot: [-0.40, 0.55, 0.28]
      lever_end: [-0.05, 0.80, 0.28]
      link_point: [-0.05, 0.82, 0.60]
  coach61_rear:
    hardpoints: coach61_rear_solid_axle
