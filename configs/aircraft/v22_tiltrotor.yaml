# V-22-like tiltrotor (reference 000 §3.1: 17.48 m, 21 545 kg, 397 rpm), in helicopter mode.
# Units: SI; a key's suffix names its unit. Body axes: x forward, y up, z starboard;
# positions are from the centre of gravity.
name: V-22-like tiltrotor               # free text, shown in logs and the viewer
kind: tiltrotor                         # multicopter | tiltrotor
reference_length_m: 17.48               # L, the overall length (000 §3.1)
size_m: [17.48, 6.73, 25.78]            # length; height with nacelles up; width over the turning rotors
mass_kg: 21545.0                        # 000 §3.1
# Inertia tensor about the CG in body axes, row-major, tensor convention (I_xy = -∫ x y dm).
# The paper gives none: estimated from a mass model with the CG at the origin:
#   2 nacelles with engine, gearbox and proprotor, 3200 kg each: boxes 5.5 x 1.2 x 1.2 m at
#     (0, +2.2, ±7.0) m
#   wing 1800 kg: box 1.6 x 0.4 x 14 m at y = +2.0 m
#   empennage 900 kg: box 1.5 x 2.5 x 5.6 m at (-7.6, +1.2, 0) m
#   fuselage with payload and fuel 12 445 kg: box 17.48 x 2.6 x 2.4 m at (+0.55, -1.51, 0) m,
#     placed so that the CG is the origin
# Summed with the parallel-axis theorem; left/right symmetry makes I_xz = I_yz = 0, the high
# wing and tail make I_xy > 0 (tensor convention).
inertia_kg_m2:
  - [428000.0,  18500.0,      0.0]      # roll  (about x)
  - [ 18500.0, 741000.0,      0.0]      # yaw   (about y)
  - [     0.0,      0.0, 465000.0]      # pitch (about z)
# T = A n², n in rpm: two proprotors hold 21 545 kg at 397 rpm, so
# A = 21545 · 9.80665 / (2 · 397²) = 0.6702798515630453 N/rpm².
thrust_coefficient_n_per_rpm2: 0.6702798515630453
# Q = B n²: blade-element momentum theory of the blades below at the hover thrust (W/2 per
# rotor, ρ = 1.247 kg/m³): 64.4 kN m at 13.6° collective (figure of merit 0.79), so
# B = 64356 / 397² = 0.408 N m/rpm².
torque_coefficient_nm_per_rpm2: 0.408
# Blade geometry shared by both proprotors: 000 gives three blades and 397 rpm only. The
# real proprotor (solidity 0.105, XN-series sections) hovers at C_T/σ ≈ 0.13; with the NACA
# 0012 stand-in (c_l,max 1.2 at 12°) a blade of that solidity cannot: blade-element momentum
# theory gives at most 108.7 kN per rotor with the earlier chord 0.80/0.50 m and -40° twist
# (W/2 = 105.6 kN, at 22.6° collective with the inboard half stalled), and in computed air
# the actuator disk made 94 kN at most, so the captive trim drove the collective through
# stall (torque 56 -> 150 kN m at constant thrust) until the flow broke down. 1.3 times the
# chord (solidity 0.139) and -30° of linear twist give 142 kN at most (1.34 W/2) and W/2 at
# 13.6° (C_T = 0.0138, C_T/σ = 0.099; tip Mach 0.71). The root cutout of 0.16 R leaves the
# resolved tier's hub room for the wider blade root.
rotor_defaults:
  axis: [0.0, 1.0, 0.0]                 # thrust axis in helicopter mode (nacelles up)
  radius_m: 5.8                         # proprotor radius (11.6 m diameter)
  blades: 3                             # 000 §1
  root_chord_m: 1.04                    # chord at the root cutout
  tip_chord_m: 0.65                     # chord at the tip (linear taper)
  root_cutout: 0.16                     # fraction of the radius without blade
  twist_deg: -30.0                      # linear stand-in for the proprotor's strong twist
  collective_deg: 13.6                  # pitch at 0.75 R for W/2 by blade-element momentum theory
  airfoil: naca0012                     # NACA 4-digit stand-in for the real (XN-series) sections
  hover_rpm: 397                        # 000 §3.1
  # The V-22's proprotors are gimballed: the disk flaps as one, so the cyclic tilts it (000
  # §3.2: pitch "by tilting two proprotor disks forward or backward at same time").
  hub: gimballed                        # rigid | gimballed
# Hubs at the wing tips: 25.78 m over the tips minus one radius on each side. The two
# proprotors turn opposite ways so that their torques cancel (which one turns which way is
# assumed). spin: +1 counter-clockwise seen from the thrust side, -1 clockwise.
rotors:
  - {name: left,  hub_m: [0.0, 3.4, -7.09], spin:  1}  # port proprotor
  - {name: right, hub_m: [0.0, 3.4,  7.09], spin: -1}  # starboard proprotor
