model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
model: {urdf: ../../tests/cli/cases/x.urdf}
initial: {joints_deg: [0, 30, 30]}
phases:
  - {name: a, controller: hold, duration: 2}
