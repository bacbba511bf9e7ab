type: StraightLineParams
provenance: >
  vehdyn's mid-size car on the straight-line rig (engineer's choice): 1500 kg, CG 1.1 m behind
  the front and 1.6 m ahead of the rear axle, wheel spin inertia 1 kg m^2, rolling radius 0.30 m,
  drag area 0.70 m^2 (c_w 0.31 x 2.25 m^2), dry road; tire: the tire/passenger_car_205_55R16
  preset (engineer's guess TMeasy data); brake contact 1e5 N m/rad, 450 N m s/rad (damping
  ratio 0.7 on the wheel), 5 % blend, 1 ms relaxation (the elements.friction defaults for a
  wheel brake at dt = 1 ms).
params:
  m: 1500.0
  a1: 1.1
  a2: 1.6
  J_w: 1.0
  r: 0.30
  cwA: 0.70
  rho: 1.2
  g: 9.81
  mu: [1.0, 1.0, 1.0, 1.0]
  tire:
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
  brake:
    c: 1.0e5
    d: 450.0
    w: 0.05
    tau: 1.0e-3
