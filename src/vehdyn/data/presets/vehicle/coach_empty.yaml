type: VehicleData
provenance: >-
  The travel coach of section 6.2 of the notes, empty.  From the notes (table 6.1 and the text
  below it): chassis mass 12 500 kg, centre of gravity 3.800 m behind the front axle, on the
  centre line, 1.500 m high, inertia tensor diag(12 500, 155 000, 155 000) kg m^2 (products 0)
  as printed; wheelbase a = 6.25 m (a2 = 6.25 - 3.80 = 2.45 m); front double wishbone, track
  s_v = 2.046 m; twin-tire rear axle with the track widths 2.152 m (outer) and 1.492 m (inner),
  guided by two longitudinal links and an A-arm; air springs with level control.  Reading
  (vehdyn's): the table's mass, CG and inertia are those of the sprung body (the unsprung bodies
  come on top); the table's sign of x (-3.800) puts the CG behind the front axle.  Own choices,
  not in the notes: the hardpoints of both axles (axle-table presets coach61_front,
  double wishbone coach_front_double_wishbone with the equivalent rack coach_rack_and_pinion and
  a front anti-roll bar, and coach61_rear, solid axle coach61_rear_solid_axle with a notable roll
  understeer, Fig. 6.6; both tabulated over +-0.12 m); twin-tire spacing 0.33 m = (2.152 -
  1.492)/2 about the hub half track 0.911 m; tires: the tire preset truck_315_80R22_5 (an
  engineer's guess after Rill 2015) on every wheel; unsprung masses 300 kg per front corner and
  550 kg per rear corner (half the axle with its twin wheels); air springs (vehdyn.elements.
  AirSpring: polytropic n = 1.4, effective area 0.09 m^2 front / 0.08 m^2 rear per corner, gas
  volumes 17.6 / 31.5 litres for body frequencies of about 1.1 Hz empty, rolling-lobe area
  gain 0.03 m^2/m), levelled to the static load, so the same data serve coach_laden; digressive
  dampers at about 0.25 of critical empty (unchanged when laden, section 6.2.4); front bar
  1900 N m/rad; stops after 80 mm; steering 10.7 mm rack per steering-wheel radian (overall
  ratio about 20) with a 10 ms lag; brake stick-slip law scaled for the larger torques; drag
  c_d 0.45 on 8.0 m^2, no lift or side-force data; rear-wheel drive (xi_drive = 0).
params:
  g: 9.81
  xi_drive: 0.0
  chassis:
    m: 12500.0
    Theta: [[12500.0, 0.0, 0.0], [0.0, 155000.0, 0.0], [0.0, 0.0, 155000.0]]
    a1: 3.800
    a2: 2.450
    y_cg: 0.0
    h_cg: 1.500
  steering: {r_pinion: 0.0107, tau: 0.01}
  aero: {rho: 1.2, A: 8.0, c_d: 0.45, c_lf: 0.0, c_lr: 0.0, c_y: 0.0, c_n: 0.0}
  front:
    kin: {axle_table: coach61_front, travel: [-0.12, 0.12], n_s: 25, n_u: 15}
    spring: {type: AirSpring, A_e: 0.09, dA_du: 0.03, V_0: 0.0176, n: 1.4, p_a: 101325.0}
    damper: {p1: 16000.0, p2: 1.0, p3: 36000.0, p4: 1.0}
    bump_stop: {c: 2.0e6, s_0: 0.08, w: 0.02}
    rebound_stop: {c: 2.0e6, s_0: 0.08, w: 0.02}
    c_arb: 1900.0
    m_u: 300.0
    Theta_u: [15.0, 10.0, 15.0]
    Theta_w: 20.0
    tire: {preset: truck_315_80R22_5}
    tires: 1
    twin_spacing: 0.0
    brake: {c: 2.0e5, d: 500.0, tau: 0.005}
  rear:
    kin: {axle_table: coach61_rear, travel: [-0.12, 0.12], n_s: 17}
    spring: {type: AirSpring, A_e: 0.08, dA_du: 0.03, V_0: 0.0315, n: 1.4, p_a: 101325.0}
    damper: {p1: 10000.0, p2: 1.0, p3: 24000.0, p4: 1.0}
    bump_stop: {c: 2.0e6, s_0: 0.08, w: 0.02}
    rebound_stop: {c: 2.0e6, s_0: 0.08, w: 0.02}
    c_arb: 0.0
    m_u: 550.0
    Theta_u: [20.0, 10.0, 20.0]
    Theta_w: 40.0
    tire: {preset: truck_315_80R22_5}
    tires: 2
    twin_spacing: 0.33
    brake: {c: 2.0e5, d: 500.0, tau: 0.005}
