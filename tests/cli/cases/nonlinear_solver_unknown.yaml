model:
  urdf: ../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: kinematic, output_dt: 0.5}
integrator: {method: adams, nonlinear_solver: newtons}
phases:
  - {name: hold, duration: 1, controller: hold}
