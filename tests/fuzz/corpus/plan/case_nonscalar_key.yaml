model: {urdf: ../../tests/cli/cases/../../../models/paper_3r.urdf}
? [a]
: 1
initial: {joints_deg: [0, 30, 30]}
phases:
  - {name: a, controller: hold, duration: 2}
