type: TMeasyParams
provenance: 'Engineer''s guess, not a measured tire: vehdyn.tire.engineer_guess(205, 55, 16, load_index=91,
  pressure_bar=2.5, kind=''car'', nominal_load=3800) -- per-load patterns of Rill (Tyre Colloquium 2015,
  passenger car, 70 series) as quoted in shared/reference/facts.md; nominal load 3.8 kN chosen by vehdyn
  (about 63 % of the LI-91 maximum load); stiffness, damping, rolling resistance and v_N by the rules
  documented in vehdyn/tire/guess.py.'
params:
  r0: 0.31595
  b: 0.205
  Fz_N: 3800.0
  cz_N: 210643.015521
  cz_2N: 231707.317073
  d_R: 1428.238812
  dF0x_N: 70968.04
  sMx_N: 0.17
  FMx_N: 4257.9
  sSx_N: 0.9
  FSx_N: 3331.08
  dF0x_2N: 153335.32
  sMx_2N: 0.15
  FMx_2N: 8147.2
  sSx_2N: 0.95
  FSx_2N: 6266.2
  dF0y_N: 56946.04
  sMy_N: 0.18197
  FMy_N: 3831.92
  sSy_N: 0.82534
  FSy_N: 3189.758
  dF0y_2N: 76383.8
  sMy_2N: 0.24472
  FMy_2N: 6840.228
  sSy_2N: 0.91309
  FSy_2N: 5835.432
  nL0_N: 0.178
  sy0_N: 0.19107
  syE_N: 0.82534
  nL0_2N: 0.19
  sy0_2N: 0.25695
  syE_2N: 0.91309
  c_x: 189578.713969
  d_x: 1354.946306
  c_y: 168514.412417
  d_y: 1277.455628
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
