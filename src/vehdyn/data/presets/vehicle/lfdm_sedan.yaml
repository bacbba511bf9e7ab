type: VehicleData
provenance: >-
  The LFDM 24-DOF Sedan (uwsbel low-fidelity-dynamic-models, JOSS 2024, doi 10.21105/joss.06548;
  a Chrono::Vehicle sedan) as read from LFDM's parameter files, shared/reference/lfdm_sedan.md:
  masses, CG, inertia, tracks, roll-centre distances, springs/dampers, TMeasy table, spin inertia,
  rolling resistance, steering delta = 0.69 s.  vehdyn's own choices (not in the peer's data):
  the roll centres become an inclined strut k_y = h_RC / (track/2) (h_RC = h_cg - 0.41377 front,
  h_cg - 0.39577 rear); steering ratio 15 (delta = delta_sw / 15, so the peer's s maps to
  delta_sw = 10.35 s) with a 5 ms rack lag; tire trail (nL0, sy0, syE) and tread dynamics (c_x,
  d_x, c_y, d_y) from vehdyn's 205/55 R16 preset; bump/rebound stops far outside the peer's
  travel (8 cm free travel); v_N = 1 mm/s (the creep speed of the regularised tire at standstill scales with it); brake stick stiffness/damping/relaxation; unsprung bodies as point
  masses (no carrier inertia) and no aerodynamics, as in LFDM.  cz_2N = cz_N: linear vertical
  tire, undamped (d_R = 0) as in LFDM.
params:
  g: 9.81
  xi_drive: 0.5  # the peer's 4WD, fixed 50/50 front/rear split
  chassis:
    m: 1671.26
    Theta: [[296.868, 0.0, 0.0], [0.0, 1119.47, 0.0], [0.0, 0.0, 1242.33]]
    a1: 1.388
    a2: 1.388
    y_cg: 0.0
    h_cg: 0.87238
  steering: {r_pinion: 0.0075, tau: 0.005}
  aero: {rho: 1.2, A: 0.0, c_d: 0.0, c_lf: 0.0, c_lr: 0.0, c_y: 0.0, c_n: 0.0}
  front:
    kin:
      half_track: 0.7979
      k_y: 0.574770
      toe: 0.0
      camber: 0.0
      i_spring: 1.0
      i_damper: 1.0
      l_arb: 1.0
      steer_gain: 8.888888889
      s_min: -0.15
      s_max: 0.15
    spring: &spring {F_0: 0.0, F_R: 50000.0, x_R: 0.1, p5: 0.0}
    damper: &damper {p1: 10000.0, p2: 0.0, p3: 10000.0, p4: 0.0}
    bump_stop: &bump_stop {c: 1.0e6, s_0: 0.08, w: 0.01}
    rebound_stop: &rebound_stop {c: 1.0e6, s_0: 0.08, w: 0.01}
    c_arb: 0.0
    m_u: 54.543
    Theta_u: [0.0, 0.0, 0.0]
    Theta_w: 4.5
    brake: &brake {c: 20000.0, d: 50.0, tau: 0.005}
    tires: 1
    twin_spacing: 0.0
    tire: &tire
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
      v_N: 0.001
  rear:
    kin:
      half_track: 0.7979
      k_y: 0.597330
      toe: 0.0
      camber: 0.0
      i_spring: 1.0
      i_damper: 1.0
      l_arb: 1.0
      steer_gain: 0.0
      s_min: -0.15
      s_max: 0.15
    spring: *spring
    damper: *damper
    bump_stop: *bump_stop
    rebound_stop: *rebound_stop
    c_arb: 0.0
    m_u: 54.543
    Theta_u: [0.0, 0.0, 0.0]
    Theta_w: 4.5
    brake: *brake
    tires: 1
    twin_spacing: 0.0
    tire: *tire
