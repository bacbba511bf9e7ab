type: SolidAxleHardpoints
provenance: >-
  Twin-tire rear solid axle of the coach of table 6.1 (notes, section 6.2: track widths
  s_h^o = 2.152 m outer, s_h^i = 1.492 m inner, guided by two longitudinal links and an A-arm;
  no hardpoints are printed).  The vehdyn developers' own layout after coach_rear_solid_axle:
  hub centre at the mean half track (2.152 + 1.492)/4 = 0.911 m (twin tires 0.33 m apart), static
  radius 0.50 m; lower trailing links falling forward from the axle (0.35 m) to the body
  (0.23 m over 0.70 m), upper A-arm level, so that the axle steers notably when the body rolls,
  in the sense of the front wheels (roll understeer: about +0.17 rad of axle steer per rad of
  roll, "tuned to a notable roll steer", Fig. 6.6).  Frame: origin on the ground
  below the axle centre, x forward, y left, z up; design position; metres and radians.  Wheel
  centre, air-spring and damper points of the left side.
params:
  link_body:
    - [0.70, 0.45, 0.23]
    - [0.70, -0.45, 0.23]
    - [0.60, 0.40, 0.75]
    - [0.60, -0.40, 0.75]
  link_axle:
    - [0.0, 0.45, 0.35]
    - [0.0, -0.45, 0.35]
    - [0.05, 0.0, 0.75]
    - [0.05, 0.0, 0.75]
  wheel_center: [0.0, 0.911, 0.50]
  spring_body: [-0.25, 0.60, 0.85]
  spring_axle: [-0.25, 0.60, 0.55]
  damper_body: [0.20, 0.70, 0.90]
  damper_axle: [0.15, 0.65, 0.45]
  toe0: 0.0
  camber0: 0.0
  r_static: 0.50
  link_names: lower_left, lower_right, upper_left, upper_right
