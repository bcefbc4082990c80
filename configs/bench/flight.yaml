# `flightsim bench flight` (issue 5): the SD-03-like octorotor hovering on blade-element
# actuator disks in computed air, coarse mesh, 2 MPI ranks, the whole loop through DDS.
# Captive (all DOFs held) at the computed-air hover rpm, so that every run does the same work.
name: bench-flight
description: octorotor hover, Euler + actuator disks, coarse mesh, 2 ranks
aircraft: ../aircraft/sd03_octorotor.yaml
time: {dt_s: 0.02, duration_s: 4.0}
solver:
  model: euler
  ranks: 2
  rotor_model: actuator_disk
  euler: {mesh_preset: coarse, cfl: 2.5, max_inner: 4, tolerance: 1e-2}
  actuator_disk: {tip_loss: true}
initial: {position_m: [0.0, 0.5, 0.0]}
dynamics: {dofs: {x: fixed, y: fixed, z: fixed, roll: fixed, yaw: fixed, pitch: fixed}}
control:
  law: open_loop
  open_loop: {rpm: 2350}
output: {record: false, video: false, log_level: info}
