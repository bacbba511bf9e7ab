type: WheelAbsParams
provenance: >
  Reset after braking (demand below 10 N m) with 0.2 s; CG - axle distances for the wheel references; slip limit 0.25 on a wheel the ESC brakes (past the force peak, to take its side force too); yaw-moment build-up delay on the front axle: the torque difference rises at most 2 kN m/s (engineer's choice).
  The ABS law of abs/basic (tuned on the pitch-plane compact car, section 3.3.5) on four
  channels: gradients halved to per-wheel values (first build-up 25 kN m/s, pulsed 5 kN m/s at
  a_mu = 9.5 m/s^2, release 10 kN m/s), 'nu' unused (the hydraulics set the distribution);
  valve dead time 6 ms and a 5 ms wheel-speed differentiator (typical of solenoid valves and
  ECU filters; engineer's choice); reference slope margin 10 % + 0.5 m/s^2 (the measured wheel
  acceleration lags and the estimate sees neither the aerodynamic drag nor the rolling
  resistance, about 0.35 m/s^2 at 100 km/h); select-low on the rear axle;
  the ECU's car: 1500 kg, wheel
  inertia 1 kg m^2, rolling radius 0.30 m, track 1.55 m, front wheel load share 0.296
  (a1 = 1.1 m, a2 = 1.6 m), load transfer h / (2 L) = 0.1 (h = 0.55 m, L = 2.7 m).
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
  m: 1500.0
  Theta: 1.0
  r_D: 0.30
  track: 1.55
  a1: 1.1
  a2: 1.6
  share_f: 0.2963
  chi: 0.1
  M_off: 10.0
  s_esc: 0.25
  rate_gma: 2000.0
  tau_reset: 0.2
