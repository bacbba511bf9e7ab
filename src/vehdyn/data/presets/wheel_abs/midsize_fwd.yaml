type: WheelAbsParams
provenance: >
  The preset wheel_abs/midsize (written for vehdyn's mid-size car: 1500 kg, a1 = 1.10 m, a2 = 1.60 m,
  rolling radius 0.30 m, track 1.55 m, steering ratio 16) under the name of the vehicle preset
  vehicle/midsize_fwd, so that vehdyn.control.chassis.chassis_params("midsize_fwd") finds one
  preset per sub-system.
params:
  preset: midsize
