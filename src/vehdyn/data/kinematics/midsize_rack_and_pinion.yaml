type: RackPinionParams
provenance: >-
  Representative rack-and-pinion steering of a mid-size car: pinion radius 8 mm (rack travel
  per steering-wheel radian), 70 mm rack stroke to either side, wheelbase 2.80 m; values chosen
  by the vehdyn developers from typical published data (overall ratio about 15, about 2.8 turns
  lock to lock); not the data of a particular vehicle.
params:
  rack_gain: 0.008
  rack_stroke: 0.07
  wheelbase: 2.80
