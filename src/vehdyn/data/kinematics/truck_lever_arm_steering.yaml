type: LeverArmParams
provenance: >-
  Representative lever-arm steering (Fig. 1.5) of a truck with independent front suspension:
  kingpin track 1.80 m, steering arms 0.25 m aimed at the rear-axle centre (tan(arm_angle) =
  0.9 / 4.5), steer levers 0.25 m long pivoting 0.25 m behind the kingpins at y = ±0.45 m,
  steering-box ratio 20, wheelbase 4.5 m; chosen by the vehdyn developers, not the data of a
  particular vehicle.  Planar model, kingpin inclination and caster neglected.
params:
  kingpin_track: 1.8
  arm_length: 0.25
  arm_angle: 0.19740
  lever_x: -0.25
  lever_y: 0.45
  lever_length: 0.25
  lever_angle: 0.0
  steering_ratio: 20.0
  wheelbase: 4.5
  track: 1.8
