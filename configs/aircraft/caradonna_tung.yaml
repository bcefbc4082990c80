# Caradonna & Tung's model rotor in hover (NASA TM-81232, 1981): the resolved-blade method's
# check against experiment (issue 23), flown captive by flightsim_spin (`--rotor CT`).
# Units: SI; a key's suffix names its unit. Body axes: x forward, y up, z starboard.
#
# From the report: two untwisted, untapered rectangular NACA 0012 blades, aspect ratio 6,
# R 1.143 m (half the 7.5 ft diameter, Fig. 1), so c = R / 6 = 0.1905 m; collective 8 deg at
# 1250 rpm, tip Mach 0.439 (Omega R 149.6 m/s); measured C_T 0.00459 (Fig. 4; Fig. 6 prints
# 0.00460) and the section lift at r/R 0.50, 0.68, 0.80, 0.89, 0.96 (Table 17), kept with the
# test in tests/integration/data/caradonna_tung_1981.json.
# Not from the report, and why:
#   - the root cutout: one chord (r/R 0.167), as in the blade-element models of this rotor;
#     the report's blades are held by a root fitting, and inboard of r/R 0.2 a section of
#     this rotor carries under 1 % of the thrust (thrust goes as r^2);
#   - no precone (the report's 0.5 deg): meshgen's blades stand in the rotor plane;
#   - the test stand and the chamber are not modelled: the rotor turns in free air;
#   - the air is the solver's reference (rho 1.247 kg/m^3, c 340.29 m/s: tip Mach 0.4396).
name: Caradonna-Tung model rotor (NASA TM-81232)
kind: multicopter                       # a rotor on a stand: no airframe in flightsim_spin
reference_length_m: 2.286               # the rotor's diameter
size_m: [2.286, 0.5, 2.286]
# A test stand holds the rotor (flightsim_spin turns it captive); mass and inertia stand in
# for the schema only: the blades' pair, about 5 kg at 0.5 R.
mass_kg: 5.0
inertia_kg_m2:
  - [0.6, 0.0, 0.0]
  - [0.0, 1.2, 0.0]
  - [0.0, 0.0, 0.6]
# T = A n^2 at the measured thrust: C_T rho pi R^2 (Omega R)^2 = 0.00459 x 1.247 x 4.1043 x
# 149.6^2 = 525.885 N at 1250 rpm, A = 525.885 / 1250^2. Only flightsim_spin's momentum-theory
# starting slipstream uses it.
thrust_coefficient_n_per_rpm2: 3.3656672e-4
# Q = B n^2 at a figure of merit of 0.7: v_i = sqrt(T / (2 rho A)) = 7.23 m/s,
# P = T v_i / 0.7 = 5.43 kW, Q = P / Omega = 41.5 N m at 130.9 rad/s, B = 41.5 / 1250^2.
torque_coefficient_nm_per_rpm2: 2.66e-5
rotors:
  - name: CT
    hub_m: [0.0, 0.0, 0.0]
    axis: [0.0, 1.0, 0.0]               # thrust up
    spin: 1
    radius_m: 1.143
    blades: 2
    root_chord_m: 0.1905
    tip_chord_m: 0.1905
    root_cutout: 0.1667                 # one chord
    twist_deg: 0.0
    collective_deg: 8.0
    airfoil: naca0012
    hover_rpm: 1250
