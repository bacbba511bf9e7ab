type: TwistBeamHardpoints
provenance: >-
  Representative twist-beam rear axle of a compact front-wheel-drive car (track 1.44 m,
  static tire radius 0.29 m, beam 0.25 m ahead of the wheel centres), laid out by the vehdyn
  developers from typical published proportions; not the data of a particular vehicle.  Left
  half, frame: origin on the ground below the rear-axle centre, x forward, y left, z up;
  design position; metres and radians.  Rigid-body approximation, see TwistBeamHardpoints.
params:
  bushing: [0.45, 0.55, 0.32]
  shear_center: [0.25, 0.0, 0.30]
  wheel_center: [0.0, 0.72, 0.29]
  spring_body: [-0.05, 0.55, 0.55]
  spring_arm: [-0.05, 0.55, 0.25]
  damper_body: [-0.12, 0.60, 0.62]
  damper_arm: [-0.10, 0.62, 0.24]
  toe0: 0.003
  camber0: -0.017
  r_static: 0.29
  mode: roll
