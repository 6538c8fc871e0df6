model:
  urdf: ../../tests/cli/cases/nonplanar.urdf
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
