type: VehicleData
provenance: >-
  vehdyn's mid-size passenger car (Mondeo class) as the rear-wheel-driven car of sections 6.1.1
  and 6.3: the preset midsize_fwd (all its sources and choices) with these changes, the vehdyn
  developers' choice: rear axle the semi-trailing arm of section 6.3 (axle-table preset
  sedan_rear, corner sedan_rear_semi_trailing_arm, no bar), the sprung CG 1.20 m behind the
  front axle (55.6 % front, the planar_single_track/midsize_car preset's axle loads), springs
  re-tuned for 1.2 / 1.35 Hz with the semi-trailing arm's lever ratios (spring 0.796, damper
  1.124), dampers at about 0.3 of critical; drive xi_drive = 0 (all drive torque on the rear
  axle).  The front anti-roll bar is that of midsize_fwd (450 N m/rad): set front.c_arb = 0
  for the car without it (section 6.1.1).
params:
  preset: midsize_fwd
  xi_drive: 0.0
  chassis: {a1: 1.20, a2: 1.50}
  front:
    spring: {F_0: 0.0, F_R: 1285.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 1550.0, p2: 2.0, p3: 3500.0, p4: 2.0}
  rear:
    kin: {axle_table: sedan_rear, travel: [-0.10, 0.10], n_s: 21}
    spring: {F_0: 0.0, F_R: 1870.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 850.0, p2: 2.0, p3: 1900.0, p4: 2.0}
