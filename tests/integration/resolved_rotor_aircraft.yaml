# One small resolved rotor and no body (the flight test of resolved rotors on the bus): a
# 2 kg "aircraft" that is only its rotor, 2 blades of 0.5 m at 600 rpm. Its mesh is made by
# the test with sizes well below the coarse preset's, so that a flight step takes seconds.
name: one resolved rotor
kind: multicopter
reference_length_m: 1.0
size_m: [1.0, 1.0, 1.0]
mass_kg: 2.0
inertia_kg_m2:
  - [0.1, 0.0, 0.0]
  - [0.0, 0.1, 0.0]
  - [0.0, 0.0, 0.1]
thrust_coefficient_n_per_rpm2: 5.0e-5
torque_coefficient_nm_per_rpm2: 0.0
rotor_defaults:
  axis: [0.0, 1.0, 0.0]
  radius_m: 0.5
  blades: 2
  root_chord_m: 0.12
  tip_chord_m: 0.12
  root_cutout: 0.25
  twist_deg: -8.0
  collective_deg: 10.0
  airfoil: naca0012
  hover_rpm: 600
rotors:
  - {name: L, hub_m: [0.0, 0.0, 0.0], spin: 1}
