# Reference 001: the SD-03-like octorotor hovers under PD control (attitude 0, altitude
# 0.5 m, §3.3) until stable, then a sudden stop of FLU-FLL without rotor speed limits (§4.3: RRU-RRL reverse, recovers).
# Units: SI; a key's suffix names its unit.
name: 001_flu_fll_stop_unlimited
description: "001: FLU-FLL stop without limits"
aircraft: ../aircraft/sd03_octorotor.yaml    # aircraft file, relative to this file

time:
  dt_s: 0.02                                 # laptop tier: 0.02 s flight steps (dual time; the demo's); resolved: tiers below
  duration_s: 12.0                           # captive spin-up and trim (about 5 s), hover until stable, the stop

solver:
  model: euler                               # the finite-volume Euler solver
  ranks: 2                                   # MPI ranks (laptop tier)
  rotor_model: actuator_disk                 # laptop tier: blade-element actuator disks; resolved blades: --tier resolved
  euler:
    mesh_preset: coarse                      # meshed and cached by the launcher
    inner: lusgs                             # matrix-free LU-SGS inner iterations, as the demo (rk2 x 4 took twice the time
    cfl: 1000                                # and lagged the converged flight more: solver_ranks/README.md, "Inner solvers")
    max_inner: 1                             # inner iterations per step, at most (as the demo)
    multigrid_levels: 3                      # a coarse-grid correction each iteration, three levels (in the time of
                                             # x 2 without it, nearer converged: solver_ranks/README.md)
    tolerance: 1e-2                          # inner residual drop that ends a step early
    output_every: 50                         # VTU of the flow every K steps (flow/flow.pvd)

initial:
  position_m: [0.0, 0.5, 0.0]                # at the target altitude of 0.5 m (001 §3.3)

control:
  law: octorotor_pd                          # PD loops and the mixing matrix (001 eqs. 7-13)
  rpm_min: 0                                 # rotor speed limits (001 §4.3: 0..4000 rpm)
  rpm_max: 4000
  rpm_limited: false                         # false: no limits, reverse rotation allowed
  octorotor_pd:
    allocation: fixed                        # as 001: M over all eight rotors, stopped or not
    trim_rpm: 2440                           # start of the captive trim (the demo's): the computed air needs
                                             # more than T = A n² gives (1930 rpm): coaxial pairs, cabin download
    # 001 gives no gains. A coaxial pair stopping rolls and pitches the aircraft at 5.7 rad/s²
    # (980 N lost 1.2 m off both axes): with the demo's loops (ω ≈ 4 rad/s) the FLU-FLL stop
    # without limits reached 20° of roll before the diagonal pair could reverse, and crashed.
    # Attitude kp 8x the demo's, kd 2x (ω ≈ 11 rad/s): both RRU and RRL reverse within 0.46 s.
    # At 4x kp (ω ≈ 8) only RRL did: the yaw loop's rudder split the coaxial pair and RRU bottomed
    # out at +5..-19 rpm after 0.8 s. Measured 2026-12-25 (README, "The three studies").
    roll:       {kp: 64000, kd: 4400}        # rpm/rad, rpm/(rad/s)
    pitch:      {kp: 160000, kd: 7200}
    yaw:        {kp: 35000, kd: 28000}
    altitude:   {kp: 28000, kd: 7600, ki: 0} # rpm/m, rpm/(m/s), rpm/(m s)
    climb_rate: {kp: 1600, kd: 0, ki: 0}     # rpm/(m/s), rpm/(m/s²), rpm/m
    speed:      {kp: 0.05, kd: 0}            # rad of pitch per m/s of forward-speed error

mission:
  phases:
    - name: spin_up                          # held captive while the wake develops; rpm trimmed to the weight
      kind: captive_trim                     # (the study starts from a developed hover; 001 §3.3)
      trim_by: rpm
      spin_up_s: 1.0                         # rotor speeds ramp up from 0 first (soft start)
      trim_rate_per_s: 3.0                   # relative rpm change per s per relative lift error
      until: {lift_balanced: {tolerance: 0.03, hold_s: 0.3}}
    - name: hover                            # 001 §3.3: roll, pitch, yaw 0, altitude 0.5 m
      kind: hover
      altitude_m: 0.5
      attitude_deg: {roll: 0, yaw: 0, pitch: 0}
      # Stable: attitude and rates settled; the PD altitude loop (no integral, as 001) holds a few cm
      # under 0.5 m while the released rotors' wake keeps developing, so the altitude band is 0.1 m.
      until: {stable: {hold_s: 0.5, attitude_deg: 0.5, rate_deg_s: 1.0, altitude_m: 0.1}}
    - name: stop                             # the sudden stop; the other rotors hold on
      kind: hover
      stop_rotors: [FLU, FLL]
      altitude_m: 0.5
      attitude_deg: {roll: 0, yaw: 0, pitch: 0}

# `flightsim run FILE --tier resolved` (or `flightsim study 001 --tier resolved`): the
# papers' own method, blades meshed behind sliding interfaces; a cluster's work.
tiers:
  laptop: {}                                 # the file as written
  resolved:
    solver.rotor_model: resolved             # blades meshed, forces from surface pressure (as the study)
    solver.ranks: 16
    time.dt_s: 8.0e-5                        # 1930 rpm turns a rotor by 0.93° per step (not given in 001)
    solver.euler.max_inner: 8                # the resolved hover check's setting (solver_ranks/README.md)
    solver.euler.output_every: 500
