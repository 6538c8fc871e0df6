model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: dynamic, output_dt: 0.1}
phases:
  - {name: push, duration: 1, controller: torque, torques: [0.5, -0.2, 0.1]}
  - {name: hold, duration: 1, controller: hold}
