type: SolidAxleHardpoints
provenance: >-
  Representative leaf-spring front solid axle of a medium truck (track 2.0 m, static tire radius
  0.50 m, springs 1.5 m long at y = ±0.42 m, front eyes at x = +0.75 m, 0.62 m high), laid out by
  the vehdyn developers; not the data of a particular vehicle.  Rigid-link approximation of the
  leaf-spring guidance: each leaf is replaced by the classic three-link equivalent swing link
  from a pivot a quarter of the front half-length behind the front eye to the spring seat
  (radius 3/4 of the half-length); a central link parallel to them below the axle stands for the
  wind-up stiffness of the leaves (no axle wind-up), and a 1-m lateral link at seat height stands
  for their lateral stiffness.  Leaf elasticity, shackle motion and inter-leaf friction are not
  modelled.  Frame: origin on the ground below the axle centre, x forward, y left, z up.
params:
  link_body:
    - [0.5625, 0.42, 0.62]
    - [0.5625, -0.42, 0.62]
    - [0.5625, 0.0, 0.42]
    - [0.0, -0.58, 0.60]
  link_axle:
    - [0.0, 0.42, 0.60]
    - [0.0, -0.42, 0.60]
    - [0.0, 0.0, 0.40]
    - [0.0, 0.42, 0.60]
  wheel_center: [0.0, 1.0, 0.50]
  spring_body: [0.0, 0.42, 0.90]
  spring_axle: [0.0, 0.42, 0.60]
  damper_body: [0.10, 0.55, 0.95]
  damper_axle: [0.10, 0.55, 0.45]
  toe0: 0.0
  camber0: 0.0
  r_static: 0.50
  link_names: leaf_left, leaf_right, leaf_wind_up, leaf_lateral
