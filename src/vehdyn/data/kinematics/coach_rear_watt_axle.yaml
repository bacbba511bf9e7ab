type: WattAxleHardpoints
provenance: >-
  Representative air-sprung rear solid axle of a coach (twin tires, track 1.83 m, static tire
  radius 0.50 m) guided by two lower trailing links, one central upper trailing link and a Watt
  linkage for lateral guidance: a 0.30 m vertical centre link pivoting about the x axis on the
  back of the axle housing and two 0.50 m horizontal rods, the upper one to the body on the
  left, the lower one on the right.  Laid out by the vehdyn developers from typical published
  proportions (the trailing links of coach_rear_solid_axle); not the data of a particular
  vehicle.  Frame: origin on the ground below the axle centre, x forward, y left, z up; design
  position; metres and radians.  Wheel centre, air-spring and damper points of the left side.
params:
  link_body:
    - [0.70, 0.45, 0.40]
    - [0.70, -0.45, 0.40]
    - [0.60, 0.0, 0.75]
  link_axle:
    - [0.0, 0.45, 0.35]
    - [0.0, -0.45, 0.35]
    - [0.05, 0.0, 0.75]
  watt_pivot: [-0.15, 0.0, 0.55]
  watt_axis: [1.0, 0.0, 0.0]
  watt_end:
    - [-0.15, 0.0, 0.70]
    - [-0.15, 0.0, 0.40]
  watt_body:
    - [-0.15, 0.50, 0.70]
    - [-0.15, -0.50, 0.40]
  wheel_center: [0.0, 0.915, 0.50]
  spring_body: [-0.25, 0.60, 0.85]
  spring_axle: [-0.25, 0.60, 0.55]
  damper_body: [0.20, 0.70, 0.90]
  damper_axle: [0.15, 0.65, 0.45]
  toe0: 0.0
  camber0: 0.0
  r_static: 0.50
  link_names: lower_left, lower_right, upper, watt
