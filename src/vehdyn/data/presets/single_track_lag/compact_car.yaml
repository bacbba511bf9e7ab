type: SingleTrackLagParams
provenance: >
  Engineer's choice for a compact passenger car (m = 1500 kg, wheelbase 2.7 m, static axle loads
  from a1/a2); cornering stiffnesses ~ 5.4 and 6.1 times the axle loads per radian; side-force
  limits = 0.9 x axle load; relaxation length 0.5 m.  Not a measured vehicle.
params:
  m: 1500.0
  Theta: 2500.0
  a1: 1.2
  a2: 1.5
  v: 20.0
  c_alpha1: 80000.0
  c_alpha2: 90000.0
  F_max1: 7358.0
  F_max2: 5886.0
  sigma1: 0.5
  sigma2: 0.5
