# The restart tests (test_restarts.cpp, issue 22): a closed-loop mission on the solver fixture
# (2 ranks) long enough to kill a process at a random step — captive start, a PD hover with an
# altitude integral, a rotor stop — recorded, with a checkpoint every 0.5 s (250 steps).
name: restart-mission
description: captive, hover, FLU stop on the fixture; checkpoints every 0.5 s
aircraft: ../../configs/aircraft/sd03_octorotor.yaml
time: {dt_s: 0.002, duration_s: 8.0}
solver: {model: fixture, ranks: 2}
bus: {domain_id: 0, peer_timeout_s: 5.0, startup_timeout_s: 30.0}
initial:
  position_m: [0.0, 0.5, 0.0]
control:
  law: octorotor_pd
  octorotor_pd:
    roll:       {kp: 8000, kd: 2200}
    pitch:      {kp: 20000, kd: 3600}
    yaw:        {kp: 35000, kd: 28000}
    altitude:   {kp: 7000, ki: 500, kd: 3800}
    climb_rate: {kp: 1600, kd: 0}
    speed:      {kp: 0.05, kd: 0}
mission:
  phases:
    - {name: captive, kind: captive_trim, until: {after_s: 0.5}}
    - {name: hover, kind: hover, altitude_m: 0.5, until: {at_s: 3.0}}
    - {name: flu_stop, kind: hover, altitude_m: 0.5, stop_rotors: [FLU]}
output: {record: true, video: false, log_level: info}
run: {checkpoint_every_s: 0.5}
