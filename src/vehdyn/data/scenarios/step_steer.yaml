description: Step steer of 2 degrees at 0.5 s, compact car at 20 m/s (single-track with tire lag).
model: single_track_lag
preset: compact_car
x0: {v_y: 0.0, r: 0.0, F_y1: 0.0, F_y2: 0.0}
inputs:
  delta: {step: {t: 0.5, before: 0.0, after: 0.0349066}}
simulation: {t_end: 5.0, dt: 0.001, method: rk4, save_every: 10}
plot: [v_y, r, F_y1, F_y2, a_y]
