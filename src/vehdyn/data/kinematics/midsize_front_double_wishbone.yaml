type: DoubleWishboneHardpoints
provenance: >-
  Representative short-long-arm double-wishbone front corner of a mid-size passenger car
  (track 1.56 m, 215/55 R17 tire, static radius 0.305 m), laid out by the vehdyn developers
  from typical published proportions (upper arm about 60 % of the lower arm, kingpin
  inclination about 6 deg, caster about 3 deg, tie rod behind the axle, inner tie-rod height set for a bump steer of -0.02 rad/m); not the data of a
  particular vehicle.  Left corner, vehicle frame: origin on the ground below the front-axle
  centre, x forward, y left, z up; design (static-load) position; metres and radians.
params:
  lower_front: [0.20, 0.38, 0.14]
  lower_rear: [-0.15, 0.40, 0.15]
  lower_outer: [0.00, 0.72, 0.13]
  upper_front: [0.12, 0.48, 0.50]
  upper_rear: [-0.12, 0.49, 0.51]
  upper_outer: [-0.02, 0.68, 0.52]
  tie_inner: [-0.14, 0.40, 0.2075]
  tie_outer: [-0.13, 0.70, 0.20]
  wheel_center: [0.0, 0.78, 0.305]
  spring_body: [-0.02, 0.55, 0.70]
  spring_arm: [-0.02, 0.58, 0.16]
  damper_body: [0.01, 0.56, 0.68]
  damper_arm: [0.01, 0.59, 0.155]
  toe0: 0.0017
  camber0: -0.0087
  r_static: 0.305
