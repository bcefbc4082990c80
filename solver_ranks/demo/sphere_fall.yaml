# A sphere (the mesh's "wall", diameter 1 m) thrown forward at 20 m/s and falling under
# gravity through still air: the grid accelerates with the body (MCD). Mesh: make it with
#    gmsh -3 -setnumber hwall 0.12 -setnumber hfar 1.0 /work/shared/sphere_box.geo -o sphere_box.msh
# next to this file (or point mesh_file elsewhere). Run: flightsim run sphere_fall.yaml
name: sphere-fall
description: Euler solver demo, a sphere accelerating through still air
aircraft: ../../configs/aircraft/sd03_octorotor.yaml
time: {dt_s: 0.002, steps: 40}
solver:
  model: euler
  ranks: 2
  euler: {mesh_file: sphere_box.msh, cfl: 2.5, max_inner: 10, tolerance: 1e-2, output_every: 10}
initial: {position_m: [0.0, 100.0, 0.0], velocity_m_s: [20.0, 0.0, 0.0]}
control:
  law: open_loop
  open_loop: {rpm: 0}
output: {record: false, video: false, log_level: info}
run: {checkpoint_every_s: 0.04}           # a whole-run checkpoint every 20 steps
