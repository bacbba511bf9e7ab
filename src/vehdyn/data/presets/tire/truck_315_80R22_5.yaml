type: TMeasyParams
provenance: 'Engineer''s guess, not a measured tire: vehdyn.tire.engineer_guess(315, 80, 22.5, load_index=156,
  pressure_bar=8.5, kind=''truck'', nominal_load=35000) -- per-load patterns of Rill (Tyre Colloquium
  2015, truck, 80 series) as quoted in shared/reference/facts.md; nominal load 35 kN chosen by vehdyn
  (about 89 % of the LI-156 maximum load); stiffness, damping, rolling resistance and v_N by the rules
  documented in vehdyn/tire/guess.py.'
params:
  r0: 0.53775
  b: 0.315
  Fz_N: 35000.0
  cz_N: 868055.555556
  cz_2N: 954861.111111
  d_R: 8799.201909
  dF0x_N: 619031.0
  sMx_N: 0.12
  FMx_N: 30963.8
  sSx_N: 0.9
  FSx_N: 19038.95
  dF0x_2N: 966322.0
  sMx_2N: 0.15
  FMx_2N: 52353.0
  sSx_2N: 0.95
  FSx_2N: 35255.5
  dF0y_N: 208180.0
  sMy_N: 0.38786
  FMy_N: 27038.55
  sSy_N: 0.82534
  FSy_N: 24898.65
  dF0y_2N: 385420.0
  sMy_2N: 0.38786
  FMy_2N: 51133.6
  sSy_2N: 0.91309
  FSy_2N: 46776.1
  nL0_N: 0.178
  sy0_N: 0.40726
  syE_N: 0.82534
  nL0_2N: 0.19
  sy0_2N: 0.40726
  syE_2N: 0.91309
  c_x: 781250.0
  d_x: 8347.655888
  c_y: 694444.444444
  d_y: 7870.245447
  f_r: 0.015
  v_N: 0.01
  # TMeasy options (docs/tire.md): vehdyn's defaults; LFDM/Chrono: two_parabolas, plain,
  # coulomb_blend (the three speeds are LFDM's, used by coulomb_blend only)
  transition: cubic
  combined_slip: normalised
  low_speed: regularised
  v_coulomb: 1.0
  v_blend_begin: 1.0
  v_blend_end: 3.0
