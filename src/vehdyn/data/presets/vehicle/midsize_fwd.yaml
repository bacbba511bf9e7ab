type: VehicleData
provenance: >-
  vehdyn's mid-size passenger car (Mondeo class), front-wheel drive: the vehdyn developers'
  choice in the range of C/D-segment cars, not a measured vehicle.  Kinematics: the axle-table
  presets midsize_front (McPherson front corner midsize_front_mcpherson with the rack
  midsize_rack_and_pinion and a front anti-roll bar) and midsize_rear (multi-link rear corner
  midsize_rear_multi_link; its bar geometry is in the table, the bar is not fitted here:
  c_arb = 0), both of vehdyn/data/kinematics/axle_tables.yaml, tabulated over +-0.10 m of
  travel.  Tires: the tire preset passenger_car_205_55R16 (an engineer's guess after Rill 2015;
  205/55 R16 is a Mondeo fitment) on both axles.  Own choices: total mass 1500 kg (sprung
  1330 kg + 4 unsprung bodies 45/40 kg), wheelbase 2.70 m with the sprung CG 1.10 m behind the
  front axle (59 % front, FWD) and 0.55 m high, the mass and wheelbase of vehdyn's other
  mid-size presets (straight_line/midsize, planar_single_track/midsize_car); sprung inertia
  Ixx 500, Iyy 2100, Izz 2200 kg m^2 without products (the yaw inertia of
  planar_single_track/midsize_car, 2600 kg m^2, less the unsprung bodies); linear coil springs
  for body frequencies of 1.2 Hz front and 1.35 Hz rear with the tire in series (spring rates
  from the tables' lever ratios 0.952 / 0.920); digressive dampers at about 0.3 of critical
  (rebound 2.25 x compression); front bar 450 N m/rad (about 45 % of the front roll stiffness);
  bump stops after 70 mm and rebound stops after 80 mm of spring travel; steering: the rack's
  8 mm per steering-wheel radian (overall ratio about 16) with a 5 ms lag; brake stick-slip law
  as lfdm_sedan; drag c_d 0.31 on 2.25 m^2, no lift or side-force data (zero).  Drive: xi_drive
  = 1 (all drive torque on the front axle; the vehicle takes per-wheel M_drive, see
  vehdyn.models.vehicle.drive_torques and the powertrain preset driveline/midsize_fwd).
params:
  g: 9.81
  xi_drive: 1.0
  chassis:
    m: 1330.0
    Theta: [[500.0, 0.0, 0.0], [0.0, 2100.0, 0.0], [0.0, 0.0, 2200.0]]
    a1: 1.10
    a2: 1.60
    y_cg: 0.0
    h_cg: 0.55
  steering: {r_pinion: 0.008, tau: 0.005}
  aero: {rho: 1.2, A: 2.25, c_d: 0.31, c_lf: 0.0, c_lr: 0.0, c_y: 0.0, c_n: 0.0}
  front:
    kin: {axle_table: midsize_front, travel: [-0.10, 0.10], n_s: 21, n_u: 15}
    spring: {F_0: 0.0, F_R: 1383.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 1600.0, p2: 2.0, p3: 3600.0, p4: 2.0}
    bump_stop: {c: 5.0e5, s_0: 0.07, w: 0.02}
    rebound_stop: {c: 5.0e5, s_0: 0.08, w: 0.02}
    c_arb: 450.0
    m_u: 45.0
    Theta_u: [1.0, 0.5, 1.0]
    Theta_w: 1.0
    tire: {preset: passenger_car_205_55R16}
    tires: 1
    twin_spacing: 0.0
    brake: {c: 20000.0, d: 50.0, tau: 0.005}
  rear:
    kin: {axle_table: midsize_rear, travel: [-0.10, 0.10], n_s: 21}
    spring: {F_0: 0.0, F_R: 1270.0, x_R: 0.05, p5: 0.0}
    damper: {p1: 1200.0, p2: 2.0, p3: 2700.0, p4: 2.0}
    bump_stop: {c: 5.0e5, s_0: 0.07, w: 0.02}
    rebound_stop: {c: 5.0e5, s_0: 0.08, w: 0.02}
    c_arb: 0.0
    m_u: 40.0
    Theta_u: [0.8, 0.4, 0.8]
    Theta_w: 1.0
    tire: {preset: passenger_car_205_55R16}
    tires: 1
    twin_spacing: 0.0
    brake: {c: 20000.0, d: 50.0, tau: 0.005}
