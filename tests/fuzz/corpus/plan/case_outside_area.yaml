model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
simulation: {mode: kinematic, output_dt: 0.5}
phases:
  - name: ptp
    duration: 5
    controller: split_ptp
    goal: {ee: [1.5, 0.5], frame: A}
