model:
  urdf: nonplanar.urdf
  backend: planar
initial:
  joints_deg: [0, 30, 30]
phases:
  - {name: hold, duration: 1, controller: hold}
