type: VehicleOutline
provenance: >
  Engineer's choice for a typical compact passenger car (notes, Fig. 4.3, give no dimensions):
  wheelbase 2.6 m, width 1.75 m, front overhang 0.9 m -- round values of current compact cars.
params:
  a: 2.6
  b: 1.75
  f: 0.9
