type: DrivelineParams
provenance: >
  driveline/lfdm_sedan (the LFDM Sedan's engine, gears, shift speeds and 4WD limited-slip axles,
  shared/reference/lfdm_sedan.md) with a torque converter instead of the automated launch clutch
  (LFDM has neither: its engine speed is the mean wheel speed times the ratio).  Converter data
  are vehdyn's choice, a typical passenger-car converter: stall torque ratio 2.0 falling to the
  coupling point at nu = 0.85, capacity factor K = 110 rpm/sqrt(N m) at stall rising to 250 at
  nu = 0.95 (stall speed about 2300 rpm at the 444 N m full load), reverse-flow capacity 90 ->
  150 rpm/sqrt(N m) (converted to rad/s/sqrt(N m)); lock-up clutch (600 N m) closing from
  1400 to 1700 rpm turbine speed in gears 3 to 6, open during shifts; half the engine torque cut
  during a shift.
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
    type: TorqueConverterParams
    nu: [0.0, 0.2, 0.4, 0.6, 0.8, 0.85, 0.9, 0.95]
    K: [11.519, 11.729, 12.147, 12.776, 14.661, 15.917, 18.85, 26.18]
    TR: [2.0, 1.8, 1.55, 1.3, 1.05, 1.0, 1.0, 1.0]
    nu_r: [0.0, 0.5, 0.9]
    K_r: [9.4248, 10.472, 15.708]
    M_lockup: 600.0
    gear_lu: 3.0
    omega_lu0: 146.608
    omega_lu1: 178.024
    shift_cut: 0.5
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
