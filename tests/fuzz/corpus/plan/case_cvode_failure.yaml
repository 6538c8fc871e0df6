model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: dynamic}
integrator: {max_step: 1.0e-9, max_num_steps: 50}
phases:
  - name: ptp
    duration: 5
    controller: split_ptp
    goal: {ee: [-0.2, -0.2], frame: A}
