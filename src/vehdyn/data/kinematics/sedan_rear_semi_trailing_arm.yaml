type: ArmHardpoints
provenance: >-
  Representative semi-trailing-arm rear corner of a rear-wheel-drive sedan of the 1980s
  (track 1.48 m, static tire radius 0.30 m, arm axis swept about 15 deg in plan view, inner pivot behind the outer one, and level
  in rear view), laid out by the vehdyn developers from typical published proportions; not the
  data of a particular vehicle.  Left corner, frame: origin on the ground below the rear-axle
  centre, x forward, y left, z up; design position; metres and radians.
params:
  pivot_a: [0.25, 0.15, 0.25]
  pivot_b: [0.35, 0.52, 0.25]
  wheel_center: [0.0, 0.74, 0.30]
  spring_body: [-0.02, 0.50, 0.55]
  spring_arm: [0.02, 0.50, 0.22]
  damper_body: [-0.10, 0.62, 0.62]
  damper_arm: [-0.08, 0.63, 0.22]
  toe0: 0.002
  camber0: -0.01
  r_static: 0.30
  kind: semi_trailing_arm
