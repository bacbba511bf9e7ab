type: DrivelineParams
provenance: >
  vehdyn's mid-size front-wheel-drive car (engineer's choice, not a measured car): a 1.8 l
  turbo petrol engine in the manner of the 2015-2020 European C/D segment, 250 N m from 1500 to
  4500 rpm, 130 kW at 5500 rpm, drag 12..48 N m, part-load map progressive at low speed ('map'
  law); 6-speed automated manual gearbox (ratios 3.62 / 2.05 / 1.32 / 0.98 / 0.78 / 0.64,
  final drive 3.94, efficiencies 0.95..0.975), shift lines at 1800 / 6000 rpm up and
  1000 / 3000 rpm down at zero / full throttle (hysteresis checked), 0.3 s shifts; automated
  launch clutch 400 N m (engagement 900 -> 2200 rpm, closed above 900 rpm input speed); open
  front and rear differentials, FWD; driveline stiffness 2e4 N m/rad (two half-shafts of about
  1e4 N m/rad), 100 N m s/rad.
params:
  engine:
    throttle_law: map
    speeds: [0, 83.7758, 104.72, 130.9, 157.08, 209.44, 418.879, 471.239, 523.599, 575.959, 628.319, 680.678, 733.038]
    T_full: [60, 150, 190, 230, 250, 250, 250, 250, 245, 225, 205, 175, 100]
    T_drag: [0, -12, -13, -14.25, -15.5, -18, -28, -31, -34, -37, -40, -44, -48]
    part_throttle: [0, 0.25, 0.5, 0.75, 1]
    part_load: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0.455861, 0.455861, 0.445449, 0.432768, 0.420448, 0.39685, 0.31498, 0.297302, 0.280616, 0.264866, 0.25, 0.25, 0.25], [0.675175, 0.675175, 0.66742, 0.657851, 0.64842, 0.629961, 0.561231, 0.545254, 0.529732, 0.514651, 0.5, 0.5, 0.5], [0.849574, 0.849574, 0.845511, 0.840458, 0.835436, 0.825482, 0.786836, 0.777461, 0.768197, 0.759044, 0.75, 0.75, 0.75], [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]]
    J: 0.18
    omega_idle: 78.5398
    k_p: 0.01
    k_i: 0.05
    a_idle_max: 0.3
    omega_cut: 712.094
    d_omega_cut: 20.944
  coupling:
    type: ClutchParams
    launch: auto
    M_max: 400.0
    omega_l0: 94.2478
    omega_l1: 230.383
    omega_s0: 73.3038
    omega_s1: 94.2478
    contact: {c: 2.0e4, d: 40.0, w: 0.05, tau: 1.0e-3}
  gearbox:
    ratios: [3.62, 2.05, 1.32, 0.98, 0.78, 0.64]
    final_drive: 3.94
    efficiency: [0.95, 0.96, 0.97, 0.975, 0.975, 0.97]
    J_gear: [0.004, 0.004, 0.004, 0.004, 0.004, 0.004]
    J_in: 0.015
    J_out: 0.15
    shift_throttle: [0.0, 1.0]
    omega_up: [[188.496, 628.319], [188.496, 628.319], [188.496, 628.319], [188.496, 628.319], [188.496, 628.319]]
    omega_down: [[104.72, 314.159], [104.72, 314.159], [104.72, 314.159], [104.72, 314.159], [104.72, 314.159]]
    t_shift: 0.3
    ramp: 0.25
  split: fixed
  xi: 1.0
  front:
    kind: open
    c_v: 0.0
    T_pre: 0.0
    kappa: 0.0
    tbr: 1.0
    dw0: 0.25
    dw1: 0.5
    contact: {c: 2.0e4, d: 100.0, w: 0.05, tau: 1.0e-3}
  rear:
    kind: open
    c_v: 0.0
    T_pre: 0.0
    kappa: 0.0
    tbr: 1.0
    dw0: 0.25
    dw1: 0.5
    contact: {c: 2.0e4, d: 100.0, w: 0.05, tau: 1.0e-3}
  centre:
    kind: open
    c_v: 0.0
    T_pre: 0.0
    kappa: 0.0
    tbr: 1.0
    dw0: 0.25
    dw1: 0.5
    contact: {c: 2.0e4, d: 100.0, w: 0.05, tau: 1.0e-3}
  k: 2.0e4
  d: 100.0
