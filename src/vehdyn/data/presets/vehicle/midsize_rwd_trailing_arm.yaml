type: VehicleData
provenance: >-
  Section 6.3 of the notes: the rear-wheel-driven mid-size car midsize_rwd (all its sources and
  choices) with its semi-trailing rear axle turned into a trailing arm by changed hardpoint data
  (axle-table preset sedan_rear_trailing_arm, corner sedan_rear_trailing_arm: the arm axis turned in plan
  view, the spring and damper ratios kept), "without adaption of the other system parameters"
  (notes, 6.3): springs, dampers, bars, masses and tires are those of midsize_rwd.
params:
  preset: midsize_rwd
  rear:
    kin: {axle_table: sedan_rear_trailing_arm, travel: [-0.10, 0.10], n_s: 21}
