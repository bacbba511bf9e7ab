type: SolidAxleHardpoints
provenance: >-
  Representative air-sprung rear solid axle of a coach (twin tires, track 1.83 m, static tire
  radius 0.50 m) guided by two lower trailing links and an upper A-frame (two links meeting at
  the axle centre), laid out by the vehdyn developers from typical published proportions; not
  the data of a particular vehicle.  Frame: origin on the ground below the axle centre, x
  forward, y left, z up; design position; metres and radians.  Wheel centre, air-spring and
  damper points of the left side.
params:
  link_body:
    - [0.70, 0.45, 0.40]
    - [0.70, -0.45, 0.40]
    - [0.60, 0.40, 0.75]
    - [0.60, -0.40, 0.75]
  link_axle:
    - [0.0, 0.45, 0.35]
    - [0.0, -0.45, 0.35]
    - [0.05, 0.0, 0.75]
    - [0.05, 0.0, 0.75]
  wheel_center: [0.0, 0.915, 0.50]
  spring_body: [-0.25, 0.60, 0.85]
  spring_axle: [-0.25, 0.60, 0.55]
  damper_body: [0.20, 0.70, 0.90]
  damper_axle: [0.15, 0.65, 0.45]
  toe0: 0.0
  camber0: 0.0
  r_static: 0.50
  link_names: lower_left, lower_right, upper_left, upper_right
