type: WheelAbsParams
provenance: >
  Reset after braking (demand below 10 N m) with 0.2 s; CG - axle distances for the wheel references; slip limit 0.25 on a wheel the ESC brakes (past the force peak, to take its side force too); yaw-moment build-up delay on the front axle: the torque difference rises at most 2 kN m/s (engineer's choice).
  The law and modulator of wheel_abs/midsize (abs/basic on four channels, 6 ms valve dead time,
  5 ms differentiator, select-low on the rear axle) with what the ECU knows of the LFDM Sedan
  (shared/reference/lfdm_sedan.md): mass 1889.43 kg (sprung 1671.26 + 4 x 54.543 unsprung),
  wheel spin inertia 4.5 kg m^2, rolling radius 0.3165 m (r0 0.3266 m less the static deflection
  4633.8 / 456715.6 m), track 1.5958 m, CG mid-wheelbase (front wheel load share 0.25), load
  transfer h / (2 L) = 0.87238 / (2 x 2.776) = 0.157.
params:
  law:
    enabled: true
    nu: 0.7
    a_dec: 10.0
    a_acc: 10.0
    s_hold: 0.1
    s_dec: 0.125
    s_min: 0.005
    rate_inc: 25000.0
    rate_pulse: 5000.0
    rate_dec: 10000.0
    tau_b: 0.02
    v_min: 2.0
    a_max: 9.5
    a_min: 0.5
    a_margin: 0.1
    tau_ref: 0.02
    tau_a: 0.01
    tau_c: 0.005
    tau_mu: 0.02
  select_low: 1.0
  t_dead: 0.006
  tau_d: 0.005
  m: 1889.43
  Theta: 4.5
  r_D: 0.3165
  track: 1.5958
  a1: 1.388
  a2: 1.388
  share_f: 0.25
  chi: 0.157
  M_off: 10.0
  s_esc: 0.25
  rate_gma: 2000.0
  tau_reset: 0.2
