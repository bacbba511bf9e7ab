type: TrapezoidParams
provenance: >-
  Representative steering trapezoid (drag-link steering, Fig. 1.6) of a coach front solid axle:
  kingpin track 1.75 m, steering arms 0.28 m aimed at the rear-axle centre (Jeantaud's rule,
  tan(arm_angle) = 0.875 / 6.0), wheelbase 6.0 m, track 2.05 m, steering-box ratio 22; values
  chosen by the vehdyn developers from typical published data; not the data of a particular
  vehicle.  Planar model, kingpin inclination and caster neglected.
params:
  kingpin_track: 1.75
  arm_length: 0.28
  arm_angle: 0.14481
  wheelbase: 6.0
  track: 2.05
  steering_ratio: 22.0
