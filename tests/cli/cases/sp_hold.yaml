model: {urdf: ../../../models/ets_vii.urdf}
initial: {joints_deg: [0, 30, 0, -60, 0, 40]}
phases:
  - {name: still, duration: 5, controller: hold}
