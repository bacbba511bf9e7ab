type: PitchPlaneParams
provenance: >
  Engineer's choice for a compact passenger car in the planar model of section 3.4 (values per
  axle, both sides together): chassis 1200 kg, wheel bodies 2 x 25 kg and wheels 2 x 15 kg per
  axle, wheelbase 2.6 m, chassis centre of gravity 0.25 m above the wheel centres (h = 0.55 m as in
  Fig. 3.4), loaded radius 0.30 m.  Spring rates give body frequencies of about 1.25 Hz (front) and
  1.4 Hz (rear), dampers about 35 % of critical.  Tires: two per axle, the vehdyn tire preset
  tire/passenger_car_205_55R16 (an engineer's guess after Rill 2015, see that file) with one change:
  the slip regularisation speed v_N = 1 mm/s instead of 10 mm/s, as in vehicle/lfdm_sedan: with
  the dynamic tire (tread deflection states) a braked car at rest creeps only with v_N F_x / G_x
  (0.7 mm in 60 s on a 20 % grade, tests/pitch/test_standstill.py); the patch spring bounds
  the stiffness, so RK4 stays stable down to standstill at dt = 1 ms.  (Before the tread states the preset needed
  v_N = 0.5 m/s for RK4 at 0.2 ms, and a held car crept at v_N F_x / G_x ~ 5 cm/s.)
  Linear kinematics without anti-dive/anti-squat (dx/dz = 0, dbeta/dz = 0); spring preloads are
  the static values of Eq. (3.54), so z_1 = z_2 = 0 is the static position.  Road friction mu
  relative to the tire's reference (docs/conventions.md): 3800 / 4257.9 = Fz_N / FMx_N of the
  tire, i.e. the dry road of peak coefficient 1.0 (the value this preset held when the pitch model
  read mu as absolute; same physics).  Brakes: the stick-slip contact of vehdyn.elements.friction
  per axle, 2 x 1e5 N m/rad, damping 970 N m s/rad (0.7 of critical on the axle's wheels,
  2 x 1.2 kg m^2), 5 % blend, 1 ms relaxation (RK4 stable at dt <= 1 ms); the wheels' engineer's
  values of the straight-line preset, doubled for the axle.  Flat road (grade 0).  Not a
  measured car.
params:
  m_A: 1200.0
  Theta_A: 1800.0
  m_RK1: 50.0
  Theta_RK1: 4.0
  m_R1: 30.0
  Theta_R1: 2.4
  m_RK2: 50.0
  Theta_RK2: 4.0
  m_R2: 30.0
  Theta_R2: 2.4
  a1: 1.2
  a2: 1.4
  h_R: 0.25
  R: 0.30
  c_A1: 40000.0
  d_A1: 3500.0
  c_A2: 42000.0
  d_A2: 3500.0
  F_F1_0: 6338.7692307692305
  F_F2_0: 5433.2307692307695
  kin1: {z: [-0.2, 0.2], x: [0.0, 0.0], beta: [0.0, 0.0]}
  kin2: {z: [-0.2, 0.2], x: [0.0, 0.0], beta: [0.0, 0.0]}
  tire1: &tire {preset: passenger_car_205_55R16, v_N: 0.001}  # the tire preset, one change
  tire2: *tire
  n_tires: 2.0
  mu: 0.892458723784025  # relative; peak coefficient mu FMx_N / Fz_N = 1.0
  brake: {c: 200000.0, d: 970.0, w: 0.05, tau: 0.001}  # per axle (two brakes)
  g: 9.81
  grade: 0.0  # flat road (section 3.1.2: tan of the grade angle)
