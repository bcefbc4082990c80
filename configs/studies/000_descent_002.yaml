# Reference 000 §3.2: the V-22-like tiltrotor is held fixed while its proprotors spin at
# 397 rpm and the collective is trimmed until lift balances gravity, then released to
# descend at 0.02 times the speed of sound, the collective holding the descent rate:
# stable descent (§4.1).
# Units: SI; a key's suffix names its unit.
name: 000_descent_002
description: "000: captive trim, release, descent at 0.02 x speed of sound"
aircraft: ../aircraft/v22_tiltrotor.yaml     # aircraft file, relative to this file

time:
  dt_s: 0.02                                 # laptop tier: 0.02 s flight steps (dual time); resolved: tiers below
  duration_s: 38.0                           # ~5 s captive, then the descent to t* ≈ 740 (000 Fig. 11 shows the 0.04
                                             # descent to t* = 722; pitch changes from t* = 300, 15 s; t* = t c∞ / L)

solver:
  model: euler                               # the finite-volume Euler solver
  ranks: 2                                   # MPI ranks (laptop tier)
  rotor_model: actuator_disk                 # laptop tier: blade-element actuator disks (collective and cyclic
                                             # reach them); resolved blades: --tier resolved
  euler:
    mesh_preset: coarse                      # meshed and cached by the launcher
    # The vortex ring state needs a scheme that does not damp it (issue 23, solver_ranks/README.md
    # "Actuator disks"): LU-SGS inner iterations (two-stage RK's 4 lag each step and filter the
    # ring's unsteadiness out), unlimited reconstruction (the limiter clips the ring's vortex
    # cores) and so gradients over node neighbours (those over face neighbours break down
    # unlimited on tetrahedra). About 9.5 min a case here instead of 5.
    inner: lusgs                             # inner iterations: matrix-free LU-SGS
    max_inner: 8                             # inner iterations per step, at most
    tolerance: 1e-2                          # inner residual drop that ends a step early
    gradients: least_squares_nodes
    reconstruction: unlimited
    output_every: 50                         # VTU of the flow every K steps (flow/flow.pvd)

initial:
  position_m: [0.0, 0.0, 0.0]                # CG position, inertial axes (y up)

control:
  law: tiltrotor                             # 000 §3.2
  rpm_min: 0                                 # rotor speed limits
  rpm_max: 500
  rpm_limited: true
  tiltrotor:
    collective_min_deg: 0                    # blade pitch at 0.75 R
    collective_max_deg: 30
    cyclic_max_deg: 10                       # longitudinal disk tilt
    # Gains placed for the linearised V-22 (dT/dθ = W/θ0): descent τ ≈ 1 s; roll ω ≈ 2 rad/s,
    # pitch and yaw ω ≈ 1.5 rad/s, ζ ≈ 0.8. Units: rad of blade angle per m/s, m, rad.
    descent_rate: {kp: 0.0265, kd: 0, ki: 0.01}   # collective
    altitude:     {kp: 0.0265, kd: 0.042}         # collective, hover phases
    roll:         {kp: 0.3, kd: 0.24}              # differential collective
    pitch:        {kp: 1.46, kd: 1.56, ki: 0.3}    # disk tilt, both disks; ki: the descent's pitching moment (PD left 1.5°)
    yaw:          {kp: 1.11, kd: 1.19}             # differential cyclic

mission:
  phases:
    - name: captive                          # 000 §3.2 (1)-(2): all six DOFs held
      kind: captive_trim
      trim_by: collective
      trim_rate_per_s: 2.0                   # relative collective change per s per relative lift error
      until: {lift_balanced: {tolerance: 0.01, hold_s: 0.5}}   # within 1 % for 0.5 s
    - name: descent                          # 000 §3.2 (3): released, constant descent rate
      kind: descent
      descent_rate_mach: 0.02                  # × 340.29 m/s
      attitude_deg: {roll: 0, yaw: 0, pitch: 0}

# `flightsim run FILE --tier resolved` (or `flightsim study 000 --tier resolved`): the
# paper's own method, blades meshed behind sliding interfaces; a cluster's work.
tiers:
  laptop: {}                                 # the file as written
  resolved:
    solver.rotor_model: resolved             # blades meshed, forces from surface pressure (as the study)
    solver.ranks: 16
    time.dt_s: 4.0e-4                        # 397 rpm turns a proprotor by 0.95° per step (not given in 000)
    solver.euler.max_inner: 8
    solver.euler.inner: rk2                  # the resolved tier's scheme as measured (blades unlimited
    solver.euler.gradients: least_squares    # need their leading edge resolved: solver README)
    solver.euler.reconstruction: limited
    solver.euler.output_every: 500
