model:
  urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf
initial: {joints_deg: [0, 30, 30]
phases: []
