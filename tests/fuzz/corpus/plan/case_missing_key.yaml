model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: kinematic, output_dt: 0.5}
phases:
  - name: ptp
    controller: split_ptp
    goal: {ee: [-0.2, -0.2], frame: A}
