# The demo run of the README's main command (001 §4.1): the SD-03-like octorotor spins up
# held captive while its wake develops and the rpm is trimmed until lift balances weight, is
# released to hover under PD control at 0.5 m, then rotor FLU stops suddenly and the other
# seven hold the attitude. The air is computed: Euler solver on 2 MPI ranks, coarse mesh,
# blade-element actuator disks (laptop scale; resolved blades need a cluster). Units: SI; a key's suffix names its unit (_deg, _deg_s, _km_h are
# converted on loading). `flightsim_check_scenario FILE` prints any file fully resolved.
name: demo                                   # run name, used in the run folder and logs
description: octorotor captive spin-up, PD hover at 0.5 m, then FLU stops (001 4.1); Euler + actuator disks on 2 ranks
aircraft: aircraft/sd03_octorotor.yaml       # aircraft file, relative to this file

time:
  dt_s: 0.02                                 # physical time step (dual time: not limited by the cells)
  duration_s: 10.0                           # flight time; or `steps:` (exactly one of them)

solver:
  model: euler                               # fixture | euler
  ranks: 2                                   # MPI ranks of the solver
  rotor_model: actuator_disk                 # actuator_disk | resolved
  euler:
    mesh_preset: coarse                      # meshed (and cached) by the launcher; or mesh_file: FILE.msh
    reconstruction: limited                  # limited | unlimited | first_order
    gradients: least_squares                 # least_squares | least_squares_nodes | green_gauss (the studies') | green_gauss_lsq_corrected
    inner: lusgs                             # rk2 | lusgs | newton_krylov (+ krylov_vectors: 20): inner solver
    cfl: 1000                                # pseudo-time CFL of the inner iterations (rk2: 2.5)
    max_inner: 1                             # inner iterations per step, at most (rk2: 4)
    tolerance: 1e-2                          # inner residual drop that ends a step early
    multigrid_levels: 1                      # lusgs: a coarse-grid correction each iteration, 0-3 levels (× 1 with one
                                             # is nearer converged than rk2 × 4 by every measure in 0.47 of its time; three
                                             # levels halve the roll peak's error but not the drift's: solver_ranks/README.md)
    output_every: 25                         # VTU/PVTU of the flow every K steps (flow/flow.pvd)
  actuator_disk:
    tip_loss: true                           # Prandtl tip loss on the blade-element loads
  resolved:                                  # read with rotor_model: resolved (blades behind sliding interfaces)
    turn_per_substep_deg: 5.0                # solver substeps per flight step: the fastest rotor turns at most this
    conservative: false                      # fluxes per overlap piece instead of eq. (4) ghost states
  fixture:                                   # the fixture's load, split over the ranks
    force_body_n: [0.0, 0.0, 0.0]            # constant force, body axes
    moment_body_nm: [0.0, 0.0, 0.0]          # constant moment, body axes
    rotor_thrust: true                       # add T = A n² along each rotor axis

bus:
  domain_id: 0                               # DDS domain, 0..232
  peer_timeout_s: 10.0                       # a peer silent this long is reported missing
  startup_timeout_s: 30.0                    # time for all processes to find each other

initial:
  position_m: [0.0, 0.5, 0.0]                # CG position, inertial axes (y up); 001 hovers at 0.5 m
  velocity_m_s: [0.0, 0.0, 0.0]              # or velocity_km_h
  attitude_deg: {roll: 0.0, yaw: 0.0, pitch: 0.0}   # or attitude_rad
  body_rates_deg_s: [0.0, 0.0, 0.0]          # about body x, y, z; or body_rates_rad_s

dynamics:
  gravity_m_s2: 9.80665                      # standard gravity
  dofs: {x: free, y: free, z: free, roll: free, yaw: free, pitch: free}   # free | fixed each

control:
  law: octorotor_pd                          # open_loop | octorotor_pd | tiltrotor
  rpm_min: 0                                 # rotor speed limits (001: 0..4000 rpm)
  rpm_max: 4000
  rpm_limited: true                          # false: no limits, reverse rotation allowed
  open_loop:                                 # used by law: open_loop only
    rpm: 1930                                # every rotor (the hover speed)
    rpm_per_rotor: {}                        # overrides by rotor name, e.g. {FLU: 0}
  octorotor_pd:                              # 001 eqs. 7-13; u in rpm, mixed by M = M̄ᵀ(M̄M̄ᵀ)⁻¹
    allocation: fixed                        # fixed (as 001) | failure_aware (re-solved without stopped rotors)
    trim_rpm: 2440                           # start of the captive trim: the computed air needs more than
                                             # T = A n² gives (1930 rpm): coaxial pairs, cabin download
    # Gains placed for the linearised SD-03 (dT/dn = 2 A n = 0.51 N/rpm per rotor):
    # attitude ω ≈ 4 rad/s, ζ ≈ 0.8; altitude ω ≈ 3 rad/s; yaw ω ≈ 2 rad/s.
    roll:       {kp: 8000, kd: 2200}         # rpm/rad, rpm/(rad/s)
    pitch:      {kp: 20000, kd: 3600}
    yaw:        {kp: 35000, kd: 28000}
    altitude:   {kp: 7000, kd: 3800, ki: 0}  # rpm/m, rpm/(m/s), rpm/(m s)
    climb_rate: {kp: 1600, kd: 0, ki: 0}     # rpm/(m/s), rpm/(m/s²), rpm/m
    speed:      {kp: 0.05, kd: 0}            # rad of pitch per m/s, per m/s²

mission:                                     # phases in order; each but the last ends on `until`
  phases:
    - name: spin_up                          # held captive while the wake develops; rpm trimmed to the weight
      kind: captive_trim
      trim_by: rpm
      spin_up_s: 1.0                         # rotor speeds ramp up from 0 first (soft start)
      trim_rate_per_s: 3.0                   # relative rpm change per s per relative lift error
      until: {lift_balanced: {tolerance: 0.03, hold_s: 0.3}}
    - name: hover                            # 001 §3.3: attitude 0, altitude 0.5 m, until stable
      kind: hover                            # captive_trim | hover | descent | forward | turn
      altitude_m: 0.5
      attitude_deg: {roll: 0, yaw: 0, pitch: 0}
      # In computed air the coaxial pairs' torques do not cancel at equal rpm and the PD yaw
      # loop keeps a few degrees of yaw error, so the phase ends on time, not on "stable".
      until: {after_s: 1.5}
    - name: flu_stop                         # 001 §4.1: sudden stop of FLU, the others hold on
      kind: hover
      stop_rotors: [FLU]
      altitude_m: 0.5
      attitude_deg: {roll: 0, yaw: 0, pitch: 0}

wind:
  velocity_m_s: [0.0, 0.0, 0.0]              # inertial axes; or velocity_km_h, or speed_km_h + from_heading_deg

output:
  record: true                               # MCAP recording of every topic
  video: true                                # viewer video
  log_level: info                            # trace | debug | info | warn | error
  field_every: 5                             # flow sampled for the viewer (field_slice) every K steps
  field_dims: [48, 48, 48]                   # lattice points; field_origin_m and field_spacing_m (body axes)
                                             # place it, default a 1.5 L cube centred 0.25 L below the CG
  field_planes:                              # finer planes for the viewer's contour plane and vectors
    - {normal: z, offset_m: -1.2, dims: [144, 144]}  # through the left rotor pairs (viewer.plane)

viewer:                                      # viewer_svc's picture (its flags override these)
  camera: chase                              # chase | side | top
  iso_surfaces:                              # quantity: speed u v w (m/s), p, q_criterion (solver units)
    - {quantity: q_criterion, value: 0.01, colour_by: speed, colour_range: [0, 30], opacity: 1.0}   # the studies' Q
    - {quantity: speed, value: 12, colour_by: speed, colour_range: [0, 30], opacity: 0.3}          # the rotor wakes
  plane: {normal: z, offset_m: -1.2, quantity: speed, colour_range: [0, 30], vector_stride: 12}     # through the left pairs
