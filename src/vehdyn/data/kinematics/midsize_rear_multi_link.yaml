type: MultiLinkHardpoints
provenance: >-
  Representative five-link rear corner of a mid-size passenger car (track 1.56 m, static tire
  radius 0.305 m), laid out by the vehdyn developers from typical published proportions (two
  upper transverse links, a lower leading link, a lower transverse spring link and a rear toe link whose inner joint height
  is set for a toe-in gain of 0.03 rad/m in bump); not the data of a particular vehicle.  Left corner, frame: origin on the ground below
  the rear-axle centre, x forward, y left, z up; design position; metres and radians.  The
  spring and damper seats are modelled on the wheel carrier.
params:
  upper_front_inner: [0.10, 0.45, 0.45]
  upper_front_outer: [0.04, 0.70, 0.47]
  upper_rear_inner: [-0.10, 0.45, 0.44]
  upper_rear_outer: [-0.05, 0.70, 0.46]
  lower_front_inner: [0.30, 0.40, 0.22]
  lower_front_outer: [0.05, 0.72, 0.18]
  lower_rear_inner: [-0.05, 0.35, 0.15]
  lower_rear_outer: [-0.02, 0.74, 0.13]
  toe_inner: [-0.20, 0.38, 0.2096]
  toe_outer: [-0.18, 0.72, 0.20]
  wheel_center: [0.0, 0.78, 0.305]
  spring_body: [-0.08, 0.55, 0.50]
  spring_carrier: [-0.08, 0.64, 0.18]
  damper_body: [0.05, 0.60, 0.62]
  damper_carrier: [0.05, 0.68, 0.20]
  toe0: 0.0026
  camber0: -0.0262
  r_static: 0.305
