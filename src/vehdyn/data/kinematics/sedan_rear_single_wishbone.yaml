type: ArmHardpoints
provenance: >-
  The semi-trailing arm sedan_rear_semi_trailing_arm turned into a single wishbone, as section
  6.3 of the notes does it ("by accordingly changed data this axle can easily be transformed
  into a trailing arm or a single wishbone"): the arm axis turned in plan view about the inner
  pivot (0.25, 0.15, 0.25) until it lies along x (pivot_b moved from (0.35, 0.52) to
  (-0.15, 0.15)).  The vehdyn developers' own choice, not in the notes: the spring and damper
  seats moved outwards along y by 123.0 mm and 185.1 mm so that the spring and damper ratios at
  the design position stay those of the semi-trailing arm (0.796, 1.124), i.e. the same wheel
  rates -- the variants differ in the kinematics (roll centre, camber, toe), not in the
  springing (the damper seat then lies at y = 0.815 m, a kinematic equivalent rather than a
  packaging proposal).  Left corner, frame: origin on the ground below the rear-axle centre,
  x forward, y left, z up; design position; metres and radians.
params:
  pivot_a: [0.25, 0.15, 0.25]
  pivot_b: [-0.15, 0.15, 0.25]
  wheel_center: [0.0, 0.74, 0.30]
  spring_body: [-0.02, 0.623, 0.55]
  spring_arm: [0.02, 0.623, 0.22]
  damper_body: [-0.10, 0.8051, 0.62]
  damper_arm: [-0.08, 0.8151, 0.22]
  toe0: 0.002
  camber0: -0.01
  r_static: 0.30
  kind: single_wishbone
