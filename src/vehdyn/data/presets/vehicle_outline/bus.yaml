type: VehicleOutline
provenance: >
  Engineer's choice for a typical 12 m two-axle city bus (notes, Fig. 4.3, give no dimensions):
  wheelbase 5.9 m, width 2.55 m (EU maximum), front overhang 2.7 m.
params:
  a: 5.9
  b: 2.55
  f: 2.7
