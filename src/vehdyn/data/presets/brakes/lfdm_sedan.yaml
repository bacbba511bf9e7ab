type: BrakeSystemParams
provenance: >
  Hydraulics for the LFDM Sedan (shared/reference/lfdm_sedan.md: brake torque = brake x 2000 N m
  on every wheel, no front/rear bias).  The peer's equal distribution is kept (the same calliper
  on every wheel: one 51.5 mm piston, 20.8 cm^2, pad friction 0.4, effective radius 120 mm:
  200 N m per MPa), no proportioning valve (k_valve = 1); a 30 mm master cylinder (7.0 cm^2)
  behind the booster of brakes/midsize (pedal ratio 4, gain 5) with a run-out of 10 kN:
  2000 N m per wheel at a 290 N foot force, 2950 N m at 500 N (the front wheels of a 1 g stop
  carry about 7.5 kN each, 2600 N m at mu = 1.1).  Pressure time constant 80 ms; parking brake
  800 N m per rear wheel.  Engineer's choices where the peer has none (its brake is an ideal
  torque).
params:
  i_pedal: 4.0
  gain: 5.0
  F_runout: 10000.0
  A_mc: 7.0e-4
  tau_p: 0.08
  p_knee: 1.0e7
  k_valve: 1.0
  mu_pad_f: 0.4
  A_piston_f: 2.0833e-3
  r_eff_f: 0.12
  mu_pad_r: 0.4
  A_piston_r: 2.0833e-3
  r_eff_r: 0.12
  M_park: 800.0
