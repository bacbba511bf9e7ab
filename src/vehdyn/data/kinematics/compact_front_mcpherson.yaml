type: McPhersonHardpoints
provenance: >-
  Representative McPherson front corner of a compact passenger car (track 1.48 m,
  195/65 R15 tire, static radius 0.29 m), laid out by the vehdyn developers from typical
  published proportions (kingpin inclination about 12 deg, caster about 3 deg, strut axis
  inclined inwards, tie rod behind the axle, inner tie-rod height set for a bump steer of -0.02 rad/m); not the data of a particular vehicle.  Left
  corner, vehicle frame: origin on the ground below the front-axle centre, x forward, y left,
  z up; design (static-load) position; metres and radians.
params:
  lower_front: [0.12, 0.36, 0.13]
  lower_rear: [-0.20, 0.38, 0.14]
  lower_outer: [0.0, 0.70, 0.12]
  strut_top: [-0.03, 0.57, 0.72]
  strut_lower: [-0.01, 0.64, 0.32]
  tie_inner: [-0.15, 0.33, 0.2128]
  tie_outer: [-0.14, 0.66, 0.21]
  wheel_center: [0.0, 0.74, 0.29]
  spring_body: [-0.03, 0.575, 0.68]
  spring_carrier: [-0.017, 0.615, 0.46]
  toe0: 0.0
  camber0: -0.005
  r_static: 0.29
