type: AbsParams
provenance: >
  Engineer's choice for the ABS law of section 3.3.5 with the compact car of
  pitch_plane/compact_car, tuned by a few braking runs from 100 km/h: fixed brake distribution
  70 % front; slip band 3 % (hold) to 6.5 % (decrease) against the reference speed, below the
  peak slip of the dry-road tire (about 13 % brake slip); wheel deceleration threshold 13 m/s^2
  (Eq. (3.36) with mu g for mu = 1 and a 30 % margin); hold while the wheel re-accelerates faster
  than 10 m/s^2; a held wheel decelerating 0.5 m/s^2 faster than the reference is released; brake
  torque rises at most 50 kN m/s and falls with 20 kN m/s per axle (decrement slower than
  increment, as in the notes); no control below 2 m/s; reference speed falling at most 9.5 m/s^2
  (about the dry-road deceleration).  Not a production ABS.
params:
  enabled: true
  nu: 0.7
  s_hold: 0.03
  s_dec: 0.065
  a_dec: 13.0
  a_acc: 10.0
  rate_inc: 50000.0
  rate_dec: 20000.0
  tau_b: 0.02
  v_min: 2.0
  a_ref: 9.5
  tau_ref: 0.02
  a_slip: 0.5
