type: AbsParams
provenance: >
  Engineer's choice for the ABS law of section 3.3.5 with the compact car of
  pitch_plane/compact_car, one parameter set tuned by braking runs from 100 km/h with the full
  5000 N m panic demand on mu = 1.0, 0.5 and 0.1: fixed brake distribution 70 % front; wheel
  deceleration threshold -a: 10 m/s^2 beyond the reference's slope (Eq. (3.36) with the observed
  deceleration in place of mu g); +a: 10 m/s^2; slip thresholds 10 % (hold) and 12.5 % (decrease)
  on the dry road, below the dry tire's peak slip of about 13 %, scaled with the friction
  estimate (about 1.0 % / 1.3 % on ice, peak 1.5 %), never below 0.5 %; first build-up
  50 kN m/s, pulsed build-up after a cycle 10 kN m/s mean at a_mu = 9.5 m/s^2 (scaled with the
  friction estimate), release 20 kN m/s per axle (decrement slower than increment, as in the
  notes); no control below 2 m/s; reference speed falling at most with the deceleration estimate
  (no margin, floor 0.002 m/s^2: the estimate is exact in the model, a floor of 0.02 m/s^2 already
  let the reference drift 1 % below the car on ice), ceiling 9.5 m/s^2; estimate time constant
  10 ms, friction estimate decaying with 20 ms while a wheel is released.  Not a production ABS.
params:
  enabled: true
  nu: 0.7
  a_dec: 10.0
  a_acc: 10.0
  s_hold: 0.1
  s_dec: 0.125
  s_min: 0.005
  rate_inc: 50000.0
  rate_pulse: 10000.0
  rate_dec: 20000.0
  tau_b: 0.02
  v_min: 2.0
  a_max: 9.5
  a_min: 0.002
  a_margin: 0.0
  tau_ref: 0.02
  tau_a: 0.01
  tau_c: 0.005
  tau_mu: 0.02
