type: StraightLineParams
provenance: >
  The LFDM Sedan (shared/reference/lfdm_sedan.md) on the straight-line rig: total mass
  1889.43 kg (sprung 1671.26 + 4 x 54.543), CG midway (1.388 / 1.388 m), wheel spin inertia
  4.5 kg m^2, no aerodynamics (as LFDM), the peer's TMeasy table (trail, tread dynamics and v_N
  as in vehicle/lfdm_sedan); rolling radius 0.3214 m = LFDM's r_eff = k r0 + (1 - k) r_stat at the
  static load 4633.8 N (k = 0.485, r_stat = 0.3165 m).  Static axle loads (the rig has no pitch,
  no load transfer, no suspension).  Brake contact as straight_line/midsize.
params:
  m: 1889.432
  a1: 1.388
  a2: 1.388
  J_w: 4.5
  r: 0.3214
  cwA: 0.0
  rho: 1.2
  g: 9.81
  mu: [1.0, 1.0, 1.0, 1.0]
  tire:
    r0: 0.3266
    b: 0.245
    Fz_N: 3580.65
    cz_N: 456715.6
    cz_2N: 456715.6
    d_R: 0.0
    dF0x_N: 65791.2
    sMx_N: 0.13913
    FMx_N: 4043.27
    sSx_N: 0.66667
    FSx_N: 2869.86
    dF0x_2N: 139408.3
    sMx_2N: 0.13913
    FMx_2N: 7802.95
    sSx_2N: 0.66667
    FSx_2N: 5508.26
    dF0y_N: 57228.1
    sMy_N: 0.14852
    FMy_N: 3583.87
    sSy_N: 0.96524
    FSy_N: 2984.83
    dF0y_2N: 92029.2
    sMy_2N: 0.18504
    FMy_2N: 6543.06
    sSy_2N: 1.0714
    FSy_2N: 5538.26
    nL0_N: 0.178
    sy0_N: 0.19107
    syE_N: 0.96524
    nL0_2N: 0.19
    sy0_2N: 0.25695
    syE_2N: 1.0714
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
  brake:
    c: 1.0e5
    d: 450.0
    w: 0.05
    tau: 1.0e-3
