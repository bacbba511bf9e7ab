type: VehicleData
provenance: >-
  The travel coach of section 6.2 of the notes, fully laden: the preset coach_empty (all its
  sources, readings and own choices) with the laden row of table 6.1 as printed: chassis mass
  18 000 kg, centre of gravity 3.860 m behind the front axle, on the centre line, 1.600 m high
  (a2 = 6.25 - 3.86 = 2.39 m), inertia tensor [[15 400, 0, 250], [0, 200 550, 0], [250, 0,
  202 160]] kg m^2 (the product 250 kg m^2 as printed, used as the tensor element Theta_xz).
  Springs and dampers are those of the empty coach: the level control raises the air-spring
  pressure with the load (stiffness up, section 6.2.4), the dampers stay the same.
params:
  preset: coach_empty
  chassis:
    m: 18000.0
    Theta: [[15400.0, 0.0, 250.0], [0.0, 200550.0, 0.0], [250.0, 0.0, 202160.0]]
    a1: 3.860
    a2: 2.390
    h_cg: 1.600
