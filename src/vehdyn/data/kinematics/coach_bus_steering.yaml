type: BusSteeringParams
provenance: >-
  Representative bus steering linkage (Fig. 1.7, section 1.3.5) of a 12 m two-axle coach with
  independent front suspension, laid out by the vehdyn developers for this package (not the
  data of a particular vehicle; dimensions chosen from typical published coach data: wheelbase
  6.0 m, front track 2.05 m, kingpin track 1.75 m, kingpin inclination 7 deg, caster 2 deg).
  Origin: front-axle centre on the ground.  The steering box sits under the driver 2.2 m ahead
  of the front axle (left-hand drive), its output shaft transverse; the 0.25 m steer lever
  (Pitman arm) hangs down and pushes the straight 2.25 m steer link, which turns the left lever arm
  (vertical pivot 0.05 m behind the axle at y = 0.45 m) by its 0.20 m transverse arm.  Forward
  0.18 m arms and a transverse coupling link make the lever arms a parallelogram; rearward
  0.22 m arms, turned 0.2 rad outwards, drive the nearly transverse drag links to the 0.25 m
  rearward steering arms (the arm angles set for a small Ackermann deviation up to 50 deg).
  Steering-box ratio 21 (power-assisted recirculating-ball box), lock at 14 rad (2.2 steering-wheel
  turns) from centre, about 48 (left) to 50 (right lock) deg at the inner wheel.
params:
  box_ratio: 21.0
  lock_angle: 14.0
  wheelbase: 6.0
  track: 2.05
  pitman_pivot: [2.2, 0.65, 0.85]
  pitman_axis: [0.0, 1.0, 0.0]
  pitman_end: [2.2, 0.65, 0.6]
  lever_pivot: [-0.05, 0.45, 0.6]
  lever_axis: [0.0, 0.0, 1.0]
  lever_steer_joint: [-0.05, 0.65, 0.6]
  lever_coupling_joint: [0.13, 0.45, 0.6]
  lever_drag_joint: [-0.2656, 0.4937, 0.6]
  kingpin_point: [0.0, 0.875, 0.5]
  kingpin_axis: [-0.0349, -0.1228, 1.0]
  arm_joint: [-0.25, 0.875, 0.55]
