type: RackPinionParams
provenance: >-
  Representative rack-and-pinion steering of a compact car: pinion radius 7.5 mm, 68 mm rack
  stroke to either side, wheelbase 2.55 m; values chosen by the vehdyn developers from typical
  published data; not the data of a particular vehicle.
params:
  rack_gain: 0.0075
  rack_stroke: 0.068
  wheelbase: 2.55
