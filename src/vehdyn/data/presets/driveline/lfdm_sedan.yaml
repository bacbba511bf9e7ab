type: DrivelineParams
provenance: >
  LFDM Sedan (uwsbel low-fidelity-dynamic-models, JOSS 2024, doi 10.21105/joss.06548) as read in
  shared/reference/lfdm_sedan.md: full-throttle torque and loss maps (rpm converted to rad/s, the
  two LFDM grids merged, both piecewise linear so the merge is exact), 'additive' throttle law
  (T = map x throttle + losses), overall gear ratios = 1 / (LFDM wheel/crank ratios) with a final
  drive of 1, shift rpm (up 4500; down 1200..2000 per gear), 4WD fixed 50/50 (open centre) with
  LFDM's limited-slip rule in each axle (bias 1 up to 0.25 rad/s, 2 from 0.5 rad/s: kind 'bias').
  vehdyn's choices where LFDM has none (LFDM's engine speed is the mean wheel speed times the
  ratio, without engine inertia, clutch or shift time): engine inertia 0.2 kg m^2, idle 800 rpm
  with a PI idle controller, rev limiter 6600 rpm (fuel cut over 200 rpm; the map ends at 6500),
  an automated launch clutch (700 N m, engagement 1000 -> 2500 rpm engine speed, closed above
  1150 rpm input speed), gear shifts of 0.2 s with the torque ramped over 20 % of it, efficiency
  1 (LFDM has none), small gearbox inertias, driveline stiffness 3e4 N m/rad with 100 N m s/rad.
params:
  engine:
    throttle_law: additive
    speeds: [-5.23599, -1.0472, 0, 5.23599, 104.72, 125.664, 146.608, 157.08, 167.552, 209.44, 314.159, 366.519, 418.879, 471.239, 481.711, 502.655, 523.599, 544.543, 575.959, 596.903, 628.319, 649.262, 680.678]
    T_full: [125.568, 125.568, 127.138, 134.989, 284.16, 355.2, 405.96, 426.24, 444, 444, 444, 444, 444, 444, 443.16, 436.8, 424, 407.64, 385.44, 371.88, 353.28, 336.48, 293.52]
    T_drag: [30, 6, 0, -10, -10, -11, -12, -12.5, -13, -15, -15, -20, -20, -30, -34, -42, -50, -54, -60, -64, -70, -82, -100]
    part_throttle: [0.0]
    part_load: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
    J: 0.2
    omega_idle: 83.7758
    k_p: 0.01
    k_i: 0.05
    a_idle_max: 0.3
    omega_cut: 691.15
    d_omega_cut: 20.944
  coupling:
    type: ClutchParams
    launch: auto
    M_max: 700.0
    omega_l0: 104.72
    omega_l1: 261.799
    omega_s0: 94.2478
    omega_s1: 120.428
    contact: {c: 2.0e4, d: 40.0, w: 0.05, tau: 1.0e-3}
  gearbox:
    ratios: [18.8679, 9.4518, 6.37755, 4.70367, 3.9185, 3.33556]
    final_drive: 1.0
    efficiency: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    J_gear: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
    J_in: 0.02
    J_out: 0.2
    shift_throttle: [0.0]
    omega_up: [[471.239], [471.239], [471.239], [471.239], [471.239]]
    omega_down: [[125.664], [146.608], [167.552], [188.496], [209.44]]
    t_shift: 0.2
    ramp: 0.2
  split: fixed
  xi: 0.5
  front:
    kind: bias
    c_v: 0.0
    T_pre: 0.0
    kappa: 0.0
    tbr: 2.0
    dw0: 0.25
    dw1: 0.5
    contact: {c: 2.0e4, d: 100.0, w: 0.05, tau: 1.0e-3}
  rear:
    kind: bias
    c_v: 0.0
    T_pre: 0.0
    kappa: 0.0
    tbr: 2.0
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
  k: 3.0e4
  d: 100.0
