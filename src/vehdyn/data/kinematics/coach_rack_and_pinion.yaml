type: RackPinionParams
provenance: >-
  Equivalent rack of the coach of table 6.1 (section 6.2): coaches with independent front
  suspension steer through a steering box and a relay linkage; vehdyn's axle tables take the
  steering input as a rack travel, so the linkage is represented by a rack moving the inner
  tie-rod joints (the vehdyn developers' choice): 10.7 mm rack travel per steering-wheel radian
  (steering arm about 0.21 m: overall ratio about 20), 120 mm stroke to either side, wheelbase
  6.25 m.  Not the data of a particular vehicle.
params:
  rack_gain: 0.0107
  rack_stroke: 0.12
  wheelbase: 6.25
