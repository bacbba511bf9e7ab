type: DoubleWishboneHardpoints
provenance: >-
  Independent double-wishbone front corner of the coach of table 6.1 (notes, section 6.2: front
  track s_v = 2.046 m, double wishbone single wheel suspension; no hardpoints are printed).  The
  vehdyn developers' own layout: the mid-size double-wishbone corner
  (midsize_front_double_wishbone) scaled by 0.5/0.305 = 1.6393 about its wheel centre and moved
  to the coach's half track 1.023 m (a similarity: camber/toe/caster/kingpin angles kept, rates
  per unit travel divided by 1.6393, bump steer about -0.012 rad/m, so that roll motions hardly
  steer the front wheels, Fig. 6.6), static radius 0.50 m (315/80 R22.5).  Coordinates rounded
  to 0.1 mm.  Left corner, frame: origin on the ground below the front-axle centre, x forward,
  y left, z up; design position; metres and radians.  Steering: coach_rack_and_pinion.
params:
  lower_front: [0.3279, 0.3673, 0.2295]
  lower_rear: [-0.2459, 0.4, 0.2459]
  lower_outer: [0.0, 0.9246, 0.2131]
  upper_front: [0.1967, 0.5312, 0.8197]
  upper_rear: [-0.1967, 0.5476, 0.8361]
  upper_outer: [-0.0328, 0.8591, 0.8525]
  tie_inner: [-0.2295, 0.4, 0.3402]
  tie_outer: [-0.2131, 0.8919, 0.3279]
  wheel_center: [0.0, 1.023, 0.5]
  spring_body: [-0.0328, 0.646, 1.1475]
  spring_arm: [-0.0328, 0.6951, 0.2623]
  damper_body: [0.0164, 0.6623, 1.1148]
  damper_arm: [0.0164, 0.7115, 0.2541]
  toe0: 0.0017
  camber0: -0.0087
  r_static: 0.5
