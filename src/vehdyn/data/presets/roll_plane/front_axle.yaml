type: RollPlaneParams
provenance: >
  Engineer's choice for the front axle of a mid-size passenger car (the notes print no data for
  Fig. 4.8/4.9): half the body mass 700 kg, wheel 40 kg, body centre of gravity 0.55 m, wheel
  radius 0.30 m, track 1.50 m, suspension 25 kN/m and anti-roll bar 10 kN/m at the wheel centre,
  tire radial 200 kN/m and lateral 100 kN/m; no kinematics (wheels move vertically, Fig. 4.9 a).
params:
  m_A: 700.0
  m_R: 40.0
  h0: 0.55
  r0: 0.30
  b: 1.50
  c_A: 25000.0
  c_S: 10000.0
  c_Q: 100000.0
  c_R: 200000.0
  dy_dz: 0.0
  dalpha_dz: 0.0
