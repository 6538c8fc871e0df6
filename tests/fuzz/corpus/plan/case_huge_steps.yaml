model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
initial: {joints_deg: [0, 30, 30]}
integrator: {max_num_steps: 1e19}
phases:
  - {name: a, controller: hold, duration: 2}
