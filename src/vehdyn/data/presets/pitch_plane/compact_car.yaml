type: PitchPlaneParams
provenance: >
  Engineer's choice for a compact passenger car in the planar model of section 3.4 (values per
  axle, both sides together): chassis 1200 kg, wheel bodies 2 x 25 kg and wheels 2 x 15 kg per
  axle, wheelbase 2.6 m, chassis centre of gravity 0.25 m above the wheel centres (h = 0.55 m as in
  Fig. 3.4), loaded radius 0.30 m.  Spring rates give body frequencies of about 1.25 Hz (front) and
  1.4 Hz (rear), dampers about 35 % of critical.  Tires: TMeasy "engineer's guess" pattern of a
  70-series passenger-car tire at F_zN = 4000 N (Rill, Tyre Colloquium 2015; see
  shared/reference/facts.md): dF0/Fz = 18.6758 | 20.1757, sM = 0.17 | 0.15, FM/Fz = 1.1205 | 1.072,
  sS = 0.9 | 0.95, FS/Fz = 0.8766 | 0.8245; radial stiffness 200 | 230 kN/m, damping 200 N s/m.
  Linear kinematics without anti-dive/anti-squat (dx/dz = 0, dbeta/dz = 0); spring preloads are
  the static values of Eq. (3.54), so z_1 = z_2 = 0 is the static position.  Not a measured car.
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
  tire1: &tire
    F_zN: 4000.0
    dF0_1: 74703.2
    dF0_2: 161405.6
    sM_1: 0.17
    sM_2: 0.15
    FM_1: 4482.0
    FM_2: 8576.0
    sS_1: 0.9
    sS_2: 0.95
    FS_1: 3506.4
    FS_2: 6596.0
    c_z1: 200000.0
    c_z2: 230000.0
    d_z: 200.0
    v_N: 0.5
  tire2: *tire
  n_tires: 2.0
  mu: 1.0
  omega_B: 1.0
  g: 9.81
