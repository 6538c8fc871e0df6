model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: kinematic, output_dt: 0.5}
integrator: {rtol: 0}
phases:
  - {name: hold, duration: 1, controller: hold}
