model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial:
  joints_deg: [0, 30, 30]
phases:
  - name: ptp
    duration: 5
    controler: split_ptp
    goal: {ee: [-0.2, -0.2], frame: A}
