description: >-
  lfdm_sedan with its chassis systems: panic stop with ABS from 100 km/h on mu = 0.5 (500 N on
  the pedal within 0.1 s)
model: vehicle_chassis
vehicle: lfdm_sedan
road: {type: FlatRoad, mu: 0.5}
initial: {v: 27.7778}
inputs:
  F_pedal: {table: {t: [0, 0.1, 0.2, 10], values: [0, 0, 500, 500]}}
simulation: {t_end: 8.0, dt: 0.001, method: rk4, save_every: 10}
plot: [vehicle.v_x, "vehicle.omega[fl]", "vehicle.omega[rl]", "abs.M_brake[fl]", vehicle.x]
