type: LinearSingleTrackParams
provenance: >
  Engineer's choice for Fig. 4.14 of the notes, which prints no vehicle data: the wheelbase
  a1 + a2 = 2.5 m follows from the printed delta0 = 1.4321 deg = arctan(2.5 m / 100 m) for
  R0 = 100 m at v -> 0 (Eq. (4.2)); small car (m = 700 kg, Theta = 1000 kg m^2), understeering
  (a2 c_S2 > a1 c_S1).  Speed v is set per study.
params:
  m: 700.0
  Theta: 1000.0
  a1: 1.2
  a2: 1.3
  c_S1: 80000.0
  c_S2: 110000.0
  v: 20.0
