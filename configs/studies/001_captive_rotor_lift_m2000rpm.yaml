# Reference 001 Fig. 14: lift of one captive rotor against its speed, forward and reversed
# (-4000 to 4000 rpm, §4.4): the octorotor held fixed in still air, rotor FLU alone turning
# at -2000 rpm (negative: reversed), every other rotor stopped. The lift is FLU's thrust
# in rotor_loads.csv, averaged over the second half of the run.
# Units: SI; a key's suffix names its unit.
name: 001_captive_rotor_lift_m2000rpm
description: "001 Fig. 14: captive rotor FLU at -2000 rpm"
aircraft: ../aircraft/sd03_octorotor.yaml    # aircraft file, relative to this file

time:
  dt_s: 0.02                                 # laptop tier: 0.02 s steps (dual time); resolved: tiers below
  duration_s: 2.0                            # the disk's wake settles in about 1 s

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
    output_every: 0                          # no VTU

initial:
  position_m: [0.0, 0.5, 0.0]                # as in the hover of 001

dynamics:
  dofs: {x: fixed, y: fixed, z: fixed, roll: fixed, yaw: fixed, pitch: fixed}   # captive

control:
  law: open_loop                             # rotor speeds as given, no feedback
  rpm_limited: false                         # reverse rotation allowed (001 §4.3)
  open_loop:
    rpm: 0                                   # every other rotor stopped
    rpm_per_rotor: {FLU: -2000}

output:
  video: false                               # a captive measurement: the recording is enough

# `flightsim run FILE --tier resolved`: the paper's own method, blades meshed behind sliding
# interfaces; a cluster's work.
tiers:
  laptop: {}                                 # the file as written
  resolved:
    solver.rotor_model: resolved             # blades meshed, forces from surface pressure (as the study)
    solver.ranks: 16
    time.dt_s: 8.0e-5                        # 4000 rpm turns a rotor by 1.9° per step (not given in 001)
    solver.euler.max_inner: 8
