type: VehicleData
provenance: >-
  vehdyn's compact passenger car (Golf class), front-wheel drive: the vehdyn developers' choice
  in the range of C-segment cars, not a measured vehicle.  Kinematics: the axle-table presets
  compact_front (McPherson corner compact_front_mcpherson with compact_rack_and_pinion) and
  compact_rear (twist beam compact_rear_twist_beam, tabulated as independent arms in its
  hardpoint set's mode; the beam's own torsional roll stiffness is not modelled and neither
  preset has an anti-roll-bar geometry, so both bars are 0), tabulated over +-0.10 m.  Tires:
  the tire preset passenger_car_205_55R16.  Own choices: total mass 1250 kg (sprung 1104 kg +
  unsprung 38/35 kg), wheelbase 2.60 m, sprung CG 1.00 m behind the front axle (61.5 % front)
  and 0.53 m high; sprung inertia Ixx 400, Iyy 1600, Izz 1700 kg m^2 without products; linear
  coil springs for 1.25 Hz front and 1.4 Hz rear with the tire in series (tables' lever ratios
  0.952 / 0.977), digressive dampers at about 0.3 of critical; stops after 70 / 80 mm; steering
  rack gain of compact_rack_and_pinion (7.5 mm/rad) with a 5 ms lag; brake law as lfdm_sedan;
  drag c_d 0.30 on 2.2 m^2, no lift or side-force data.  Drive: xi_drive = 1 (front).
params:
  g: 9.81
  xi_drive: 1.0
  chassis:
    m: 1104.0
    Theta: [[400.0, 0.0, 0.0], [0.0, 1600.0, 0.0], [0.0, 0.0, 1700.0]]
    a1: 1.00
    a2: 1.60
    y_cg: 0.0
    h_cg: 0.53
  steering: {r_pinion: 0.0075, tau: 0.005}
  aero: {rho: 1.2, A: 2.2, c_d: 0.30, c_lf: 0.0, c_lr: 0.0, c_y: 0.0, c_n: 0.0}
  front:
    kin: {axle_table: compact_front, travel: [-0.10, 0.10], n_s: 21, n_u: 15}
    spring: {F_0: 0.0, F_R: 1285.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 1300.0, p2: 2.0, p3: 2900.0, p4: 2.0}
    bump_stop: {c: 5.0e5, s_0: 0.07, w: 0.02}
    rebound_stop: {c: 5.0e5, s_0: 0.08, w: 0.02}
    c_arb: 0.0
    m_u: 38.0
    Theta_u: [0.9, 0.45, 0.9]
    Theta_w: 0.9
    tire: {preset: passenger_car_205_55R16}
    tires: 1
    twin_spacing: 0.0
    brake: {c: 20000.0, d: 50.0, tau: 0.005}
  rear:
    kin: {axle_table: compact_rear, travel: [-0.10, 0.10], n_s: 21}
    spring: {F_0: 0.0, F_R: 932.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 650.0, p2: 2.0, p3: 1450.0, p4: 2.0}
    bump_stop: {c: 5.0e5, s_0: 0.07, w: 0.02}
    rebound_stop: {c: 5.0e5, s_0: 0.08, w: 0.02}
    c_arb: 0.0
    m_u: 35.0
    Theta_u: [0.7, 0.35, 0.7]
    Theta_w: 0.9
    tire: {preset: passenger_car_205_55R16}
    tires: 1
    twin_spacing: 0.0
    brake: {c: 20000.0, d: 50.0, tau: 0.005}
