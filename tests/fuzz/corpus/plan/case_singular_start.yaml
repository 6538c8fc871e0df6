model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [20, 0, 0]
simulation: {mode: kinematic}
phases:
  - name: ptp
    duration: 5
    controller: split_ptp
    goal: {ee: [-0.2, -0.2], frame: A}
