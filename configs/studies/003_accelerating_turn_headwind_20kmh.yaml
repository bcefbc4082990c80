# Reference 003: the SD-03-like octorotor flies forward to 60 km/h and, once within 2 km/h
# of it, turns at 30° roll until the yaw passes 90°: acceleration turning flight (§3.1, §4.2),
# headwind 20 km/h (003 Table 2: u = -20 km/h).
# Units: SI; a key's suffix names its unit.
name: 003_accelerating_turn_headwind_20kmh
description: "003: accelerating turn, headwind 20 km/h"
aircraft: ../aircraft/sd03_octorotor.yaml    # aircraft file, relative to this file

time:
  dt_s: 0.02                                 # laptop tier: 0.02 s flight steps (dual time; the demo's); resolved: tiers below
  duration_s: 38.0                           # spin-up, trim, forward flight (forces over 4-8 s of it) and the turn, which
                                             # with the yaw held ends (|yaw| > 90°) 9-16 s after the roll command

solver:
  model: euler                               # the finite-volume Euler solver
  ranks: 2                                   # MPI ranks (laptop tier)
  rotor_model: actuator_disk                 # laptop tier: blade-element actuator disks; resolved blades: --tier resolved
  euler:
    mesh_preset: coarse                      # meshed and cached by the launcher
    inner: lusgs                             # matrix-free LU-SGS inner iterations, the demo's setting: nearer the
    cfl: 1000                                # converged flight than rk2 x 4 by every measure in 0.47 of its time, and
    max_inner: 1                             # this study in 27 min instead of 76 (solver_ranks/README.md, "Inner
    multigrid_levels: 1                      # solvers"; README, "The three studies")
    tolerance: 1e-2                          # inner residual drop that ends a step early
    output_every: 50                         # VTU of the flow every K steps (flow/flow.pvd)

initial:
  position_m: [0.0, 10.0, 0.0]               # in the air, clear of the ground (not given in 003)

control:
  law: octorotor_pd                          # PD loops and the mixing matrix (001 eqs. 7-13)
  rpm_min: 0                                 # rotor speed limits (001 §4.3: 0..4000 rpm)
  rpm_max: 4000
  rpm_limited: true                          # rotor speed kept within [rpm_min, rpm_max]
  octorotor_pd:
    allocation: fixed                        # as 001: M over all eight rotors, stopped or not
    trim_rpm: 2440                           # start of the captive trim (the demo's): the computed air needs
                                             # more than T = A n² gives (1930 rpm): coaxial pairs, cabin download
    roll:       {kp: 8000, kd: 2200}         # rpm/rad, rpm/(rad/s)  (the demo's gains, configs/demo.yaml)
    pitch:      {kp: 20000, kd: 3600, ki: 10000}   # rpm/(rad s): 003 holds 15° nose down (§4.1); PD alone sagged to 11-13°
    yaw:        {kp: 35000, kd: 28000}
    altitude:   {kp: 7000, kd: 3800, ki: 0}  # rpm/m, rpm/(m/s), rpm/(m s)
    climb_rate: {kp: 1600, kd: 0, ki: 0}     # rpm/(m/s), rpm/(m/s²), rpm/m
    # 003 §4.1: the pitch is held at 15° nose down through the forward flight: a gain that keeps
    # the pitch target at its limit until the speed is within 2 km/h (0.556 m/s x 0.5 > 0.26 rad)
    speed:      {kp: 0.5, kd: 0}             # rad of pitch per m/s of forward-speed error

mission:
  phases:
    - name: spin_up                          # held captive while the wake develops; rpm trimmed to the weight
      kind: captive_trim                     # (the study starts from a developed hover; 001 §3.3)
      trim_by: rpm
      spin_up_s: 1.0                         # rotor speeds ramp up from 0 first (soft start)
      trim_rate_per_s: 3.0                   # relative rpm change per s per relative lift error
      until: {lift_balanced: {tolerance: 0.03, hold_s: 0.3}}
    - name: forward                          # 003 §3.1 (2): target speed 60 km/h along +x
      kind: forward
      speed_km_h: 60
      altitude_m: 10.0
      attitude_deg: {roll: 0, yaw: 0, pitch: -15}   # at most 15° nose down (003 §4.1)
      until: {speed_within_km_h: 2}          # 003 §3.1 (3)
    - name: turn                             # 30° roll toward -z; acceleration continues
      kind: turn
      turn_mode: accelerating                # pitch stays at the forward phase's -15°
      turn_yaw: held                         # the papers' law: only the roll target changes (yaw target 0);
                                             # "coordinated" (yaw rate g tan φ / V) is ours, opt-in
      altitude_m: 10.0
      attitude_deg: {roll: -30, yaw: 0, pitch: -15}   # roll to port (-z side down) turns toward -z
      until: {yaw_beyond_deg: 90}            # 003 §3.1 (5): ended when yaw exceeds 90°
    - name: level                            # after the turn: wings level on the new heading
      kind: forward
      speed_km_h: 60
      altitude_m: 10.0
      attitude_deg: {roll: 0, yaw: 90, pitch: -15}

wind:
  speed_km_h: 20                             # 003 Table 2
  from_heading_deg: 0                        # a headwind: from ahead (+x), blowing along -x

# `flightsim run FILE --tier resolved` (or `flightsim study 003 --tier resolved`): the
# papers' own method, blades meshed behind sliding interfaces; a cluster's work.
tiers:
  laptop: {}                                 # the file as written
  resolved:
    solver.rotor_model: resolved             # blades meshed, forces from surface pressure (as the study)
    solver.ranks: 16
    time.dt_s: 8.0e-5                        # 1930 rpm turns a rotor by 0.93° per step (not given in 003)
    solver.euler.max_inner: 8                # the resolved hover check's setting (solver_ranks/README.md)
    solver.euler.output_every: 500
