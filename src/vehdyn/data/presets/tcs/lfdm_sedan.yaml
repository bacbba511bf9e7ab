type: TcsParams
provenance: >
  The thresholds and gains of tcs/midsize_fwd on the LFDM Sedan (4WD: all wheels driven;
  rolling radius 0.3165 m, track 1.5958 m, shared/reference/lfdm_sedan.md).  The slip reference
  is the vehicle's v_x (an ideal reference: with four driven wheels a production TCS needs the
  ABS's reference speed estimate).  Engine torque reduction to a slip of 12 %, just below the
  force peak of the sedan's tire (sMx = 0.139; tcs/midsize_fwd holds 8 %), slip speeds referred to at
  least 3 m/s (a launch may spin the wheels by 0.36 m/s).
params:
  enabled: true
  driven: [1.0, 1.0, 1.0, 1.0]
  r_D: 0.3165
  track: 1.5958
  v_0: 3.0
  tau_s: 0.01
  s_brake: 0.05
  k_brake: 5000.0
  M_brake_max: 1500.0
  v_brake_max: 15.0
  s_engine: 0.12
  k_p: 2.0
  k_i: 10.0
