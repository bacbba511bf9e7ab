type: EscParams
provenance: >
  Engineer's choice for a mid-size car: wheelbase 2.7 m, understeer gradient 2.5e-3 rad/(m/s^2)
  (0.14 deg/(m/s^2) at the road wheels, a mildly understeering car; replace by
  vehdyn.control.esc.esc_params_from_single_track for a given car), steering ratio 16; reference
  saturated at 85 % of mu_peak g / v with the peak coefficient mu_peak = 1
  (a physical coefficient, not a relative road friction: docs/conventions.md); yaw error filter 20 ms, dead band 0.05 rad/s,
  side-slip limit 4 deg (5 rad/s per rad beyond); 6 kN m of brake torque per rad/s of demand up
  to 2.5 kN m on one wheel, engine reduction 2 per rad/s; inactive below 5 m/s.
params:
  enabled: true
  L: 2.7
  EG: 0.0025
  i_s: 16.0
  mu_peak: 1.0
  k_mu: 0.85
  g: 9.81
  tau_e: 0.02
  e_thr: 0.05
  beta_max: 0.07
  k_beta: 5.0
  k_M: 6000.0
  M_max: 2500.0
  k_red: 2.0
  v_min: 5.0
