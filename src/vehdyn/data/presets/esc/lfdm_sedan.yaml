type: EscParams
provenance: >
  ESC for the LFDM Sedan (shared/reference/lfdm_sedan.md): wheelbase 2.776 m, steering ratio 15
  (the vehicle preset's delta = delta_sw / 15), understeer gradient 0 (a symmetric car with the
  same tire front and rear: the linear single-track gradient vanishes); thresholds and gains as
  esc/midsize (engineer's choice).
params:
  enabled: true
  L: 2.776
  EG: 0.0
  i_s: 15.0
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
