# a torque phase in the dynamic mode: `--mode kinematic` cannot run it (overrideSimMode)
model:
  urdf: ../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: dynamic, output_dt: 0.5}
phases:
  - {name: push, duration: 1, controller: torque, torques: [1, 0, 0]}
