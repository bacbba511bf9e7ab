description: >-
  lfdm_sedan with its powertrain (automated launch clutch, 6-speed automatic shift schedule,
  4WD limited-slip axles), brakes, ABS, TCS and ESC: the peer's acc10 full-throttle standing
  start (shared/reference/lfdm_sedan.md)
model: vehicle_chassis
vehicle: lfdm_sedan
chassis: {driveline: lfdm_sedan, brakes: lfdm_sedan, abs: lfdm_sedan, tcs: lfdm_sedan, esc: lfdm_sedan}
road: {type: FlatRoad, mu: 1.0}
initial: {v: 0.0}
inputs:
  throttle: {table: {t: [0, 1, 1.5, 7.5, 8.5, 10], values: [0, 0, 1, 1, 0, 0]}}
simulation: {t_end: 10.0, dt: 0.001, method: rk4, save_every: 10}
plot: [vehicle.v_x, driveline.n_e, vehicle.a_x, tcs.tq_red]
